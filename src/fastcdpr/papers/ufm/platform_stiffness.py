"""Elastic cables and the stiffness of the UFM platform, eqs (17)-(19) and (22) of the ufm paper.

The platform pose is X = [t_p; ZYX Euler angles] in the star frame S (t_p in m, angles in
rad). Cables are elastic straight-and-pulley cables of axial stiffness EA: their unstrained
lengths L_i0 come from the undisturbed pose (eq (18)) and their tensions at any pose from
T_i = EA (L_i(X) / L_i0 - 1) (eq (19)), L_i(X) from eq (9). Wrenches are in S, about the
platform's centre of gravity M (``moment_point='platform'``) or about the origin of S
(``'star'``). The stiffness is K(X) = -dW/dX of the net wrench W (cables and weight) of the
full nonlinear model, so it holds both the elastic and the
geometric (tension) terms; it is computed exactly through the pulley centres (see ``stiffness``).
Everything is batched over leading axes.
"""

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np

from fastcdpr.core.cables.pulley import PulleyCable, pulley_cable, pulley_cable_and_gradient
from fastcdpr.papers.ufm.mechanism import UFM, anchors, orientation, pulley_offsets
from fastcdpr.papers.ufm.study import tensions
from fastcdpr.core.rotations import cross, euler_matrix, skew, zyx_angles, zyx_matrix_and_derivatives

MOMENT_POINTS = ("platform", "star")


class Frame(NamedTuple):
    """What the cables of one design keep between poses (eqs (4)-(5))."""

    b: np.ndarray  # sb_i, the frame points above the pulleys (6, 3), m
    d: np.ndarray  # sd_i, those below (6, 3), m
    offsets: np.ndarray  # mp_i, the pulley centres in M (6, 3), m; z = 0
    r_u: float  # pulley radius, m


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
    def frame(self) -> Frame:
        """The design's anchors and pulley offsets, the same at every pose (read-only)."""
        b, d = anchors(self.ufm.design)
        frame = Frame(b, d, pulley_offsets(self.ufm.design), self.ufm.design.r_u)
        if frame.offsets.shape != (6, 3) or np.any(frame.offsets[:, 2] != 0.0):
            raise ValueError("the elastic model takes one design whose pulley centres lie in the platform plane")
        for a in frame[:3]:
            a.flags.writeable = False
        return frame


def _cables(model: ElasticUFM, s_R_m: np.ndarray, s_t_p: np.ndarray) -> tuple[PulleyCable, np.ndarray]:
    """The pulley cables (eqs (7)-(11)) at platform attitudes (..., 3, 3) and positions (..., 3)
    in S, and the arms sRm mp_i (..., 6, 3)."""
    f = model.frame
    arms = f.offsets @ np.swapaxes(s_R_m, -1, -2)
    return pulley_cable(f.b, f.d, arms + np.asarray(s_t_p)[..., None, :], f.r_u), arms


class RestState(NamedTuple):
    """The undisturbed pose and what the elastic model needs from it (batched)."""

    pose: np.ndarray  # X0 (..., 6)
    unstrained: np.ndarray  # L_i0 (..., 6), eq (18)
    weight: np.ndarray  # the platform's weight in S (..., 3), N
    tension: np.ndarray  # T_i at X0 (..., 6), N (the rigid solution, eq (13))


def rest_state(model: ElasticUFM, theta, phi) -> RestState:
    """X0, L_i0 = L_i EA / (T_i + EA) (eq (18)) and the weight in S at the poses (theta, phi)."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    ufm = model.ufm
    attitude = orientation(theta, phi)
    s_R_m = attitude.s_R_m
    t_p = np.zeros(theta.shape + (3,))
    t_p[..., 2] = ufm.design.z_p
    pose = np.concatenate([t_p, zyx_angles(s_R_m)], axis=-1)
    length = _cables(model, s_R_m, t_p)[0].length
    t0 = tensions(ufm, theta, phi)
    weight = -ufm.weight_N * attitude.g_R_s[..., 2, :]
    return RestState(pose, length * model.ea_N / (t0 + model.ea_N), weight, t0)


def cable_tensions(model: ElasticUFM, rest: RestState, pose: np.ndarray) -> np.ndarray:
    """T_i = EA (L_i(X) / L_i0 - 1), eq (19), N (..., 6); negative means slack."""
    cable, _ = _cables(model, euler_matrix("ZYX", pose[..., 3:]), pose[..., :3])
    return model.ea_N * (cable.length / rest.unstrained - 1.0)


def net_wrench(model: ElasticUFM, rest: RestState, pose: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Net wrench of the cables and the weight on the platform at ``pose`` (..., 6), in S about
    the moment point, and the cable tensions (..., 6). Zero at the rest pose."""
    cable, arms = _cables(model, euler_matrix("ZYX", pose[..., 3:]), pose[..., :3])
    t = model.ea_N * (cable.length / rest.unstrained - 1.0)
    forces = cable.direction * t[..., None]
    if model.moment_point == "star":
        arms = arms + pose[..., None, :3]
    force = forces.sum(-2) + rest.weight
    moment = cross(arms, forces).sum(-2)
    if model.moment_point == "star":
        moment = moment + cross(pose[..., :3], rest.weight)
    return np.concatenate([force, moment], axis=-1), t


