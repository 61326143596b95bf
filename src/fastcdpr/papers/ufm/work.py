"""The work of the ufm rules, estimated from the ``ufm`` config section alone (the generic machinery:
:mod:`fastcdpr.workflow.work_estimate`; the types: :mod:`fastcdpr.core.work_limits`)."""

from __future__ import annotations

import math

from fastcdpr.core.design.costs import REFERENCE_DESIGNS
from fastcdpr.core.work_limits import READ_ROW_B, READ_ROW_S, Estimate, Factor, Part, bisections, n_arange, read_back

# Costs per unit, CPU seconds and bytes held, fitted to the peak RSS and CPU time in the logs of
# runs of each rule at the shipped config and at enlarged ones (2-core CI-like machine, 2026-12;
# e.g. ufm_phimax at azimuth_step_deg 0.1 and 0.05: 447 and 744 MiB, 7.5 and 13.5 s).
UFM_SCAN_POSE_S = 4.5e-6  # one rigid UFM pose of a large tilt scan (tensions, margins; memory-bound)
UFM_POSE_S = 2.5e-6  # one pose of phi_Max on the symmetry sector (smaller batches)
UFM_POSE_B = 240.0  # bytes per pose of a tilt scan held at once (flat poses, tensions, margins, masks)
UFM_TENSION_POSE_S = 1.8e-6  # one pose of a workspace tension range (tensions only, solved in chunks)
UFM_TENSION_POSE_B = 60.0  # bytes per pose of it held (the tensions; the solve works in chunks of 4096)
UFM_PSO_PARTICLE_S = 1.2e-5  # one particle of a phi_max PSO (tiny batches: overhead-bound)
TENSION_ROW_B = 130.0  # bytes per (design, cell, cable) row of the tension table at its peak (frame, Arrow table)
TENSION_ROW_S = 1.0e-6
PAIR_STEP_S = 7.0e-6  # one (pose, wrench) pair, one sub-increment of the disturbance increment method
PAIR_B = 11000.0  # bytes per (pose, wrench) pair held during a ladder rung (stiffness and its temporaries)
WORST_CASE_S = 2.5e-3  # one pose, one iteration of the exact worst case (Newton bisections)


def _scan_and_bisection(search: dict, prefix: str) -> tuple[Factor, Factor]:
    """fastcdpr.core.tilt_search.tilt_limits: the scan tilts, and the margins calls of its two
    bisections (plus the binding-cable call)."""
    scan = Factor("scan tilts", math.ceil(search["tilt_upper_deg"] / search["scan_step_deg"]) + 1,
                  (f"{prefix}.tilt_upper_deg", f"{prefix}.scan_step_deg"))
    steps = Factor("bisection calls", 2 * bisections(search["scan_step_deg"], search["tolerance_deg"]) + 1,
                   (f"{prefix}.scan_step_deg", f"{prefix}.tolerance_deg"))
    return scan, steps


DS = "ufm.design_search"


def _design_evaluations(what: str, designs: Factor, search: dict) -> Part:
    """``designs`` evaluations of phi_Max (fastcdpr.papers.ufm.study.phi_Max: the exact search on the
    symmetry sector, then the suspension check on 61 azimuths); one scan is held at a time."""
    az = n_arange(30.0, 90.0 + search["azimuth_step_deg"] / 2, search["azimuth_step_deg"])
    scan, steps = _scan_and_bisection(search, DS)
    per = Factor("poses per phi_Max", az * (scan.count + steps.count) + 61,
                 (f"{DS}.azimuth_step_deg", *scan.keys, f"{DS}.tolerance_deg"))
    return Part(what, (designs, per), "poses", UFM_POSE_S, UFM_POSE_B, held=az * scan.count,
                held_what="the tilt scan of one phi_Max")


