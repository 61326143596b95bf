"""Typed settings of the cdfp studies, built once from their parts of the validated ``cdfp``
config section (a rule passes only the keys its study reads). With the builders of the
mechanism (:meth:`fastcdpr.papers.cdfp.mechanism.CDFP.from_config`, ``targets_from_config``,
``bounds_from_config``), where the cdfp slice reads config keys (besides
:mod:`.config_checks` and :mod:`.work`, which check and size the config itself)."""

import math
from dataclasses import dataclass

from fastcdpr.papers.cdfp.mechanism import PlanarCSPR


@dataclass(frozen=True)
class MapGrid:
    """``cdfp.maps`` (deg): direction angles 0..<360 by ``theta_step_deg``, zenith angles
    0..``zenith_max_deg`` by ``zenith_step_deg``, and method I's coarser sub-grid. A rule that
    needs only the zenith range passes only it: the other steps are then NaN and any use of
    them shows."""

    zenith_max_deg: float
    theta_step_deg: float = math.nan
    zenith_step_deg: float = math.nan
    method1_theta_step_deg: float = math.nan
    method1_zenith_step_deg: float = math.nan

    @classmethod
    def from_config(cls, maps: dict) -> "MapGrid":
        return cls(float(maps["zenith_max_deg"]),
                   **{k: float(maps[k]) for k in ("theta_step_deg", "zenith_step_deg", "method1_theta_step_deg",
                                                   "method1_zenith_step_deg") if k in maps})


def planar_robot(example: dict) -> PlanarCSPR:
    """The planar 3-cable suspended robot of ``cdfp.planar_example``."""
    return PlanarCSPR(
        outlets=tuple(tuple(float(v) for v in p) for p in example["outlets_m"]),
        anchors=tuple(tuple(float(v) for v in p) for p in example["anchors_m"]),
        weight_N=float(example["weight_N"]),
        tension_min_N=float(example["tension_min_N"]),
        tension_max_N=float(example["tension_max_N"]),
        com_offset=tuple(float(v) for v in example.get("com_offset_m", (0.0, 0.0))),
    )


@dataclass(frozen=True)
class PlanarBranch:
    """``cdfp.auxiliary.planar_branch`` (Fig. 8): one rigid RPR branch from its ground joint
    ``base_m`` (x, z; m) to the anchor of index ``anchor``, its force within
    [``force_min_N``, ``force_max_N``] sampled at ``samples`` points."""

    anchor: int
    base_m: tuple[float, float]
    force_min_N: float
    force_max_N: float
    samples: int

    @classmethod
    def from_config(cls, branch: dict) -> "PlanarBranch":
        x, z = branch["base_m"]
        return cls(int(branch["anchor"]), (float(x), float(z)), float(branch["force_min_N"]),
                   float(branch["force_max_N"]), int(branch["samples"]))


@dataclass(frozen=True)
class OneBranch:
    """``cdfp.auxiliary.one_branch`` (sec. 4.2): the UPS strut from C0 (``base_height_m``
    above the base centre) to C (``ee_height_m`` above the end effector), its force within
    [``force_min_mg``, ``force_max_mg``] (mg; positive pushes C away from C0)."""

    base_height_m: float
    ee_height_m: float
    force_min_mg: float
    force_max_mg: float

    @classmethod
    def from_config(cls, branch: dict) -> "OneBranch":
        return cls(float(branch["base_height_m"]), float(branch["ee_height_m"]), float(branch["force_min_mg"]),
                   float(branch["force_max_mg"]))


