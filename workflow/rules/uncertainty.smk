# Beyond the papers (config `uncertainty:`): the studies an INFERRED value feeds, rerun at the two
# ends of its plausible range, one job per value x end (and per shard of a sharded study). The
# scorecard shows the smallest and largest of our value over these runs as each fed row's band.
from fastcdpr.workflow.uncertainty import range_end


wildcard_constraints:
    point="|".join(POINTS),
    parameter="|".join(BAND_GEOMETRY) or "-",


localrules:
    uncertainty_cdfp_geometry,
    uncertainty_cdfp_wind_ensemble,


# --- ufm.model.mass_kg at the ends of uncertainty.ufm_mass_kg (the design search with uncertainty.ufm_design_search)


use rule ufm_phimax as uncertainty_ufm_phimax with:
    output:
        out("ufm_phimax", rerun="ufm_mass_{point}"),
    log:
        "results/logs/uncertainty/ufm_mass_{point}_phimax.log",
    benchmark:
        "results/benchmarks/uncertainty_ufm_phimax_{point}.tsv"
    params:
        model=lambda w: UFM["model"] | {"mass_kg": range_end(UNCERTAINTY["ufm_mass_kg"], w.point)},


use rule ufm_optimize_restarts as uncertainty_ufm_optimize_restarts with:
    output:
        runs=temp(out("ufm_optimize_runs", rerun="ufm_mass_{point}")),
        histories=temp(out("ufm_optimize_histories", rerun="ufm_mass_{point}")),
        broken=temp(out("ufm_optimize_broken", rerun="ufm_mass_{point}")),
    log:
        "results/logs/uncertainty/ufm_mass_{point}_optimize_restarts_from{start}.log",
    benchmark:
        "results/benchmarks/uncertainty_ufm_optimize_restarts_{point}_from{start}.tsv"
    params:
        model=lambda w: UFM["model"] | {"mass_kg": range_end(UNCERTAINTY["ufm_mass_kg"], w.point)},


use rule ufm_optimize as uncertainty_ufm_optimize with:
    input:
        runs=expand(
            out("ufm_optimize_runs", rerun="ufm_mass_{{point}}"),
            start=shard_starts(OPTIMIZE["restarts"], RESTARTS_SHARD),
        ),
        histories=expand(
            out("ufm_optimize_histories", rerun="ufm_mass_{{point}}"),
            start=shard_starts(OPTIMIZE["restarts"], RESTARTS_SHARD),
        ),
        broken=expand(
            out("ufm_optimize_broken", rerun="ufm_mass_{{point}}"),
            start=shard_starts(OPTIMIZE["restarts"], RESTARTS_SHARD),
        ),
    output:
        history=out("ufm_optimization_history", rerun="ufm_mass_{point}"),
        optimum=out("ufm_optimum", rerun="ufm_mass_{point}"),
    log:
        "results/logs/uncertainty/ufm_mass_{point}_optimize.log",
    benchmark:
        "results/benchmarks/uncertainty_ufm_optimize_{point}.tsv"
    params:
        model=lambda w: UFM["model"] | {"mass_kg": range_end(UNCERTAINTY["ufm_mass_kg"], w.point)},


use rule ufm_tension_grid as uncertainty_ufm_tension_grid with:
    input:  # the optimum at this mass when the design search is rerun, else the configured mass's
        optimum=(out("ufm_optimum", rerun="ufm_mass_{point}") if BAND_SEARCH else rules.ufm_optimize.output.optimum),
    output:
        out("ufm_tension_grid", rerun="ufm_mass_{point}"),
    log:
        "results/logs/uncertainty/ufm_mass_{point}_tension_grid.log",
    benchmark:
        "results/benchmarks/uncertainty_ufm_tension_grid_{point}.tsv"
    params:
        model=lambda w: UFM["model"] | {"mass_kg": range_end(UNCERTAINTY["ufm_mass_kg"], w.point)},


# --- the CDFP geometry: each of uncertainty.cdfp_geometry.parameters at the ends of its profile range


BAND_GEOMETRY_RUNS = [(parameter, point) for parameter in BAND_GEOMETRY for point in POINTS]


