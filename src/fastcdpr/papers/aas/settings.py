"""Typed settings of the aas studies, each built once from its part of the validated config
(``aas`` and ``aas_telemetry``; a rule passes only the keys its study reads, so that editing
another key does not rerun it). The only module of the aas slice that reads config keys
(with :mod:`.config_checks` and :mod:`.work`, which check and size the config itself)."""

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from fastcdpr.core.catenary_settings import CatenarySolverSettings
from fastcdpr.core.telemetry.reader import TelemetryLimits
from fastcdpr.papers.aas.mechanism import SixTowerCDPR

LOAD_KEYS = ("mass_kg", "mass_centre_m", "rotate_mass_centre")


def _point(values) -> np.ndarray:
    return np.asarray(values, dtype=float)


def mechanism_from_config(mech: dict) -> SixTowerCDPR:
    """The mechanism of ``config['aas']['mechanism']`` (SI units, keys carry the unit). The
    cabin load (``LOAD_KEYS``) may be left out by studies of the cables alone (R^2, Figs. 5-6),
    so that editing it does not rerun them; it is then NaN and any use of it shows."""
    return SixTowerCDPR(
        anchor_radius=float(mech["anchor_radius_m"]),
        tower_radius=float(mech["tower_radius_m"]),
        tower_height=float(mech["tower_height_m"]),
        elastic_modulus=float(mech["elastic_modulus_Pa"]),
        cross_section=float(mech["cross_section_m2"]),
        linear_density=float(mech["linear_density_kg_per_m"]),
        gravity=float(mech["gravity_m_per_s2"]),
        mass=float(mech.get("mass_kg", np.nan)),
        mass_centre=tuple(float(v) for v in mech.get("mass_centre_m", (np.nan,) * 3)),
        reflector_radius=float(mech["reflector_radius_m"]),
        pi_value=float(mech["pi_value"]),
        rotate_mass_centre=bool(mech.get("rotate_mass_centre", False)),
    )


def solver_from_config(solver: dict, length_factors=None) -> CatenarySolverSettings:
    """The solvers' settings of ``aas.solver`` (or of its catenary keys alone, for the
    studies of the cables) and the AAS factors ``aas.aas.length_factors``."""
    extra = {} if length_factors is None else {"length_factors": tuple(float(f) for f in length_factors)}
    if "iteration_tol_length_m" in solver:
        extra |= {"iteration_tol_length_m": float(solver["iteration_tol_length_m"]),
                  "iteration_tol_force_N": float(solver["iteration_tol_force_N"])}
    return CatenarySolverSettings(float(solver["catenary_tol_m"]), int(solver["max_iter"]), **extra)


@dataclass(frozen=True)
class AttitudeFit:
    """``aas.attitude``: the fit of the attitude factor to the paper's Table 3 rows
    ``table3_kN`` (method -> six forces, kN), from ``initial_factor``; the row ``fit_to`` is
    the one the study uses."""

    initial_factor: float
    fit_to: str
    table3_kN: Mapping[str, tuple[float, ...]]

    @classmethod
    def from_config(cls, attitude: dict, table3_kN: dict) -> "AttitudeFit":
        return cls(float(attitude["initial_factor"]), str(attitude["fit_to"]),
                   {m: tuple(float(v) for v in row) for m, row in table3_kN.items()})


@dataclass(frozen=True)
class PointCases:
    """``aas.poses``: the positions (m) K1 (Table 2) and K2 (Table 3)."""

    k1: np.ndarray
    k2: np.ndarray

    @classmethod
    def from_config(cls, poses: dict) -> "PointCases":
        return cls(_point(poses["K1_m"]), _point(poses["K2_m"]))


@dataclass(frozen=True)
class Trajectories:
    """``aas.trajectories``: ``nodes`` evenly spaced nodes on the line ``line_start`` ->
    ``line_end`` (m) and on the arc of ``circle_radius`` (m) about ``circle_centre`` (m) from
    ``circle_start_deg`` to ``circle_end_deg``."""

    nodes: int
    line_start: np.ndarray
    line_end: np.ndarray
    circle_centre: np.ndarray
    circle_radius: float
    circle_start_deg: float
    circle_end_deg: float

    @classmethod
    def from_config(cls, trajectories: dict) -> "Trajectories":
        line, circle = trajectories["line"], trajectories["circle"]
        return cls(int(trajectories["nodes"]), _point(line["start_m"]), _point(line["end_m"]),
                   _point(circle["centre_m"]), float(circle["radius_m"]), float(circle["start_deg"]),
                   float(circle["end_deg"]))


