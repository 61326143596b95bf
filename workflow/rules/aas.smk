# Six-tower FAST CDPR with catenary cables (the aas paper, Yin, Jiang & Yao 2021): iteration method vs AAS.
AAS = config["aas"]
# The cables alone (R^2, Figs. 5-6) do not depend on the cabin load or the iteration settings.
AAS_CABLES = {k: v for k, v in AAS["mechanism"].items() if k not in ("mass_kg", "mass_centre_m", "rotate_mass_centre")}
AAS_CATENARY_SOLVER = {k: AAS["solver"][k] for k in ("catenary_tol_m", "max_iter")}


rule aas_attitude_fit:
    """Attitude-rule factor (tilt towards the centre of curvature) fitted to Table 3, with residuals."""
    output:
        out("aas_attitude_fit"),
    log:
        "results/logs/aas_attitude_fit.log",
    benchmark:
        "results/benchmarks/aas_attitude_fit.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        mechanism=AAS["mechanism"],
        position=AAS["poses"]["K2_m"],
        table3_kN=AAS["attitude"]["table3_kN"],
        attitude={k: v for k, v in AAS["attitude"].items() if k != "table3_kN"},
        length_factors=AAS["aas"]["length_factors"],
    script:
        "../scripts/aas_attitude_fit.py"


rule aas_tables:
    """Tables 2-5: both methods at K1, K2 (level and fitted attitude) and along the line and
    the half circle; wall times in timings.parquet (varies run to run, never baseline-compared)."""
    input:
        attitude_fit=rules.aas_attitude_fit.output[0],
    output:
        point_cases=out("aas_point_cases"),
        trajectories=out("aas_trajectories"),
        timings=out("aas_timings"),
    log:
        "results/logs/aas_tables.log",
    benchmark:
        "results/benchmarks/aas_tables.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        mechanism=AAS["mechanism"],
        poses=AAS["poses"],
        trajectories=AAS["trajectories"],
        length_factors=AAS["aas"]["length_factors"],
        solver=AAS["solver"],
        timing=AAS["timing"],
    script:
        "../scripts/aas_tables.py"


rule aas_force_vs_length:
    """F_l and F_z of the six cables against s_0 over [0.95k, 1.05k] at one pose (Figs. 5-6)."""
    input:
        attitude_fit=rules.aas_attitude_fit.output[0],
    output:
        out("aas_force_vs_length"),
    log:
        "results/logs/aas_force_vs_length.log",
    benchmark:
        "results/benchmarks/aas_force_vs_length.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        mechanism=AAS_CABLES,
        position=AAS["poses"][f"{AAS['force_vs_length']['pose']}_m"],
        force_vs_length=AAS["force_vs_length"],
        length_factors=AAS["aas"]["length_factors"],
        solver=AAS_CATENARY_SOLVER,
    script:
        "../scripts/aas_force_vs_length.py"


rule aas_linearity:
    """R^2 of F_z vs F_l over a grid of cabin positions on the focal surface, per s_0 range."""
    input:
        attitude_fit=rules.aas_attitude_fit.output[0],
    output:
        out("aas_linearity"),
    log:
        "results/logs/aas_linearity.log",
    benchmark:
        "results/benchmarks/aas_linearity.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        mechanism=AAS_CABLES,
        linearity=AAS["linearity"],
        solver=AAS_CATENARY_SOLVER,
    script:
        "../scripts/aas_linearity.py"
