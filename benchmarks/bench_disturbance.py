"""The UFM disturbance study (paper ufm sec. IV) on the core's stiffness and worst-case search,
against the same study before issue 23 (git revision ``BEFORE``: the UFM's own stiffness kernel
and exact search), in one run.

Run: ``.venv/bin/python benchmarks/bench_disturbance.py [--seeds S] [--phi DEG]``. Prints the
best CPU time, now and before alternated, of: the stiffness K over 360 poses by the UFM study's
route (now the core's kernel in ZYX angles) and, before, by both routes (the UFM kernel and the
generic elastic_stiffness + in_zyx_angles); the same at the 5400 (pose, wrench) pairs of a rung;
one rung of the increment method (``apply_level``: the wrenches x sub-increments at the
azimuths of the seed study, at the rung of its answer); the exact worst case over the tilt's
azimuth map; and ``seed_study_table`` for S seeds; each with the ratio, and checks that the
rung outcomes and the paper norms are the same and how far the exact worst case moved.
Not a test: timings depend on the machine and its load (issue 23: the UFM's studies on the
core at no more than about 1.5x the time of the UFM's own kernel).
"""

import argparse
import os
import time
from dataclasses import replace

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from common import best_interleaved, config, reference  # noqa: E402

from fastcdpr.papers.ufm import disturbance  # noqa: E402
from fastcdpr.papers.ufm import disturbance_study as study  # noqa: E402
from fastcdpr.papers.ufm.mechanism import UFM  # noqa: E402
from fastcdpr.papers.ufm.platform_stiffness import rest_state, stiffness  # noqa: E402
from fastcdpr.papers.ufm.settings import Disturbance  # noqa: E402
from fastcdpr.workflow.shards import seed_study_shard, shard_key  # noqa: E402

BEFORE = "04e736f"  # main before issue 23's stiffness and disturbance-search work
CPU = time.process_time  # on a shared machine CPU time, alternated, is far steadier than wall time


