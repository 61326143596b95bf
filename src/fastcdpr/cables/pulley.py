"""A cable that runs from frame point B round a pulley of radius r_u centred at P to frame
point D: the one pulley cable model (eqs (7)-(11) of the ufm paper).

Restriction (that of eq (10) as printed, checked when a robot is loaded, see
:func:`check_vertical`): B and D lie on one line parallel to the base z axis, and the cable
wraps in the vertical plane through that line and P (a pulley free to swivel about it). All
points in one frame (the base frame; the ufm paper's star frame S), batched over leading
axes; lengths in m, angles in rad.

Because B - P and D - P share their horizontal part h, the law-of-cosines terms of eqs
(7)-(8) reduce to s bz / |BP| and -s dz / |DP| (bz, dz the heights of B and D above P, s
the sign of bz - dz), and cos/sin of alpha = asin(r_u/|BP|) + acos(s bz/|BP|) (and of
beta) follow from the angle-sum formulas with square roots only: the force direction needs
no trigonometry (only the wrap angles and the length do).
"""

from typing import NamedTuple

import numpy as np

VERTICAL_TOLERANCE_M = 1e-9  # horizontal offset allowed between B and D


class PulleyCable(NamedTuple):
    """Geometry of pulley-wrapped cables (each field batched like the inputs)."""

    wrap_b: np.ndarray  # alpha_i, eq (7), rad
    wrap_d: np.ndarray  # beta_i, eq (8), rad
    length: np.ndarray  # L_i, eq (9), m
    direction: np.ndarray  # u_i, eq (11): force on the pulley per unit tension, (..., 3)


class _Tangents(NamedTuple):
    hx: np.ndarray  # horizontal part of B - P (= of D - P), m
    hy: np.ndarray
    h: np.ndarray  # its norm
    bz: np.ndarray  # height of B above P, m
    dz: np.ndarray  # height of D above P
    bp2: np.ndarray  # |BP|^2, |DP|^2
    dp2: np.ndarray
    lb: np.ndarray  # tangent lengths, m
    ld: np.ndarray
    sign: np.ndarray  # s = sign(bz - dz) (NaN where B = D in height)
    r_u: np.ndarray


def _tangents(b, d, p, r_u) -> _Tangents:
    b, d, p = (np.asarray(v, dtype=float) for v in (b, d, p))
    r_u = np.asarray(r_u, dtype=float)
    hx, hy = b[..., 0] - p[..., 0], b[..., 1] - p[..., 1]
    bz, dz = b[..., 2] - p[..., 2], d[..., 2] - p[..., 2]
    h2 = hx * hx + hy * hy
    bp2, dp2 = h2 + bz * bz, h2 + dz * dz
    r2 = r_u * r_u
    diff = b[..., 2] - d[..., 2]
    sign = np.where(diff != 0, np.sign(diff), np.nan)
    return _Tangents(hx, hy, np.sqrt(h2), bz, dz, bp2, dp2, np.sqrt(bp2 - r2), np.sqrt(dp2 - r2), sign, r_u)


def _direction(g: _Tangents) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Components of u_i, eq (11): the unit vectors from the tangent points (eq (10), whose
    vectors run from the tangent point to P) towards B and D, summed. Towards B the vector
    is [h_xy (1 + r_u cos(alpha) / h), bz - r_u sin(alpha)], whose horizontal length
    h + r_u cos(alpha) is |BT| sin(alpha) (|BT| the tangent length); likewise towards D."""
    r_u = g.r_u
    sin_a = (r_u * g.sign * g.bz + g.lb * g.h) / g.bp2
    sin_b = (g.ld * g.h - r_u * g.sign * g.dz) / g.dp2
    ua, uz = g.lb * sin_a, g.bz - r_u * sin_a  # horizontal length and height of T_alpha -> B
    va, vz = g.ld * sin_b, g.dz + r_u * sin_b
    iu, iv = 1.0 / np.sqrt(ua * ua + uz * uz), 1.0 / np.sqrt(va * va + vz * vz)
    k = (ua * iu + va * iv) / g.h
    return g.hx * k, g.hy * k, uz * iu + vz * iv


def pulley_direction(b, d, p, r_u) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Force direction u_i of eq (11) as its three components (each (...)): ``b``, ``d``,
    ``p`` (..., 3) are B, D and the pulley centre P, ``r_u`` the radius (broadcasts)."""
    return _direction(_tangents(b, d, p, r_u))


def pulley_cable(b, d, p, r_u) -> PulleyCable:
    """Wrap angles, length and force direction of cables B -> pulley P -> D, eqs (7)-(11),
    arguments as for :func:`pulley_direction`."""
    g = _tangents(b, d, p, r_u)
    root_b, root_d = np.sqrt(g.bp2), np.sqrt(g.dp2)
    alpha = np.arcsin(g.r_u / root_b) + np.arccos(np.clip(g.sign * g.bz / root_b, -1.0, 1.0))
    beta = np.arcsin(g.r_u / root_d) + np.arccos(np.clip(-g.sign * g.dz / root_d, -1.0, 1.0))
    length = g.lb + g.ld + g.r_u * (alpha + beta)
    return PulleyCable(alpha, beta, length, np.stack(_direction(g), axis=-1))


def check_vertical(b: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Indices of pulley cables whose frame points B, D (m, 3) are not on one vertical line
    (the restriction of this model)."""
    offset = np.hypot(b[..., 0] - d[..., 0], b[..., 1] - d[..., 1])
    return np.flatnonzero(~(offset <= VERTICAL_TOLERANCE_M * np.maximum(1.0, np.abs(b).max(axis=-1))))
