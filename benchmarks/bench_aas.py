"""Throughput of the six-tower solvers of paper aas: iteration method vs AAS.

Run: ``.venv/bin/python benchmarks/bench_aas.py [--poses N] [--repeat R]``. Prints a table of
poses/second (best of R runs) for a batch of N workspace poses, a single pose and the two
101-node trajectories of Tables 4-5, plus the iteration/AAS time ratio. Not a test: timings
depend on the machine and its load. Targets: iteration >= 2000 poses/s batched and one pose
well under 1 ms; AAS >= 5000 poses/s; a 101-node trajectory under 50 ms. Then, per method on
the two trajectories, the best of many calls against the same code at the reference revision
(issue 12 target: >= 3x faster), the two called in turn (:func:`best_interleaved`).
"""

import argparse
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import yaml  # noqa: E402
from common import CONFIG, REFERENCE_REVISION, best_interleaved, reference  # noqa: E402

from fastcdpr.papers.aas.mechanism import attitude_towards_point  # noqa: E402
from fastcdpr.core.robots.catenary_solvers import solve_aas, solve_iteration  # noqa: E402
from fastcdpr.core.robots.model import Poses  # noqa: E402
from fastcdpr.core.timing import best_time  # noqa: E402
from fastcdpr.papers.aas.settings import Trajectories, mechanism_from_config  # noqa: E402
from fastcdpr.papers.aas.study import trajectory_poses  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--factor", type=float, default=0.392, help="attitude tilt factor")
    args = parser.parse_args()
    aas = yaml.safe_load(CONFIG.read_text())["aas"]
    mech = mechanism_from_config(aas["mechanism"])
    robot = mech.robot
    centre = mech.curvature_centre
    rng = np.random.default_rng(0)
    # cabin positions on the focal surface (radius 160.5 m about the centre), zenith <= 40 deg
    zen = np.arccos(rng.uniform(np.cos(np.radians(40.0)), 1.0, args.poses))
    az = rng.uniform(0.0, 2.0 * np.pi, args.poses)
    focal = 300.0 - 140.0
    batch = centre + focal * np.stack([np.sin(zen) * np.cos(az), np.sin(zen) * np.sin(az), -np.cos(zen)], -1)
    paths = trajectory_poses(Trajectories.from_config(aas["trajectories"]))
    line, circle = paths["line"][0], paths["circle"][0]
    k2 = np.array(aas["poses"]["K2_m"])
    cases = [
        (f"batch of {args.poses} workspace poses", batch, 1),
        ("single pose K2", k2, 50),
        ("101-node straight line (Table 4)", line, 5),
        ("101-node half circle (Table 5)", circle, 5),
    ]
    print(f"{'case':38s} {'method':9s} {'time/call':>12s} {'poses/s':>10s}")
    for name, pos, number in cases:
        rot = attitude_towards_point(pos, centre, args.factor)
        n = int(np.prod(pos.shape[:-1]))
        times = {}
        for method, fn in (("iteration", solve_iteration), ("AAS", solve_aas)):
            fn(robot, Poses(pos, rot))  # warm-up
            times[method] = best_time(lambda: fn(robot, Poses(pos, rot)), args.repeat, number)
            print(f"{name:38s} {method:9s} {times[method] * 1e3:9.3f} ms {n / times[method]:10.0f}")
        print(f"{'':38s} {'ratio':9s} iteration/AAS time = {times['iteration'] / times['AAS']:.2f}")
    sol = solve_iteration(robot, Poses(batch, attitude_towards_point(batch, centre, args.factor)))
    print(f"Newton iterations over the batch: {np.bincount(sol.iterations.ravel()).tolist()} (count per number)")
    old = reference("mechanisms.six_tower")
    old_mech = reference("studies.aas").mechanism_from_config(aas["mechanism"])
    print(f"\n{'101-node trajectory':38s} {'method':9s} {'now':>9s} {REFERENCE_REVISION:>9s} {'speed-up':>9s}")
    for name, pos in (("straight line", line), ("half circle", circle)):
        rot = attitude_towards_point(pos, centre, args.factor)
        for method, fn, old_fn in (("iteration", solve_iteration, old.solve_iteration), ("AAS", solve_aas, old.solve_aas)):
            best = best_interleaved({"now": lambda: fn(robot, Poses(pos, rot)), "then": lambda: old_fn(old_mech, pos, rot)})
            now, then = best["now"], best["then"]
            print(f"{name:38s} {method:9s} {now * 1e3:6.2f} ms {then * 1e3:6.2f} ms {then / now:8.2f}x")


if __name__ == "__main__":
    main()
