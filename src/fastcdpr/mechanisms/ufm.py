"""The upgraded feed mechanism (UFM) of the ufm paper, eqs (1)-(13).

Six cables run from anchors B_i (height h_B) round pulleys P_i on the moving platform to
anchors D_i (height h_D) on the star frame. Frames: G (global), S (star frame, tilted by
phi_s) and M (platform, at its centre of gravity, tilted by phi in total), all tilts about
the horizontal axis of azimuth theta - 90 deg (eq (3)).

The structure matrix as printed mixes frames; this module uses the consistent reading
(it reproduces the paper's phi_Max): force rows gRs su_i, moment rows (gRm mp_i) x (gRs su_i) about M, and
W = [0, 0, -m g, 0, 0, 0]. ``structure_matrix(..., frame="S")`` gives the same system in S.
Poses are arrays of azimuth ``theta`` and total tilt ``phi`` (rad) that broadcast.

Paper: X. Wang, B. Zhang, Z. Li, X. Gao, F. Zhang, Y. Ma, R. Yao, J.-N. Yin, H. Li, Q. Yang, Q. Li,
W. Shang, "Dimensional Optimization and Anti-Disturbance Analysis of an Upgraded Feed
Mechanism in FAST" (IEEE-style journal article, 2022 or later; our copy names no venue).
"""

from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np

from fastcdpr.cables.pulley import pulley_cable
from fastcdpr.rotations import tilt_matrix
from fastcdpr.statics import solve_batched

N_CABLES = 6
CABLE_AZIMUTHS = np.arange(1, N_CABLES + 1) * np.pi / 3  # anchors B_i, D_i, eq (4)
PULLEY_AZIMUTHS = np.arange(N_CABLES) // 2 * 2 * np.pi / 3 + np.pi / 2  # eq (5)
_CABLE_COS, _CABLE_SIN = np.cos(CABLE_AZIMUTHS), np.sin(CABLE_AZIMUTHS)
_PULLEY_COS, _PULLEY_SIN = np.cos(PULLEY_AZIMUTHS), np.sin(PULLEY_AZIMUTHS)
CHUNK = 256  # poses per batched tension solve: keeps the temporaries in cache
# D3 symmetry with mirror lines every 60 deg (at 30, 90, 150, ... deg; tested): anything that
# depends on the azimuth over [0, 360) is fixed by its values on this sector (deg).
SYMMETRY_SECTOR_DEG = (30.0, 90.0)


@dataclass(frozen=True)
class UFMDesign:
    """Structural dimensions of Table I, in m."""

    r_u: float  # pulley radius
    z_p: float  # platform centre below the star-frame origin (negative)
    h_B: float  # height of the movable anchors B_i
    h_D: float  # height of the fixed anchors D_i
    r_p: float  # distribution radius of the pulleys
    r: float  # distribution radius of B_i and D_i

    @classmethod
    def names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in fields(cls))


@dataclass(frozen=True)
class UFM:
    """A UFM design with its load and tension bounds (SI units)."""

    design: UFMDesign
    mass_kg: float
    gravity: float  # m/s^2, acting along -z of G
    tension_min_N: float
    tension_max_N: float

    @classmethod
    def from_config(cls, model: dict, design: dict) -> "UFM":
        """From the ``ufm.model`` section and one entry of ``ufm.designs`` of the config."""
        return cls(
            design=UFMDesign(**{k: float(design[k]) for k in UFMDesign.names()}),
            mass_kg=float(model["mass_kg"]),
            gravity=float(model["gravity"]),
            tension_min_N=float(model["tension_min_N"]),
            tension_max_N=float(model["tension_max_N"]),
        )

    @property
    def weight_N(self) -> float:
        return self.mass_kg * self.gravity


def star_tilt(phi: np.ndarray) -> np.ndarray:
    """Tilt phi_s of the star frame for a total tilt phi, eq (1) (rad in, rad out)."""
    deg = np.degrees(np.asarray(phi, dtype=float))
    low = 3 * deg / 8
    high = -21 * deg**2 / 1600 + 93 * deg / 80 - 189 / 16
    return np.radians(np.where(deg <= 30.0, low, high))


class Orientation(NamedTuple):
    g_R_s: np.ndarray  # star frame in G, (..., 3, 3)
    g_R_m: np.ndarray  # platform in G
    s_R_m: np.ndarray  # platform in S


