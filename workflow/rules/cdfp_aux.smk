# Cable-driven fine-tuning platform (the cdfp paper) with auxiliary branches: secs. 3.4, 4.2, 4.3
# (Figs. 8, 12, 14) and the simulations of sec. 5 (Figs. 15, 16). Builds on cdfp.smk.
AUX = CDFP["auxiliary"]
WIND = CDFP["wind"]


# Small jobs (figures, gathers) run on the submitting node: a cluster job costs seconds to start.
localrules:
    cdfp_fig12,
    cdfp_fig14,
    cdfp_fig08,
    cdfp_fig15abc,
    cdfp_fig_davenport,
    cdfp_fig16,
    cdfp_fig15def,
    cdfp_wind_ensemble,
    cdfp_fig_wind_ensemble,


rule cdfp_aux_margins:
    """Figs. 12, 14: FMI, MMI and optimal branch forces on the map, one branch (exact) and three (LP; SLSQP on rings)."""
    input:
        unpack(cdfp_geometry_input),
    output:
        "results/cdfp/aux_margins.parquet",
    log:
        "results/logs/cdfp_aux_margins.log",
    benchmark:
        "results/benchmarks/cdfp_aux_margins.tsv"
    threads: AUX["lp"]["workers"]
    resources:
        mem_mb=2000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        maps=map_grid(),
        auxiliary=aux_branches("lp", "slsqp"),
    script:
        "../scripts/cdfp_aux_margins.py"


rule cdfp_fig12:
    """Fig. 12 (a-c): FMI, MMI and the optimal force of one UPS branch as polar maps."""
    input:
        rules.cdfp_aux_margins.output,
    output:
        figure("cdfp_fig12_one_branch"),
    log:
        "results/logs/cdfp_fig12.log",
    benchmark:
        "results/benchmarks/cdfp_fig12.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_aux_fig12.py"


rule cdfp_fig14:
    """Fig. 14: FMI, MMI and the force of branch 1 with three branches (LP), and LP vs SLSQP at the largest zenith."""
    input:
        rules.cdfp_aux_margins.output,
    output:
        figure("cdfp_fig14_three_branches"),
    log:
        "results/logs/cdfp_fig14.log",
    benchmark:
        "results/benchmarks/cdfp_fig14.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_aux_fig14.py"


rule cdfp_planar_aux:
    """Fig. 8: the planar 3-cable robot with one RPR branch; the AAS segment and the FMI along it."""
    output:
        "results/cdfp/planar_aux.parquet",
    log:
        "results/logs/cdfp_planar_aux.log",
    benchmark:
        "results/benchmarks/cdfp_planar_aux.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        example=CDFP["planar_example"],
        branch=AUX["planar_branch"],
    script:
        "../scripts/cdfp_aux_planar.py"


rule cdfp_fig08:
    """Fig. 8: robot with the branch, AWS with the AAS segment and the force polygons, FMI along the segment."""
    input:
        aux=rules.cdfp_planar_aux.output[0],
        planar=rules.cdfp_planar_example.output[0],
    output:
        figure("cdfp_fig08_planar_aux"),
    log:
        "results/logs/cdfp_fig08.log",
    benchmark:
        "results/benchmarks/cdfp_fig08.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_aux_fig08.py"


rule cdfp_rotation_sweep:
    """Sec. 5, Fig. 15(a-c): quasi-static tensions from zenith 0 to 50 deg with 0 / 1 / 3 branches, servo noise."""
    input:
        unpack(cdfp_geometry_input),
    output:
        sweep="results/cdfp/rotation_sweep.parquet",
        jump="results/cdfp/force_jump.parquet",
    log:
        "results/logs/cdfp_rotation_sweep.log",
    benchmark:
        "results/benchmarks/cdfp_rotation_sweep.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        sweep=CDFP["sweep"],
    script:
        "../scripts/cdfp_sweep.py"


rule cdfp_fig15abc:
    """Fig. 15(a-c): cable tensions along the sweep for each scheme and rate, the force jump marked."""
    input:
        sweep=rules.cdfp_rotation_sweep.output.sweep,
        jump=rules.cdfp_rotation_sweep.output.jump,
    output:
        figure("cdfp_fig15abc_sweep"),
    log:
        "results/logs/cdfp_fig15abc.log",
    benchmark:
        "results/benchmarks/cdfp_fig15abc.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_sweep_fig15abc.py"


rule cdfp_davenport_fit:
    """Sec. 5: the Davenport gust spectrum and the rational filter fitted to it (coefficients, poles, errors)."""
    output:
        "results/cdfp/davenport_fit.parquet",
    log:
        "results/logs/cdfp_davenport_fit.log",
    benchmark:
        "results/benchmarks/cdfp_davenport_fit.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        wind={"mean_speed_ms": WIND["mean_speed_ms"], "davenport": WIND["davenport"]},
    script:
        "../scripts/cdfp_wind_davenport.py"


rule cdfp_fig_davenport:
    """Beyond the paper: the Davenport spectrum beside the fitted filter's spectrum, and the fit error."""
    input:
        rules.cdfp_davenport_fit.output,
    output:
        figure("cdfp_davenport_fit"),
    log:
        "results/logs/cdfp_fig_davenport.log",
    benchmark:
        "results/benchmarks/cdfp_fig_davenport.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_wind_fig_davenport.py"


