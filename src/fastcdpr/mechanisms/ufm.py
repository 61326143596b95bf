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
CHUNK = 4096  # poses per batched solve: keeps the temporaries in cache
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
    c, s = design.r * np.cos(CABLE_AZIMUTHS), design.r * np.sin(CABLE_AZIMUTHS)
    b = np.stack([c, s, np.full(N_CABLES, design.h_B)], axis=-1)
    d = np.stack([c, s, np.full(N_CABLES, design.h_D)], axis=-1)
    return b, d


def pulley_offsets(design: UFMDesign) -> np.ndarray:
    """Pulley centres mp_i in M, eq (5), (6, 3)."""
    a = PULLEY_AZIMUTHS
    return np.stack([design.r_p * np.cos(a), design.r_p * np.sin(a), np.zeros(N_CABLES)], axis=-1)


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


def _tensions_in_star_frame(ufm: UFM, theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
    phi_s = star_tilt(phi)
    geo = geometry(ufm.design, tilt_matrix(theta, phi - phi_s))
    weight = -ufm.weight_N * tilt_matrix(theta, phi_s)[..., 2, :]
    w = np.concatenate([weight, np.zeros_like(weight)], axis=-1)
    return -solve_batched(_wrench_matrix(geo.directions, geo.arms), w)


def tensions(ufm: UFM, theta, phi, frame: str = "S") -> np.ndarray:
    """Cable tensions T = -N^-1 W, eq (13), in N, shape (..., 6); NaN where N is singular.

    The frame only changes the round-off (solving in S skips two rotations). Poses are
    solved in chunks that fit the cache, which is several times faster on large grids."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    if frame == "G":
        n, w = structure_matrix(ufm.design, theta, phi, "G"), gravity_wrench(ufm, theta, phi, "G")
        return -solve_batched(n, w)
    if frame != "S":
        raise ValueError(f"frame must be 'G' or 'S', got {frame!r}")
    flat_theta, flat_phi = theta.ravel(), phi.ravel()
    out = np.empty((flat_theta.size, N_CABLES))
    for start in range(0, flat_theta.size, CHUNK):
        chunk = slice(start, start + CHUNK)
        out[chunk] = _tensions_in_star_frame(ufm, flat_theta[chunk], flat_phi[chunk])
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
