"""Elastic cables on any robot: stiffness K = -dW/dX and the first-order worst disturbance.

Cables are elastic chords (or pulley cables) of axial stiffness EA (``Robot.ea``): the
unstrained lengths come from the rest pose and its tensions t0, L_i0 = L_i EA/(t0_i + EA),
and at a displaced pose T_i = EA (L_i(X)/L_i0 - 1) (eqs (18)-(19) of the ufm paper, any
cable model of :func:`fastcdpr.core.robots.model.statics`; a model may give its own dT/dL,
:meth:`~fastcdpr.core.cables.model.CableModel.axial_stiffness`). The displacement X = [dp; dtheta] is
a platform translation dp (m) and a small rotation dtheta (rad) about the base axes,
R = exp([dtheta]x) R0. W(X) = A(X) T(X) - q(X) is the net wrench (cables and gravity) about
the platform origin, zero at rest; K = -dW/dX and dT/dX are analytic and batched, from each
model's derivatives of a cable's length and force direction u with respect to its platform
point A (:meth:`~fastcdpr.core.cables.model.CableModel.gradients`; straight: -e and
-(I - e e^T)/L; pulley: :func:`fastcdpr.core.cables.pulley.pulley_gradient`; over an outlet
pulley: :func:`fastcdpr.core.cables.outlet.outlet_direction_gradient`). With dA_i/dX =
[I, -[a_i]x] (a_i = R a_i0 the arm), k_i = dT_i/dL_i and J_i = dF_i/dA_i = u_i k_i (dL_i/dA)^T
+ T_i du_i/dA for the cable force F_i = T_i u_i:

    dT_i/dX = k_i [dL_i/dA, a_i x dL_i/dA],
    -K = sum_i [[J_i, -J_i [a_i]x], [[a_i]x J_i, -[a_i]x J_i [a_i]x + [F_i]x [a_i]x]]
         + [[0, 0], [0, [F_g]x [R c]x]]   (the weight F_g at a centre of mass c turning with the platform),

the kernel of every disturbance study, assembled without per-cable matrix products: J_i and
J_i [a_i]x are elementwise cross products, and since a_i = sum_k a0_ik r_k (r_k the columns of
R, a0_i the platform point), sum_i [a_i]x M_i = sum_k [r_k]x S_k with S_k = sum_i a0_ik M_i
(the cable sums weighted by 1 and a0_ik: one matrix product) and, per pose, Q = R [S_1; S_2;
S_3] giving (sum_k [r_k]x S_k)_x = Q_y,z - Q_z,y for (x, y, z) cyclic (a second one). :func:`about_point` moves the moment to a
fixed point of the base, :func:`in_zyx_angles` takes X to ZYX angles.
"""

from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.model import CableModel
from fastcdpr.core.rotations import cross, skew, zyx_rate_matrix
from fastcdpr.core.ties import first_minimum
from fastcdpr.core.robots.model import Poses, Robot, as_poses, gravity_wrench


def cable_lengths(robot: Robot, poses) -> np.ndarray:
    """Cable lengths (..., m), m: chords, the wrapped length of pulley cables (eq (9) of the
    ufm paper), or from the entry point over the outlet pulley (:mod:`fastcdpr.core.cables.outlet`)."""
    attach = _attachments(robot, as_poses(robot, poses), ())[1]
    length = np.empty(attach.shape[:-1])
    for group in robot.cables:
        length[..., group.index] = group.lengths(robot.frame_points[..., group.index, :], attach[..., group.index, :])
    return length


def _attachments(robot: Robot, poses: Poses, shape: tuple) -> tuple[np.ndarray, np.ndarray]:
    """The arms R a_i and the attachment points p + R a_i (..., m, 3) in the base frame, m,
    broadcast with ``shape``."""
    shape = np.broadcast_shapes(poses.shape, robot.batch_shape, shape)
    rotation = np.broadcast_to(poses.rotation, shape + (3, 3))
    arms = robot.platform_points @ np.swapaxes(rotation, -1, -2)
    return arms, arms + np.broadcast_to(poses.position, shape + (3,))[..., None, :]


