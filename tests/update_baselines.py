"""Regenerate tests/baseline/ (and the README's scorecard) from a fresh full run, on purpose.

    .venv/bin/python tests/update_baselines.py

Commit the new baselines with a message that says why the data or figures changed.
"""

import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.regression import BASELINE, embed_scorecard, make_workdir, result_files, snakemake  # noqa: E402


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        work = make_workdir(Path(tmp))
        snakemake(work, "-c2")
        results = work / "results"
        parquet, figures = result_files(results)
        shutil.rmtree(BASELINE, ignore_errors=True)
        for rel in parquet:
            (BASELINE / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(results / rel, BASELINE / rel)
        (BASELINE / "figures").mkdir(parents=True, exist_ok=True)
        for rel in figures:
            shutil.copy2(results / "figures" / rel, BASELINE / "figures" / rel)
        embed_scorecard((results / "scorecard.md").read_text())
    print(f"baselines: {len(parquet)} Parquet files and {len(figures)} figures in {BASELINE}; README scorecard updated")


if __name__ == "__main__":
    main()
