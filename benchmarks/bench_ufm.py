"""Speed of the UFM studies (issue targets in the last column).

    taskset -c 0 .venv/bin/python benchmarks/bench_ufm.py [--quick]

Batched tension solves [>= 1 000 000 poses/s on one core] through the UFM's robot (the
square solve of any robot), timed as the best of many calls of one chunk (``CHUNK`` poses: a
shared machine interrupts long calls), against the same at the reference revision, the
hand-written eq. (13) kernel this path replaced (revision 70a7a15, in the same run) and a
plain per-pose loop; the 361-azimuth phi_max profile at 1e-4 deg [< 0.5 s]; phi_Max of 30 random
designs as the eq. (16) cost asks for it (and with both readings) against the full scan of every
azimuth at revision c477206 (same numbers, checked); the eq. (16) PSO with the
paper's 1-deg azimuth resolution inside [< 2 min on one core]; the Fig. 6 tension grid
[< 2 s]; one disturbance map (36 azimuths, k = 150, n = 20) by the paper's method [both
maps < 30 s on two cores, i.e. one map < 30 s per core] and the exact worst-case maps
[< 1 s]; peak memory [< 2 GiB]. ``--quick`` skips the PSO and the disturbance map.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import resource  # noqa: E402
import sys  # noqa: E402

import numpy as np  # noqa: E402
from common import (  # noqa: E402
    REFERENCE_REVISION,
    STUDIES_REVISION,
    best_interleaved,
    config,
    reference,
)

KERNEL_REVISION = "70a7a15"  # the hand-written UFM kernel, before the robot path replaced it
SEARCH_REVISION = STUDIES_REVISION  # phi_Max of designs by the full scan and bisection of every azimuth

from fastcdpr.core.timing import best_time  # noqa: E402
from fastcdpr.papers.ufm.disturbance import worst_case  # noqa: E402
from fastcdpr.papers.ufm.mechanism import UFM  # noqa: E402
from fastcdpr.papers.ufm.settings import Disturbance, TensionGrid, TiltSearch, pso_from_config  # noqa: E402
from fastcdpr.papers.ufm.platform_stiffness import rest_state  # noqa: E402
from fastcdpr.papers.ufm.study import (  # noqa: E402
    CHUNK,
    DesignProblem,
    azimuth_grid_deg,
    optimise_pso,
    phi_Max_many,
    pose_margins,
    tension_grid_table,
    tensions,
)
from fastcdpr.papers.ufm.disturbance_study import disturbance_table, elastic_model  # noqa: E402
from fastcdpr.core.tilt_search import tilt_limits  # noqa: E402



def main():
    cfg = config()["ufm"]
    ufm = UFM.from_config(cfg["model"], cfg["designs"]["preliminary"])
    rng = np.random.default_rng(0)
    n = 1_000_000
    theta, phi = rng.uniform(0, 2 * np.pi, n), rng.uniform(0, np.radians(60), n)

    batched = best_time(lambda: tensions(ufm, theta, phi), 3)
    chunk = best_time(lambda: tensions(ufm, theta[:CHUNK], phi[:CHUNK]), 1000, seconds=2.0) / CHUNK
    old = reference("mechanisms.ufm")
    old_ufm = old.UFM.from_config(cfg["model"], cfg["designs"]["preliminary"])
    old_chunk = best_time(lambda: old.tensions(old_ufm, theta[:CHUNK], phi[:CHUNK]), 1000, seconds=2.0) / CHUNK
    kernel = reference("mechanisms.ufm", KERNEL_REVISION)
    kernel_ufm = kernel.UFM.from_config(cfg["model"], cfg["designs"]["preliminary"])
    kernel_chunk = best_time(lambda: kernel.tensions(kernel_ufm, theta[:CHUNK], phi[:CHUNK]), 1000, seconds=2.0) / CHUNK
    m = 2000
    loop = best_time(lambda: [tensions(ufm, theta[i], phi[i]) for i in range(m)], 3) / m

    search = cfg["phimax"]
    az = np.radians(azimuth_grid_deg(search["azimuth_step_deg"]))
    margins = lambda t, p: pose_margins(ufm, t, p)  # noqa: E731
    args = (np.radians(search["tilt_upper_deg"]), np.radians(search["scan_step_deg"]))
    profile = best_time(lambda: tilt_limits(margins, az, *args, np.radians(search["tolerance_deg"])))
    profile_1e4 = best_time(lambda: tilt_limits(margins, az, *args, np.radians(1e-4)))

    opt = cfg["optimize"]
    design_search = TiltSearch.from_config(cfg["design_search"])
    problem = DesignProblem(ufm, opt["parameters"], cfg["bounds"], opt["min_radius_gap_m"], design_search)
    swarm = problem.lower + rng.uniform(size=(200, len(problem.names))) * (problem.upper - problem.lower)
    swarm = [problem.design(x) for x in swarm if x[problem.names.index("r")] - x[problem.names.index("r_p")] >= problem.min_gap][:30]
    old_search = reference("studies.ufm", SEARCH_REVISION)
    old_swarm = [old_search.UFM(old_search.UFMDesign(**vars(u.design)), u.mass_kg, u.gravity, u.tension_min_N,
                                u.tension_max_N) for u in swarm]
    searches = {"new": lambda: phi_Max_many(swarm, design_search, connected=False),
                "both": lambda: phi_Max_many(swarm, design_search),
                "old": lambda: old_search.phi_Max_many(old_swarm, cfg["design_search"])}
    search_times = best_interleaved(searches, rounds=3)
    if not all(np.array_equal(a, b) for a, b in zip(searches["both"](), searches["old"]())):
        raise AssertionError("phi_Max of the designs differs from the full search")

    optimised = UFM.from_config(cfg["model"], cfg["designs"]["optimised_paper"])
    grid_time = best_time(lambda: tension_grid_table({"paper": optimised}, TensionGrid.from_config(cfg["tension_grid"])), 3)
    dist = cfg["disturbance"]
    model = elastic_model(optimised, Disturbance.from_config(dist))
    theta = np.radians(np.arange(0.0, 360.0, dist["azimuth_step_deg"]))
    rests = [rest_state(model, theta, np.radians(phi)) for phi in dist["tilts_deg"]]
    exact = best_time(lambda: [worst_case(model, r, dist["moment_ratio"], dist["worst_case_iterations"]) for r in rests], 3)
    rows_slow = []
    if "--quick" not in sys.argv:
        pso = best_time(lambda: optimise_pso(problem, pso_from_config(opt["pso"])), 1)
        one_map = best_time(lambda: disturbance_table(optimised, Disturbance.from_config(dist), dist["tilts_deg"][-1]), 1)
        rows_slow = [
            (f"eq. (16) PSO, {opt['pso']['n_particles']} x {opt['pso']['iterations']}", f"{pso:.1f} s", "< 120 s"),
            (f"disturbance map phi = {dist['tilts_deg'][-1]:g} (paper's method + exact)", f"{one_map:.1f} s",
             "< 30 s (one map per core)"),
        ]

    grid = np.meshgrid(np.radians(np.arange(361.0)), np.radians(np.arange(0, 90, 0.25)))
    tensions(ufm, *grid)
    peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

    rows = [
        (f"batched tension solves, {CHUNK}-pose calls", f"{1 / chunk:,.0f} poses/s", ">= 1,000,000 poses/s"),
        (f"  the same at {REFERENCE_REVISION}", f"{1 / old_chunk:,.0f} poses/s", f"now {old_chunk / chunk:.2f}x faster"),
        (f"  the eq. (13) kernel at {KERNEL_REVISION}", f"{1 / kernel_chunk:,.0f} poses/s",
         f"now {kernel_chunk / chunk:.2f}x as fast"),
        (f"batched tension solves, one call of {n:,}", f"{n / batched:,.0f} poses/s", ""),
        ("per-pose Python loop, same model", f"{1 / loop:,.0f} poses/s", f"batched is {loop * n / batched:.0f}x faster"),
        (f"phi_max profile, {az.size} azimuths, 1e-4 deg", f"{profile_1e4:.3f} s", "< 0.5 s"),
        (f"phi_max profile, {az.size} azimuths, {search['tolerance_deg']:g} deg (config)", f"{profile:.3f} s", ""),
        (f"phi_Max of {len(swarm)} designs (eq. (16) cost: largest only)", f"{search_times['new']:.3f} s",
         f"{search_times['old'] / search_times['new']:.2f}x faster than the full scan ({SEARCH_REVISION})"),
        ("  the same, both readings", f"{search_times['both']:.3f} s",
         f"{search_times['old'] / search_times['both']:.2f}x faster"),
        ("Fig. 6 tension grid (361 x 51 poses)", f"{grid_time:.3f} s", "< 2 s"),
        (f"exact worst-case maps ({len(rests)} x {theta.size} poses)", f"{exact:.2f} s", "< 1 s"),
        *rows_slow,
        ("peak memory of this process", f"{peak_mib:,.0f} MiB", "< 2048 MiB"),
    ]
    w = max(len(r[0]) for r in rows)
    print(f"{'benchmark':<{w}}  {'measured':>18}  target")
    for name, value, target in rows:
        print(f"{name:<{w}}  {value:>18}  {target}")


if __name__ == "__main__":
    main()
