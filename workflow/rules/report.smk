# The scorecard: every reproduced number beside the paper's.


rule scorecard:
    """results/scorecard.{parquet,md} from config/paper_values.yaml and the results."""
    input:
        paper_values="config/paper_values.yaml",
        ufm_phimax=rules.ufm_phimax.output[0],
    output:
        parquet="results/scorecard.parquet",
        markdown="results/scorecard.md",
    log:
        "results/logs/scorecard.log",
    script:
        "../scripts/scorecard.py"
