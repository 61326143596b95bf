"""The exact worst disturbance of any robot with elastic cables (beyond the first order of
:func:`fastcdpr.core.elastic.worst_disturbance`), batched over poses.

A disturbance is Delta F = s [f; N_r m] with unit f and m (eqs (20)-(21) of the ufm paper): s
is the force norm (N), N_r the moment-to-force ratio (m). The cables have the unstrained
lengths L_i0 of their rest poses (eq (18)) and the tensions T_i = EA (L_i(X) / L_i0 - 1) of
eq (19) at a displaced pose X; a cable is slack when T_i <= 0. The pose under a load is the
equilibrium W(X) + Delta F = 0 of the net wrench (:func:`fastcdpr.core.elastic.elastic_state`),
by Newton in X = [dp; small rotation]; the onset of slack along a direction is bisected;
the direction is then re-aligned with the first-order critical direction at the onset pose.
Moments are about the platform origin, or with ``moment_about`` about a point fixed in the
base frame (m; :func:`fastcdpr.core.elastic.about_point`), for the net wrench and the load alike.
"""

from typing import NamedTuple

import numpy as np

from fastcdpr.core.elastic import Elastic, about_point, critical_direction, elastic_state
from fastcdpr.core.robots.model import Poses, Robot
from fastcdpr.core.rotations import axis_angle_matrix
from fastcdpr.core.ties import first_minimum


def elastic_at(robot: Robot, poses: Poses, unstrained: np.ndarray, moment_about=None) -> Elastic:
    """:func:`fastcdpr.core.elastic.elastic_state` with the moments about ``moment_about``
    (a base point (3,), m; None: the platform origin)."""
    el = elastic_state(robot, poses, unstrained)
    return el if moment_about is None else about_point(el, poses.position, moment_about)


def displaced(poses: Poses, dx: np.ndarray) -> Poses:
    """The poses moved by dx (..., 6) = [dp (m); a rotation vector dtheta about the base axes
    (rad)]: p + dp and R = exp([dtheta]x) R."""
    angle = np.linalg.norm(dx[..., 3:], axis=-1)
    axis = np.where(angle[..., None] > 0, dx[..., 3:] / np.where(angle > 0, angle, 1.0)[..., None], [1.0, 0.0, 0.0])
    return Poses(poses.position + dx[..., :3], axis_angle_matrix(axis, angle) @ poses.rotation, poses.base_rotation)


def _where(mask: np.ndarray, a: Poses, b: Poses) -> Poses:
    """The poses of ``a`` where ``mask`` (...), else those of ``b`` (same base rotations)."""
    return Poses(np.where(mask[..., None], a.position, b.position),
                 np.where(mask[..., None, None], a.rotation, b.rotation), a.base_rotation)


def equilibrium(robot: Robot, poses: Poses, unstrained: np.ndarray, load: np.ndarray, moment_about=None,
                tol: float = 1e-9, max_iter: int = 30) -> tuple[Poses, Elastic]:
    """The poses X where the net wrench balances the disturbance ``load`` (..., 6) (N, N m):
    W(X) + load = 0, by Newton from ``poses`` (X <- X + K^-1 (W + load), K = -dW/dX), to
    |W + load| < ``tol`` m g; the poses and the :class:`~fastcdpr.core.elastic.Elastic`
    there (tensions eq (19)). Raises if Newton does not converge."""
    for _ in range(max_iter):
        el = elastic_at(robot, poses, unstrained, moment_about)
        residual = el.wrench + load
        if np.max(np.abs(residual)) < tol * robot.weight:
            return poses, el
        poses = displaced(poses, np.linalg.solve(el.stiffness, residual[..., None])[..., 0])
    raise RuntimeError(f"equilibrium: Newton did not converge in {max_iter} iterations "
                       f"(largest residual {np.max(np.abs(residual)):.3g} N)")


