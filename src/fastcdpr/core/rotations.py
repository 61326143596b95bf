"""Rotation matrices, batched over leading axes. Angles in rad.

Every function returns arrays of shape ``(..., 3, 3)`` and broadcasts its inputs.
"""

import numpy as np


def quaternion_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix of unit quaternions ``q = [q0, q1, q2, q3]`` (scalar first), eq (2) of ufm."""
    q = np.asarray(q, dtype=float)
    q0, q1, q2, q3 = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            np.stack([q0**2 + q1**2 - q2**2 - q3**2, 2 * (q1 * q2 - q0 * q3), 2 * (q0 * q2 + q1 * q3)], -1),
            np.stack([2 * (q1 * q2 + q0 * q3), q0**2 - q1**2 + q2**2 - q3**2, 2 * (q2 * q3 - q0 * q1)], -1),
            np.stack([2 * (q1 * q3 - q0 * q2), 2 * (q0 * q1 + q2 * q3), q0**2 - q1**2 - q2**2 + q3**2], -1),
        ],
        -2,
    )


def axis_angle_matrix(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotation by ``angle`` about the unit vector ``axis`` (shape ``(..., 3)``), via eq (2) of ufm."""
    axis = np.asarray(axis, dtype=float)
    half = 0.5 * np.asarray(angle, dtype=float)[..., None]
    q = np.concatenate([np.cos(half), axis * np.sin(half)], axis=-1)
    return quaternion_matrix(q)


def tilt_matrix(azimuth: np.ndarray, tilt: np.ndarray) -> np.ndarray:
    """Tilt-and-torsion rotation with zero torsion (Bonev): tilt about the horizontal axis
    ``k = [sin(azimuth), -cos(azimuth), 0]``, eq (3) of ufm as printed, written out by
    Rodrigues' formula R = c I + (1 - c) k k^T + s [k]x. The tilted z axis leans towards
    ``azimuth + pi`` (Bonev's convention, whose axis is the opposite one, leans it towards
    ``azimuth``)."""
    return tilt_matrices(azimuth, (tilt,))[0]


def tilt_matrices(azimuth: np.ndarray, tilts) -> list[np.ndarray]:
    """:func:`tilt_matrix` of one azimuth array and each of ``tilts`` (broadcasting with it),
    the azimuth's sine and cosine computed once."""
    azimuth = np.asarray(azimuth, dtype=float)
    sa, ca = np.sin(azimuth), np.cos(azimuth)
    return [_tilt_matrix(*np.broadcast_arrays(sa, ca, np.asarray(tilt, dtype=float))) for tilt in tilts]


def _tilt_matrix(sa: np.ndarray, ca: np.ndarray, tilt: np.ndarray) -> np.ndarray:
    """Rodrigues' formula of :func:`tilt_matrix` from the azimuth's sine and cosine."""
    c, s = np.cos(tilt), np.sin(tilt)
    omc = 1.0 - c
    r = np.empty(tilt.shape + (3, 3))
    r[..., 0, 0], r[..., 0, 1], r[..., 0, 2] = c + omc * sa * sa, -omc * sa * ca, -s * ca
    r[..., 1, 0], r[..., 1, 1], r[..., 1, 2] = r[..., 0, 1], c + omc * ca * ca, -s * sa
    r[..., 2, 0], r[..., 2, 1], r[..., 2, 2] = s * ca, s * sa, c
    return r


def elementary_matrix(axis: str, angle: np.ndarray) -> np.ndarray:
    """Rotation about the coordinate axis ``'x'``, ``'y'`` or ``'z'``."""
    angle = np.asarray(angle, dtype=float)
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]  # the plane turned, i -> j
    c, s = np.cos(angle), np.sin(angle)
    r = np.zeros(angle.shape + (3, 3))
    r[..., 3 - i - j, 3 - i - j] = 1.0
    r[..., i, i], r[..., i, j], r[..., j, i], r[..., j, j] = c, -s, s, c
    return r


def euler_matrix(sequence: str, angles: np.ndarray) -> np.ndarray:
    """Intrinsic Euler rotation, e.g. ``'ZYX'`` or ``'ZYZ'``: R = R_a(a1) R_b(a2) R_c(a3);
    ``angles`` has shape ``(..., 3)``."""
    angles = np.asarray(angles, dtype=float)
    r = elementary_matrix(sequence[0].lower(), angles[..., 0])
    for k in (1, 2):
        r = r @ elementary_matrix(sequence[k].lower(), angles[..., k])
    return r


