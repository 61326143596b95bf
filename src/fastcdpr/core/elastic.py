"""Elastic cables on any robot: stiffness K = -dW/dX and the first-order worst disturbance.

Cables are elastic chords (or pulley cables) of axial stiffness EA (``Robot.ea``): the
unstrained lengths come from the rest pose and its tensions t0, L_i0 = L_i EA/(t0_i + EA),
and at a displaced pose T_i = EA (L_i(X)/L_i0 - 1) (eqs (18)-(19) of the ufm paper, any
cable model of :func:`fastcdpr.core.robots.model.statics`). The displacement X = [dp; dtheta] is
a platform translation dp (m) and a small rotation dtheta (rad) about the base axes,
R = exp([dtheta]x) R0. W(X) = A(X) T(X) - q(X) is the net wrench (cables and gravity) about
the platform origin, zero at rest; K = -dW/dX and dT/dX are analytic (batched): per cable
the derivatives of its length and force direction with respect to its platform point
(straight: -e and -(I - e e^T)/L; pulley: :func:`fastcdpr.core.cables.pulley.pulley_gradient`;
over an outlet pulley: :func:`fastcdpr.core.cables.outlet.outlet_direction_gradient`),
chained through dc/dX = [I, -[R a]x], plus the moving arms and centre of mass.
"""

from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.outlet import outlet_cable, outlet_direction_gradient
from fastcdpr.core.cables.pulley import pulley_cable, pulley_gradient
from fastcdpr.core.rotations import skew, zyx_rate_matrix
from fastcdpr.core.ties import first_minimum
from fastcdpr.core.robots.model import Poses, Robot, as_poses, statics


def cable_lengths(robot: Robot, poses) -> np.ndarray:
    """Cable lengths (..., m), m: chords, the wrapped length of pulley cables (eq (9) of the
    ufm paper), or from the entry point over the outlet pulley (:mod:`fastcdpr.core.cables.outlet`)."""
    poses = as_poses(robot, poses)
    st = statics(robot, poses)
    length = np.linalg.norm(st.chords, axis=-1)
    pulley = robot.is_("pulley")
    if pulley.any():
        centres = st.arms[..., pulley, :] + np.asarray(poses.position)[..., None, :]
        cable = pulley_cable(robot.frame_points[pulley], robot.far_frame_points[pulley], centres, robot.pulley_radius[pulley])
        length = length.copy()
        length[..., pulley] = cable.length
    outlet = robot.has_outlet()
    if outlet.any():
        anchors = st.arms[..., outlet, :] + np.asarray(poses.position)[..., None, :]
        length = length.copy()
        length[..., outlet] = outlet_cable(robot.frame_points[outlet], robot.outlet_axis[outlet], robot.outlet_radius[outlet], anchors).length
    return length


class Elastic(NamedTuple):
    """``stiffness`` K = -dW/dX (..., 6, 6) (N/m, N/rad, N m/m, N m/rad), ``tension_gradient``
    dT/dX (..., m, 6) and the rest tensions (..., m) N."""

    stiffness: np.ndarray
    tension_gradient: np.ndarray
    tension: np.ndarray


