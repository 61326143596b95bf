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
        **SCORECARD_INPUTS,
        paper_values="config/paper_values.yaml",
        paper_inputs="config/paper_inputs.yaml",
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