rule uncertainty_cdfp_geometry:
    """The adopted CDFP geometry refitted with each parameter of uncertainty.cdfp_geometry at
    each end of its profile range (one job: each refit takes well under a second)."""
    input:
        unpack(cdfp_geometry_input),
        profiles=rules.cdfp_geometry_profiles.output[0],
    output:
        [out("cdfp_fit", rerun=f"cdfp_geometry_{parameter}_{point}") for parameter, point in BAND_GEOMETRY_RUNS],
    log:
        "results/logs/uncertainty/cdfp_geometry.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_geometry.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        geometry=cdfp_geometry_param(),
        cost_ratio=UNCERTAINTY["cdfp_geometry"]["cost_ratio"],
        runs=BAND_GEOMETRY_RUNS,  # (parameter, point) of each output, in order
    script:
        "../scripts/uncertainty_cdfp_geometry.py"


use rule cdfp_margins as uncertainty_cdfp_margins with:
    input:
        fit=out("cdfp_fit", rerun="cdfp_geometry_{parameter}_{point}"),
    output:
        out("cdfp_margins", rerun="cdfp_geometry_{parameter}_{point}"),
    log:
        "results/logs/uncertainty/cdfp_geometry_{parameter}_{point}_margins.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_margins_{parameter}_{point}.tsv"
    params:
        geometry="fitted",


# the branch maps on the largest zenith's ring (and zenith 0) only: the rows read that ring
use rule cdfp_aux_margins as uncertainty_cdfp_aux_margins with:
    input:
        fit=out("cdfp_fit", rerun="cdfp_geometry_{parameter}_{point}"),
    output:
        out("cdfp_aux_margins", rerun="cdfp_geometry_{parameter}_{point}"),
    log:
        "results/logs/uncertainty/cdfp_geometry_{parameter}_{point}_aux_margins.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_aux_margins_{parameter}_{point}.tsv"
    params:
        geometry="fitted",
        maps=map_grid() | {"zenith_step_deg": map_grid()["zenith_max_deg"]},


use rule cdfp_rotation_sweep as uncertainty_cdfp_rotation_sweep with:
    input:
        fit=out("cdfp_fit", rerun="cdfp_geometry_{parameter}_{point}"),
    output:
        sweep=out("cdfp_sweep", rerun="cdfp_geometry_{parameter}_{point}"),
        jump=out("cdfp_force_jump", rerun="cdfp_geometry_{parameter}_{point}"),
    log:
        "results/logs/uncertainty/cdfp_geometry_{parameter}_{point}_rotation_sweep.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_rotation_sweep_{parameter}_{point}.tsv"
    params:
        geometry="fitted",


# --- cdfp.wind.davenport.drag_coefficient (the gust constant k) at the ends of uncertainty.gust_drag_coefficient


use rule cdfp_davenport_fit as uncertainty_cdfp_davenport_fit with:
    output:
        out("cdfp_davenport", rerun="cdfp_gust_k_{point}"),
    log:
        "results/logs/uncertainty/cdfp_gust_k_{point}_davenport_fit.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_davenport_fit_{point}.tsv"
    params:
        wind=lambda w: {
            "mean_speed_ms": WIND["mean_speed_ms"],
            "davenport": WIND["davenport"]
            | {"drag_coefficient": range_end(UNCERTAINTY["gust_drag_coefficient"], w.point)},
        },


use rule cdfp_wind as uncertainty_cdfp_wind with:
    input:
        unpack(cdfp_geometry_input),
        davenport=out("cdfp_davenport", rerun="cdfp_gust_k_{point}"),
    output:
        out("cdfp_wind", rerun="cdfp_gust_k_{point}"),
    log:
        "results/logs/uncertainty/cdfp_gust_k_{point}_wind.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_wind_{point}.tsv"


use rule cdfp_wind_ensemble_shard as uncertainty_cdfp_wind_ensemble_shard with:
    input:
        unpack(cdfp_geometry_input),
        davenport=out("cdfp_davenport", rerun="cdfp_gust_k_{point}"),
    output:
        temp(out("cdfp_wind_ensemble_shard", rerun="cdfp_gust_k_{point}")),
    log:
        "results/logs/uncertainty/cdfp_gust_k_{point}_wind_ensemble_from{start}.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_wind_ensemble_shard_{point}_from{start}.tsv"


use rule cdfp_wind_ensemble as uncertainty_cdfp_wind_ensemble with:
    input:
        expand(
            out("cdfp_wind_ensemble_shard", rerun="cdfp_gust_k_{{point}}"),
            start=shard_starts(ENSEMBLE_SEEDS, ENSEMBLE_SHARD),
        ),
    output:
        out("cdfp_wind_ensemble", rerun="cdfp_gust_k_{point}"),
    log:
        "results/logs/uncertainty/cdfp_gust_k_{point}_wind_ensemble.log",
    benchmark:
        "results/benchmarks/uncertainty_cdfp_wind_ensemble_{point}.tsv"
