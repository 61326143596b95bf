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
