"""Timing of the AWS decomposition methods on the CDFP (not a test).

    .venv/bin/python benchmarks/bench_wrench_set.py

Prints one table: method II on the full 360 x 51 (theta, zenith) map, and per pose method I
(Qhull, section 3.2), method II and the HiGHS LP check (one LP per direction).
"""

import numpy as np
from common import best_of, config_cdfp

from fastcdpr import wrench_set as ws
from fastcdpr.mechanisms.cdfp import (
    cdfp_index_map,
    cdfp_state_point,
    cdfp_structure_matrix,
    grid_rad,
)


def main():
    d = np.deg2rad
    cdfp = config_cdfp()
    lo, hi = cdfp.tension_min_N, cdfp.tension_max_N
    th, ze = grid_rad(1.0, 360.0, False), grid_rad(1.0, 50.0, True)
    n_map = len(th) * len(ze)
    t_map = best_of(lambda: cdfp_index_map(cdfp, th, ze), 5)

    rng = np.random.default_rng(0)
    poses = np.stack([rng.uniform(0, 2 * np.pi, 20), rng.uniform(0, d(50.0), 20)], axis=1)
    mats = [(cdfp_structure_matrix(cdfp, a, b), cdfp_state_point(cdfp, a, b)) for a, b in poses]
    t_m1 = best_of(lambda: [ws.margin_indices_method1(A, q, lo, hi) for A, q in mats], 2) / len(mats)
    t_m2 = best_of(lambda: [ws.margin_indices(A, q, lo, hi) for A, q in mats], 3) / len(mats)
    dirs = rng.normal(size=(len(mats), 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    pairs = list(zip(mats, dirs))
    t_lp = best_of(lambda: [ws.lp_max_step(A, q, np.r_[u, 0, 0, 0], lo, hi) for (A, q), u in pairs], 2) / len(pairs)

    rows = [
        ("method II, full map (FMI+MMI+tensions)", f"{n_map} poses", t_map, t_map / n_map),
        ("method I (Qhull, FMI+MMI), per pose", "1 pose", t_m1, t_m1),
        ("method II, unbatched, per pose", "1 pose", t_m2, t_m2),
        ("LP (HiGHS), one direction, per pose", "1 pose", t_lp, t_lp),
    ]
    print(f"{'case':42s} {'size':>13s} {'time [s]':>10s} {'per pose [ms]':>14s}")
    for name, size, t, per in rows:
        print(f"{name:42s} {size:>13s} {t:10.4f} {per * 1e3:14.4f}")


if __name__ == "__main__":
    main()