@dataclass(frozen=True)
class ThreeBranches:
    """``cdfp.auxiliary.three_branches`` (sec. 4.3): three UPS branches between a base ring
    (radius, height above the base, azimuths in deg) and an end-effector ring, each force
    within [``force_min_mg``, ``force_max_mg``] (mg)."""

    base_radius_m: float
    base_height_m: float
    ee_radius_m: float
    ee_height_m: float
    base_azimuths_deg: tuple[float, ...]
    ee_azimuths_deg: tuple[float, ...]
    force_min_mg: float
    force_max_mg: float

    @classmethod
    def from_config(cls, branches: dict) -> "ThreeBranches":
        return cls(float(branches["base_radius_m"]), float(branches["base_height_m"]), float(branches["ee_radius_m"]),
                   float(branches["ee_height_m"]), tuple(float(v) for v in branches["base_azimuths_deg"]),
                   tuple(float(v) for v in branches["ee_azimuths_deg"]), float(branches["force_min_mg"]),
                   float(branches["force_max_mg"]))


@dataclass(frozen=True)
class LPSettings:
    """``cdfp.auxiliary.lp``: the exact LP of the branch forces (warm starts along the zenith,
    worker processes, certification tolerance)."""

    warm_start: bool = True
    workers: int = 1
    tol: float = 1e-9

    @classmethod
    def from_config(cls, lp: dict) -> "LPSettings":
        return cls(bool(lp["warm_start"]), int(lp["workers"]), float(lp["tol"]))


@dataclass(frozen=True)
class SLSQPSettings:
    """``cdfp.auxiliary.slsqp``: the paper's penalty formulation solved by SLSQP from
    ``start_mg`` (mg per branch; None: zero force), on the zenith rings ``zeniths_deg``."""

    start_mg: tuple[float, ...] | None = None
    maxiter: int = 100
    ftol: float = 1e-6
    zeniths_deg: tuple[float, ...] = ()

    @classmethod
    def from_config(cls, slsqp: dict) -> "SLSQPSettings":
        return cls(tuple(float(v) for v in slsqp["start_mg"]), int(slsqp["maxiter"]), float(slsqp["ftol"]),
                   tuple(float(v) for v in slsqp["zeniths_deg"]))


@dataclass(frozen=True)
class Auxiliary:
    """``cdfp.auxiliary`` (or the part a rule passes): the MMI target (mgr), the branch
    schemes and, for the maps, the LP and SLSQP settings."""

    mmi_min_mgr: float
    one_branch: OneBranch
    three_branches: ThreeBranches
    lp: LPSettings = LPSettings()
    slsqp: SLSQPSettings = SLSQPSettings()

    @classmethod
    def from_config(cls, aux: dict) -> "Auxiliary":
        optional = {}
        if "lp" in aux:
            optional["lp"] = LPSettings.from_config(aux["lp"])
        if "slsqp" in aux:
            optional["slsqp"] = SLSQPSettings.from_config(aux["slsqp"])
        return cls(float(aux["mmi_min_mgr"]), OneBranch.from_config(aux["one_branch"]),
                   ThreeBranches.from_config(aux["three_branches"]), **optional)


@dataclass(frozen=True)
class Sweep:
    """``cdfp.sweep`` (sec. 5, Fig. 15(a)-(c)): direction ``theta_deg`` held, zenith from
    ``zenith_start_deg`` to ``zenith_end_deg`` at each of ``rates_deg_s`` every ``dt_s``;
    servo noise (N, kind) from ``seed``; the zenith grid that brackets the one-branch force jump."""

    theta_deg: float
    zenith_start_deg: float
    zenith_end_deg: float
    rates_deg_s: tuple[float, ...]
    dt_s: float
    servo_noise_N: float
    servo_noise_kind: str
    seed: int
    jump_grid_deg: float

    @classmethod
    def from_config(cls, sweep: dict) -> "Sweep":
        return cls(float(sweep["theta_deg"]), float(sweep["zenith_start_deg"]), float(sweep["zenith_end_deg"]),
                   tuple(float(r) for r in sweep["rates_deg_s"]), float(sweep["dt_s"]), float(sweep["servo_noise_N"]),
                   str(sweep["servo_noise_kind"]), int(sweep["seed"]), float(sweep["jump_grid_deg"]))
