"""What each workflow job cost: the Snakemake benchmark files (results/benchmarks/*.tsv) in
one table and one Markdown summary, most expensive first."""

from pathlib import Path

import pandas as pd


def cost_table(folder: Path, names=None) -> pd.DataFrame:
    """One row per benchmark file (job): wall and CPU time (s), max RSS (MB) of its last run;
    only the files named in ``names`` if given (the jobs of the workflow), so the files of
    jobs an older workflow had are left out."""
    rows = []
    for f in sorted(Path(folder).glob("*.tsv")):
        if names is not None and f.name not in names:
            continue
        b = pd.read_csv(f, sep="\t").iloc[-1]
        rows.append({"job": f.stem, "wall_s": float(b["s"]), "cpu_s": float(b["cpu_time"]),
                     "max_rss_MB": float(b["max_rss"])})
    return pd.DataFrame(rows, columns=["job", "wall_s", "cpu_s", "max_rss_MB"]).sort_values(
        "wall_s", ascending=False, ignore_index=True)


def write_cost_summary(folder: Path, names=None) -> None:
    """``folder``/summary.md from the benchmark files in ``folder`` named in ``names`` (see
    :func:`cost_table`; nothing if there are none)."""
    table = cost_table(folder, names)
    if table.empty:
        return
    lines = [
        "# Cost per job",
        "",
        f"{len(table)} job{'s' * (len(table) > 1)} (those of the last run's targets), {table['wall_s'].sum():.1f} s of wall time "
        "in all (each job's last run; "
        "varies with the machine's load, never baseline-compared). The resources each rule declares "
        "(`threads`, `mem_mb`, `runtime`) are set from these numbers with headroom.",
        "",
        "| job | wall (s) | CPU (s) | max RSS (MB) |",
        "| --- | ---: | ---: | ---: |",
    ]
    lines += [f"| {r.job} | {r.wall_s:.1f} | {r.cpu_s:.1f} | {r.max_rss_MB:.0f} |" for r in table.itertuples()]
    (Path(folder) / "summary.md").write_text("\n".join(lines) + "\n")