class Elastic(NamedTuple):
    """``stiffness`` K = -dW/dX (..., 6, 6) (N/m, N/rad, N m/m, N m/rad), ``tension_gradient``
    dT/dX (..., m, 6), the tensions T (..., m) N and the net wrench W = A T - q (..., 6) (N,
    N m; zero at an equilibrium), all at the same poses."""

    stiffness: np.ndarray
    tension_gradient: np.ndarray
    tension: np.ndarray
    wrench: np.ndarray


def elastic_stiffness(robot: Robot, poses, tension: np.ndarray) -> Elastic:
    """K = -dW/dX and dT/dX at rest poses with rest tensions ``tension`` (..., m) N (the
    unstrained lengths those of eq (18), so dT_i/dL_i = EA / L_i0)."""
    return _elastic(robot, poses, tension=np.asarray(tension, float))


def unstrained_lengths(robot: Robot, poses, tension: np.ndarray) -> np.ndarray:
    """L_i0 = L_i EA / (T_i + EA) (..., m), m: the unstrained lengths of cables at tension
    ``tension`` (..., m) N at ``poses`` (eq (18) of the ufm paper)."""
    return cable_lengths(robot, poses) * robot.ea / (np.asarray(tension, float) + robot.ea)


def elastic_state(robot: Robot, poses, unstrained: np.ndarray) -> Elastic:
    """K, dT/dX, the tensions T_i = EA (L_i(X) / L_i0 - 1) (eq (19) of the ufm paper; negative:
    slack) and the net wrench W at any, e.g. displaced, ``poses`` of cables of unstrained
    lengths ``unstrained`` (..., m) m (:func:`unstrained_lengths`)."""
    for group in robot.cables:
        if type(group).axial_stiffness is not CableModel.axial_stiffness:
            raise ValueError(f"{robot.name}: the {group.name} model has its own dT/dL; elastic_state takes "
                             "cables of axial stiffness EA (eq (19))")
    return _elastic(robot, poses, unstrained=np.asarray(unstrained, float))


_Y, _Z = np.array([1, 2, 0]), np.array([2, 0, 1])  # (x, y, z) cyclic: (a x b)_x = a_y b_z - a_z b_y


def _rows_cross(v: np.ndarray, mat: np.ndarray) -> np.ndarray:
    """-M [v]x: each row of M (..., 3, 3) crossed with v (..., 3) from the left, v x M_j."""
    return cross(v[..., None, :], mat)