def ufm_estimates(ufm: dict, shards: dict | None = None) -> list[Estimate]:
    """The ufm rules; ``shards`` (config ``shards:``) sets the jobs of the sharded ones (default one job)."""
    shards = shards or {}
    out = []
    ph = ufm["phimax"]
    az = Factor("azimuths", n_arange(0.0, 360.0 + ph["azimuth_step_deg"] / 2, ph["azimuth_step_deg"]),
                ("ufm.phimax.azimuth_step_deg",))
    scan, steps = _scan_and_bisection(ph, "ufm.phimax")
    pso = ph["pso"]
    pso_az = Factor("PSO azimuths", min(az.count, math.floor(360.0 / pso["azimuth_every_deg"]) + 1),
                    ("ufm.phimax.pso.azimuth_every_deg",))
    swarm = Factor("particles x iterations", pso["n_particles"] * pso["iterations"],
                   ("ufm.phimax.pso.n_particles", "ufm.phimax.pso.iterations"))
    out.append(Estimate("ufm_phimax", [
        Part("the exact search's scan", (az, scan), "poses", UFM_SCAN_POSE_S, UFM_POSE_B),
        Part("the exact search's bisections", (az, steps), "poses", UFM_SCAN_POSE_S, UFM_POSE_B),
        Part("the PSO of eq. (14)", (pso_az, swarm), "particle evaluations", UFM_PSO_PARTICLE_S)]))

    ds = ufm["design_search"]
    sens = ufm["sensitivity"]
    out.append(Estimate("ufm_sensitivity", [_design_evaluations(
        "the phi_Max of each design", Factor("designs", len(sens["parameters"]) * sens["n_values"],
                                             ("ufm.sensitivity.parameters", "ufm.sensitivity.n_values")), ds)]))

    opt = ufm["optimize"]
    d = len(opt["parameters"])
    per_job = min(shards.get("ufm_optimize_restarts", opt["restarts"]), opt["restarts"])
    restart_keys = ("ufm.optimize.restarts", "shards.ufm_optimize_restarts")
    # each job first measures the design search's reference designs (the scales of its cost)
    out.append(Estimate("ufm_optimize_restarts", [_design_evaluations(
        "the PSO swarms of eq. (16) (restarts per job x swarm x iterations, and the reference designs)",
        Factor("designs", per_job * opt["pso"]["n_particles"] * opt["pso"]["iterations"] + REFERENCE_DESIGNS,
               (*restart_keys, "ufm.optimize.pso.iterations", "ufm.optimize.pso.n_particles")), ds)],
        jobs=math.ceil(opt["restarts"] / per_job), jobs_keys=restart_keys))
    # the reference designs, the polish, the grid check (points_per_axis^d neighbours), the edge
    # enumeration (2^(d-2) edges, each sampled and refined by a bounded 1-D search of about 25
    # evaluations; 2^d corners) and the table
    verify = opt["verify"]
    n_eval = (REFERENCE_DESIGNS + verify["polish_max_evaluations"] + verify["check"]["points_per_axis"] ** d
              + 2 ** max(d - 2, 0) * (verify["edge_samples"] + 25) + 2**d + 8)
    out.append(Estimate("ufm_optimize", [_design_evaluations(
        "the designs of the verification of eq. (16) (polish, grid check, edge enumeration)",
        Factor("designs", n_eval, ("ufm.optimize.verify.polish_max_evaluations", "ufm.optimize.verify.check.points_per_axis",
                                   "ufm.optimize.verify.edge_samples", "ufm.optimize.parameters")), ds)]))

    tg = ufm["tension_grid"]
    cells = (Factor("azimuths", n_arange(0.0, 360.0 + tg["theta_step_deg"] / 2, tg["theta_step_deg"]),
                    ("ufm.tension_grid.theta_step_deg",)),
             Factor("tilts", n_arange(0.0, tg["phi_max_deg"] + tg["phi_step_deg"] / 2, tg["phi_step_deg"]),
                    ("ufm.tension_grid.phi_max_deg", "ufm.tension_grid.phi_step_deg")))
    # at most two designs: the paper's, and ours when the optimum differs from it
    rows = (Factor("designs (at most)", 2), *cells, Factor("cables", 6))
    out.append(Estimate("ufm_tension_grid", [Part("the tension table", rows, "rows", TENSION_ROW_S, TENSION_ROW_B)]))
    out.append(read_back("ufm_figures_design", "Fig. 6", "the tension table read back", rows))
    out.append(Estimate("scorecard", [Part("the tension table read back", rows, "rows", READ_ROW_S, READ_ROW_B)]))

    ms = ufm["mass_scan"]
    count = n_arange(ms["mass_kg"][0], ms["mass_kg"][1] + ms["step_kg"] / 2, ms["step_kg"])
    per_job = min(shards.get("ufm_mass_scan_masses", count), count)
    masses = Factor("masses per job", per_job, ("ufm.mass_scan.mass_kg", "ufm.mass_scan.step_kg", "shards.ufm_mass_scan_masses"))
    ws = ms["workspace_step_deg"]
    ws_cells = n_arange(30.0, 90.0 + ws / 2, ws) * n_arange(0.0, ms["workspace_phi_deg"] + ws / 2, ws)
    workspace = Factor("workspace cells", ws_cells, ("ufm.mass_scan.workspace_step_deg", "ufm.mass_scan.workspace_phi_deg"))
    designs_masses = Factor("designs x masses", 2 * masses.count, masses.keys)
    out.append(Estimate("ufm_mass_scan_shard", [
        _design_evaluations("the phi_Max at each mass", designs_masses, ds),
        Part("the workspace tensions at each mass", (designs_masses, workspace), "poses", UFM_TENSION_POSE_S,
             UFM_TENSION_POSE_B, held=ws_cells, held_what="one mass's workspace")],
        jobs=math.ceil(count / per_job), jobs_keys=masses.keys))
    bis = bisections(ms["step_kg"], ms["mass_tolerance_kg"])
    # the in-bounds range ends and the phi_Max matches are bisected: about 4 ends and 2 matches
    # (the shipped config has 2 and 2), each match then evaluated for both designs
    ends = Factor("bisected masses (about 4 range ends)", 4 * bis, ("ufm.mass_scan.step_kg", "ufm.mass_scan.mass_tolerance_kg"))
    matches = _design_evaluations("the phi_Max matches", Factor("bisected masses (about 2 matches)", 2 * (bis + 2),
                                                                ends.keys), ds)
    out.append(Estimate("ufm_mass_scan", [
        Part("the workspace tensions of the range ends", (ends, workspace), "poses", UFM_TENSION_POSE_S,
             UFM_TENSION_POSE_B, held=ws_cells, held_what="one mass's workspace"),
        matches]))
    sobol = ufm["sobol"]
    if sobol["enabled"]:  # Saltelli sampling: N (d + 2) designs, in jobs of shards.ufm_sobol_designs
        count = 2 ** sobol["base_samples_log2"] * (len(sobol["parameters"]) + 2)
        per_job = min(shards.get("ufm_sobol_designs", count), count)
        keys = ("ufm.sobol.base_samples_log2", "ufm.sobol.parameters", "shards.ufm_sobol_designs")
        out.append(Estimate("ufm_sobol_shard", [_design_evaluations(
            "the phi_Max of each Saltelli design", Factor("designs per job", per_job, keys), ds)],
            jobs=math.ceil(count / per_job), jobs_keys=keys))
    out += _disturbance_estimates(ufm["disturbance"])
    return out


