"""Every output of the workflow below results/, written once: name -> path, the rule that writes
it and who reads it (the scorecard; the uncertainty runs that rewrite it for the scorecard's
bands). The rules (workflow/rules/*.smk: ``out(name)``), the figures' inputs
(fastcdpr.workflow.figures), the scorecard's tables, the uncertainty runs' tables and the
baseline tolerances (fastcdpr.workflow.tolerances, keyed by these names) all come from here;
tests/test_catalogue.py checks that no other file spells a path and that each rule writes its
entries. Logs and benchmarks (results/logs/<rule>.log, results/benchmarks/<rule>.tsv) are one
per rule and named by the rule, not listed.

A path may hold ``{wildcards}`` (a shard's ``{start}``, a tilt's ``{phi}``, a robot's ``{robot}``, a
design's ``{design}`` and a design search's ``{step}``).
"""

import re
from dataclasses import dataclass

RESULTS = "results"
UNCERTAINTY = "uncertainty"  # results/uncertainty/<value>_<point>/<path>: an uncertainty run's copy


@dataclass(frozen=True)
class Output:
    """``path`` below results/, written by rule ``rule`` (None: every figure rule of
    fastcdpr.workflow.figures.SECTIONS); ``scorecard``: rule scorecard reads it (by its name);
    ``reruns``: the inferred values (config ``uncertainty:``) whose runs rewrite it for the
    scorecard's bands; ``temp``: a shard, removed once gathered; ``compared``: a table compared
    with its baseline, column by column (not the wall-time tables, which vary run to run; a
    figure is compared through the tables it is drawn from, tests/regression.py)."""

    path: str
    rule: str | None
    scorecard: bool = False
    reruns: tuple[str, ...] = ()
    temp: bool = False
    compared: bool = True


def _shard(path: str, rule: str) -> Output:
    return Output(path, rule, temp=True, compared=False)


def _scored(path: str, rule: str, *reruns: str, compared: bool = True) -> Output:
    return Output(path, rule, scorecard=True, reruns=reruns, compared=compared)