def orientation(theta: np.ndarray, phi: np.ndarray) -> Orientation:
    """Rotations of the star frame and the platform at azimuth theta, total tilt phi, eq (3)."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    phi_s = star_tilt(phi)
    # Both tilts share the axis k (the same in G and S), so sRm = gRs^T gRm is a tilt by phi - phi_s.
    return Orientation(tilt_matrix(theta, phi_s), tilt_matrix(theta, phi), tilt_matrix(theta, phi - phi_s))


def anchors(design: UFMDesign) -> tuple[np.ndarray, np.ndarray]:
    """Anchors sb_i and sd_i in S, eq (4), each (6, 3)."""
    c, s = design.r * _CABLE_COS, design.r * _CABLE_SIN
    b = np.stack([c, s, np.full(N_CABLES, design.h_B)], axis=-1)
    d = np.stack([c, s, np.full(N_CABLES, design.h_D)], axis=-1)
    return b, d


def pulley_offsets(design: UFMDesign) -> np.ndarray:
    """Pulley centres mp_i in M, eq (5), (6, 3)."""
    return np.stack([design.r_p * _PULLEY_COS, design.r_p * _PULLEY_SIN, np.zeros(N_CABLES)], axis=-1)


class UFMGeometry(NamedTuple):
    """Cable geometry of a batch of poses; arrays (..., 6) or (..., 6, 3), in S."""

    pulleys: np.ndarray  # sp_i, eq (6)
    lengths: np.ndarray  # L_i, eq (9)
    directions: np.ndarray  # su_i, eq (11)
    arms: np.ndarray  # sRm mp_i, pulley centre relative to M


def geometry(design: UFMDesign, s_R_m: np.ndarray, s_t_p: np.ndarray | None = None) -> UFMGeometry:
    """Cable geometry for platform attitudes ``s_R_m`` (..., 3, 3) and positions ``s_t_p``
    (..., 3) in S (default [0, 0, z_p]), eqs (6)-(11)."""
    if s_t_p is None:
        s_t_p = np.array([0.0, 0.0, design.z_p])
    arms = pulley_offsets(design) @ np.swapaxes(s_R_m, -1, -2)
    pulleys = arms + np.asarray(s_t_p)[..., None, :]
    b, d = anchors(design)
    cable = pulley_cable(b, d, pulleys, design.r_u)
    return UFMGeometry(pulleys, cable.length, cable.direction, arms)


def _wrench_matrix(directions: np.ndarray, arms: np.ndarray) -> np.ndarray:
    """Columns [u_i; a_i x u_i] of directions and arms (..., 6, 3) -> (..., 6, 6)."""
    return np.concatenate([directions, np.cross(arms, directions)], axis=-1).swapaxes(-1, -2)


def structure_matrix(design: UFMDesign, theta, phi, frame: str = "G") -> np.ndarray:
    """Structure matrix N (..., 6, 6) of eq (12): columns [u_i; a_i x u_i] in frame G or S."""
    if frame not in ("G", "S"):
        raise ValueError(f"frame must be 'G' or 'S', got {frame!r}")
    rot = orientation(theta, phi)
    geo = geometry(design, rot.s_R_m)
    u, a = geo.directions, geo.arms
    if frame == "G":
        g_R_s_T = np.swapaxes(rot.g_R_s, -1, -2)
        u, a = u @ g_R_s_T, a @ g_R_s_T
    return _wrench_matrix(u, a)


def gravity_wrench(ufm: UFM, theta, phi, frame: str = "G") -> np.ndarray:
    """W of eq (12): the platform's weight as a wrench about M, in frame G or S, (..., 6)."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    if frame == "S":  # gRs^T [0, 0, -m g]: the third row of gRs
        force = -ufm.weight_N * tilt_matrix(theta, star_tilt(phi))[..., 2, :]
    else:
        force = np.zeros(theta.shape + (3,))
        force[..., 2] = -ufm.weight_N
    return np.concatenate([force, np.zeros_like(force)], axis=-1)