def _disturbance_estimates(dist: dict) -> list[Estimate]:
    P = "ufm.disturbance"
    poses = Factor("azimuths", n_arange(0.0, 360.0, dist["azimuth_step_deg"]), (f"{P}.azimuth_step_deg",))
    wrenches = Factor("wrenches", dist["wrenches"], (f"{P}.wrenches",))
    subs = Factor("sub-increments", dist["sub_increments"], (f"{P}.sub_increments",))
    levels = dist["max_levels"]
    if dist["ladder_search"] == "bracket":  # one guess, a doubling bracket and a bisection
        rungs = Factor("ladder rungs tried", 2 * math.ceil(math.log2(max(levels, 2))) + 1,
                       (f"{P}.max_levels", f"{P}.ladder_search"))
    else:  # the paper's climb stops at the first slack rung, about a third up the shipped ladder
        rungs = Factor("ladder rungs climbed", max(1.0, levels / 3), (f"{P}.max_levels", f"{P}.ladder_search"))
    tilts = len(dist["tilts_deg"])
    iters = Factor("worst-case iterations", dist["worst_case_iterations"], (f"{P}.worst_case_iterations",))
    worst = Part("the exact worst case", (poses, iters), "pose iterations", WORST_CASE_S)

    def increment(what, *extra, near=1.0):
        held = poses.count * near * wrenches.count
        return Part(what, (*extra, poses, wrenches, subs, rungs), "pair sub-increments", PAIR_STEP_S * near, PAIR_B,
                    held=held, held_what="every (azimuth, wrench) pair of a ladder rung")

    seeds = Factor("seeds", dist["seed_study"]["seeds"], (f"{P}.seed_study.seeds",))
    # the seed study runs at the azimuths whose worst case is within the window of the minimum
    # (9 and 6 of 36 on the shipped config): about this share of them
    near = min(1.0, 0.1 + 4 * dist["seed_study"]["window"])
    readings = Factor("masses x moment points x tilts", len(dist["readings_masses_kg"]) * 2 * tilts,
                      (f"{P}.readings_masses_kg", f"{P}.tilts_deg"))
    return [
        Estimate("ufm_disturbance_tilt", [increment("the increment method"), worst], jobs=tilts,
                 jobs_keys=(f"{P}.tilts_deg",)),
        Estimate("ufm_disturbance_seeds_tilt", [increment("the seed study", seeds, near=near), worst], jobs=tilts,
                 jobs_keys=(f"{P}.tilts_deg",)),
        Estimate("ufm_disturbance_readings", [Part("the exact worst case of every reading", (readings, poses, iters),
                                                   "pose iterations", WORST_CASE_S)]),
    ]
