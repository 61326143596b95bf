"""The upgraded feed mechanism (UFM) of the ufm paper, eqs (1)-(13).

Six cables run from anchors B_i (height h_B) round pulleys P_i on the moving platform to
anchors D_i (height h_D) on the star frame. Frames: G (global), S (star frame, tilted by
phi_s) and M (platform, at its centre of gravity, tilted by phi in total), all tilts about
the horizontal axis of azimuth theta - 90 deg (eq (3)).

This module holds the paper's parameterisation only: the Table I design, the anchors and
pulleys of eqs (4)-(5), the star-frame tilt of eqs (1)-(3), the tension bounds and the
suspension constraint of eq (16). Directions, the structure matrix and tensions are those of
any robot: :func:`fastcdpr.papers.ufm.robot.ufm_model` turns a UFM into its
:class:`~fastcdpr.core.robots.model.Robot` (pulley cables, :mod:`fastcdpr.core.cables.pulley`) and
:func:`fastcdpr.papers.ufm.study.tensions` solves it. The structure matrix as printed mixes
frames; the robot uses the consistent reading (it reproduces the paper's phi_Max), written in
S: force rows su_i, moment rows (sRm mp_i) x su_i about M, the weight gRs^T [0, 0, -m g].
Poses are arrays of azimuth ``theta`` and total tilt ``phi`` (rad) that broadcast.

Paper: X. Wang, B. Zhang, Z. Li, X. Gao, F. Zhang, Y. Ma, R. Yao, J.-N. Yin, H. Li, Q. Yang, Q. Li,
W. Shang, "Dimensional Optimization and Anti-Disturbance Analysis of an Upgraded Feed
Mechanism in FAST" (IEEE-style journal article, 2022 or later; our copy names no venue).
"""

from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np

from fastcdpr.core.rotations import tilt_matrices, tilt_matrix

N_CABLES = 6
CABLE_AZIMUTHS = np.arange(1, N_CABLES + 1) * np.pi / 3  # anchors B_i, D_i, eq (4)
PULLEY_AZIMUTHS = np.arange(N_CABLES) // 2 * 2 * np.pi / 3 + np.pi / 2  # eq (5)
_CABLE_COS, _CABLE_SIN = np.cos(CABLE_AZIMUTHS), np.sin(CABLE_AZIMUTHS)
_PULLEY_COS, _PULLEY_SIN = np.cos(PULLEY_AZIMUTHS), np.sin(PULLEY_AZIMUTHS)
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
    g_R_s, s_R_m = star_and_platform(theta, phi)
    return Orientation(g_R_s, tilt_matrix(theta, phi), s_R_m)


def star_and_platform(theta: np.ndarray, phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """gRs and sRm of :func:`orientation` (each (..., 3, 3)), without gRm."""
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    phi_s = star_tilt(phi)
    # Both tilts share the axis k (the same in G and S), so sRm = gRs^T gRm is a tilt by phi - phi_s.
    g_R_s, s_R_m = tilt_matrices(theta, (phi_s, phi - phi_s))
    return g_R_s, s_R_m


def anchors(design: UFMDesign) -> tuple[np.ndarray, np.ndarray]:
    """Anchors sb_i and sd_i in S, eq (4), each (..., 6, 3) (fields may be arrays (...))."""
    r, h_b, h_d = (a[..., None] for a in np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (design.r, design.h_B, design.h_D))))
    b = np.empty(r.shape[:-1] + (N_CABLES, 3))
    np.multiply(r, _CABLE_COS, out=b[..., 0])
    np.multiply(r, _CABLE_SIN, out=b[..., 1])
    d = b.copy()
    b[..., 2], d[..., 2] = h_b, h_d
    return b, d


def pulley_offsets(design: UFMDesign) -> np.ndarray:
    """Pulley centres mp_i in M, eq (5), (..., 6, 3) (r_p may be an array (...))."""
    r_p = np.asarray(design.r_p, dtype=float)[..., None]
    p = np.zeros(r_p.shape[:-1] + (N_CABLES, 3))
    np.multiply(r_p, _PULLEY_COS, out=p[..., 0])
    np.multiply(r_p, _PULLEY_SIN, out=p[..., 1])
    return p


def tension_margins(ufm: UFM, tension: np.ndarray) -> np.ndarray:
    """Signed margins to the bounds, (..., 12): columns 0-5 T_i - T_min, 6-11 T_max - T_i (N).
    A pose is feasible when every margin is >= 0; NaN tensions (no equilibrium) count as
    infeasible (margin -inf)."""
    margins = np.concatenate([tension - ufm.tension_min_N, ufm.tension_max_N - tension], axis=-1)
    return np.where(np.isnan(margins), -np.inf, margins)


def suspension_margin(design: UFMDesign, theta, phi) -> np.ndarray:
    """h_D minus the highest pulley centre, eq (16)'s sd_i(3) > sp_i(3), in m (..., ): the
    configuration stays suspended where this is > 0."""
    heights = pulley_offsets(design) @ orientation(theta, phi).s_R_m[..., 2, :, None]  # (sRm mp_i)_z
    return design.h_D - (design.z_p + heights[..., 0].max(axis=-1))
