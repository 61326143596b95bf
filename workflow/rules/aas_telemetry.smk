# Measured cable forces vs the six-tower model (aas sec. 4, Figs. 11-14, Table 6), on synthetic
# telemetry or on a user's own file (aas_telemetry.telemetry_file).
TELEMETRY = config["aas_telemetry"]  # checked with the whole config (fastcdpr.workflow.config.check_config)
SYNTHETIC_TELEMETRY = out("aas_telemetry_synthetic")
TELEMETRY_SOLVER = {"solver": AAS["solver"], "aas": AAS["aas"]}


rule aas_telemetry_synthetic:
    """Synthetic telemetry of the Fig. 11 circle: iteration-method tensions with a known mass
    centre, the attitude rule plus noise as measured attitude, seeded relative sensor error."""
    input:
        attitude_fit=rules.aas_attitude_fit.output[0],
    output:
        SYNTHETIC_TELEMETRY,
    log:
        "results/logs/aas_telemetry_synthetic.log",
    benchmark:
        "results/benchmarks/aas_telemetry_synthetic.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        mechanism=AAS["mechanism"],
        synthetic=TELEMETRY["synthetic"],
        solver=TELEMETRY_SOLVER,
    script:
        "../scripts/aas_telemetry_synthetic.py"


rule aas_telemetry_compare:
    """Table 6: the three comparisons (model attitude, measured attitude, fitted mass centre)
    by both methods, per-sample forces at both cable ends, and the fitted mass centre."""
    input:
        telemetry=TELEMETRY["telemetry_file"] or SYNTHETIC_TELEMETRY,
        attitude_fit=rules.aas_attitude_fit.output[0],
    output:
        samples=out("aas_telemetry_samples"),
        table6=out("aas_telemetry_table6"),
        mass_centre=out("aas_telemetry_mass_centre"),
    log:
        "results/logs/aas_telemetry_compare.log",
    benchmark:
        "results/benchmarks/aas_telemetry_compare.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        mechanism=AAS["mechanism"],
        fit=TELEMETRY["fit"],
        limits=TELEMETRY["limits"],
        solver=TELEMETRY_SOLVER,
        truth=None if TELEMETRY["telemetry_file"] else TELEMETRY["synthetic"]["true_mass_centre_m"],
    script:
        "../scripts/aas_telemetry_compare.py"
