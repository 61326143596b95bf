"""Elastic cables on any robot: stiffness K = -dW/dX and the first-order worst disturbance.

Cables are elastic chords (or pulley cables) of axial stiffness EA (``Robot.ea``): the
unstrained lengths come from the rest pose and its tensions t0, L_i0 = L_i EA/(t0_i + EA),
and at a displaced pose T_i = EA (L_i(X)/L_i0 - 1) (eqs (18)-(19) of the ufm paper, any
cable model of :func:`fastcdpr.core.robots.model.statics`; a model may give its own dT/dL,
:meth:`~fastcdpr.core.cables.model.CableModel.axial_stiffness`). The displacement X = [dp; dtheta] is
a platform translation dp (m) and a small rotation dtheta (rad) about the base axes,
R = exp([dtheta]x) R0. W(X) = A(X) T(X) - q(X) is the net wrench (cables and gravity) about
the platform origin, zero at rest; K = -dW/dX and dT/dX are analytic (batched): per cable
the derivatives of its length and force direction with respect to its platform point
(straight: -e and -(I - e e^T)/L; pulley: :func:`fastcdpr.core.cables.pulley.pulley_gradient`;
over an outlet pulley: :func:`fastcdpr.core.cables.outlet.outlet_direction_gradient`),
chained through dc/dX = [I, -[R a]x] (:meth:`~fastcdpr.core.cables.model.CableModel.pose_derivatives`),
plus the moving arms and centre of mass.
"""

from typing import NamedTuple

import numpy as np

from fastcdpr.core.rotations import skew, zyx_rate_matrix
from fastcdpr.core.ties import first_minimum
from fastcdpr.core.robots.model import Poses, Robot, as_poses, statics


def cable_lengths(robot: Robot, poses) -> np.ndarray:
    """Cable lengths (..., m), m: chords, the wrapped length of pulley cables (eq (9) of the
    ufm paper), or from the entry point over the outlet pulley (:mod:`fastcdpr.core.cables.outlet`)."""
    poses = as_poses(robot, poses)
    attach = statics(robot, poses).arms + np.asarray(poses.position)[..., None, :]
    length = np.empty(attach.shape[:-1])
    for group in robot.cables:
        length[..., group.index] = group.lengths(robot.frame_points[..., group.index, :], attach[..., group.index, :])
    return length


class Elastic(NamedTuple):
    """``stiffness`` K = -dW/dX (..., 6, 6) (N/m, N/rad, N m/m, N m/rad), ``tension_gradient``
    dT/dX (..., m, 6) and the rest tensions (..., m) N."""

    stiffness: np.ndarray
    tension_gradient: np.ndarray
    tension: np.ndarray


def elastic_stiffness(robot: Robot, poses, tension: np.ndarray) -> Elastic:
    """K = -dW/dX and dT/dX at rest poses with rest tensions ``tension`` (..., m) N."""
    poses = as_poses(robot, poses)
    shape = np.broadcast_shapes(poses.shape, np.shape(tension)[:-1])
    poses = Poses(np.broadcast_to(poses.position, shape + (3,)), np.broadcast_to(poses.rotation, shape + (3, 3)),
                  None if poses.base_rotation is None else np.broadcast_to(poses.base_rotation, shape + (3, 3)))
    st = statics(robot, poses)
    attach = st.arms + poses.position[..., None, :]
    tension = np.asarray(tension, float)
    m = robot.m
    dl, d_column, k = np.empty(shape + (m, 6)), np.empty(shape + (m, 6, 6)), np.empty(shape + (m,))
    for group in robot.cables:
        i = group.index
        length, dl[..., i, :], d_column[..., i, :, :] = group.pose_derivatives(
            robot.frame_points[..., i, :], attach[..., i, :], st.arms[..., i, :])
        try:
            k[..., i] = group.axial_stiffness(length, tension[..., i], robot.ea[i])
        except ValueError as err:
            raise ValueError(f"{robot.name}: {err}") from None
    dt = k[..., None] * dl  # (..., m, 6)
    dw = st.A @ dt + np.einsum("...i,...ijk->...jk", tension, d_column)  # d(A T) = A dT + sum_i T_i dA_i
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