def _tensions_in_star_frame(design: UFMDesign, weight_N: float, theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """Eq (13) in S for flat pose arrays (k,), written for speed: (poses, cables) arrays and
    the force directions of eq (11) without trigonometry. The design's fields are scalars or
    (k, 1) arrays (one design per pose).

    B_i and D_i share (x, y) (eq (4)), so B - P and D - P have the same horizontal part h and
    the law-of-cosines terms of eqs (7)-(8) reduce to s bz / |BP| and -s dz / |DP| (s the
    sign of h_B - h_D); cos and sin of alpha = asin(r_u/|BP|) + acos(s bz/|BP|) and of beta
    then follow from the angle-sum formulas with square roots only. Equal to
    :func:`geometry` and a generic solve to round-off (tested)."""
    phi_s = star_tilt(phi)
    psi = (phi - phi_s)[:, None]  # sRm = tilt_matrix(theta, psi), eq (3), first two columns
    s, c = np.sin(theta)[:, None], np.cos(theta)[:, None]
    cos_p, sin_p = np.cos(psi), np.sin(psi)
    omc_sc = (1.0 - cos_p) * s * c
    ox, oy = design.r_p * _PULLEY_COS, design.r_p * _PULLEY_SIN  # mp_i, eq (5)
    ax = (cos_p + (1.0 - cos_p) * s * s) * ox - omc_sc * oy  # sRm mp_i, (k, 6)
    ay = (cos_p + (1.0 - cos_p) * c * c) * oy - omc_sc * ox
    az = sin_p * (c * ox + s * oy)
    bx, by = design.r * _CABLE_COS - ax, design.r * _CABLE_SIN - ay  # horizontal part of B - P = D - P
    pz = az + design.z_p
    bz, dz = design.h_B - pz, design.h_D - pz
    r_u = design.r_u
    sign = np.where(design.h_B != design.h_D, np.sign(design.h_B - design.h_D), np.nan)
    h2 = bx * bx + by * by
    h = np.sqrt(h2)
    bp2, dp2 = h2 + bz * bz, h2 + dz * dz
    lb, ld = np.sqrt(bp2 - r_u * r_u), np.sqrt(dp2 - r_u * r_u)  # tangent lengths
    sbz, sdz = sign * bz, -sign * dz
    cos_a, sin_a = (lb * sbz - r_u * h) / bp2, (r_u * sbz + lb * h) / bp2
    cos_b, sin_b = (ld * sdz - r_u * h) / dp2, (r_u * sdz + ld * h) / dp2
    fa, fb = 1.0 + cos_a * r_u / h, 1.0 + cos_b * r_u / h  # eq (10): horizontal scale
    uz, vz = bz - r_u * sin_a, dz + r_u * sin_b
    iu, iv = 1.0 / np.sqrt(h2 * fa * fa + uz * uz), 1.0 / np.sqrt(h2 * fb * fb + vz * vz)
    k = fa * iu + fb * iv
    dx, dy, dzu = bx * k, by * k, uz * iu + vz * iv  # su_i, eq (11)
    n = np.empty(theta.shape + (6, N_CABLES))
    n[:, 0], n[:, 1], n[:, 2] = dx, dy, dzu
    n[:, 3], n[:, 4], n[:, 5] = ay * dzu - az * dy, az * dx - ax * dzu, ax * dy - ay * dx
    sin_s = np.sin(phi_s)  # the weight in S: m g times the third row of gRs (eq (3))
    w = np.zeros(theta.shape + (6,))
    w[:, 0], w[:, 1], w[:, 2] = sin_s * np.cos(theta), sin_s * np.sin(theta), np.cos(phi_s)
    return solve_batched(n, weight_N * w)


def tensions(ufm: UFM, theta, phi, frame: str = "S") -> np.ndarray:
    """Cable tensions T = -N^-1 W, eq (13), in N, shape (..., 6); NaN where N is singular.

    The frame only changes the round-off (solving in S skips two rotations). Poses are
    solved in chunks that fit the cache, which is several times faster on large grids. In
    frame S the design's fields and the mass may be arrays that broadcast with the poses (one
    design per pose: many designs in one call)."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    if frame == "G":
        n, w = structure_matrix(ufm.design, theta, phi, "G"), gravity_wrench(ufm, theta, phi, "G")
        return -solve_batched(n, w)
    if frame != "S":
        raise ValueError(f"frame must be 'G' or 'S', got {frame!r}")
    fields = {name: np.asarray(getattr(ufm.design, name), dtype=float) for name in UFMDesign.names()}
    weight = np.asarray(ufm.weight_N, dtype=float)
    per_pose = weight.ndim > 0 or any(v.ndim for v in fields.values())
    if per_pose:
        shape = np.broadcast_shapes(theta.shape, weight.shape, *(v.shape for v in fields.values()))
        theta, phi = np.broadcast_to(theta, shape), np.broadcast_to(phi, shape)
        fields = {name: np.broadcast_to(v, shape).reshape(-1, 1) for name, v in fields.items()}
        weight = np.broadcast_to(weight, shape).reshape(-1, 1)
    flat_theta, flat_phi = theta.ravel(), phi.ravel()
    out = np.empty((flat_theta.size, N_CABLES))
    for start in range(0, flat_theta.size, CHUNK):
        chunk = slice(start, start + CHUNK)
        design = UFMDesign(**{k: v[chunk] for k, v in fields.items()}) if per_pose else ufm.design
        w = weight[chunk] if per_pose else ufm.weight_N
        out[chunk] = _tensions_in_star_frame(design, w, flat_theta[chunk], flat_phi[chunk])
    return out.reshape(theta.shape + (N_CABLES,))


def tension_margins(ufm: UFM, tension: np.ndarray) -> np.ndarray:
    """Signed margins to the bounds, (..., 12): columns 0-5 T_i - T_min, 6-11 T_max - T_i (N).
    A pose is feasible when every margin is >= 0."""
    return np.concatenate([tension - ufm.tension_min_N, ufm.tension_max_N - tension], axis=-1)


def pose_margins(ufm: UFM, theta, phi) -> np.ndarray:
    """Tension margins (..., 12) of the poses (theta, phi); NaN tensions count as infeasible."""
    margins = tension_margins(ufm, tensions(ufm, theta, phi))
    return np.where(np.isnan(margins), -np.inf, margins)


def suspension_margin(design: UFMDesign, theta, phi) -> np.ndarray:
    """h_D minus the highest pulley centre, eq (16)'s sd_i(3) > sp_i(3), in m (..., ): the
    configuration stays suspended where this is > 0."""
    pulleys = geometry(design, orientation(theta, phi).s_R_m).pulleys
    return design.h_D - pulleys[..., 2].max(axis=-1)
