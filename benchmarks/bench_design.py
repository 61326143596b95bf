"""Speed of design evaluation (issue 24 targets in the last column).

    taskset -c 0 .venv/bin/python benchmarks/bench_design.py

* the 8-cable CoGiRo, 64 particles x 2 000 task poses (a region sampled from a seed): one
  minimum-FMI evaluation of the whole swarm through a design file (decode + statics + FMI
  of the 128 000 design-poses) [<= 0.5 s on one core], fc.margins alone on the decoded
  robot, and the method II kernel on its structure matrices against the kernel at 5b0e49f
  (before the layout work; the same numbers to round-off, 8 eps of each array's scale, asserted);
* the tilt capability (phi_Max, eq. (15)) of a 64-particle UFM swarm through the ufm_eq16
  design file, against today's eq. (16) evaluation, DesignProblem.swarm_cost at revision
  cec7f92 (the first call of a swarm, every particle searched) and in this tree, the same
  numbers checked [>= 3x faster than cec7f92] (the eq. (16) swarm cost in this tree is gone:
  the ufm rules use the design file).

Times are the best of interleaved calls (benchmarks/common.py). One BLAS thread.

Before (2026-12-24, main 5b0e49f, shared 2-core machine, load about 3.5, one core): CoGiRo min
FMI 1.33 s (fc.margins alone 1.29 s, about 10 us per design-pose); UFM tilt capability 0.093 s
against 0.205 s at cec7f92 (2.2x).

Where the CoGiRo FMI time went then (cProfile of fc.margins on the 64 x 2000 batch, 63 blocks of
margin_indices, load about 6.8 so 4.26 s in all): wrench_sets._dual_normals 34 % (the 4-D gather of
the complement rows of the null basis and their cross products, the scatter into p_block and its
matmul by B^-1), numpy reductions 22 % (the sums over the 3 complement cables of (poses x 112 facets
x 3) arrays, the minima), _margin_block's own elementwise arithmetic 16 %, einsum 12 %, the 6 x 6
inverses 9 %, the robot's structure 7 %.

After (2026-12-24, this tree, load 3 to 5 from the other sessions, ``taskset -c 0``, best of 5
interleaved rounds; two runs): the method II kernel 0.468 / 0.495 s against 0.994 / 0.927 s for the
kernel at 5b0e49f on the same arrays (2.1x / 1.9x; about 3.7 us per design-pose; the numbers are
asserted equal bit for bit), fc.margins 0.556 / 0.653 s, CoGiRo min FMI through the design file
0.575 / 0.599 s: the 0.5 s target is still missed, by about 15-20 %. The kernel now takes the facet
products from all m^2 2 x 2 minors of the null basis by one gather, sums the complement cables one
(poses, subsets) slice at a time in numpy's own order, keeps every (poses, facets) array in one
layout and works in blocks of 512 poses (its arrays stay in L2). What is left: the 6 x 6 inverses
(LAPACK, about 1 us each, a quarter of the kernel), the batched matmul c = p_B B^-1 and the norms
of c, and the statics (0.075 s); none of them can be written differently without changing the
last bits (BLAS's fused multiply-adds; checked), and pruning facets for the minimum would need a
second, gathered path through them. UFM tilt capability 0.109 / 0.104 s against 0.216 / 0.226 s
at cec7f92 (2.0x / 2.2x, unchanged: the tilt search goes through the square tension solve, not
method II; the target 3x is still missed, for the reason above: the exact search must scan from the
top every azimuth that ties the minimum's scan level, about 17 of 61 per design).

Second round (2026-12-24, branch perf2, ``taskset -c 0``, load about 4 with unit tests on the
other core): UFM tilt capability 0.035 s against 0.234 s at cec7f92 (6.6x; 0.037 s / 0.236 s, 6.5x,
in an earlier run) [target 3x met], the same numbers bit for bit (asserted above; and tested against
the full scan of tilt_limits). lowest_tilt_limits no longer scans the tied azimuths from the top:
one feasible at the seed's level but not above it is bisected together with its group's other
candidates, dropped as soon as a group-mate is seen infeasible where it is feasible (it ends above
that mid-point, the other below it), and only the rows left, about one per design, are scanned from
the top to prove their level: 23.6k poses in 30 margins calls instead of 94.3k in 41. CoGiRo min FMI
0.559 s (kernel 0.471 s against 1.000 s at 5b0e49f): unchanged, the 0.5 s target is still missed
by about 12 %, for the reasons above (the kernel's numbers are kept bit for bit, and the statics'
share, 0.075 s, needs the design space to share the platform points across designs, which this
round did not touch).

Third round (2026-12-24, branch perf3, ``taskset -c 0``, load 2.5 to 4): CoGiRo min FMI 0.478 s
(fc.margins 0.480 s, kernel 0.416 s against 0.951 s at 5b0e49f, 2.29x) [target 0.5 s met, by 4 %,
in a quiet moment]; interleaved in one run against main 90bc6d9 under more load: 0.525 s against
0.598 s (-12 %), statics 0.070 s against 0.080 s, kernel 0.463 s against 0.508 s (-9 %), so on a
busier machine the target is still missed by about 5 %. What changed: the decode keeps one copy of
the platform points when no parameter moves them (CoGiRo's are shared by every design; the
statics rotate them once per pose; the same numbers); the kernel sums the squared norms of c
and the rank test's |p_T|^2 one contiguous (poses, facets) slice at a time instead of einsum over
strided slices (round-off: the min FMI of the design file moves by at most 1.7e-16 relative), and
takes the rank test's Hadamard bound as one gemm and a chain of products (bit for bit). Left: the
6 x 6 inverses (0.34 ms of a 1.8 ms block of 512 poses; np.linalg.solve with [I, A_R, q] as right
sides was slower), the batched matmul c = p_B B^-1 (scattering p_B straight from the minors was no
faster) and the per-facet sqrt / divide / minimum for margin, FMI and MMI.
UFM tilt capability 0.033 s against 0.212 s at cec7f92 (6.35x).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402
from common import best_interleaved, config, reference  # noqa: E402

import fastcdpr as fc  # noqa: E402
from fastcdpr.core import wrench_sets  # noqa: E402
from fastcdpr.core.robots.model import statics  # noqa: E402

TODAY = "cec7f92"  # main before issue 24's design core
BEFORE = "5b0e49f"  # main before the kernel's layout work (issue 24, section 4)
PARTICLES, POSES = 64, 2000


def round_off_equal(a: np.ndarray, b: np.ndarray) -> bool:
    """The same flags, infinities, NaNs and signs, and finite values within 8 eps of the array's scale."""
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype == bool:
        return np.array_equal(a, b)
    finite = np.isfinite(a)
    if not (np.array_equal(a[~finite], b[~finite], equal_nan=True) and np.array_equal(np.sign(a), np.sign(b))):
        return False
    return not finite.any() or np.abs(a[finite] - b[finite]).max() <= 8 * np.finfo(float).eps * np.abs(a[finite]).max()