rule cdfp_wind:
    """Sec. 5, Figs. 15(d-f), 16: one seeded 1800 s wind run at direction 30, zenith 50 deg for the three schemes."""
    input:
        unpack(cdfp_geometry_input),
        davenport=rules.cdfp_davenport_fit.output[0],
    output:
        "results/cdfp/wind.parquet",
    log:
        "results/logs/cdfp_wind.log",
    benchmark:
        "results/benchmarks/cdfp_wind.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        wind=wind_params(),
        servo=servo_params(),
    script:
        "../scripts/cdfp_wind.py"


rule cdfp_fig16:
    """Fig. 16: the wind force on the end effector (magnitude, components) and the gust speed."""
    input:
        rules.cdfp_wind.output,
    output:
        figure("cdfp_fig16_wind_force"),
    log:
        "results/logs/cdfp_fig16.log",
    benchmark:
        "results/benchmarks/cdfp_fig16.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_wind_fig16.py"


rule cdfp_fig15def:
    """Fig. 15(d-f): the six cable tensions under wind for each scheme, with the 1 kN bound."""
    input:
        rules.cdfp_wind.output,
    output:
        figure("cdfp_fig15def_wind_tensions"),
    log:
        "results/logs/cdfp_fig15def.log",
    benchmark:
        "results/benchmarks/cdfp_fig15def.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_wind_fig15def.py"


ENSEMBLE_SEEDS = WIND["ensemble_seeds"]
ENSEMBLE_SHARD = SHARDS["cdfp_wind_ensemble_seeds"]


rule cdfp_wind_ensemble_shard:
    """Sec. 5 statistics for the shards.cdfp_wind_ensemble_seeds seeds from {start} (per seed and scheme)."""
    input:
        unpack(cdfp_geometry_input),
        davenport=rules.cdfp_davenport_fit.output[0],
    output:
        temp("results/cdfp/wind_ensemble_from{start}.parquet"),
    log:
        "results/logs/cdfp_wind_ensemble_from{start}.log",
    benchmark:
        "results/benchmarks/cdfp_wind_ensemble_shard_from{start}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        wind=wind_params(),
        servo=servo_params(),
        seeds=lambda w: shard(range(ENSEMBLE_SEEDS), w.start, ENSEMBLE_SHARD),
    script:
        "../scripts/cdfp_wind_ensemble.py"


rule cdfp_wind_ensemble:
    """Sec. 5 statistics over cdfp.wind.ensemble_seeds seeds (per seed and scheme), all shards."""
    input:
        expand(
            "results/cdfp/wind_ensemble_from{start}.parquet",
            start=shard_starts(ENSEMBLE_SEEDS, ENSEMBLE_SHARD),
        ),
    output:
        "results/cdfp/wind_ensemble.parquet",
    log:
        "results/logs/cdfp_wind_ensemble.log",
    benchmark:
        "results/benchmarks/cdfp_wind_ensemble.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        sort_by=["branches", "seed"],  # one job's order: scheme by scheme, seeds within
        merge_provenance=True,
    script:
        "../scripts/concat_parquet.py"


rule cdfp_fig_wind_ensemble:
    """Beyond the paper: the spread over seeds of each sec. 5 statistic, the paper's value marked."""
    input:
        ensemble=rules.cdfp_wind_ensemble.output[0],
        paper_values="config/paper_values.yaml",
    output:
        figure("cdfp_wind_ensemble"),
    log:
        "results/logs/cdfp_fig_wind_ensemble.log",
    benchmark:
        "results/benchmarks/cdfp_fig_wind_ensemble.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/cdfp_wind_fig_ensemble.py"


rule cdfp_wind_readings:
    """The unstated wind parameters: each reading of cdfp.wind.readings and how it moves each statistic."""
    input:
        unpack(cdfp_geometry_input),
    output:
        "results/cdfp/wind_readings.parquet",
    log:
        "results/logs/cdfp_wind_readings.log",
    benchmark:
        "results/benchmarks/cdfp_wind_readings.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        wind=wind_params("davenport", "readings_seeds", "readings"),
        servo=servo_params(),
    script:
        "../scripts/cdfp_wind_readings.py"


rule cdfp_aux_timings:
    """Issue-7 speed: wall times of the branch maps, one wind run and the ensemble (varies: not baseline-compared)."""
    input:
        unpack(cdfp_geometry_input),
        davenport=rules.cdfp_davenport_fit.output[0],
    output:
        parquet="results/cdfp/aux/timings.parquet",
        markdown=target("results/cdfp/aux/timings.md"),
    log:
        "results/logs/cdfp_aux_timings.log",
    benchmark:
        "results/benchmarks/cdfp_aux_timings.tsv"
    threads: AUX["lp"]["workers"]
    resources:
        mem_mb=2000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        maps=map_grid(),
        auxiliary=aux_branches(),
        wind=wind_params("ensemble_seeds"),
        servo=servo_params(),
        repeats=AUX["timing_repeats"],
    script:
        "../scripts/cdfp_aux_timings.py"
