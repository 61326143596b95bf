"""Regenerate tests/baseline/, docs/scorecard.md and the README's scorecard counts from a fresh
full run, on purpose.

    .venv/bin/python tests/update_baselines.py [--paper-inputs]

With --paper-inputs it also rewrites config/paper_inputs.yaml from the run's provenance: only
when a shipped config value that the scorecard compares has changed on purpose.

Commit the new baselines with a message that says why the data or figures changed.
"""

import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fastcdpr.core.io import read_parquet  # noqa: E402
from fastcdpr.workflow.scorecard import input_differences  # noqa: E402
from tests.regression import (BASELINE, PAPER_INPUTS, compare_frames, make_workdir, publish_scorecard,  # noqa: E402
                              result_files, snakemake, write_paper_inputs)


def unchanged(new: Path, old: Path) -> bool:
    """Keep a baseline whose data (Parquet, within its tolerances, computed from the same
    config and seed, fitted upstream values to round-off) or bytes (PNG) are the same, so
    that regenerating does not churn files whose version, commit or last bits alone changed."""
    if not old.exists():
        return False
    if new.suffix == ".png":
        return new.read_bytes() == old.read_bytes()
    (a, meta_a), (b, meta_b) = read_parquet(new), read_parquet(old)
    same_inputs = not input_differences(meta_a, meta_b) and not input_differences(meta_b, meta_a)  # fitted inputs to round-off
    return same_inputs and not compare_frames(a, b, str(old.relative_to(BASELINE)))


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        work = make_workdir(Path(tmp))
        results = work / "results"
        if "--paper-inputs" in sys.argv[1:]:  # the scorecard compares with the inputs the tables record
            snakemake(work, "-c2", "--omit-from", "scorecard")
            write_paper_inputs(results)
            shutil.copy2(PAPER_INPUTS, work / "config" / PAPER_INPUTS.name)
        snakemake(work, "-c2")
        parquet, figures = result_files(results)
        pairs = [(results / rel, BASELINE / rel) for rel in parquet]
        pairs += [(results / "figures" / rel, BASELINE / "figures" / rel) for rel in figures]
        keep = {old for new, old in pairs if unchanged(new, old)}
        for stale in {*BASELINE.rglob("*.parquet"), *BASELINE.rglob("*.png")} - {old for _, old in pairs}:  # no longer made
            stale.unlink()
        for new, old in pairs:
            if old not in keep:
                old.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(new, old)
        publish_scorecard((results / "scorecard.md").read_text())
    print(f"baselines: {len(parquet)} Parquet files and {len(figures)} figures in {BASELINE} "
          f"({len(pairs) - len(keep)} written, {len(keep)} unchanged); docs/scorecard.md and README counts updated")


if __name__ == "__main__":
    main()