OUTPUTS: dict[str, Output] = {
    # ufm (workflow/rules/ufm.smk)
    "ufm_phimax": _scored("ufm/phimax_preliminary.parquet", "ufm_phimax", "ufm_mass"),
    "ufm_sensitivity_shard": _shard("ufm/sensitivity_from{start}.parquet", "ufm_sensitivity_shard"),
    "ufm_sensitivity": _scored("ufm/sensitivity.parquet", "ufm_sensitivity"),
    "ufm_optimize_runs": _shard("ufm/optimize_restarts_from{start}.parquet", "ufm_optimize_restarts"),
    "ufm_optimize_histories": _shard("ufm/optimize_histories_from{start}.parquet", "ufm_optimize_restarts"),
    "ufm_optimize_broken": _shard("ufm/optimize_broken_from{start}.parquet", "ufm_optimize_restarts"),
    "ufm_optimization_history": Output("ufm/optimization_history.parquet", "ufm_optimize"),
    "ufm_optimum": _scored("ufm/optimum.parquet", "ufm_optimize", "ufm_mass"),  # rerun with uncertainty.ufm_design_search
    "ufm_tension_grid": _scored("ufm/tension_grid.parquet", "ufm_tension_grid", "ufm_mass"),
    "ufm_mass_scan_shard": _shard("ufm/mass_scan_from{start}.parquet", "ufm_mass_scan_shard"),
    "ufm_mass_scan": _scored("ufm/mass_scan.parquet", "ufm_mass_scan"),
    "ufm_mass_in_bounds": _scored("ufm/mass_in_bounds.parquet", "ufm_mass_scan"),
    "ufm_mass_matches": _scored("ufm/mass_matches.parquet", "ufm_mass_scan"),
    "ufm_disturbance_tilt": _shard("ufm/disturbance_phi{phi}.parquet", "ufm_disturbance_tilt"),
    "ufm_disturbance_seeds_tilt": _shard("ufm/disturbance_seeds_phi{phi}_from{start}.parquet",
                                         "ufm_disturbance_seeds_tilt"),
    "ufm_disturbance": _scored("ufm/disturbance.parquet", "ufm_disturbance"),
    "ufm_disturbance_seeds": _scored("ufm/disturbance_seeds.parquet", "ufm_disturbance_seeds"),
    "ufm_disturbance_readings": _scored("ufm/disturbance_readings.parquet", "ufm_disturbance_readings"),
    "ufm_sobol_shard": _shard("ufm/sobol_from{start}.parquet", "ufm_sobol_shard"),
    "ufm_sobol": Output("ufm/sobol.parquet", "ufm_sobol"),
    "ufm_sobol_designs": Output("ufm/sobol_designs.parquet", "ufm_sobol"),
    # aas (workflow/rules/aas.smk, aas_telemetry.smk)
    "aas_attitude_fit": _scored("aas/attitude_fit.parquet", "aas_attitude_fit"),
    "aas_point_cases": _scored("aas/point_cases.parquet", "aas_tables"),
    "aas_trajectories": _scored("aas/trajectories.parquet", "aas_tables"),
    "aas_timings": Output("aas/timings.parquet", "aas_tables", compared=False),
    "aas_force_vs_length": Output("aas/force_vs_length.parquet", "aas_force_vs_length"),
    "aas_linearity": _scored("aas/linearity.parquet", "aas_linearity"),
    "aas_tables_md": Output("aas/tables.md", "aas_figures", compared=False),
    "aas_telemetry_synthetic": Output("aas_telemetry/synthetic_telemetry.parquet", "aas_telemetry_synthetic"),
    "aas_telemetry_samples": Output("aas_telemetry/samples.parquet", "aas_telemetry_compare"),
    "aas_telemetry_table6": _scored("aas_telemetry/table6.parquet", "aas_telemetry_compare"),
    "aas_telemetry_mass_centre": _scored("aas_telemetry/mass_centre.parquet", "aas_telemetry_compare"),
    "aas_telemetry_table6_md": Output("aas_telemetry/table6.md", "aas_telemetry_figures", compared=False),
    # cdfp (workflow/rules/cdfp.smk, cdfp_aux.smk)
    "cdfp_planar": _scored("cdfp/planar_example.parquet", "cdfp_planar_example"),
    "cdfp_fit": _scored("cdfp/geometry_fit.parquet", "cdfp_geometry_fit"),  # refitted by the cdfp_geometry runs
    "cdfp_residuals": _scored("cdfp/geometry_residuals.parquet", "cdfp_geometry_fit"),
    "cdfp_profiles": _scored("cdfp/geometry_profiles.parquet", "cdfp_geometry_profiles"),
    "cdfp_margins": _scored("cdfp/margins.parquet", "cdfp_margins", "cdfp_geometry"),
    "cdfp_hulls": _scored("cdfp/hulls.parquet", "cdfp_hulls"),
    "cdfp_aws": _scored("cdfp/aws_summary.parquet", "cdfp_hulls"),
    "cdfp_timings": _scored("cdfp/timings.parquet", "cdfp_timings", compared=False),
    "cdfp_timings_md": Output("cdfp/timings.md", "cdfp_timings", compared=False),
    "cdfp_aux_margins": _scored("cdfp/aux_margins.parquet", "cdfp_aux_margins", "cdfp_geometry"),  # its largest zenith
    "cdfp_aux_tradeoff": _scored("cdfp/aux_tradeoff.parquet", "cdfp_aux_tradeoff"),
    "cdfp_planar_aux": _scored("cdfp/planar_aux.parquet", "cdfp_planar_aux"),
    "cdfp_sweep": _scored("cdfp/rotation_sweep.parquet", "cdfp_rotation_sweep", "cdfp_geometry"),
    "cdfp_sweep_ensemble": _scored("cdfp/sweep_ensemble.parquet", "cdfp_sweep_ensemble"),
    "cdfp_force_jump": _scored("cdfp/force_jump.parquet", "cdfp_rotation_sweep", "cdfp_geometry"),
    "cdfp_davenport": _scored("cdfp/davenport_fit.parquet", "cdfp_davenport_fit", "cdfp_gust_k"),
    "cdfp_wind": _scored("cdfp/wind.parquet", "cdfp_wind", "cdfp_gust_k"),
    "cdfp_wind_held_pose": _scored("cdfp/wind_held_pose.parquet", "cdfp_wind_held_pose"),
    "cdfp_wind_ensemble_shard": _shard("cdfp/wind_ensemble_from{start}.parquet", "cdfp_wind_ensemble_shard"),
    "cdfp_wind_ensemble": _scored("cdfp/wind_ensemble.parquet", "cdfp_wind_ensemble", "cdfp_gust_k"),
    "cdfp_wind_readings": _scored("cdfp/wind_readings.parquet", "cdfp_wind_readings"),
    "cdfp_aux_timings": Output("cdfp/aux/timings.parquet", "cdfp_aux_timings", compared=False),
    "cdfp_aux_timings_md": Output("cdfp/aux/timings.md", "cdfp_aux_timings", compared=False),
    # robots of config `robots:` (workflow/rules/robots.smk)
    **{f"robots_{a}": Output(f"robots/{{robot}}/{a}.parquet", "robots_analysis")
       for a in ("tensions", "margins", "interference", "stiffness")},
    "robots_view": Output("robots/{robot}/view.parquet", "robots_view"),  # what its 3-D view draws
    # designs of config `designs:` (workflow/rules/designs.smk)
    # (a search's steps: one, a lexicographic stage each or a Pareto epsilon each, fastcdpr.core.design.steps)
    "design_reference": Output("designs/{design}/reference.parquet", "design_reference"),
    **{f"design_{t}_shard": _shard(f"designs/{{design}}/step{{step}}/{t}_from{{start}}.parquet", "design_restarts")
       for t in ("restarts", "histories", "broken")},
    **{f"design_{t}_step": _shard(f"designs/{{design}}/step{{step}}/{t}.parquet", "design_step")
       for t in ("restarts", "history", "optimum", "check", "broken", "stages")},
    **{f"design_{t}": Output(f"designs/{{design}}/{t}.parquet", "design_gather")
       for t in ("restarts", "history", "optimum", "check", "broken", "stages", "front", "sweeps", "pose_map")},
    # figures (workflow/rules/figures.smk) and the scorecard (workflow/rules/report.smk)
    "figure": Output("figures/{name}.png", None, compared=False),
    "scorecard": Output("scorecard.parquet", "scorecard"),
    "scorecard_md": Output("scorecard.md", "scorecard", compared=False),
    "report_scorecard": Output("report/scorecard.html", "scorecard", compared=False),
    "report_counts": Output("report/counts.rst", "scorecard", compared=False),
    "report_rows": Output("report/rows/{figure}.rst", "scorecard", compared=False),
}  # fmt: skip