def elastic_stiffness(robot: Robot, poses, tension: np.ndarray) -> Elastic:
    """K = -dW/dX and dT/dX at rest poses with rest tensions ``tension`` (..., m) N."""
    if not np.all(np.isfinite(robot.ea)):
        raise ValueError(f"{robot.name}: stiffness needs ea_N on every cable")
    poses = as_poses(robot, poses)
    shape = np.broadcast_shapes(poses.shape, np.shape(tension)[:-1])
    poses = Poses(np.broadcast_to(poses.position, shape + (3,)), np.broadcast_to(poses.rotation, shape + (3, 3)),
                  None if poses.base_rotation is None else np.broadcast_to(poses.base_rotation, shape + (3, 3)))
    st = statics(robot, poses)
    length = np.linalg.norm(st.chords, axis=-1)
    u = st.A[..., :3, :].swapaxes(-1, -2)  # force directions (..., m, 3)
    with np.errstate(invalid="ignore", divide="ignore"):  # straight cables: dL/dc = -e, de/dc = -(I - e e^T)/L
        d_length = -u
        d_dir = -(np.eye(3) - u[..., :, None] * u[..., None, :]) / length[..., None, None]
    pulley = robot.is_("pulley")
    if pulley.any():
        centres = st.arms[..., pulley, :] + poses.position[..., None, :]
        near, far = robot.frame_points[pulley], robot.far_frame_points[pulley]
        grad = pulley_gradient(near, far, centres, robot.pulley_radius[pulley])
        length[..., pulley] = pulley_cable(near, far, centres, robot.pulley_radius[pulley]).length
        d_length[..., pulley, :], d_dir[..., pulley, :, :] = grad.length, grad.direction
    outlet = robot.has_outlet()
    if outlet.any():  # dL/dA = -d (the tangent property), so d_length is already right
        anchors = st.arms[..., outlet, :] + poses.position[..., None, :]
        args = robot.frame_points[outlet], robot.outlet_axis[outlet], robot.outlet_radius[outlet], anchors
        length[..., outlet] = outlet_cable(*args).length
        d_dir[..., outlet, :, :] = outlet_direction_gradient(*args)
    tension = np.asarray(tension, float)
    k = robot.ea / (length * robot.ea / (tension + robot.ea))  # EA / L0 (eq (18)), N/m
    arm_skew = skew(st.arms)  # (..., m, 3, 3)
    dc = np.concatenate([np.broadcast_to(np.eye(3), arm_skew.shape), -arm_skew], axis=-1)  # dc_i/dX (..., m, 3, 6)
    dt = k[..., None] * (d_length[..., None, :] @ dc)[..., 0, :]  # (..., m, 6)
    d_force = u[..., :, None] * dt[..., None, :] + tension[..., None, None] * (d_dir @ dc)  # (..., m, 3, 6)
    d_arm = np.concatenate([np.zeros_like(arm_skew), -arm_skew], axis=-1)
    dw = np.empty(shape + (6, 6))
    dw[..., :3, :] = d_force.sum(-3)
    dw[..., 3:, :] = (arm_skew @ d_force - skew(u * tension[..., None]) @ d_arm).sum(-3)
    if not robot.com_in_base:  # the weight's moment (R c) x F_g turns with the platform
        force = -st.q[..., :3]  # the gravity force (q is the wrench the cables supply)
        com = np.einsum("...ij,j->...i", poses.rotation, robot.centre_of_mass)
        dw[..., 3:, 3:] += skew(force) @ skew(com)  # d(r x F) = (dtheta x r) x F = [F]x [r]x dtheta
    return Elastic(-dw, dt, tension)


def in_zyx_angles(elastic: Elastic, angles: np.ndarray) -> Elastic:
    """:func:`elastic_stiffness` in the coordinates X' = [p; ZYX angles (a, b, c)] of the pose
    (rad; R = Rz(a) Ry(b) Rx(c), ``angles`` (..., 3) those of the pose's R), e.g. the ufm
    paper's eq (22): dX = T dX' with T = diag(I, J), J = :func:`fastcdpr.core.rotations.
    zyx_rate_matrix` (d(small rotation) = J d(angles)), so K' = -dW/dX' = K T and dT/dX' =
    dT/dX T at any pose. The wrench W itself is unchanged (the same force and moment, N and
    N m), so no dJ/dangles term enters; it would only for the generalised forces J^T m."""
    t = zyx_rate_matrix(angles)
    change = lambda m: np.concatenate([m[..., :3], m[..., 3:] @ t], axis=-1)  # noqa: E731  (M T, T block diagonal)
    return Elastic(change(elastic.stiffness), change(elastic.tension_gradient), elastic.tension)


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
    """First-order smallest disturbance force norm (...) N that slackens a cable, over all
    directions [f; N_r m] with unit f, m (moment N_r |F|), its direction (..., 6) and cable."""

    force_N: np.ndarray
    direction: np.ndarray
    cable: np.ndarray


def worst_disturbance(elastic: Elastic, ratio: float) -> WorstDisturbance:
    """s_i = T_i / (|G_iF| + N_r |G_iM|) with G = dT/dX K^-1 (the ufm paper's disturbance
    increment method to first order; :mod:`fastcdpr.papers.ufm.disturbance`), smallest over cables."""
    sensitivity = elastic.tension_gradient @ np.linalg.inv(elastic.stiffness)
    s, direction, cable = critical_direction(sensitivity, elastic.tension, ratio)
    return WorstDisturbance(s, direction, cable)
