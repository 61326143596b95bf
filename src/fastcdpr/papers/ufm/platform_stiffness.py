"""The elastic UFM of the ufm paper (eqs (17)-(19), (22)) in its own coordinates, on the core's
stiffness (:mod:`fastcdpr.core.elastic`).

The platform pose is X = [t_p; ZYX Euler angles] in the star frame S (t_p in m, angles in
rad, R = Rz(a) Ry(b) Rx(c) = sRm). The cables are the UFM robot's pulley cables
(:func:`fastcdpr.papers.ufm.robot.ufm_model`) of axial stiffness EA: unstrained lengths from
the undisturbed pose (eq (18)), tensions T_i = EA (L_i(X) / L_i0 - 1) (eq (19)). Wrenches are
in S about the platform's centre M (``moment_point='platform'``, the robot's platform origin)
or about the origin of S (``'star'``, :func:`fastcdpr.core.elastic.about_point`). The
stiffness K(X) = -dW/dX of eq (22) is the core's K, taken from small rotations to the ZYX
angles by :func:`fastcdpr.core.elastic.in_zyx_angles`. Everything is batched over leading axes.
"""

from dataclasses import dataclass, replace
from functools import cached_property
from typing import NamedTuple

import numpy as np

from fastcdpr.core.elastic import Elastic, about_point, cable_lengths, elastic_state, in_zyx_angles, unstrained_lengths
from fastcdpr.core.robots.model import Poses, Robot
from fastcdpr.core.rotations import euler_matrix, zyx_angles
from fastcdpr.papers.ufm.mechanism import UFM, orientation
from fastcdpr.papers.ufm.robot import ufm_model
from fastcdpr.papers.ufm.study import tensions

MOMENT_POINTS = ("platform", "star")
STAR_ORIGIN = np.zeros(3)


@dataclass(frozen=True)
class ElasticUFM:
    """A UFM with elastic cables of axial stiffness ``ea_N`` = E A (N) and a moment point."""

    ufm: UFM
    ea_N: float
    moment_point: str = "platform"

    def __post_init__(self):
        if self.moment_point not in MOMENT_POINTS:
            raise ValueError(f"moment_point must be one of {MOMENT_POINTS}, got {self.moment_point!r}")
        if not self.ea_N > 0:
            raise ValueError(f"ea_N must be positive, got {self.ea_N}")

    @cached_property
    def robot(self) -> Robot:
        """The UFM's robot with cables of axial stiffness EA (one design)."""
        robot = ufm_model(self.ufm)
        if robot.batch_shape != ():
            raise ValueError("the elastic model takes one design, not a batch of designs")
        return replace(robot, ea=np.full(robot.m, float(self.ea_N)))

    @property
    def moment_about(self):
        """The base point the moments are taken about, None for the platform origin M."""
        return STAR_ORIGIN if self.moment_point == "star" else None


class RestState(NamedTuple):
    """The undisturbed pose and what the elastic model needs from it (batched)."""

    pose: np.ndarray  # X0 (..., 6)
    unstrained: np.ndarray  # L_i0 (..., 6), eq (18)
    tension: np.ndarray  # T_i at X0 (..., 6), N (the rigid solution, eq (13))
    base_rotation: np.ndarray  # gRs (..., 3, 3): the tilt of S, which sets the weight's direction in S


def core_poses(rest: RestState, pose: np.ndarray) -> Poses:
    """The core's poses of X = [t_p; ZYX angles] (..., 6) with the tilts of ``rest``."""
    return Poses(pose[..., :3], euler_matrix("ZYX", pose[..., 3:]), rest.base_rotation)


def rest_state(model: ElasticUFM, theta, phi) -> RestState:
    """X0, L_i0 = L_i EA / (T_i + EA) (eq (18)) and the tilt of S at the poses (theta, phi)."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    attitude = orientation(theta, phi)
    t_p = np.zeros(theta.shape + (3,))
    t_p[..., 2] = model.ufm.design.z_p
    pose = np.concatenate([t_p, zyx_angles(attitude.s_R_m)], axis=-1)
    t0 = tensions(model.ufm, theta, phi)
    rest = RestState(pose, None, t0, attitude.g_R_s)
    return rest._replace(unstrained=unstrained_lengths(model.robot, core_poses(rest, pose), t0))


def state(model: ElasticUFM, rest: RestState, pose: np.ndarray) -> Elastic:
    """K = -dW/dX (eq (22)) and dT/dX in X = [t_p; ZYX angles], the tensions (eq (19)) and the
    net wrench of the cables and the weight in S about the moment point, at ``pose`` (..., 6)."""
    el = in_zyx_angles(elastic_state(model.robot, core_poses(rest, pose), rest.unstrained), pose[..., 3:])
    return el if model.moment_about is None else about_point(el, pose[..., :3], model.moment_about)


def cable_tensions(model: ElasticUFM, rest: RestState, pose: np.ndarray) -> np.ndarray:
    """T_i = EA (L_i(X) / L_i0 - 1), eq (19), N (..., 6); negative means slack."""
    return model.ea_N * (cable_lengths(model.robot, core_poses(rest, pose)) / rest.unstrained - 1.0)


def stiffness(model: ElasticUFM, rest: RestState, pose: np.ndarray, tension_gradient: bool = True):
    """K = -dW/dX (..., 6, 6), eq (22), with dT/dX (..., 6, 6; None unless ``tension_gradient``)
    and the tensions at ``pose`` (:func:`state`)."""
    el = state(model, rest, pose)
    return el.stiffness, el.tension_gradient if tension_gradient else None, el.tension
