"""Typed settings of the ufm studies, each built once from its part of the validated ``ufm``
config section (a rule passes only the keys its study reads, so that editing another key
does not rerun it). With :meth:`fastcdpr.papers.ufm.mechanism.UFM.from_config`, the only
code of the ufm slice that reads config keys (besides :mod:`.config_checks` and
:mod:`.work`, which check and size the config itself)."""

from dataclasses import dataclass
from typing import Mapping

from fastcdpr.core.pso import PSOSettings


def pso_from_config(pso: dict) -> PSOSettings:
    """A ``pso:`` section (swarm size, iterations, seed, weights, bound handling)."""
    return PSOSettings(int(pso["n_particles"]), int(pso["iterations"]), int(pso["seed"]), float(pso["w"]),
                       float(pso["c1"]), float(pso["c2"]), str(pso["bound_handling"]))


def bounds_from_config(bounds: dict) -> Mapping[str, tuple[float, float]]:
    """``ufm.bounds``: Table I's [lower, upper] (m) by parameter name."""
    return {name: (float(lo), float(hi)) for name, (lo, hi) in bounds.items()}


@dataclass(frozen=True)
class PhiMaxPSO:
    """``ufm.phimax.pso``: the paper's PSO of eq. (14), run at every ``azimuth_every_deg``."""

    azimuth_every_deg: float
    swarm: PSOSettings


@dataclass(frozen=True)
class TiltSearch:
    """``ufm.phimax`` or ``ufm.design_search``: the exact tilt-limit search (azimuth step,
    upper tilt, scan step, bisection tolerance; deg) and, for ``phimax``, the PSO beside it."""

    azimuth_step_deg: float
    tilt_upper_deg: float
    scan_step_deg: float
    tolerance_deg: float
    pso: PhiMaxPSO | None = None

    @classmethod
    def from_config(cls, search: dict) -> "TiltSearch":
        pso = search.get("pso")
        return cls(float(search["azimuth_step_deg"]), float(search["tilt_upper_deg"]), float(search["scan_step_deg"]),
                   float(search["tolerance_deg"]),
                   None if pso is None else PhiMaxPSO(float(pso["azimuth_every_deg"]), pso_from_config(pso)))


@dataclass(frozen=True)
class Sensitivity:
    """``ufm.sensitivity``: ``n_values`` values of each of ``parameters`` over its bounds."""

    parameters: tuple[str, ...]
    n_values: int

    @classmethod
    def from_config(cls, sensitivity: dict) -> "Sensitivity":
        return cls(tuple(sensitivity["parameters"]), int(sensitivity["n_values"]))


@dataclass(frozen=True)
class Optimization:
    """``ufm.optimize``: eq. (16) over ``parameters`` with r - r_p >= ``min_radius_gap_m``,
    by ``restarts`` PSO runs, then (``verify``) a polish of at most ``polish_max_evaluations``
    designs, the check of the polished optimum by a grid of ``check_points_per_axis`` values of
    each parameter over +-``check_span`` of its range, and the enumeration of the active edges
    (``edge_samples`` along each)."""

    parameters: tuple[str, ...]
    min_radius_gap_m: float
    pso: PSOSettings
    restarts: int
    polish_max_evaluations: int
    check_points_per_axis: int
    check_span: float
    edge_samples: int

    @classmethod
    def from_config(cls, optimize: dict) -> "Optimization":
        verify = optimize["verify"]
        return cls(tuple(optimize["parameters"]), float(optimize["min_radius_gap_m"]), pso_from_config(optimize["pso"]),
                   int(optimize["restarts"]), int(verify["polish_max_evaluations"]),
                   int(verify["check"]["points_per_axis"]), float(verify["check"]["span"]), int(verify["edge_samples"]))


