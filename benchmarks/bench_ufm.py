"""Throughput of the UFM model and the tilt-limit search (issue targets in brackets).

    .venv/bin/python benchmarks/bench_ufm.py

Prints poses per second of batched tension solves [>= 500 000 on one core], the time of the
361-azimuth phi_max profile at 1e-4 deg or better [< 0.5 s], the ratio to a plain per-pose
Python loop over the same model, and the peak memory of a full-grid solve [< 2 GiB].
Pin to one core with `taskset -c 0`; single-threaded BLAS is set below.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import resource  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from fastcdpr.mechanisms.ufm import UFM, pose_margins, tensions  # noqa: E402
from fastcdpr.studies.ufm import azimuth_grid_deg  # noqa: E402
from fastcdpr.workspace import tilt_limits  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def best_of(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["ufm"]
    ufm = UFM.from_config(cfg["model"], cfg["designs"]["preliminary"])
    rng = np.random.default_rng(0)
    n = 1_000_000
    theta, phi = rng.uniform(0, 2 * np.pi, n), rng.uniform(0, np.radians(60), n)

    batched = best_of(lambda: tensions(ufm, theta, phi), repeat=3)
    m = 2000
    loop = best_of(lambda: [tensions(ufm, theta[i], phi[i]) for i in range(m)], repeat=3) / m

    search = cfg["phimax"]
    az = np.radians(azimuth_grid_deg(search["azimuth_step_deg"]))
    margins = lambda t, p: pose_margins(ufm, t, p)  # noqa: E731
    args = (np.radians(search["tilt_upper_deg"]), np.radians(search["scan_step_deg"]))
    profile = best_of(lambda: tilt_limits(margins, az, *args, np.radians(search["tolerance_deg"])))
    profile_1e4 = best_of(lambda: tilt_limits(margins, az, *args, np.radians(1e-4)))

    grid = np.meshgrid(np.radians(np.arange(361.0)), np.radians(np.arange(0, 90, 0.25)))
    tensions(ufm, *grid)
    peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

    rows = [
        ("batched tension solves", f"{n / batched:,.0f} poses/s", ">= 500,000 poses/s"),
        ("per-pose Python loop, same model", f"{1 / loop:,.0f} poses/s", f"batched is {loop * n / batched:.0f}x faster"),
        (f"phi_max profile, {az.size} azimuths, 1e-4 deg", f"{profile_1e4:.3f} s", "< 0.5 s"),
        (f"phi_max profile, {az.size} azimuths, {search['tolerance_deg']:g} deg (config)", f"{profile:.3f} s", ""),
        ("peak memory (1e6-pose batch, full grid)", f"{peak_mib:,.0f} MiB", "< 2048 MiB"),
    ]
    w = max(len(r[0]) for r in rows)
    print(f"{'benchmark':<{w}}  {'measured':>18}  target")
    for name, value, target in rows:
        print(f"{name:<{w}}  {value:>18}  {target}")


if __name__ == "__main__":
    main()
