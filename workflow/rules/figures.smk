# Every figure (and the Markdown tables beside them), one job per paper section: a job's
# imports cost about a second, its figures about half a second each. Which rule makes which
# figure, what each is made from and how: fastcdpr.workflow.figures (SECTIONS, PRODUCTS).
# `snakemake results/figures/<name>.png` runs the job of its section. No cluster node needed.
for _rule in SECTIONS:  # every figure and table is part of `rule all`
    for _name in section(_rule, phi=TILTS, robot=list(ROBOTS), design=list(DESIGNS), front=PARETO_DESIGNS):
        target(output_path(_name))


localrules:
    ufm_figures_design,
    ufm_figures_disturbance,
    aas_figures,
    aas_telemetry_figures,
    cdfp_figures_planar,
    cdfp_figures_maps,
    cdfp_figures_simulation,
    robots_figures,


rule ufm_figures_design:
    """ufm III: Fig. 4 (phi_max of the preliminary design), Fig. 5 (sensitivity), Fig. 6
    (tensions of the optimised design) and, beyond the paper, phi_Max against mass."""
    input:
        input_paths(SECTIONS["ufm_figures_design"]),
    output:
        **products(SECTIONS["ufm_figures_design"]),
    log:
        "results/logs/ufm_figures_design.log",
    benchmark:
        "results/benchmarks/ufm_figures_design.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


rule ufm_figures_disturbance:
    """ufm IV at tilt {phi} (one job per configured tilt): Figs. 7 and 8 (disturbance norms and
    minimum tensions) and Fig. 9 (critical disturbance forces and moments)."""
    input:
        input_paths(SECTIONS["ufm_figures_disturbance"]),
    output:
        **products(SECTIONS["ufm_figures_disturbance"]),
    log:
        "results/logs/ufm_figures_disturbance_phi{phi}.log",
    benchmark:
        "results/benchmarks/ufm_figures_disturbance_phi{phi}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


rule aas_figures:
    """aas 3-4: Figs. 5, 6 (F_l, F_z against s_0), 9, 10 (forces along the line and the half
    circle), the map of 1 - R^2, and results/aas/tables.md (Tables 2-5 and the wall times)."""
    input:
        input_paths(SECTIONS["aas_figures"]),
    output:
        **products(SECTIONS["aas_figures"]),
    log:
        "results/logs/aas_figures.log",
    benchmark:
        "results/benchmarks/aas_figures.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


rule aas_telemetry_figures:
    """aas 4, measured forces: Figs. 12-14 analogues (forces and relative errors along the
    trajectory, per comparison of Table 6) and results/aas_telemetry/table6.md."""
    input:
        input_paths(SECTIONS["aas_telemetry_figures"]),
    output:
        **products(SECTIONS["aas_telemetry_figures"]),
    log:
        "results/logs/aas_telemetry_figures.log",
    benchmark:
        "results/benchmarks/aas_telemetry_figures.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


rule cdfp_figures_planar:
    """cdfp 3: Figs. 6 and 7 (the planar AWS by methods I and II) and Fig. 8 (with one branch)."""
    input:
        input_paths(SECTIONS["cdfp_figures_planar"]),
    output:
        **products(SECTIONS["cdfp_figures_planar"]),
    log:
        "results/logs/cdfp_figures_planar.log",
    benchmark:
        "results/benchmarks/cdfp_figures_planar.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


rule cdfp_figures_maps:
    """cdfp 4: Fig. 9 (FMI and MMI maps), Fig. 10 (hulls), Figs. 12 and 14 (one and three
    branches) and, beyond the paper, the fit-cost profiles of the geometry."""
    input:
        input_paths(SECTIONS["cdfp_figures_maps"]),
    output:
        **products(SECTIONS["cdfp_figures_maps"]),
    log:
        "results/logs/cdfp_figures_maps.log",
    benchmark:
        "results/benchmarks/cdfp_figures_maps.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


rule cdfp_figures_simulation:
    """cdfp 5: Fig. 15 (a-c: the sweep; d-f: tensions under wind), Fig. 16 (the wind force) and,
    beyond the paper, the Davenport fit and the spread over the wind ensemble's seeds."""
    input:
        input_paths(SECTIONS["cdfp_figures_simulation"]),
    output:
        **products(SECTIONS["cdfp_figures_simulation"]),
    log:
        "results/logs/cdfp_figures_simulation.log",
    benchmark:
        "results/benchmarks/cdfp_figures_simulation.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"


rule robots_figures:
    """Robot {robot}'s FMI over x-y at up to four heights, outside the workspace blank, and its 3-D
    view at the centre of its grid (one job per robot of config `robots:`)."""
    input:
        input_paths(SECTIONS["robots_figures"]),
    output:
        **products(SECTIONS["robots_figures"]),
    log:
        "results/logs/robots_figures_{robot}.log",
    benchmark:
        "results/benchmarks/robots_figures_{robot}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/figures.py"
