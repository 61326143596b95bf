# Upgraded feed mechanism (papers/000): tilt limits, optimisation, disturbance.
UFM = config["ufm"]


rule ufm_phimax:
    """phi_max(theta) of the preliminary design, exact search and PSO (Fig. 4, eq. (14))."""
    output:
        "results/ufm/phimax_preliminary.parquet",
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        search=UFM["phimax"],
    log:
        "results/logs/ufm_phimax.log",
    script:
        "../scripts/ufm_phimax.py"


rule ufm_fig04:
    """Fig. 4: polar plot of phi_max(theta) with phi_Max marked."""
    input:
        rules.ufm_phimax.output,
    output:
        figure("ufm_fig04_phimax"),
    log:
        "results/logs/ufm_fig04.log",
    script:
        "../scripts/ufm_fig04.py"


rule ufm_sensitivity:
    """Fig. 5: phi_Max as each parameter sweeps its Table I bounds (both readings)."""
    output:
        "results/ufm/sensitivity.parquet",
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        bounds=UFM["bounds"],
        sensitivity=UFM["sensitivity"],
        search=UFM["design_search"],
    log:
        "results/logs/ufm_sensitivity.log",
    script:
        "../scripts/ufm_sensitivity.py"


rule ufm_fig05:
    """Fig. 5: six panels of phi_Max against one parameter."""
    input:
        rules.ufm_sensitivity.output,
    output:
        figure("ufm_fig05_sensitivity"),
    log:
        "results/logs/ufm_fig05.log",
    script:
        "../scripts/ufm_fig05.py"


rule ufm_optimize:
    """eq. (16) by PSO as the paper did, verified by a polish and an active-edge enumeration."""
    output:
        history="results/ufm/optimization_history.parquet",
        optimum="results/ufm/optimum.parquet",
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        paper_design=UFM["designs"]["optimised_paper"],
        bounds=UFM["bounds"],
        optimize=UFM["optimize"],
        search=UFM["design_search"],
    log:
        "results/logs/ufm_optimize.log",
    script:
        "../scripts/ufm_optimize.py"


rule ufm_tension_grid:
    """Fig. 6: cable tensions of the optimised design(s) over the workspace."""
    input:
        optimum=rules.ufm_optimize.output.optimum,
    output:
        "results/ufm/tension_grid.parquet",
    params:
        model=UFM["model"],
        paper_design=UFM["designs"]["optimised_paper"],
        grid=UFM["tension_grid"],
    log:
        "results/logs/ufm_tension_grid.log",
    script:
        "../scripts/ufm_tension_grid.py"


rule ufm_fig06:
    """Fig. 6: six panels of tension (mg) over theta x phi, the paper's optimised design."""
    input:
        rules.ufm_tension_grid.output,
    output:
        figure("ufm_fig06_tensions"),
    log:
        "results/logs/ufm_fig06.log",
    script:
        "../scripts/ufm_fig06.py"


rule ufm_mass_scan:
    """Beyond the paper: phi_Max and the in-bounds claim against the unstated mass."""
    output:
        scan="results/ufm/mass_scan.parquet",
        ranges="results/ufm/mass_in_bounds.parquet",
        matches="results/ufm/mass_matches.parquet",
    params:
        model=UFM["model"],
        designs={k: UFM["designs"][k] for k in ("preliminary", "optimised_paper")},
        scan=UFM["mass_scan"],
        search=UFM["design_search"],
    log:
        "results/logs/ufm_mass_scan.log",
    script:
        "../scripts/ufm_mass_scan.py"


rule ufm_fig_mass:
    """phi_Max against mass, both designs and readings, with the in-bounds mass range."""
    input:
        scan=rules.ufm_mass_scan.output.scan,
        ranges=rules.ufm_mass_scan.output.ranges,
    output:
        figure("ufm_mass_scan"),
    log:
        "results/logs/ufm_fig_mass.log",
    script:
        "../scripts/ufm_fig_mass.py"


DISTURBANCE = UFM["disturbance"]
TILTS = [f"{phi:g}" for phi in DISTURBANCE["tilts_deg"]]


rule ufm_disturbance_tilt:
    """Sec. IV at one tilt: the paper's increment method, the first-order and exact worst cases."""
    output:
        temp("results/ufm/disturbance_phi{phi}.parquet"),
    params:
        model=UFM["model"],
        design=lambda w: UFM["designs"][DISTURBANCE["design"]],
        settings=DISTURBANCE,
        phi=lambda w: float(w.phi),
    log:
        "results/logs/ufm_disturbance_phi{phi}.log",
    script:
        "../scripts/ufm_disturbance.py"


rule ufm_disturbance_seeds_tilt:
    """Seed study at one tilt: the paper's method for many seeds where its minimum lies."""
    output:
        temp("results/ufm/disturbance_seeds_phi{phi}.parquet"),
    params:
        model=UFM["model"],
        design=lambda w: UFM["designs"][DISTURBANCE["design"]],
        settings=DISTURBANCE,
        phi=lambda w: float(w.phi),
    log:
        "results/logs/ufm_disturbance_seeds_phi{phi}.log",
    script:
        "../scripts/ufm_disturbance_seeds.py"


rule ufm_disturbance:
    """Figs. 7-9 data: all tilts of the disturbance map in one table."""
    input:
        expand("results/ufm/disturbance_phi{phi}.parquet", phi=TILTS),
    output:
        "results/ufm/disturbance.parquet",
    log:
        "results/logs/ufm_disturbance.log",
    script:
        "../scripts/concat_parquet.py"


rule ufm_disturbance_seeds:
    """The seed study of all tilts in one table."""
    input:
        expand("results/ufm/disturbance_seeds_phi{phi}.parquet", phi=TILTS),
    output:
        "results/ufm/disturbance_seeds.parquet",
    log:
        "results/logs/ufm_disturbance_seeds.log",
    script:
        "../scripts/concat_parquet.py"


rule ufm_disturbance_readings:
    """The exact worst case under other readings (moment point, mass)."""
    output:
        "results/ufm/disturbance_readings.parquet",
    params:
        model=UFM["model"],
        design=UFM["designs"][DISTURBANCE["design"]],
        settings=DISTURBANCE,
    log:
        "results/logs/ufm_disturbance_readings.log",
    script:
        "../scripts/ufm_disturbance_readings.py"


rule ufm_fig_disturbance:
    """Figs. 7 and 8 (the paper's tilts 30 and 50 deg) at each configured tilt: disturbance norms
    and minimum tensions."""
    input:
        rules.ufm_disturbance.output,
    output:
        "results/figures/ufm_fig_disturbance_phi{phi}.png",
    params:
        phi=lambda w: float(w.phi),
    log:
        "results/logs/ufm_fig_disturbance_phi{phi}.log",
    script:
        "../scripts/ufm_fig_disturbance.py"


rule ufm_fig09:
    """Fig. 9 (the paper's tilt 50 deg) at each configured tilt: the critical disturbance forces
    and moments."""
    input:
        rules.ufm_disturbance.output,
    output:
        "results/figures/ufm_fig09_critical_wrenches_phi{phi}.png",
    params:
        phi=lambda w: float(w.phi),
    log:
        "results/logs/ufm_fig09_phi{phi}.log",
    script:
        "../scripts/ufm_fig09.py"


for _phi in TILTS:
    target(f"results/figures/ufm_fig_disturbance_phi{_phi}.png")
    target(f"results/figures/ufm_fig09_critical_wrenches_phi{_phi}.png")