def zyx_angles(rotation: np.ndarray) -> np.ndarray:
    """Intrinsic ZYX Euler angles ``[yaw, pitch, roll]`` of rotation matrices (inverse of
    ``euler_matrix('ZYX', .)`` for pitch in (-pi/2, pi/2))."""
    r = np.asarray(rotation, dtype=float)
    yaw = np.arctan2(r[..., 1, 0], r[..., 0, 0])
    pitch = -np.arcsin(np.clip(r[..., 2, 0], -1.0, 1.0))
    roll = np.arctan2(r[..., 2, 1], r[..., 2, 2])
    return np.stack([yaw, pitch, roll], axis=-1)


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b along the last axis (..., 3): np.cross's arithmetic, bit for bit, without its
    axis handling (2.6x faster on (5400, 6, 3) arrays)."""
    a, b = np.broadcast_arrays(a, b)
    out = np.empty(a.shape)
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def skew(v: np.ndarray) -> np.ndarray:
    """Cross-product matrices [v]_x (..., 3, 3): skew(v) @ w = v x w."""
    v = np.asarray(v, dtype=float)
    m = np.zeros(v.shape + (3,))
    m[..., 0, 1], m[..., 0, 2], m[..., 1, 2] = -v[..., 2], v[..., 1], -v[..., 0]
    m[..., 1, 0], m[..., 2, 0], m[..., 2, 1] = v[..., 2], -v[..., 1], v[..., 0]
    return m


def zyx_matrix_and_derivatives(angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """R = Rz(a) Ry(b) Rx(c) of ``angles`` = [a, b, c] (..., 3) and dR/d[a, b, c] (..., 3, 3, 3),
    the derivative index first, written out: dR/da = [e_z]x R, dR/dc = R [e_x]x and dR/db
    = Rz(a) dRy/db Rx(c)."""
    a, b, c = np.moveaxis(np.asarray(angles, dtype=float), -1, 0)
    ca, sa, cb, sb, cc, sc = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    r, d = np.empty(a.shape + (3, 3)), np.empty(a.shape + (3, 3, 3))
    sb_sc, sb_cc, cb_sc, cb_cc = sb * sc, sb * cc, cb * sc, cb * cc
    r[..., 0, 0], r[..., 0, 1], r[..., 0, 2] = ca * cb, ca * sb_sc - sa * cc, ca * sb_cc + sa * sc
    r[..., 1, 0], r[..., 1, 1], r[..., 1, 2] = sa * cb, sa * sb_sc + ca * cc, sa * sb_cc - ca * sc
    r[..., 2, 0], r[..., 2, 1], r[..., 2, 2] = -sb, cb_sc, cb_cc
    d[..., 0, 0, :], d[..., 0, 1, :], d[..., 0, 2, :] = -r[..., 1, :], r[..., 0, :], 0.0
    d[..., 1, 0, 0], d[..., 1, 0, 1], d[..., 1, 0, 2] = -ca * sb, ca * cb_sc, ca * cb_cc
    d[..., 1, 1, 0], d[..., 1, 1, 1], d[..., 1, 1, 2] = -sa * sb, sa * cb_sc, sa * cb_cc
    d[..., 1, 2, 0], d[..., 1, 2, 1], d[..., 1, 2, 2] = -cb, -sb_sc, -sb_cc
    d[..., 2, :, 0], d[..., 2, :, 1], d[..., 2, :, 2] = 0.0, r[..., :, 2], -r[..., :, 1]
    return r, d


def zyx_rate_matrix(angles: np.ndarray) -> np.ndarray:
    """J (..., 3, 3) with omega = J d[a, b, c]/dt for R = Rz(a) Ry(b) Rx(c) (``angles`` (..., 3),
    rad; omega the angular velocity in the base frame, [omega]x = dR/dt R^T): its columns are
    e_z, Rz(a) e_y and Rz(a) Ry(b) e_x."""
    a, b = np.moveaxis(np.asarray(angles, dtype=float), -1, 0)[:2]
    ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
    j = np.zeros(a.shape + (3, 3))
    j[..., 2, 0] = 1.0
    j[..., 0, 1], j[..., 1, 1] = -sa, ca
    j[..., 0, 2], j[..., 1, 2], j[..., 2, 2] = ca * cb, sa * cb, -sb
    return j
