# The scorecard: every reproduced number beside the paper's; what the Snakemake report shows of it.


# Small jobs (figures, gathers) run on the submitting node: a cluster job costs seconds to start.
localrules:
    scorecard,
    report_tables,


rule scorecard:
    """results/scorecard.{parquet,md} from config/paper_values.yaml, config/paper_inputs.yaml and the results
    (with the bands of the uncertainty runs, workflow/rules/uncertainty.smk)."""
    input:
        unpack(band_inputs),
        paper_values="config/paper_values.yaml",
        paper_inputs="config/paper_inputs.yaml",
        ufm_phimax=rules.ufm_phimax.output[0],
        ufm_sensitivity=rules.ufm_sensitivity.output[0],
        ufm_optimum=rules.ufm_optimize.output.optimum,
        ufm_tension_grid=rules.ufm_tension_grid.output[0],
        ufm_mass_scan=rules.ufm_mass_scan.output.scan,
        ufm_mass_in_bounds=rules.ufm_mass_scan.output.ranges,
        ufm_mass_matches=rules.ufm_mass_scan.output.matches,
        ufm_disturbance=rules.ufm_disturbance.output[0],
        ufm_disturbance_seeds=rules.ufm_disturbance_seeds.output[0],
        ufm_disturbance_readings=rules.ufm_disturbance_readings.output[0],
        aas_attitude_fit=rules.aas_attitude_fit.output[0],
        aas_point_cases=rules.aas_tables.output.point_cases,
        aas_trajectories=rules.aas_tables.output.trajectories,
        aas_linearity=rules.aas_linearity.output[0],
        aas_telemetry_table6=rules.aas_telemetry_compare.output.table6,
        aas_telemetry_mass_centre=rules.aas_telemetry_compare.output.mass_centre,
        cdfp_margins=rules.cdfp_margins.output[0],
        cdfp_fit=rules.cdfp_geometry_fit.output.fit,
        cdfp_residuals=rules.cdfp_geometry_fit.output.residuals,
        cdfp_profiles=rules.cdfp_geometry_profiles.output[0],
        cdfp_hulls=rules.cdfp_hulls.output.hulls,
        cdfp_aws=rules.cdfp_hulls.output.aws,
        cdfp_planar=rules.cdfp_planar_example.output[0],
        cdfp_timings=rules.cdfp_timings.output.parquet,
        cdfp_aux_margins=rules.cdfp_aux_margins.output[0],
        cdfp_planar_aux=rules.cdfp_planar_aux.output[0],
        cdfp_sweep=rules.cdfp_rotation_sweep.output.sweep,
        cdfp_force_jump=rules.cdfp_rotation_sweep.output.jump,
        cdfp_davenport=rules.cdfp_davenport_fit.output[0],
        cdfp_wind=rules.cdfp_wind.output[0],
        cdfp_wind_ensemble=rules.cdfp_wind_ensemble.output[0],
        cdfp_wind_readings=rules.cdfp_wind_readings.output[0],
    output:
        parquet="results/scorecard.parquet",
        markdown="results/scorecard.md",
    log:
        "results/logs/scorecard.log",
    benchmark:
        "results/benchmarks/scorecard.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/scorecard.py"


rule report_tables:
    """The scorecard as a sortable HTML table (in the report), its status counts (front page)
    and each figure's scorecard rows (its caption): `snakemake --report report.html`."""
    input:
        scorecard=rules.scorecard.output.parquet,
    output:
        html=report(
            target("results/report/scorecard.html"),
            caption="../report/scorecard.rst",
            category="Scorecard",
        ),
        counts=target("results/report/counts.rst"),
        rows=[target(f"results/report/rows/{caption_stem(n)}.rst") for n, e in REPORT_FIGURES.items() if "rows" in e],
    log:
        "results/logs/report_tables.log",
    benchmark:
        "results/benchmarks/report_tables.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        rows={caption_stem(n): e["rows"] for n, e in REPORT_FIGURES.items() if "rows" in e},
    script:
        "../scripts/report_tables.py"