def _elastic(robot: Robot, poses, tension=None, unstrained=None) -> Elastic:
    """The :class:`Elastic` at ``poses`` with the given ``tension`` or, from the
    unstrained lengths, T = EA (L / L0 - 1) (eq (19)); see :func:`elastic_stiffness`."""
    poses = as_poses(robot, poses)
    shape = np.broadcast_shapes(poses.shape, robot.batch_shape,
                                np.shape(tension if unstrained is None else unstrained)[:-1])
    arms, attach = _attachments(robot, poses, shape)
    rotation, position = np.broadcast_to(poses.rotation, shape + (3, 3)), np.broadcast_to(poses.position, shape + (3,))
    m = robot.m
    length, u, d_length, d_dir = np.empty(shape + (m,)), np.empty(shape + (m, 3)), np.empty(shape + (m, 3)), \
        np.empty(shape + (m, 3, 3))
    for group in robot.cables:
        i = group.index
        length[..., i], u[..., i, :], d_length[..., i, :], d_dir[..., i, :, :] = group.gradients(
            robot.frame_points[..., i, :], attach[..., i, :])
    t = robot.ea * (length / unstrained - 1.0) if unstrained is not None else np.broadcast_to(tension, shape + (m,))
    k = np.empty(shape + (m,))
    for group in robot.cables:
        i = group.index
        try:
            k[..., i] = group.axial_stiffness(length[..., i], t[..., i], robot.ea[..., i])
        except ValueError as err:
            raise ValueError(f"{robot.name}: {err}") from None
    dt_da = k[..., None] * d_length  # dT_i/dA_i (..., m, 3)
    dt = np.concatenate([dt_da, cross(arms, dt_da)], axis=-1)  # dA/dX = [I, -[a]x]: dL/dtheta = a x dL/dA
    force = t[..., None] * u
    jac = t[..., None, None] * d_dir + u[..., :, None] * dt_da[..., None, :]  # J_i = dF_i/dA_i (..., m, 3, 3)
    rot = _rows_cross(arms, jac)  # B_i = -J_i [a_i]x: dF_i/dtheta
    # [a_i]x M_i = sum_k a0_ik [r_k]x M_i (a_i = R a0_i, r_k the columns of R): the moment rows
    # need only the cable sums of J_i, B_i and F_i weighted by 1 and a0_ik, one matrix product
    ones = np.ones(robot.platform_points.shape[:-1] + (1,))
    weights = np.swapaxes(np.concatenate([ones, robot.platform_points], axis=-1), -1, -2)  # (..., 4, m)
    sums = weights @ np.concatenate([jac.reshape(shape + (m, 9)), rot.reshape(shape + (m, 9)), force], axis=-1)
    dw = np.empty(shape + (6, 6))
    dw[..., :3, :] = np.swapaxes(sums[..., 0, :18].reshape(shape + (2, 3, 3)), -3, -2).reshape(shape + (3, 6))  # [J, B] summed
    # Q = R [S_1; S_2; S_3] stacks Q[y, .] = sum_k r_k[y] S_k, so that (sum_k [r_k]x S_k)[x] = Q[y, z] - Q[z, y]
    # for (x, y, z) cyclic: the moment rows from one matrix product per pose
    q = rotation @ sums[..., 1:, :]  # (..., 3, 21)
    q_jb = q[..., :18].reshape(shape + (3, 2, 3, 3))  # [y, J or B, z, column]
    dw[..., 3:, :] = np.moveaxis(q_jb[..., _Y, :, _Z, :] - q_jb[..., _Z, :, _Y, :], 0, -3).reshape(shape + (3, 6))
    # - [F_i]x d(a_i) with d(a_i)/dtheta = -[a_i]x: sum_i [F_i]x [a_i]x = sum_k [G_k]x [r_k]x (G_k = sum_i a0_ik F_i)
    # = sum_k r_k G_k^T - (G_k . r_k) I = Q_G - tr(Q_G) I
    q_g = q[..., 18:]
    dw[..., 3:, 3:] += q_g
    dw[..., 3:, 3:] -= np.trace(q_g, axis1=-2, axis2=-1)[..., None, None] * np.eye(3)
    gravity = gravity_wrench(robot, Poses(position, rotation, poses.base_rotation))
    if not robot.com_in_base and robot.centre_of_mass.any():  # the weight's moment (R c) x F_g turns with the platform
        com = np.einsum("...ij,...j->...i", rotation, robot.centre_of_mass)
        dw[..., 3:, 3:] += skew(gravity[..., :3]) @ skew(com)  # d(r x F) = (dtheta x r) x F = [F]x [r]x dtheta
    wrench = np.concatenate([sums[..., 0, 18:], q_g[..., _Y, _Z] - q_g[..., _Z, _Y]], axis=-1) + gravity  # sum_i a_i x F_i
    return Elastic(-dw, dt, t, wrench)