def onset_scale(robot: Robot, poses: Poses, unstrained: np.ndarray, direction: np.ndarray, guess: np.ndarray,
                moment_about=None, rtol: float = 1e-8) -> tuple[np.ndarray, Poses]:
    """The smallest s > 0 (...) N at which the equilibrium under s * ``direction`` (..., 6) has
    a cable at T = 0, and that pose: the bracket [0, 2 guess] is widened (doubled) until
    min_i T_i changes sign, then bisected to ``rtol``, Newton warm-started from the taut side."""
    def lowest(s, start):
        pose, el = equilibrium(robot, start, unstrained, s[..., None] * direction, moment_about)
        return el.tension.min(axis=-1), pose

    lo, pose_lo = np.zeros_like(guess), poses
    hi = 2.0 * guess
    for _ in range(20):
        g_hi, pose_hi = lowest(hi, pose_lo)
        if np.all(g_hi <= 0):
            break
        lo, pose_lo = np.where(g_hi > 0, hi, lo), _where(g_hi > 0, pose_hi, pose_lo)
        hi = np.where(g_hi > 0, 2.0 * hi, hi)
    while np.any(hi - lo > rtol * hi):
        mid = 0.5 * (lo + hi)
        g, pose = lowest(mid, pose_lo)
        taut = g > 0
        lo, pose_lo = np.where(taut, mid, lo), _where(taut, pose, pose_lo)
        hi, pose_hi = np.where(taut, hi, mid), _where(taut, pose_hi, pose)
    return hi, pose_hi


class WorstCase(NamedTuple):
    """The smallest disturbance norm s (N) over all directions [f; N_r m] that slackens a cable."""

    first_order_N: np.ndarray  # closed form at the rest pose (:func:`fastcdpr.core.elastic.worst_disturbance`)
    first_order_direction: np.ndarray
    exact_N: np.ndarray  # nonlinear: exact equilibrium, direction re-aligned at the onset (inf if iterations = 0)
    direction: np.ndarray  # [f; N_r m] of the exact worst case (..., 6)
    cable: np.ndarray  # the cable that goes slack


def worst_case(robot: Robot, poses: Poses, unstrained: np.ndarray, ratio: float, iterations: int = 4,
               moment_about=None) -> WorstCase:
    """The exact worst case over all directions with |M| = N_r |F| at rest ``poses`` of cables
    of unstrained lengths ``unstrained`` (..., m) m (:func:`fastcdpr.core.elastic.unstrained_lengths`).

    First order: s_i = T_i / (|G_iF| + N_r |G_iM|) with G = dT/dX K^-1 at the rest pose. Then,
    ``iterations`` times: the exact onset s along the current direction (:func:`onset_scale`),
    and the direction re-aligned with -G_c at the onset pose (c the slack cable), the
    optimality condition of min s subject to T_c = 0. The smallest s seen wins."""
    rest = elastic_at(robot, poses, unstrained, moment_about)
    s1, w1, c1 = critical_direction(rest.tension_gradient @ np.linalg.inv(rest.stiffness), rest.tension, ratio)
    best_s, best_w, best_c = np.full_like(s1, np.inf), w1.copy(), c1.copy()
    w = w1
    for _ in range(iterations):
        s, pose = onset_scale(robot, poses, unstrained, w, s1, moment_about)
        better = s < best_s
        best_s, best_w = np.where(better, s, best_s), np.where(better[..., None], w, best_w)
        el = elastic_at(robot, pose, unstrained, moment_about)
        slack_cable = first_minimum(el.tension)
        best_c = np.where(better, slack_cable, best_c)
        g = np.take_along_axis(el.tension_gradient @ np.linalg.inv(el.stiffness), slack_cable[..., None, None],
                               axis=-2)[..., 0, :]
        f, m = -g[..., :3], -g[..., 3:]
        w = np.concatenate([f / np.linalg.norm(f, axis=-1, keepdims=True),
                            ratio * m / np.linalg.norm(m, axis=-1, keepdims=True)], axis=-1)
    return WorstCase(s1, w1, best_s, best_w, best_c)
