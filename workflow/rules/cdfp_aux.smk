# Cable-driven fine-tuning platform (the cdfp paper) with auxiliary branches: secs. 3.4, 4.2, 4.3
# (Figs. 8, 12, 14) and the simulations of sec. 5 (Figs. 15, 16). Builds on cdfp.smk.
AUX = CDFP["auxiliary"]
WIND = CDFP["wind"]


rule cdfp_aux_margins:
    """Figs. 12, 14: FMI, MMI and optimal branch forces on the map, one branch (exact) and three (LP; SLSQP on rings)."""
    input:
        unpack(cdfp_geometry_input),
    output:
        "results/cdfp/aux_margins.parquet",
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        maps=map_grid(),
        auxiliary=aux_branches("lp", "slsqp"),
    threads: AUX["lp"]["workers"]
    log:
        "results/logs/cdfp_aux_margins.log",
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
    script:
        "../scripts/cdfp_aux_fig14.py"


rule cdfp_planar_aux:
    """Fig. 8: the planar 3-cable robot with one RPR branch; the AAS segment and the FMI along it."""
    output:
        "results/cdfp/planar_aux.parquet",
    params:
        example=CDFP["planar_example"],
        branch=AUX["planar_branch"],
    log:
        "results/logs/cdfp_planar_aux.log",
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
    script:
        "../scripts/cdfp_aux_fig08.py"


rule cdfp_rotation_sweep:
    """Sec. 5, Fig. 15(a-c): quasi-static tensions from zenith 0 to 50 deg with 0 / 1 / 3 branches, servo noise."""
    input:
        unpack(cdfp_geometry_input),
    output:
        sweep="results/cdfp/rotation_sweep.parquet",
        jump="results/cdfp/force_jump.parquet",
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        sweep=CDFP["sweep"],
    log:
        "results/logs/cdfp_rotation_sweep.log",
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
    script:
        "../scripts/cdfp_sweep_fig15abc.py"


rule cdfp_davenport_fit:
    """Sec. 5: the Davenport gust spectrum and the rational filter fitted to it (coefficients, poles, errors)."""
    output:
        "results/cdfp/davenport_fit.parquet",
    params:
        wind={"mean_speed_ms": WIND["mean_speed_ms"], "davenport": WIND["davenport"]},
    log:
        "results/logs/cdfp_davenport_fit.log",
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
    script:
        "../scripts/cdfp_wind_fig_davenport.py"


rule cdfp_wind:
    """Sec. 5, Figs. 15(d-f), 16: one seeded 1800 s wind run at direction 30, zenith 50 deg for the three schemes."""
    input:
        unpack(cdfp_geometry_input),
        davenport=rules.cdfp_davenport_fit.output[0],
    output:
        "results/cdfp/wind.parquet",
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        wind=wind_params(),
        servo=servo_params(),
    log:
        "results/logs/cdfp_wind.log",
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
    script:
        "../scripts/cdfp_wind_fig15def.py"


rule cdfp_wind_ensemble:
    """Sec. 5 statistics over cdfp.wind.ensemble_seeds seeds (per seed and scheme)."""
    input:
        unpack(cdfp_geometry_input),
        davenport=rules.cdfp_davenport_fit.output[0],
    output:
        "results/cdfp/wind_ensemble.parquet",
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        wind=wind_params("ensemble_seeds"),
        servo=servo_params(),
    log:
        "results/logs/cdfp_wind_ensemble.log",
    script:
        "../scripts/cdfp_wind_ensemble.py"


rule cdfp_fig_wind_ensemble:
    """Beyond the paper: the spread over seeds of each sec. 5 statistic, the paper's value marked."""
    input:
        ensemble=rules.cdfp_wind_ensemble.output[0],
        paper_values="config/paper_values.yaml",
    output:
        figure("cdfp_wind_ensemble"),
    log:
        "results/logs/cdfp_fig_wind_ensemble.log",
    script:
        "../scripts/cdfp_wind_fig_ensemble.py"


rule cdfp_wind_readings:
    """The unstated wind parameters: each reading of cdfp.wind.readings and how it moves each statistic."""
    input:
        unpack(cdfp_geometry_input),
    output:
        "results/cdfp/wind_readings.parquet",
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        auxiliary=aux_branches(),
        wind=wind_params("davenport", "readings_seeds", "readings"),
        servo=servo_params(),
    log:
        "results/logs/cdfp_wind_readings.log",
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
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        maps=map_grid(),
        auxiliary=aux_branches(),
        wind=wind_params("ensemble_seeds"),
        servo=servo_params(),
        repeats=AUX["timing_repeats"],
    threads: AUX["lp"]["workers"]
    log:
        "results/logs/cdfp_aux_timings.log",
    script:
        "../scripts/cdfp_aux_timings.py"