# The scorecard's input tables: the name its measures read each by -> path below results/.
SCORECARD = {name: o.path for name, o in OUTPUTS.items() if o.scorecard}
# The scorecard tables each inferred value's uncertainty runs rewrite, by name -> path.
RERUNS = {value: {name: o.path for name, o in OUTPUTS.items() if value in o.reruns}
          for value in dict.fromkeys(v for o in OUTPUTS.values() for v in o.reruns)}


def results_path(name: str, /, rerun: str | None = None, **wildcards: str) -> str:
    """results/<path of ``name``> (below results/uncertainty/<rerun>/ for an uncertainty run),
    the ``wildcards`` given filled in, the others left as ``{wildcard}``."""
    path = re.sub(r"\{(\w+)\}", lambda m: str(wildcards.get(m[1], m[0])), OUTPUTS[name].path)
    return "/".join([RESULTS, *([UNCERTAINTY, rerun] if rerun else []), path])


def _pattern(path: str) -> re.Pattern:
    return re.compile(re.sub(r"\\\{\w+\\\}", "[^/]+", re.escape(path)))


PATTERNS = {name: _pattern(o.path) for name, o in OUTPUTS.items()}


def name_of(rel: str) -> str:
    """The name of the output at ``rel`` (a path below results/, an uncertainty run's copy as
    its original); KeyError if the catalogue has none."""
    rel = re.sub(rf"^{UNCERTAINTY}/[^/]+/", "", str(rel))
    for name, pattern in PATTERNS.items():
        if pattern.fullmatch(rel):
            return name
    raise KeyError(f"no output results/{rel} in fastcdpr.workflow.catalogue")
