# Per-rule cost: every rule writes results/benchmarks/<rule>[_<wildcards>].tsv (Snakemake's
# benchmark: wall time, CPU time, max RSS); after each successful run the summary lists those
# of the run's jobs (files of jobs an older workflow had are left out).
# The resources every rule declares come from these files (full run, 2 cores, ~8x
# oversubscribed): mem_mb = 1000 where the max RSS was at most 330 MB (a cluster job also holds
# its Snakemake process, ~200 MB), 2000 for the two LP-map rules (~810 MB); runtime (minutes)
# = at least twice the wall time measured, and at least 5.
from fastcdpr.workflow.costs import write_cost_summary


onsuccess:
    write_cost_summary("results/benchmarks", {Path(str(j.benchmark)).name for j in workflow.dag.jobs if j.benchmark})
