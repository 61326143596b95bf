# Upgraded feed mechanism (the ufm paper, Wang, Zhang et al.): tilt limits, optimisation, disturbance.
UFM = config["ufm"]


# Small jobs (gathers) run on the submitting node: a cluster job costs seconds to start.
localrules:
    ufm_sensitivity,
    ufm_disturbance,
    ufm_disturbance_seeds,
    ufm_sobol,


rule ufm_phimax:
    """phi_max(theta) of the preliminary design, exact search and PSO (Fig. 4, eq. (14))."""
    output:
        out("ufm_phimax"),
    log:
        "results/logs/ufm_phimax.log",
    benchmark:
        "results/benchmarks/ufm_phimax.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        search=UFM["phimax"],
    script:
        "../scripts/ufm_phimax.py"


SENSITIVITY = UFM["sensitivity"]["parameters"]
SENSITIVITY_SHARD = SHARDS["ufm_sensitivity_parameters"]


rule ufm_sensitivity_shard:
    """Fig. 5 data for the shards.ufm_sensitivity_parameters parameters from index {start}."""
    output:
        temp(out("ufm_sensitivity_shard")),
    log:
        "results/logs/ufm_sensitivity_from{start}.log",
    benchmark:
        "results/benchmarks/ufm_sensitivity_shard_from{start}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        bounds=UFM["bounds"],
        sensitivity=UFM["sensitivity"],
        search=UFM["design_search"],
        shard=lambda w: shard_key(w.start, SENSITIVITY_SHARD, len(SENSITIVITY)),
    script:
        "../scripts/ufm_sensitivity.py"


rule ufm_sensitivity:
    """Fig. 5: phi_Max as each parameter sweeps its Table I bounds (both readings), all shards."""
    input:
        expand(
            out("ufm_sensitivity_shard"),
            start=shard_starts(len(SENSITIVITY), SENSITIVITY_SHARD),
        ),
    output:
        out("ufm_sensitivity"),
    log:
        "results/logs/ufm_sensitivity.log",
    benchmark:
        "results/benchmarks/ufm_sensitivity.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        one_study=True,
    script:
        "../scripts/concat_parquet.py"


OPTIMIZE = UFM["optimize"]
RESTARTS_SHARD = SHARDS["ufm_optimize_restarts"]


rule ufm_optimize_restarts:
    """eq. (16) by PSO (the core's design search): the independent runs of ufm.optimize.restarts from restart {start}."""
    output:
        runs=temp(out("ufm_optimize_runs")),
        histories=temp(out("ufm_optimize_histories")),
        broken=temp(out("ufm_optimize_broken")),
    log:
        "results/logs/ufm_optimize_restarts_from{start}.log",
    benchmark:
        "results/benchmarks/ufm_optimize_restarts_from{start}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        bounds=UFM["bounds"],
        optimize=OPTIMIZE,
        search=UFM["design_search"],
        shard=lambda w: shard_key(w.start, RESTARTS_SHARD, OPTIMIZE["restarts"]),
    script:
        "../scripts/ufm_optimize_restarts.py"


rule ufm_optimize:
    """eq. (16): the best PSO restart as the paper did, polished and checked by the core's design search, and an active-edge enumeration."""
    input:
        runs=expand(
            out("ufm_optimize_runs"),
            start=shard_starts(OPTIMIZE["restarts"], RESTARTS_SHARD),
        ),
        histories=expand(
            out("ufm_optimize_histories"),
            start=shard_starts(OPTIMIZE["restarts"], RESTARTS_SHARD),
        ),
        broken=expand(
            out("ufm_optimize_broken"),
            start=shard_starts(OPTIMIZE["restarts"], RESTARTS_SHARD),
        ),
    output:
        history=out("ufm_optimization_history"),
        optimum=out("ufm_optimum"),
    log:
        "results/logs/ufm_optimize.log",
    benchmark:
        "results/benchmarks/ufm_optimize.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=15,
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        paper_design=UFM["designs"]["optimised_paper"],
        bounds=UFM["bounds"],
        optimize=OPTIMIZE,
        search=UFM["design_search"],
    script:
        "../scripts/ufm_optimize.py"


rule ufm_tension_grid:
    """Fig. 6: cable tensions of the optimised design(s) over the workspace."""
    input:
        optimum=rules.ufm_optimize.output.optimum,
    output:
        out("ufm_tension_grid"),
    log:
        "results/logs/ufm_tension_grid.log",
    benchmark:
        "results/benchmarks/ufm_tension_grid.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=UFM["model"],
        paper_design=UFM["designs"]["optimised_paper"],
        grid=UFM["tension_grid"],
    script:
        "../scripts/ufm_tension_grid.py"


MASS_SCAN = UFM["mass_scan"]
MASS_DESIGNS = {k: UFM["designs"][k] for k in ("preliminary", "optimised_paper")}
MASS_SHARD = SHARDS["ufm_mass_scan_masses"]
MASS_COUNT = n_arange(MASS_SCAN["mass_kg"][0], MASS_SCAN["mass_kg"][1] + MASS_SCAN["step_kg"] / 2, MASS_SCAN["step_kg"])


rule ufm_mass_scan_shard:
    """Beyond the paper: phi_Max and the workspace tensions at the scan's masses from index {start}."""
    output:
        temp(out("ufm_mass_scan_shard")),
    log:
        "results/logs/ufm_mass_scan_from{start}.log",
    benchmark:
        "results/benchmarks/ufm_mass_scan_shard_from{start}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=UFM["model"],
        designs=MASS_DESIGNS,
        scan=MASS_SCAN,
        search=UFM["design_search"],
        shard=lambda w: shard_key(w.start, MASS_SHARD, MASS_COUNT),
    script:
        "../scripts/ufm_mass_scan_shard.py"


