"""A cable that runs from anchor B round a pulley of radius r_u centred at P to anchor D.

Geometry of the upgraded feed mechanism, eqs (7)-(11) of the ufm paper. All points are
given in one frame (the star frame S in the paper), batched over leading axes; lengths in m,
angles in rad.
"""

from typing import NamedTuple

import numpy as np


class PulleyCable(NamedTuple):
    """Geometry of pulley-wrapped cables (each field batched like the inputs)."""

    wrap_b: np.ndarray  # alpha_i, eq (7), rad
    wrap_d: np.ndarray  # beta_i, eq (8), rad
    length: np.ndarray  # L_i, eq (9), m
    direction: np.ndarray  # u_i, eq (11): force on the pulley per unit tension, (..., 3)


def pulley_cable(b: np.ndarray, d: np.ndarray, p: np.ndarray, r_u: float) -> PulleyCable:
    """Wrap angles, length and force direction of cables B -> pulley P -> D, eqs (7)-(11).

    ``b``, ``d``, ``p`` have shape ``(..., 3)`` (anchor B, anchor D, pulley centre P);
    ``r_u`` is the pulley radius. The tangent points follow eq (10) as printed, whose
    vectors run from the tangent point to P, and the force direction is the sum of the two
    unit vectors from the tangent points towards B and D (eq (11)), so tensions come out
    positive. Written component by component: this is the inner loop of every UFM study.
    """
    bx, by, bz = np.moveaxis(b - p, -1, 0)  # sBP_i
    dx, dy, dz = np.moveaxis(d - p, -1, 0)  # sDP_i
    ex, ey, ez = np.moveaxis(b - d, -1, 0)  # sBD_i
    bp2, dp2, bd2 = bx * bx + by * by + bz * bz, dx * dx + dy * dy + dz * dz, ex * ex + ey * ey + ez * ez
    bp, dp, bd = np.sqrt(bp2), np.sqrt(dp2), np.sqrt(bd2)
    alpha = np.arcsin(r_u / bp) + np.arccos(np.clip((bd2 + bp2 - dp2) / (2 * bd * bp), -1.0, 1.0))
    beta = np.arcsin(r_u / dp) + np.arccos(np.clip((bd2 + dp2 - bp2) / (2 * bd * dp), -1.0, 1.0))
    length = np.sqrt(bp2 - r_u**2) + np.sqrt(dp2 - r_u**2) + r_u * (alpha + beta)

    scale = r_u / np.sqrt(bx * bx + by * by)  # r_u [lambda_x, lambda_y] = scale [bx, by], eq (10)
    ca, cb = np.cos(alpha) * scale, np.cos(beta) * scale
    # sBP + sPT_alpha and sDP + sPT_beta: from the tangent points towards B and D.
    ux, uy, uz = bx + ca * bx, by + ca * by, bz - r_u * np.sin(alpha)
    vx, vy, vz = dx + cb * bx, dy + cb * by, dz + r_u * np.sin(beta)
    iu = 1.0 / np.sqrt(ux * ux + uy * uy + uz * uz)
    iv = 1.0 / np.sqrt(vx * vx + vy * vy + vz * vz)
    direction = np.stack([ux * iu + vx * iv, uy * iu + vy * iv, uz * iu + vz * iv], axis=-1)
    return PulleyCable(alpha, beta, length, direction)
