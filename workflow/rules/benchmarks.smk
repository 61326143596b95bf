# Per-rule cost: every rule writes results/benchmarks/<rule>[_<wildcards>].tsv (Snakemake's
# benchmark: wall time, CPU time, max RSS); after each successful run the summary lists them.
# The resources every rule declares come from these files (full run, 2 cores, ~8x
# oversubscribed): mem_mb = 1000 where the max RSS was at most 330 MB (a cluster job also holds
# its Snakemake process, ~200 MB), 2000 for the two LP-map rules (~810 MB); runtime (minutes)
# = at least twice the wall time measured, and at least 5.
from pathlib import Path

BENCHMARKS = Path("results/benchmarks")


def write_benchmark_summary():
    """results/benchmarks/summary.md: every benchmarked job, most expensive first (last run of each)."""
    import pandas as pd

    files = sorted(BENCHMARKS.glob("*.tsv"))
    if not files:
        return
    rows = []
    for f in files:
        b = pd.read_csv(f, sep="\t").iloc[-1]
        rows.append({"job": f.stem, "wall_s": b["s"], "cpu_s": b["cpu_time"], "max_rss_MB": b["max_rss"]})
    table = pd.DataFrame(rows).sort_values("wall_s", ascending=False)
    lines = [
        "# Cost per job",
        "",
        f"{len(table)} jobs, {table['wall_s'].sum():.1f} s of wall time in all (each job's last run; "
        "varies with the machine's load, never baseline-compared). The resources each rule declares "
        "(`threads`, `mem_mb`, `runtime`) are set from these numbers with headroom.",
        "",
        "| job | wall (s) | CPU (s) | max RSS (MB) |",
        "| --- | ---: | ---: | ---: |",
    ]
    lines += [f"| {r.job} | {r.wall_s:.1f} | {r.cpu_s:.1f} | {r.max_rss_MB:.0f} |" for r in table.itertuples()]
    (BENCHMARKS / "summary.md").write_text("\n".join(lines) + "\n")


onsuccess:
    write_benchmark_summary()
