"""What the benchmarks share: the config, the adopted CDFP, an interleaved timer (on the
library's one timer, :mod:`fastcdpr.core.timing`, whose ``best_time`` the benchmarks call) and
the library as it was before the speed work (issue 12), to measure speed-ups in one run."""

import importlib
import io
import re
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

import yaml

from fastcdpr.core.timing import call_times
from fastcdpr.workflow.heap import keep_freed_memory

keep_freed_memory()  # as the workflow's jobs run (fastcdpr.workflow.heap)

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "config" / "config.yaml"
REFERENCE_REVISION = "7f956e9"  # the library before issue 12's kernels
STUDIES_REVISION = "c477206"  # the studies before issue 12's second round (search, disturbance, CDFP jobs)


def config() -> dict:
    return yaml.safe_load(CONFIG.read_text())


def config_cdfp():
    """The CDFP with the geometry given in the config (cdfp.geometry, the adopted fit)."""
    from fastcdpr.papers.cdfp.aux_study import adopted_cdfp

    c = config()["cdfp"]
    return adopted_cdfp(c["model"], c["pitch_schedule"], c["geometry"], None)[0]


def best_interleaved(fns: dict, seconds: float = 4.0, rounds: int | None = None, clock=time.perf_counter,
                     seed: int = 0) -> dict:
    """The shortest time (s, by ``clock``) of each function of ``fns``, called in turn (in a
    random order each round) for about ``seconds``, or for exactly ``rounds`` rounds: a load
    spike on a shared machine then slows all of them alike instead of one, and the ratio of
    two minima stays honest."""
    import numpy as np

    rng = np.random.default_rng(seed)
    best, names, start, done = dict.fromkeys(fns, float("inf")), list(fns), time.perf_counter(), 0
    while (done < rounds) if rounds is not None else (time.perf_counter() - start < seconds):
        for name in rng.permutation(names):
            best[name] = min(best[name], float(call_times(fns[name], clock=clock)[0]))
        done += 1
    return best


def reference(module: str, revision: str = REFERENCE_REVISION):
    """``fastcdpr.<module>`` as it was at ``revision`` (git), imported as a separate package
    ``fastcdpr_<revision>`` so that its own imports are of that revision too."""
    package = f"fastcdpr_{revision}"
    if package not in sys.modules:
        folder = Path(tempfile.mkdtemp(prefix="fastcdpr-reference-"))
        tar = subprocess.run(["git", "-C", str(ROOT), "archive", revision, "src/fastcdpr"], capture_output=True, check=True)
        with tarfile.open(fileobj=io.BytesIO(tar.stdout)) as archive:
            archive.extractall(folder, filter="data")
        (folder / "src" / "fastcdpr").rename(folder / package)
        for path in (folder / package).rglob("*.py"):
            path.write_text(re.sub(r"\bfastcdpr\b", package, path.read_text()))
        sys.path.insert(0, str(folder))
    return importlib.import_module(f"{package}.{module}")