def cogiro_fmi() -> list[tuple]:
    frame = [f"B{i}" for i in range(1, 9)]
    design = {
        "name": "bench", "robot": {"shipped": "cogiro"},
        "parameters": [{"name": "height", "kind": "scale", "points": frame, "axes": ["z"], "bounds": [0.8, 1.2]},
                       {"name": "spread", "kind": "scale", "points": frame, "axes": ["x", "y"], "bounds": [0.8, 1.2]}],
        "task": {"region": {"lower": [-5.0, -3.0, 0.5, -0.1, -0.1, -0.1], "upper": [5.0, 3.0, 3.5, 0.1, 0.1, 0.1],
                            "samples": POSES, "seed": 0}},
        "measures": {"fmi": {"kind": "min_fmi"}}, "objective": {"goals": [{"measure": "fmi", "sense": "max"}]},
    }
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bench.yaml"
        path.write_text(yaml.safe_dump(design))
        problem = fc.load_design(path)
    x = problem.lower + np.random.default_rng(1).random((PARTICLES, 2)) * (problem.upper - problem.lower)
    robot, poses = problem.space.decode(x).robot, problem.task.poses(None)
    st = statics(robot, poses)
    kernel = lambda ws: lambda: ws.margin_indices(st.A, st.q, robot.tension_min, robot.tension_max)  # noqa: E731
    old = reference("core.wrench_sets", BEFORE)
    assert all(round_off_equal(a, b) for a, b in zip(kernel(old)(), kernel(wrench_sets)())), \
        f"the kernel's numbers differ from {BEFORE}'s by more than round-off"
    best = best_interleaved({"measure": lambda: problem.measure(x), "margins": lambda: fc.margins(robot, poses),
                             "kernel": kernel(wrench_sets), "before": kernel(old)}, rounds=5)
    n = PARTICLES * POSES
    return [("CoGiRo min FMI, 64 particles x 2000 poses (design file)", f"{n} design-poses", best["measure"], "<= 0.5 s"),
            ("  of which fc.margins on the batched robot", f"{n} design-poses", best["margins"], ""),
            ("  of which the method II kernel (margin_indices)", f"{n} design-poses", best["kernel"], ""),
            (f"  the kernel at {BEFORE} (the same numbers to round-off)", f"{n} design-poses", best["before"],
             f"{best['before'] / best['kernel']:.2f}x")]


def ufm_tilt() -> list[tuple]:
    cfg = config()["ufm"]
    problem = fc.load_design(fc.shipped_design("ufm_eq16"))
    x = problem.lower + np.random.default_rng(0).random((PARTICLES, 5)) * (problem.upper - problem.lower)

    old_study = reference("papers.ufm.study", TODAY)
    old_mech = reference("papers.ufm.mechanism", TODAY)
    old_settings = reference("papers.ufm.settings", TODAY)

    def swarm(mod, mech, sets):
        ufm = mech.UFM.from_config(cfg["model"], cfg["designs"]["preliminary"])
        dp = mod.DesignProblem(ufm, cfg["optimize"]["parameters"], cfg["bounds"], cfg["optimize"]["min_radius_gap_m"],
                               sets.TiltSearch.from_config(cfg["design_search"]))
        return lambda: dp.swarm_cost()(x)  # a fresh swarm: its first call searches every particle

    old = swarm(old_study, old_mech, old_settings)
    ours = problem.measure(x)
    cost = old()
    ok = np.isfinite(cost) & (cost < 0)  # feasible designs: cost = -phi_Max
    assert np.array_equal(-cost[ok], ours.values["phi_max_deg"][ok]), "the design file's phi_Max differs from today's"
    best = best_interleaved({"file": lambda: problem.measure(x), "old": old}, rounds=3)
    return [("UFM tilt capability, 64 particles (ufm_eq16 design file)", "64 designs", best["file"],
             f">= 3x faster than {TODAY}: {best['old'] / best['file']:.2f}x"),
            (f"  today's eq. (16) swarm cost at {TODAY}", "64 designs", best["old"], "")]


def main():
    rows = cogiro_fmi() + ufm_tilt()
    width = max(len(r[0]) for r in rows)
    for what, size, seconds, target in rows:
        print(f"{what:<{width}}  {size:>20}  {seconds:8.3f} s  {target}")


if __name__ == "__main__":
    main()
