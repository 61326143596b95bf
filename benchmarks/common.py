"""What the benchmarks share: the config, the adopted CDFP and a best-of timer."""

import time
from pathlib import Path

import yaml

CONFIG = Path(__file__).resolve().parents[1] / "config" / "config.yaml"


def config() -> dict:
    return yaml.safe_load(CONFIG.read_text())


def config_cdfp():
    """The CDFP with the geometry given in the config (cdfp.geometry, the adopted fit)."""
    from fastcdpr.studies.cdfp_aux import adopted_cdfp

    c = config()["cdfp"]
    return adopted_cdfp(c["model"], c["pitch_schedule"], c["geometry"], None)[0]


def best_of(fn, repeat: int = 5) -> float:
    """The shortest wall time (s) of ``repeat`` calls of ``fn``."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)