@dataclass(frozen=True)
class ForceVsLength:
    """``aas.force_vs_length``: ``samples`` factors s_0 / k over ``s0_factor_range``."""

    s0_factor_range: tuple[float, float]
    samples: int

    @classmethod
    def from_config(cls, force_vs_length: dict) -> "ForceVsLength":
        lo, hi = force_vs_length["s0_factor_range"]
        return cls((float(lo), float(hi)), int(force_vs_length["samples"]))


@dataclass(frozen=True)
class Linearity:
    """``aas.linearity``: the focal-surface grid (radius ``focal_radius_m`` m, zenith
    0..``zenith_max_deg`` by ``zenith_step_deg``, azimuth by ``azimuth_step_deg``) and
    ``s0_samples`` factors over each named range of ``s0_factor_ranges``."""

    focal_radius_m: float
    zenith_max_deg: float
    zenith_step_deg: float
    azimuth_step_deg: float
    s0_samples: int
    s0_factor_ranges: Mapping[str, tuple[float, float]]

    @classmethod
    def from_config(cls, linearity: dict) -> "Linearity":
        return cls(float(linearity["focal_radius_m"]), float(linearity["zenith_max_deg"]),
                   float(linearity["zenith_step_deg"]), float(linearity["azimuth_step_deg"]),
                   int(linearity["s0_samples"]),
                   {name: (float(lo), float(hi)) for name, (lo, hi) in linearity["s0_factor_ranges"].items()})


@dataclass(frozen=True)
class SyntheticCircle:
    """``aas_telemetry.synthetic.circle``: ``samples`` samples going ``sweep_deg`` (signed)
    round the circle of ``radius_m`` about ``centre_m`` from ``start_deg``."""

    centre_m: np.ndarray
    radius_m: float
    start_deg: float
    sweep_deg: float
    samples: int


@dataclass(frozen=True)
class SyntheticTelemetry:
    """``aas_telemetry.synthetic``: see :func:`fastcdpr.papers.aas.telemetry_synthetic.synthetic_telemetry`."""

    circle: SyntheticCircle
    sample_interval_s: float
    true_mass_centre_m: np.ndarray
    attitude_noise_deg: float
    attitude_noise_harmonics: int
    force_error_relative: float
    force_end: str
    seed: int

    @classmethod
    def from_config(cls, synthetic: dict) -> "SyntheticTelemetry":
        c = synthetic["circle"]
        circle = SyntheticCircle(_point(c["centre_m"]), float(c["radius_m"]), float(c["start_deg"]),
                                 float(c["sweep_deg"]), int(c["samples"]))
        return cls(circle, float(synthetic["sample_interval_s"]), _point(synthetic["true_mass_centre_m"]),
                   float(synthetic["attitude_noise_deg"]), int(synthetic["attitude_noise_harmonics"]),
                   float(synthetic["force_error_relative"]), str(synthetic["force_end"]), int(synthetic["seed"]))


@dataclass(frozen=True)
class MassCentreFitSettings:
    """``aas_telemetry.fit``: the model of the fit (``fit_method``), the level of its
    confidence interval and the singular-value ratio below which a parameter is unidentifiable."""

    fit_method: str
    confidence: float
    rank_tol: float

    @classmethod
    def from_config(cls, fit: dict) -> "MassCentreFitSettings":
        return cls(str(fit["fit_method"]), float(fit["confidence"]), float(fit["rank_tol"]))


def telemetry_limits_from_config(limits: dict) -> TelemetryLimits:
    """``aas_telemetry.limits`` (values kept as written: the reader's messages quote them)."""
    ws = limits["workspace"]
    return TelemetryLimits(limits["max_megabytes"], int(limits["max_samples"]), tuple(limits["tension_bounds_kN"]),
                           ws["max_radius_m"], tuple(ws["z_range_m"]))
