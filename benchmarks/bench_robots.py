"""Timing of the any-robot analyses (not a test).

    .venv/bin/python benchmarks/bench_robots.py

Targets (issue 13): the closed-form tension distribution of an 8-cable robot at >= 100 000
poses/s on one core; FMI/MMI of a 6-8-cable robot over a 360 x 51 pose map in < 0.3 s.
Prints one table; one BLAS thread.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from common import config  # noqa: E402

from fastcdpr.core.timing import best_time  # noqa: E402

import fastcdpr as fc  # noqa: E402
from fastcdpr.core.robots import Poses, statics  # noqa: E402
from fastcdpr.papers.cdfp.mechanism import CDFP, cdfp_poses  # noqa: E402
from fastcdpr.core.tension_distribution import closed_form, minimum_norm  # noqa: E402
from fastcdpr.core.wrench_sets import margin_indices  # noqa: E402
from fastcdpr.core.wrench_set_sag import sag_margins  # noqa: E402


def cogiro_poses(n: int) -> Poses:
    rng = np.random.default_rng(0)
    x = np.stack([rng.uniform(-5, 5, n), rng.uniform(-3.5, 3.5, n), rng.uniform(0.5, 3.0, n)], -1)
    return Poses(x, np.broadcast_to(np.eye(3), (n, 3, 3)))


def main():
    rows = []
    cogiro = fc.load_robot(fc.shipped_robot("cogiro"))
    n = 100_000
    st = statics(cogiro, cogiro_poses(n))
    lo, hi = cogiro.tension_min, cogiro.tension_max
    t = best_time(lambda: closed_form(st.A, st.q, lo, hi), 5)
    rows.append(("closed-form distribution, CoGiRo (8 cables)", n, t, n / t, ">= 100000 poses/s"))
    t = best_time(lambda: fc.tensions(cogiro, cogiro_poses(n)), 3)
    rows.append(("fc.tensions incl. statics, CoGiRo", n, t, n / t, ""))
    small = 2000
    t = best_time(lambda: minimum_norm(st.A[:small], st.q[:small], lo, hi), 2)
    rows.append(("minimum-norm QP (Dykstra), CoGiRo", small, t, small / t, ""))

    th, ze = np.meshgrid(np.radians(np.arange(360.0)), np.radians(np.arange(51.0)), indexing="ij")
    section = config()["cdfp"]
    cdfp = fc.load_robot(fc.shipped_robot("cdfp"))
    p_map = cdfp_poses(CDFP.from_config(section), th, ze)
    t = best_time(lambda: fc.margins(cdfp, p_map), 5)
    rows.append(("FMI/MMI map 360 x 51, CDFP (6 cables), fc.margins", th.size, t, th.size / t, "< 0.3 s"))
    st_c = statics(cdfp, p_map)
    t = best_time(lambda: margin_indices(st_c.A, st_c.q, cdfp.tension_min, cdfp.tension_max), 5)
    rows.append(("  of which the wrench set (A, q given)", th.size, t, th.size / t, ""))
    x = np.zeros(th.shape + (6,))
    x[..., 0], x[..., 1], x[..., 2] = 2.0 * np.cos(th), 2.0 * np.sin(th), 1.0 + ze
    t = best_time(lambda: fc.margins(cogiro, x), 3)
    rows.append(("FMI/MMI map 360 x 51, CoGiRo (8 cables), fc.margins", th.size, t, th.size / t, "< 0.3 s"))

    fast = fc.load_robot(fc.shipped_robot("fast_six_tower"))
    p_sag = Poses(np.array([[0.0, 0.0, 140.0], [0.0, 0.0, 150.0]]), np.broadcast_to(np.eye(3), (2, 3, 3)))
    t = best_time(lambda: sag_margins(fast, p_sag, samples=33), 2)
    rows.append(("sag-aware FMI+MMI, FAST six-tower, K = 33", 2, t, 2 / t, ""))

    print(f"{'case':54s} {'poses':>8s} {'time [s]':>9s} {'poses/s':>11s}  target")
    for name, size, t, rate, target in rows:
        print(f"{name:54s} {size:8d} {t:9.4f} {rate:11.0f}  {target}")


if __name__ == "__main__":
    main()