rule ufm_mass_scan:
    """Beyond the paper: phi_Max and the in-bounds claim against the unstated mass (all mass shards)."""
    input:
        expand(out("ufm_mass_scan_shard"), start=shard_starts(MASS_COUNT, MASS_SHARD)),
    output:
        scan=out("ufm_mass_scan"),
        ranges=out("ufm_mass_in_bounds"),
        matches=out("ufm_mass_matches"),
    log:
        "results/logs/ufm_mass_scan.log",
    benchmark:
        "results/benchmarks/ufm_mass_scan.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=UFM["model"],
        designs=MASS_DESIGNS,
        scan=MASS_SCAN,
        search=UFM["design_search"],
    script:
        "../scripts/ufm_mass_scan.py"


DISTURBANCE = UFM["disturbance"]
TILTS = [f"{phi:g}" for phi in DISTURBANCE["tilts_deg"]]


rule ufm_disturbance_tilt:
    """Sec. IV at one tilt: the paper's increment method, the first-order and exact worst cases."""
    output:
        temp(out("ufm_disturbance_tilt")),
    log:
        "results/logs/ufm_disturbance_phi{phi}.log",
    benchmark:
        "results/benchmarks/ufm_disturbance_tilt_phi{phi}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        model=UFM["model"],
        design=lambda w: UFM["designs"][DISTURBANCE["design"]],
        settings=DISTURBANCE,
        phi=lambda w: float(w.phi),
    script:
        "../scripts/ufm_disturbance.py"


SEED_STUDY = DISTURBANCE["seed_study"]
SEEDS_SHARD = SHARDS["ufm_disturbance_seeds"]


rule ufm_disturbance_seeds_tilt:
    """Seed study at one tilt: the paper's method for the seeds of one shard where its minimum lies."""
    output:
        temp(out("ufm_disturbance_seeds_tilt")),
    log:
        "results/logs/ufm_disturbance_seeds_phi{phi}_from{start}.log",
    benchmark:
        "results/benchmarks/ufm_disturbance_seeds_tilt_phi{phi}_from{start}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        model=UFM["model"],
        design=lambda w: UFM["designs"][DISTURBANCE["design"]],
        settings=DISTURBANCE,
        phi=lambda w: float(w.phi),
        shard=lambda w: shard_key(w.start, SEEDS_SHARD, SEED_STUDY["seeds"]),
    script:
        "../scripts/ufm_disturbance_seeds.py"


rule ufm_disturbance:
    """Figs. 7-9 data: all tilts of the disturbance map in one table."""
    input:
        expand(out("ufm_disturbance_tilt"), phi=TILTS),
    output:
        out("ufm_disturbance"),
    log:
        "results/logs/ufm_disturbance.log",
    benchmark:
        "results/benchmarks/ufm_disturbance.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/concat_parquet.py"


rule ufm_disturbance_seeds:
    """The seed study of all tilts and seed shards in one table."""
    input:
        expand(
            out("ufm_disturbance_seeds_tilt"),
            phi=TILTS,
            start=shard_starts(SEED_STUDY["seeds"], SEEDS_SHARD),
        ),
    output:
        out("ufm_disturbance_seeds"),
    log:
        "results/logs/ufm_disturbance_seeds.log",
    benchmark:
        "results/benchmarks/ufm_disturbance_seeds.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/concat_parquet.py"


rule ufm_disturbance_readings:
    """The exact worst case under other readings (moment point, mass)."""
    output:
        out("ufm_disturbance_readings"),
    log:
        "results/logs/ufm_disturbance_readings.log",
    benchmark:
        "results/benchmarks/ufm_disturbance_readings.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        model=UFM["model"],
        design=UFM["designs"][DISTURBANCE["design"]],
        settings=DISTURBANCE,
    script:
        "../scripts/ufm_disturbance_readings.py"


SOBOL = {k: v for k, v in UFM["sobol"].items() if k != "enabled"}
SOBOL_SHARD = SHARDS["ufm_sobol_designs"]
SOBOL_DESIGNS = 2 ** SOBOL["base_samples_log2"] * (len(SOBOL["parameters"]) + 2)
if UFM["sobol"]["enabled"]:
    target(out("ufm_sobol"))


rule ufm_sobol_shard:
    """Beyond the paper (ufm.sobol): phi_Max of the Saltelli designs of one shard, from row {start}."""
    output:
        temp(out("ufm_sobol_shard")),
    log:
        "results/logs/ufm_sobol_from{start}.log",
    benchmark:
        "results/benchmarks/ufm_sobol_shard_from{start}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=20,
    params:
        model=UFM["model"],
        design=UFM["designs"]["preliminary"],
        bounds=UFM["bounds"],
        sobol=SOBOL,
        search=UFM["design_search"],
        shard=lambda w: shard_key(w.start, SOBOL_SHARD, SOBOL_DESIGNS),
    script:
        "../scripts/ufm_sobol_shard.py"


rule ufm_sobol:
    """Beyond the paper (ufm.sobol): Sobol indices of phi_Max over the Table I box, from all shards."""
    input:
        expand(out("ufm_sobol_shard"), start=shard_starts(SOBOL_DESIGNS, SOBOL_SHARD)),
    output:
        indices=out("ufm_sobol"),
        designs=out("ufm_sobol_designs"),
    log:
        "results/logs/ufm_sobol.log",
    benchmark:
        "results/benchmarks/ufm_sobol.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        sobol=SOBOL,
    script:
        "../scripts/ufm_sobol.py"
