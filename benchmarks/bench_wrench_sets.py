"""Timing of the AWS decomposition methods on the CDFP (not a test).

    .venv/bin/python benchmarks/bench_wrench_sets.py

Prints the FMI/MMI kernel of method II (``margin_indices``, the one path the API and the
workflow use) on the structure matrices of the 360 x 51 (theta, zenith) map against one
batched 6 x 6 ``np.linalg.solve`` of the same poses, all in this process [target: <= 4x the
solve], the facet arithmetic (``hyperplane_shifting`` + ``indices_from_facets``) and the
kernel at the reference revision; the same for the 8-cable CoGiRo over a 360 x 51 map
[target: < 0.3 s]; then method II on the full CDFP map including the structure matrices, and
per pose method I (Qhull, section 3.2; also at the reference revision), method II and the
HiGHS LP check (one LP per direction).
One BLAS thread; run under ``taskset -c 0`` for one core.

The full map against issue 24's target [<= 20 ms]: 33.7 ms at 5b0e49f (39.7 ms for a
straightforward numpy version); 35.1 ms on 2026-12-24 after the layout work on method II (best
of interleaved calls for 8 s, load about 4; its kernel 14.68 ms against 14.67 ms at 5b0e49f on
the same structure matrices: for six cables the kernel was already the square inverse's rows).
Missed by about 15 ms. Where a map call went then (cProfile, 20 calls): the 6 x 6 inverses 24 %
(LAPACK, about 1 us each), the statics 19 % and the ZYZ pitch rotations 18 % (two batched 3 x 3
matmuls each), the second factorisation for the unique tensions (solve_batched) 12 %, the
method II arithmetic about 20 %.

Second round (2026-12-24, branch perf2, ``taskset -c 0``, load about 4, unit tests on the other
core; the map at 91a7d15 timed interleaved in the same run, its numbers asserted equal to round-off):
the full map 19.3 ms against 38.1 ms (1.97x; 21.0 / 43.7 ms in an earlier run) [target 20 ms met,
narrowly on a loaded machine]. cdfp_index_map now takes grid_statics (eqs (A1)-(A3) written out on
the grid: the rotations from the sines and cosines of the 360 azimuths and 51 pitches, only the two
columns the planar anchors need, and only the third row of R_OB for q; about 3.3 ms) and
square_margin_indices (the unique tensions B^-1 q from the kernel's own inverse, no second
factorisation); the kernel for six cables takes its facets in cable order and its six-facet minima
as elementwise chains (the same numbers bit for bit). The map differs from the statics path by
1e-15 relative (tensions 2.5e-11 N). What is left: the 6 x 6 inverses (LAPACK, 0.6-0.7 us each
under this load, about 60 % of the map), the statics about 17 %, the rest of method II about 23 %.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from common import REFERENCE_REVISION, best_interleaved, config_cdfp, reference  # noqa: E402

from fastcdpr.core.timing import best_time  # noqa: E402

from fastcdpr.core import wrench_sets as ws  # noqa: E402
from fastcdpr.papers.cdfp.mechanism import (  # noqa: E402
    cdfp_index_map,
    cdfp_statics,
    grid_rad,
)

MAP_BEFORE = "91a7d15"  # the map before grid_statics and the tensions from the kernel's inverse
CHUNK = 2048  # poses per timed call: short calls, so that the best of many is uninterrupted


def kernel_ratios(cdfp, theta, zenith) -> list[tuple[str, str, float, float]]:
    """Per-pose cost of the kernel, of one batched solve and of the reference kernel."""
    th, ze = np.meshgrid(theta, zenith, indexing="ij")
    st = cdfp_statics(cdfp, th, ze)
    A, q = st.A.reshape(-1, 6, 6), st.q.reshape(-1, 6)
    lo, hi = cdfp.tension_min_N, cdfp.tension_max_N
    old = reference("wrench_set")
    chunks = [(A[i : i + CHUNK], q[i : i + CHUNK]) for i in range(0, len(A), CHUNK)]

    def per_pose(fn):
        return sum(best_time(lambda: fn(a, b), 1000, seconds=1.0) for a, b in chunks) / len(A)

    solve = per_pose(lambda a, b: np.linalg.solve(a, b[..., None]))
    kernel = per_pose(lambda a, b: ws.margin_indices(a, b, lo, hi))
    facets = per_pose(lambda a, b: ws.indices_from_facets(ws.hyperplane_shifting(a, lo, hi), b, 6, 3))
    before = per_pose(lambda a, b: old.margin_indices(a, b, lo, hi))
    return [
        ("one batched 6x6 np.linalg.solve", f"{len(A)} poses", solve * len(A), solve),
        (f"FMI/MMI margin_indices: {kernel / solve:.2f}x the solve", f"{len(A)} poses", kernel * len(A), kernel),
        (f"FMI/MMI by facets: {facets / solve:.2f}x the solve", f"{len(A)} poses", facets * len(A), facets),
        (f"  at {REFERENCE_REVISION}: {before / solve:.1f}x the solve", f"{len(A)} poses", before * len(A), before),
    ]


def cogiro_map() -> list[tuple[str, str, float, float]]:
    """FMI/MMI of the 8-cable CoGiRo over a 360 x 51 map (A, q given): the kernel in chunks
    (sum of the best chunk times), the whole map in one call, and the cofactor facets."""
    import fastcdpr as fc
    from fastcdpr.core.robots import statics

    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    th, ze = np.meshgrid(np.radians(np.arange(360.0)), np.radians(np.arange(51.0)), indexing="ij")
    x = np.zeros(th.shape + (6,))
    x[..., 0], x[..., 1], x[..., 2] = 2.0 * np.cos(th), 2.0 * np.sin(th), 1.0 + ze
    st = statics(robot, x)
    A, q = st.A.reshape(-1, 6, 8), st.q.reshape(-1, 6)
    lo, hi = robot.tension_min, robot.tension_max
    chunks = [(A[i : i + CHUNK], q[i : i + CHUNK]) for i in range(0, len(A), CHUNK)]
    kernel = sum(best_time(lambda: ws.margin_indices(a, b, lo, hi), 1000, seconds=1.0) for a, b in chunks)
    whole = best_time(lambda: fc.margins(robot, x), 3)
    general = best_time(lambda: ws.indices_from_facets(ws.hyperplane_shifting(A, lo, hi, general=True), q, 6, 3), 1)
    n = len(A)
    return [
        ("CoGiRo (8 cables) margin_indices, chunks", f"{n} poses", kernel, kernel / n),
        ("CoGiRo fc.margins incl. statics, one call", f"{n} poses", whole, whole / n),
        ("CoGiRo by cofactor facets (general=True)", f"{n} poses", general, general / n),
    ]


def main():
    d = np.deg2rad
    cdfp = config_cdfp()
    lo, hi = cdfp.tension_min_N, cdfp.tension_max_N
    th, ze = grid_rad(1.0, 360.0, False), grid_rad(1.0, 50.0, True)
    n_map = len(th) * len(ze)
    before = reference("papers.cdfp.mechanism", MAP_BEFORE)
    old_cdfp = before.CDFP(before.CDFPGeometry(**vars(cdfp.geometry)), cdfp.mass_kg, cdfp.gravity, lo, hi,
                           before.PitchSchedule(**vars(cdfp.schedule)))
    new_map, old_map = cdfp_index_map(cdfp, th, ze), before.cdfp_index_map(old_cdfp, th, ze)
    for a, b in zip(new_map, old_map):  # the same map to round-off
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-9 * np.nanmax(np.abs(b)))
    maps = best_interleaved({"new": lambda: cdfp_index_map(cdfp, th, ze),
                             "old": lambda: before.cdfp_index_map(old_cdfp, th, ze)}, seconds=8.0)
    t_map, t_map_old = maps["new"], maps["old"]

    rng = np.random.default_rng(0)
    poses = np.stack([rng.uniform(0, 2 * np.pi, 20), rng.uniform(0, d(50.0), 20)], axis=1)
    mats = [tuple(cdfp_statics(cdfp, a, b)[:2]) for a, b in poses]
    old = reference("wrench_set")
    method1 = best_interleaved({"old": lambda: [old.margin_indices_method1(A, q, lo, hi) for A, q in mats],
                                "new": lambda: [ws.margin_indices_method1(A, q, lo, hi) for A, q in mats]}, rounds=3)
    t_m1_old, t_m1 = method1["old"] / len(mats), method1["new"] / len(mats)
    t_m2 = best_time(lambda: [ws.margin_indices(A, q, lo, hi) for A, q in mats], 3) / len(mats)
    dirs = rng.normal(size=(len(mats), 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    pairs = list(zip(mats, dirs))
    t_lp = best_time(lambda: [ws.lp_max_step(A, q, np.r_[u, 0, 0, 0], lo, hi) for (A, q), u in pairs], 2) / len(pairs)

    rows = kernel_ratios(cdfp, th, ze) + cogiro_map() + [
        ("method II, full map (FMI+MMI+tensions)", f"{n_map} poses", t_map, t_map / n_map),
        (f"  the map at {MAP_BEFORE}: {t_map_old / t_map:.2f}x", f"{n_map} poses", t_map_old, t_map_old / n_map),
        ("method I (Qhull, FMI+MMI), per pose", "1 pose", t_m1, t_m1),
        (f"  at {REFERENCE_REVISION}: {t_m1_old / t_m1:.1f}x", "1 pose", t_m1_old, t_m1_old),
        ("method II, unbatched, per pose", "1 pose", t_m2, t_m2),
        ("LP (HiGHS), one direction, per pose", "1 pose", t_lp, t_lp),
    ]
    print(f"{'case':46s} {'size':>13s} {'time [s]':>10s} {'per pose [us]':>14s}")
    for name, size, t, per in rows:
        print(f"{name:46s} {size:>13s} {t:10.4f} {per * 1e6:14.2f}")


if __name__ == "__main__":
    main()
