"""Margin indices (FMI/MMI, method II) cost per pose against the number of cables (not a test).

    .venv/bin/python benchmarks/bench_margins_cables.py

Issue 22's target: for 10-12 cables at most 3x the cost per pose of CoGiRo (8 cables). The
robots are spatial ones of m = 6, 8, 10, 12 cables (frame points on a 10 m x 8 m x 5 m box,
platform points on a 1 m cube, seeded), and CoGiRo itself; 10 000 poses each, structure
matrices given (``margin_indices``), one BLAS thread, best of 3. Also: the facet count
2 C(m, 5) that makes a 40-cable robot's method II refused by the work-size limit.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

from math import comb  # noqa: E402

import numpy as np  # noqa: E402
from fastcdpr.core.timing import best_time  # noqa: E402

import fastcdpr as fc  # noqa: E402
from fastcdpr.core.robots import statics  # noqa: E402
from fastcdpr.core.cables.straight import wrench_matrix  # noqa: E402
from fastcdpr.core.wrench_sets import margin_indices  # noqa: E402

POSES = 10_000


def random_structure(m: int, poses: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Structure matrices (poses, 6, m) and the state point of a 100 kg platform of a random
    spatial m-cable robot at random positions (no rotation)."""
    rng = np.random.default_rng(seed + m)
    frame = rng.uniform([-5.0, -4.0, 0.0], [5.0, 4.0, 5.0], (m, 3))
    platform = rng.uniform(-0.5, 0.5, (m, 3))
    position = rng.uniform([-2.0, -1.5, 1.5], [2.0, 1.5, 3.5], (poses, 3))
    chords = frame - (position[:, None] + platform)  # platform point to frame point, (poses, m, 3)
    A = wrench_matrix(chords / np.linalg.norm(chords, axis=-1, keepdims=True), np.broadcast_to(platform, chords.shape))
    q = np.broadcast_to([0.0, 0.0, 981.0, 0.0, 0.0, 0.0], (poses, 6))
    return A, q


def main():
    rows = []
    cogiro = fc.load_robot(fc.shipped_robot("cogiro"))
    x = np.zeros((POSES, 6))
    rng = np.random.default_rng(1)
    x[:, :3] = rng.uniform([-5.0, -3.5, 0.5], [5.0, 3.5, 3.0], (POSES, 3))
    st = statics(cogiro, x)
    t_ref = best_time(lambda: margin_indices(st.A, st.q, cogiro.tension_min, cogiro.tension_max), 3) / POSES
    rows.append(("CoGiRo", 8, 2 * comb(8, 5), t_ref))
    for m in (6, 8, 10, 12):
        A, q = random_structure(m, POSES)
        t = best_time(lambda: margin_indices(A, q, 10.0, 5000.0), 3) / POSES
        rows.append((f"random {m} cables", m, 2 * comb(m, 5), t))
    print(f"{'robot':<18} {'m':>3} {'facets':>7} {'us/pose':>9} {'x CoGiRo':>9}")
    for name, m, facets, t in rows:
        print(f"{name:<18} {m:>3} {facets:>7} {t * 1e6:>9.2f} {t / t_ref:>9.2f}")
    print(f"40 cables: {2 * comb(40, 5):,} facets per pose (refused by the work-size limit)")


if __name__ == "__main__":
    main()
