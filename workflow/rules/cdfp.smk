# Cable-driven fine-tuning platform (the cdfp paper, Duan et al. 2024): AWS decomposition, Table A1 fit, FMI/MMI.
CDFP = config["cdfp"]


rule cdfp_planar_example:
    """Figs. 5-7: the planar 3-cable robot's AWS by both methods and its force polygon."""
    output:
        out("cdfp_planar"),
    log:
        "results/logs/cdfp_planar_example.log",
    benchmark:
        "results/benchmarks/cdfp_planar_example.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        example=CDFP["planar_example"],
    script:
        "../scripts/cdfp_planar_example.py"


rule cdfp_geometry_fit:
    """Table A1 (missing): the geometry fitted to the sec. 4.1 / 5 statistics, with residuals."""
    output:
        fit=out("cdfp_fit"),
        residuals=out("cdfp_residuals"),
    log:
        "results/logs/cdfp_geometry_fit.log",
    benchmark:
        "results/benchmarks/cdfp_geometry_fit.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        constraints=CDFP["constraints"],
        fit={k: v for k, v in CDFP["fit"].items() if k != "profiles"},
        maps=map_grid(),
    script:
        "../scripts/cdfp_geometry_fit.py"


rule cdfp_geometry_profiles:
    """Profiles of the fit cost: how well the statistics pin down each geometry parameter."""
    input:
        fit=rules.cdfp_geometry_fit.output.fit,
    output:
        out("cdfp_profiles"),
    log:
        "results/logs/cdfp_geometry_profiles.log",
    benchmark:
        "results/benchmarks/cdfp_geometry_profiles.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        constraints=CDFP["constraints"],
        fit={k: CDFP["fit"][k] for k in ("targets", "bounds", "theta_step_deg", "zenith_step_deg", "profiles")},
        maps={"zenith_max_deg": CDFP["maps"]["zenith_max_deg"]},
    script:
        "../scripts/cdfp_geometry_profiles.py"


rule cdfp_margins:
    """Fig. 9: FMI and MMI over direction x zenith without branch (method II; method I sub-grid)."""
    input:
        unpack(cdfp_geometry_input),
    output:
        out("cdfp_margins"),
    log:
        "results/logs/cdfp_margins.log",
    benchmark:
        "results/benchmarks/cdfp_margins.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        maps=CDFP["maps"],
    script:
        "../scripts/cdfp_margins.py"


rule cdfp_hulls:
    """Fig. 10: force and moment hulls at one pose, inscribed spheres and tangent points; AWS counts."""
    input:
        unpack(cdfp_geometry_input),
    output:
        hulls=out("cdfp_hulls"),
        aws=out("cdfp_aws"),
    log:
        "results/logs/cdfp_hulls.log",
    benchmark:
        "results/benchmarks/cdfp_hulls.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        hulls=CDFP["hulls"],
    script:
        "../scripts/cdfp_hulls.py"


rule cdfp_timings:
    """Sec. 4.3: wall time per pose of method I and II (varies run to run: not baseline-compared)."""
    input:
        unpack(cdfp_geometry_input),
    output:
        parquet=out("cdfp_timings"),
        markdown=out("cdfp_timings_md"),
    log:
        "results/logs/cdfp_timings.log",
    benchmark:
        "results/benchmarks/cdfp_timings.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=CDFP["model"],
        pitch_schedule=CDFP["pitch_schedule"],
        geometry=cdfp_geometry_param(),
        maps=map_grid(),
        timing=CDFP["timing"],
    script:
        "../scripts/cdfp_timings.py"
