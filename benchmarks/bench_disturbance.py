"""The UFM disturbance study (paper ufm sec. IV): its kernels and a seed-study job against the
same code before the speed work (git revision ``STUDIES_REVISION``), in one run.

Run: ``.venv/bin/python benchmarks/bench_disturbance.py [--seeds S] [--phi DEG]``. Prints the
best CPU time, old and new alternated, of the elastic stiffness K over 360 poses, of one rung
of the increment method (``apply_level``: 150 wrenches x 20 sub-increments at the azimuths of
the seed study, at the rung of its answer) and of ``seed_study_table`` for S seeds, each with
the speed-up, and checks that both revisions give the same rung outcomes and paper norms (the
exact worst case, a bisection to rtol 1e-8, moves by round-off only). Not a test: timings
depend on the machine and its load (issue 12: the disturbance jobs at least 2x faster).
"""

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from common import STUDIES_REVISION, best_interleaved, config, reference  # noqa: E402

from fastcdpr.papers.ufm import disturbance  # noqa: E402
from fastcdpr.papers.ufm.mechanism import UFM  # noqa: E402
from fastcdpr.papers.ufm.settings import Disturbance  # noqa: E402
from fastcdpr.workflow.shards import seed_study_shard, shard_key  # noqa: E402
from fastcdpr.papers.ufm.platform_stiffness import rest_state, stiffness  # noqa: E402
from fastcdpr.papers.ufm import disturbance_study as study  # noqa: E402

CPU = time.process_time  # on a shared machine CPU time, alternated, is far steadier than wall time

def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=2, help="seeds of the seed-study job timed")
    parser.add_argument("--phi", type=float, default=30.0, help="tilt, deg")
    args = parser.parse_args()
    ufm_config = config()["ufm"]
    settings = ufm_config["disturbance"]
    old = {name: reference(name, STUDIES_REVISION) for name in ("disturbance", "stiffness", "studies.ufm_disturbance")}
    ufm = UFM.from_config(ufm_config["model"], ufm_config["designs"][settings["design"]])
    old_ufm = reference("mechanisms.ufm", STUDIES_REVISION).UFM.from_config(ufm_config["model"],
                                                                             ufm_config["designs"][settings["design"]])
    typed = Disturbance.from_config(settings)
    model = study.elastic_model(ufm, typed)
    old_model = old["studies.ufm_disturbance"].elastic_model(old_ufm, settings)

    theta = np.radians(np.arange(0.0, 360.0, 1.0))
    rest = rest_state(model, theta, np.radians(args.phi))
    pose = rest.pose + np.random.default_rng(0).normal(scale=1e-3, size=rest.pose.shape)
    old_rest = old["stiffness"].RestState(*rest)
    new_k, old_k = best_interleaved({"new": lambda: stiffness(model, rest, pose),
                                    "old": lambda: old["stiffness"].stiffness(old_model, old_rest, pose)},
                                    rounds=100, clock=CPU).values()
    print(f"{'kernel':44s} {'now':>10s} {STUDIES_REVISION:>10s} {'speed-up':>9s}")
    label = f"stiffness K, {theta.size} poses"
    print(f"{label:44s} {new_k * 1e3:7.2f} ms {old_k * 1e3:7.2f} ms {old_k / new_k:8.2f}x")

    # one rung of the seed study: its azimuths, one seed's wrench sets, the rung of the answer
    key = shard_key(0, args.seeds, settings["seed_study"]["seeds"])
    seeded = seed_study_shard(typed, key)
    old_seeded = settings | {"seed": seeded.seed, "seed_study": settings["seed_study"] | {"seeds": seeded.seed_study_seeds}}
    table = study.seed_study_table(ufm, seeded, args.phi)
    first = table[table.seed == settings["seed"]]
    theta_deg = first.theta_deg.to_numpy()
    rest = rest_state(model, np.radians(theta_deg), np.radians(args.phi))
    old_rest = old["stiffness"].RestState(*rest)
    directions = disturbance.wrench_directions(study.pose_seeds(settings["seed"], args.phi, theta_deg),
                                               settings["wrenches"], settings["moment_ratio"], settings["sampling"])
    norms = first.norm_F_mg.to_numpy() * ufm.weight_N
    n = settings["sub_increments"]
    new_rung = disturbance.apply_level(model, rest, directions, norms, n)
    old_rung = old["disturbance"].apply_level(old_model, old_rest, directions, norms, n)
    same = all(np.array_equal(a, b) for a, b in zip(new_rung, old_rung))
    new_t, old_t = best_interleaved({"new": lambda: disturbance.apply_level(model, rest, directions, norms, n),
                                    "old": lambda: old["disturbance"].apply_level(old_model, old_rest, directions, norms, n)},
                                    rounds=5, clock=CPU).values()
    label = f"apply_level, {theta_deg.size} x {settings['wrenches']} wrenches"
    print(f"{label:44s} {new_t * 1e3:7.1f} ms {old_t * 1e3:7.1f} ms {old_t / new_t:8.2f}x  same outcome: {same}")

    old_table = old["studies.ufm_disturbance"].seed_study_table(old_ufm, old_seeded, args.phi)
    new_t, old_t = best_interleaved({"new": lambda: study.seed_study_table(ufm, seeded, args.phi),
                                    "old": lambda: old["studies.ufm_disturbance"].seed_study_table(old_ufm, old_seeded, args.phi)},
                                    rounds=2, clock=CPU).values()
    label = f"seed_study_table, {args.seeds} seeds at {args.phi:g} deg"
    same = table.drop(columns="worst_case_norm_F_mg").equals(old_table.drop(columns="worst_case_norm_F_mg"))
    worst = np.max(np.abs(table.worst_case_norm_F_mg / old_table.worst_case_norm_F_mg - 1))
    print(f"{label:44s} {new_t:8.2f} s {old_t:8.2f} s {old_t / new_t:8.2f}x  same norms: {same}, "
          f"worst case within {worst:.1e}")


if __name__ == "__main__":
    main()