def row(label: str, now: float, before: float, unit: str = "ms", note: str = "") -> None:
    scale = 1e3 if unit == "ms" else 1.0
    print(f"{label:52s} {now * scale:8.2f} {unit} {before * scale:8.2f} {unit} {now / before:7.2f}x  {note}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=2, help="seeds of the seed-study job timed")
    parser.add_argument("--phi", type=float, default=30.0, help="tilt, deg")
    args = parser.parse_args()
    ufm_config = config()["ufm"]
    settings = ufm_config["disturbance"]
    old = {name: reference(f"papers.ufm.{name}", BEFORE) for name in ("platform_stiffness", "disturbance",
                                                                      "disturbance_study", "mechanism", "robot")}
    old_elastic = reference("core.elastic", BEFORE)
    old_poses = reference("core.robots.model", BEFORE).Poses
    old_euler = reference("core.rotations", BEFORE).euler_matrix
    design = ufm_config["designs"][settings["design"]]
    ufm, old_ufm = UFM.from_config(ufm_config["model"], design), old["mechanism"].UFM.from_config(ufm_config["model"], design)
    typed = Disturbance.from_config(settings)  # the current code takes typed settings, the revision before a dict
    model, old_model = study.elastic_model(ufm, typed), old["disturbance_study"].elastic_model(old_ufm, settings)
    old_robot = replace(old["robot"].ufm_model(old_ufm), ea=np.full(6, old_model.ea_N))
    print(f"{'':52s} {'now':>11s} {BEFORE:>11s} {'ratio':>8s}")

    for n in (360, 5400):
        theta = np.radians(np.linspace(0.0, 360.0, n, endpoint=False))
        rest, old_rest = rest_state(model, theta, np.radians(args.phi)), old["platform_stiffness"].rest_state(
            old_model, theta, np.radians(args.phi))
        pose = rest.pose + np.random.default_rng(0).normal(scale=1e-3, size=rest.pose.shape)
        base = rest.base_rotation
        t = stiffness(model, rest, pose)[2]

        def generic_before():
            small = old_elastic.elastic_stiffness(old_robot, old_poses(pose[:, :3], old_euler("ZYX", pose[:, 3:]), base), t)
            return old_elastic.in_zyx_angles(small, pose[:, 3:])

        times = best_interleaved({"now": lambda: stiffness(model, rest, pose, False),
                                  "ufm": lambda: old["platform_stiffness"].stiffness(old_model, old_rest, pose, False),
                                  "generic": generic_before}, rounds=30 if n == 360 else 10, clock=CPU)
        row(f"stiffness K, {n} poses: core / UFM kernel before", times["now"], times["ufm"])
        row(f"stiffness K, {n} poses: core / generic route before", times["now"], times["generic"],
            note=f"(before: generic {times['generic'] / times['ufm']:.2f}x the UFM kernel)")

    # one rung of the seed study: its azimuths, one seed's wrench sets, the rung of the answer
    seeded = seed_study_shard(typed, shard_key(0, args.seeds, settings["seed_study"]["seeds"]))
    old_seeded = settings | {"seed": seeded.seed, "seed_study": settings["seed_study"] | {"seeds": seeded.seed_study_seeds}}
    table = study.seed_study_table(ufm, seeded, args.phi)
    first = table[table.seed == settings["seed"]]
    theta_deg = first.theta_deg.to_numpy()
    rest = rest_state(model, np.radians(theta_deg), np.radians(args.phi))
    old_rest = old["platform_stiffness"].rest_state(old_model, np.radians(theta_deg), np.radians(args.phi))
    directions = disturbance.wrench_directions(study.pose_seeds(settings["seed"], args.phi, theta_deg),
                                               settings["wrenches"], settings["moment_ratio"], settings["sampling"])
    norms = first.norm_F_mg.to_numpy() * ufm.weight_N
    n = settings["sub_increments"]
    same = all(np.array_equal(a, b) for a, b in zip(disturbance.apply_level(model, rest, directions, norms, n),
                                                     old["disturbance"].apply_level(old_model, old_rest, directions, norms, n)))
    times = best_interleaved({"now": lambda: disturbance.apply_level(model, rest, directions, norms, n),
                              "before": lambda: old["disturbance"].apply_level(old_model, old_rest, directions, norms, n)},
                             rounds=5, clock=CPU)
    row(f"apply_level, {theta_deg.size} x {settings['wrenches']} wrenches", times["now"], times["before"],
        note=f"same outcome: {same}")

    theta = np.radians(np.arange(0.0, 360.0, settings["azimuth_step_deg"]))
    rest = rest_state(model, theta, np.radians(args.phi))
    old_rest = old["platform_stiffness"].rest_state(old_model, theta, np.radians(args.phi))
    ratio, iterations = settings["moment_ratio"], settings["worst_case_iterations"]
    now_wc = disturbance.worst_case(model, rest, ratio, iterations)
    old_wc = old["disturbance"].worst_case(old_model, old_rest, ratio, iterations)
    times = best_interleaved({"now": lambda: disturbance.worst_case(model, rest, ratio, iterations),
                              "before": lambda: old["disturbance"].worst_case(old_model, old_rest, ratio, iterations)},
                             rounds=3, clock=CPU)
    moved = np.max(np.abs(now_wc.exact_N / old_wc.exact_N - 1))
    row(f"exact worst case, {theta.size} azimuths at {args.phi:g} deg", times["now"], times["before"],
        note=f"moved by {moved:.1e} (bisection rtol 1e-8)")

    old_table = old["disturbance_study"].seed_study_table(old_ufm, old_seeded, args.phi)
    times = best_interleaved({"now": lambda: study.seed_study_table(ufm, seeded, args.phi),
                              "before": lambda: old["disturbance_study"].seed_study_table(old_ufm, old_seeded, args.phi)},
                             rounds=2, clock=CPU)
    same = table.drop(columns="worst_case_norm_F_mg").equals(old_table.drop(columns="worst_case_norm_F_mg"))
    worst = np.max(np.abs(table.worst_case_norm_F_mg / old_table.worst_case_norm_F_mg - 1))
    row(f"seed_study_table, {args.seeds} seeds at {args.phi:g} deg", times["now"], times["before"], unit="s",
        note=f"same norms: {same}, worst case within {worst:.1e}")


if __name__ == "__main__":
    main()