@dataclass(frozen=True)
class TensionGrid:
    """``ufm.tension_grid``: theta = 0..360 deg by ``theta_step_deg``, phi = 0..``phi_max_deg``
    by ``phi_step_deg``."""

    theta_step_deg: float
    phi_max_deg: float
    phi_step_deg: float

    @classmethod
    def from_config(cls, grid: dict) -> "TensionGrid":
        return cls(float(grid["theta_step_deg"]), float(grid["phi_max_deg"]), float(grid["phi_step_deg"]))


@dataclass(frozen=True)
class MassScan:
    """``ufm.mass_scan``: masses ``mass_range_kg`` by ``step_kg``; the workspace of the
    in-bounds check (phi up to ``workspace_phi_deg``, grid ``workspace_step_deg``); the
    bisection tolerance; the design and phi_Max (deg) whose matching masses are sought."""

    mass_range_kg: tuple[float, float]
    step_kg: float
    workspace_phi_deg: float
    workspace_step_deg: float
    mass_tolerance_kg: float
    match_design: str
    match_phi_Max_deg: float

    @classmethod
    def from_config(cls, scan: dict) -> "MassScan":
        lo, hi = scan["mass_kg"]  # kept as written: the masses' dtype follows them, as before
        return cls((lo, hi), scan["step_kg"], float(scan["workspace_phi_deg"]),
                   float(scan["workspace_step_deg"]), float(scan["mass_tolerance_kg"]), str(scan["match_design"]),
                   float(scan["match_phi_Max_deg"]))


@dataclass(frozen=True)
class Disturbance:
    """``ufm.disturbance`` (sec. IV): the elastic cables (E in Pa, A in m^2), the tilts and
    azimuth step of the map (deg), the increment method (``wrenches`` k, moment ratio N_r,
    initial norm and step in mg, ``sub_increments`` n, ``max_levels``, ``seed``, ``sampling``,
    ``moment_point``, ``ladder_search``), the exact worst case's ``worst_case_iterations``,
    the seed study (``seed_study_seeds`` seeds at the azimuths within ``seed_study_window`` of
    the minimum) and the masses tried as readings (kg)."""

    elastic_modulus_Pa: float
    cable_area_m2: float
    tilts_deg: tuple[float, ...]
    azimuth_step_deg: float
    wrenches: int
    moment_ratio: float
    initial_norm_mg: float
    norm_step_mg: float
    sub_increments: int
    max_levels: int
    seed: int
    sampling: str
    moment_point: str
    ladder_search: str
    worst_case_iterations: int
    seed_study_seeds: int
    seed_study_window: float
    readings_masses_kg: tuple[float, ...]

    @classmethod
    def from_config(cls, d: dict) -> "Disturbance":
        study = d["seed_study"]
        return cls(
            float(d["elastic_modulus_Pa"]), float(d["cable_area_m2"]), tuple(float(v) for v in d["tilts_deg"]),
            float(d["azimuth_step_deg"]), int(d["wrenches"]), float(d["moment_ratio"]), float(d["initial_norm_mg"]),
            float(d["norm_step_mg"]), int(d["sub_increments"]), int(d["max_levels"]), int(d["seed"]),
            str(d["sampling"]), str(d["moment_point"]), str(d["ladder_search"]), int(d["worst_case_iterations"]),
            int(study["seeds"]), float(study["window"]), tuple(float(v) for v in d["readings_masses_kg"]),
        )


@dataclass(frozen=True)
class Sobol:
    """``ufm.sobol``: Saltelli sampling of ``parameters`` (2^``base_samples_log2`` base
    samples), the scrambling and bootstrap ``seed`` and ``bootstrap`` resamples."""

    parameters: tuple[str, ...]
    base_samples_log2: int
    seed: int
    bootstrap: int

    @classmethod
    def from_config(cls, sobol: dict) -> "Sobol":
        return cls(tuple(sobol["parameters"]), int(sobol["base_samples_log2"]), int(sobol["seed"]),
                   int(sobol["bootstrap"]))