def about_point(elastic: Elastic, position: np.ndarray, point) -> Elastic:
    """The wrench and stiffness with the moment about a point ``point`` (3,) m fixed in the base
    frame instead of the platform origin at ``position`` (..., 3) m: W_o = [F; M + (p - o) x F],
    so -dW_o/dX = [[I, 0], [[p - o]x, I]] K + [[0, 0], [[F]x, 0]] (the lever p - o moves with
    the translation, d((p - o) x F)/dp = -[F]x; F the net force, zero at an equilibrium).
    dT/dX is unchanged."""
    lever = np.asarray(position, float) - np.asarray(point, float)
    k = elastic.stiffness.copy()
    k[..., 3:, :] += skew(lever) @ elastic.stiffness[..., :3, :]
    k[..., 3:, :3] += skew(elastic.wrench[..., :3])
    wrench = elastic.wrench.copy()
    wrench[..., 3:] += cross(lever, elastic.wrench[..., :3])
    return elastic._replace(stiffness=k, wrench=wrench)


def in_zyx_angles(elastic: Elastic, angles: np.ndarray) -> Elastic:
    """:func:`elastic_stiffness` in the coordinates X' = [p; ZYX angles (a, b, c)] of the pose
    (rad; R = Rz(a) Ry(b) Rx(c), ``angles`` (..., 3) those of the pose's R), e.g. the ufm
    paper's eq (22): dX = T dX' with T = diag(I, J), J = :func:`fastcdpr.core.rotations.
    zyx_rate_matrix` (d(small rotation) = J d(angles)), so K' = -dW/dX' = K T and dT/dX' =
    dT/dX T at any pose. The wrench W itself is unchanged (the same force and moment, N and
    N m), so no dJ/dangles term enters; it would only for the generalised forces J^T m."""
    t = zyx_rate_matrix(angles)
    change = lambda m: np.concatenate([m[..., :3], m[..., 3:] @ t], axis=-1)  # noqa: E731  (M T, T block diagonal)
    return elastic._replace(stiffness=change(elastic.stiffness), tension_gradient=change(elastic.tension_gradient))


def critical_direction(sensitivity: np.ndarray, tension: np.ndarray, ratio: float):
    """First-order worst case from dT/dDeltaF = dT/dX K^-1 (..., 6, 6): per cable i the
    smallest s with T_i + s min_{f,m} (G_iF f + N_r G_iM m) = 0 is
    s_i = T_i / (|G_iF| + N_r |G_iM|); returns (s, direction, cable) of the smallest."""
    g_f, g_m = sensitivity[..., :3], sensitivity[..., 3:]
    nf, nm = np.linalg.norm(g_f, axis=-1), np.linalg.norm(g_m, axis=-1)
    s = np.where(tension > 0, tension, 0.0) / (nf + ratio * nm)
    c = first_minimum(s)
    pick = lambda a: np.take_along_axis(a, c[..., None, None], axis=-2)[..., 0, :]  # noqa: E731
    f = -pick(g_f) / np.take_along_axis(nf, c[..., None], -1)
    m = -pick(g_m) / np.take_along_axis(nm, c[..., None], -1)
    return np.take_along_axis(s, c[..., None], -1)[..., 0], np.concatenate([f, ratio * m], axis=-1), c


class WorstDisturbance(NamedTuple):
    """Smallest disturbance force norm (...) N that slackens a cable, over all directions
    [f; N_r m] with unit f, m (moment N_r |F|), its direction (..., 6) and cable: to first
    order (:func:`worst_disturbance`) or exactly (:mod:`fastcdpr.core.disturbance_search`)."""

    force_N: np.ndarray
    direction: np.ndarray
    cable: np.ndarray


def worst_disturbance(elastic: Elastic, ratio: float) -> WorstDisturbance:
    """s_i = T_i / (|G_iF| + N_r |G_iM|) with G = dT/dX K^-1 (the ufm paper's disturbance
    increment method to first order; :mod:`fastcdpr.papers.ufm.disturbance`), smallest over cables."""
    sensitivity = elastic.tension_gradient @ np.linalg.inv(elastic.stiffness)
    s, direction, cable = critical_direction(sensitivity, elastic.tension, ratio)
    return WorstDisturbance(s, direction, cable)
