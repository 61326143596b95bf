"""Elastic cables on any robot: stiffness K = -dW/dX and the first-order worst disturbance.

Cables are elastic chords (or pulley cables) of axial stiffness EA (``Robot.ea``): the
unstrained lengths come from the rest pose and its tensions t0, L_i0 = L_i EA/(t0_i + EA),
and at a displaced pose T_i = EA (L_i(X)/L_i0 - 1) (eqs (18)-(19) of the ufm paper, any
cable model of :func:`fastcdpr.robots.model.statics`). The displacement X = [dp; dtheta] is
a platform translation dp (m) and a small rotation dtheta (rad) about the base axes,
R = exp([dtheta]x) R0. W(X) = A(X) T(X) - q(X) is the net wrench (cables and gravity) about
the platform origin, zero at rest; K = -dW/dX and dT/dX are central differences (batched).
"""

from typing import NamedTuple

import numpy as np

from fastcdpr.cables.outlet import outlet_cable
from fastcdpr.cables.pulley import pulley_cable
from fastcdpr.disturbance import _critical_direction
from fastcdpr.rotations import axis_angle_matrix
from fastcdpr.robots.model import Poses, Robot, as_poses, statics

FD_STEP = 1e-6  # m and rad


def cable_lengths(robot: Robot, poses) -> np.ndarray:
    """Cable lengths (..., m), m: chords, the wrapped length of pulley cables (eq (9) of the
    ufm paper), or from the entry point over the outlet pulley (:mod:`fastcdpr.cables.outlet`)."""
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


def _displaced(poses: Poses, dx: np.ndarray) -> Poses:
    angle = np.linalg.norm(dx[..., 3:], axis=-1)
    axis = np.where(angle[..., None] > 0, dx[..., 3:] / np.where(angle > 0, angle, 1.0)[..., None], [1.0, 0.0, 0.0])
    rot = axis_angle_matrix(axis, angle) @ poses.rotation
    return Poses(np.asarray(poses.position) + dx[..., :3], rot, poses.base_rotation)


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
    rest = cable_lengths(robot, poses) * robot.ea / (tension + robot.ea)
    cols_w, cols_t = [], []
    for k in range(6):
        pair = []
        for sign in (1.0, -1.0):
            dx = np.zeros(shape + (6,))
            dx[..., k] = sign * FD_STEP
            moved = _displaced(poses, dx)
            t = robot.ea * (cable_lengths(robot, moved) / rest - 1.0)
            st = statics(robot, moved)
            pair.append(((st.A @ t[..., None])[..., 0] - st.q, t))
        cols_w.append((pair[0][0] - pair[1][0]) / (2 * FD_STEP))
        cols_t.append((pair[0][1] - pair[1][1]) / (2 * FD_STEP))
    return Elastic(-np.stack(cols_w, axis=-1), np.stack(cols_t, axis=-1), np.asarray(tension, float))


class WorstDisturbance(NamedTuple):
    """First-order smallest disturbance force norm (...) N that slackens a cable, over all
    directions [f; N_r m] with unit f, m (moment N_r |F|), its direction (..., 6) and cable."""

    force_N: np.ndarray
    direction: np.ndarray
    cable: np.ndarray


def worst_disturbance(elastic: Elastic, ratio: float) -> WorstDisturbance:
    """s_i = T_i / (|G_iF| + N_r |G_iM|) with G = dT/dX K^-1 (the ufm paper's disturbance
    increment method to first order; :mod:`fastcdpr.disturbance`), smallest over cables."""
    sensitivity = elastic.tension_gradient @ np.linalg.inv(elastic.stiffness)
    s, direction, cable = _critical_direction(sensitivity, elastic.tension, ratio)
    return WorstDisturbance(s, direction, cable)