def stiffness(model: ElasticUFM, rest: RestState, pose: np.ndarray, tension_gradient: bool = True):
    """K = -dW/dX (..., 6, 6), eq (22), with dT/dX (..., 6, 6; None unless ``tension_gradient``)
    and the tensions at ``pose``.

    Analytic: the chain rule through the pulley centres p_i = t_p + R(angles) mp_i, with the
    exact derivatives of each pulley cable's length and force direction with respect to its
    pulley centre (:func:`fastcdpr.core.cables.pulley.pulley_cable_and_gradient`, eqs (7)-(11) as printed).
    Holds the elastic term (dT/dX) and the geometric terms (T du/dX and the moving arms).

    Per cable, J_i = dF_i/dp_i = u_i (dT_i/dp_i)^T + T_i du_i/dp_i (3 x 3). The pulley offsets
    mp_i = (x_i, y_i, 0) lie in the platform plane (eq (5)), so the arm R mp_i = x_i R_x + y_i R_y
    (R_x, R_y the first two columns of R) and its derivative darm_i = x_i G_x + y_i G_y
    (G_c[:, k] = dR/dangle_k [:, c]) are linear in (x_i, y_i): the sums over cables of
    J_i, [arm_i]x J_i, J_i darm_i, [arm_i]x J_i darm_i and [F_i]x darm_i reduce to the sums of
    J_i and F_i weighted by 1, x_i, y_i, x_i^2, x_i y_i, y_i^2 (one matrix product) and a few
    3 x 3 products per pose."""
    b, d, mp, r_u = model.frame
    _, dr = zyx_matrix_and_derivatives(pose[..., 3:])
    r = euler_matrix("ZYX", pose[..., 3:])  # R as cable_tensions builds it: the same tensions, bit for bit
    pulleys = mp @ np.swapaxes(r, -1, -2) + pose[..., None, :3]
    base, grad = pulley_cable_and_gradient(b, d, pulleys, r_u)
    t = model.ea_N * (base.length / rest.unstrained - 1.0)  # eq (19), as cable_tensions
    dt_dp = (model.ea_N / rest.unstrained)[..., None] * grad.length  # dT_i/dp_i (..., 6, 3)
    force = base.direction * t[..., None]
    jac = base.direction[..., :, None] * dt_dp[..., None, :] + t[..., None, None] * grad.direction
    x, y = mp[:, 0], mp[:, 1]
    weights = np.stack([np.ones_like(x), x, y, x * x, x * y, y * y], axis=-1)  # (6 cables, 6)
    per_cable = np.concatenate([jac.reshape(jac.shape[:-2] + (9,)), force], axis=-1)  # (..., 6, 12)
    sums = np.moveaxis(weights.T @ per_cable, -2, 0)  # (6, ..., 12)
    s1, sx, sy, sxx, sxy, syy = (w[..., :9].reshape(w.shape[:-1] + (3, 3)) for w in sums)
    gx, gy = (np.ascontiguousarray(np.swapaxes(dr[..., c], -1, -2)) for c in (0, 1))
    rx, ry = skew(r[..., :, 0]), skew(r[..., :, 1])
    dw = np.empty(pose.shape[:-1] + (6, 6))
    dw[..., :3, :3] = s1
    dw[..., :3, 3:] = f_angles = sx @ gx + sy @ gy
    dw[..., 3:, :3] = rx @ sx + ry @ sy
    dw[..., 3:, 3:] = (rx @ (sxx @ gx + sxy @ gy) + ry @ (sxy @ gx + syy @ gy)
                       - skew(sums[1][..., 9:]) @ gx - skew(sums[2][..., 9:]) @ gy)
    if model.moment_point == "star":  # the lever is the pulley centre t_p + arm, and the weight has a moment
        lever = skew(pose[..., :3])
        dw[..., 3:, :3] += lever @ s1 - skew(sums[0][..., 9:] + rest.weight)
        dw[..., 3:, 3:] += lever @ f_angles
    if not tension_gradient:
        return -dw, None, t
    dt = np.concatenate([dt_dp, (x[:, None] * dt_dp) @ gx + (y[:, None] * dt_dp) @ gy], axis=-1)  # (..., 6, 6)
    return -dw, dt, t
