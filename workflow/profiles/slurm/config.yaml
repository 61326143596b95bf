# Snakemake on a Slurm cluster, from the repository root (or with -d for another working folder):
#   snakemake --profile workflow/profiles/slurm
# Needs the `slurm` extra (pip install -e ".[slurm]": snakemake-executor-plugin-slurm).
# Every rule declares its threads, mem_mb and runtime (minutes), measured with the benchmark
# files in results/benchmarks/, so no resource defaults are set here; jobs go to the cluster's
# default partition unless `--default-resources slurm_partition=NAME` (or slurm_account=...)
# is given. The small jobs (figures, gathers, the scorecard) run on the submitting node
# (`localrules`): each Slurm job pays a few seconds of start-up and workflow parsing.
executor: slurm
jobs: 100
local-cores: 1
latency-wait: 60  # seconds for outputs to appear on a shared file system
# Status checks: sacct when the cluster keeps accounting (slurmdbd), else pass
# `--slurm-status-command squeue` (then Slurm must keep finished jobs visible: MinJobAge >= 120 s).
slurm-init-seconds-before-status-checks: 20
printshellcmds: true
