"""The work of every rule, estimated from the config alone, and the ``limits:`` it must stay in.

Before any job starts, the workflow estimates for each rule the size of what it computes
(poses, grid cells, swarm evaluations, time steps, seeds) from the config keys that set it,
and from that its peak memory and CPU time; a config whose estimate passes ``limits:``
(``memory_gib`` per job, ``job_hours`` per job, ``run_hours`` for all jobs) is refused, the
message naming the keys that set the size, the counts and the estimate, e.g.::

    ufm.phimax.azimuth_step_deg = 0.0001: rule ufm_phimax holds the exact search's scan,
    3.6e+06 azimuths (ufm.phimax.azimuth_step_deg = 0.0001) x 361 scan tilts (...) =
    1.3e+09 poses at once: about 330 GiB > limits.memory_gib = 4

The estimates mirror the loops and arrays of the library (``fastcdpr.studies``) with costs
per unit (bytes per pose held, CPU seconds per pose) measured on the shipped config and on
enlarged ones (peak RSS and CPU time that ``fastcdpr.workflow.logs`` writes at the end of every log;
see ``tests/test_work_estimate.py`` and ``benchmarks/``); they are meant to be right within a
factor of about two, which is what a limit needs. Nothing here allocates an array: the grid
sizes are computed with the same formulas as the code that builds them.
"""

from __future__ import annotations

import math

from fastcdpr.core.work_limits import (BASE_MIB, GIB, MIB, Estimate, Factor, Part, format_bytes, format_count,
                                         format_seconds, margins_estimate)
from fastcdpr.workflow.config_files import key_path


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
READ_ROW_B = 120.0  # bytes per row of a table that a figure or the scorecard reads back
READ_ROW_S = 5.0e-7
FIGURE_S = 0.6  # drawing and saving one figure
WIND_DRAWN_B = 550.0  # bytes per (scheme, time step) row of the wind table read back and drawn as lines
WIND_DRAWN_S = 2.5e-6
PAIR_STEP_S = 7.0e-6  # one (pose, wrench) pair, one sub-increment of the disturbance increment method
PAIR_B = 11000.0  # bytes per (pose, wrench) pair held during a ladder rung (stiffness and its temporaries)
WORST_CASE_S = 2.5e-3  # one pose, one iteration of the exact worst case (Newton bisections)
CATENARY_S = 4.0e-6  # one vectorised catenary solve (position x cable x s_0 sample), Newton to convergence
CATENARY_B = 800.0  # bytes per (position, cable, s_0 sample) of the R^2 study held at once
AAS_NODE_S = 6.0e-3  # one trajectory node solved alone by the three solvers of the timing table
CDFP_POSE_S = 2.0e-5  # one CDFP pose by method II (hyperplane shifting, indices) in a batched map
CDFP_POSE_B = 2600.0  # bytes per map pose held (structure matrices, facets, sections, the table)
CDFP_METHOD1_S = 0.07  # one pose by method I (Qhull, cross-sections), pose by pose
LP_POSE_S = 2.5e-4  # one pose of the three-branch LP map (mostly certified warm starts; workers included)
LP_POSE_B = 4000.0
SLSQP_POSE_S = 0.012  # one pose by SLSQP at 100 iterations (the paper's penalty formulation)
SWEEP_STEP_S = 1.0e-4  # one time step of the rotation sweep, three schemes (LP warm starts for three)
SWEEP_STEP_B = 2000.0
WIND_STEP_S = 1.2e-6  # one seed x time step of a wind run, three schemes (vectorised over time)
WIND_CHUNK_B = 380.0  # bytes per seed x (burn-in + time) step of a chunk of at most 25 seeds
WIND_KEPT_S = 8.0e-6  # one time step of the kept run of rule cdfp_wind (histories and the table)
WIND_KEPT_B = 1400.0  # bytes per kept time step (three schemes' histories and the wind table)
WIND_REOPT_STEP_S = 3.0e-4  # one seed x step with the branch forces re-optimised (an LP per step)




# --------------------------------------------------------------------------- grid sizes (as the code builds them)


def n_arange(start: float, stop: float, step: float) -> int:
    """len(np.arange(start, stop, step))."""
    return max(0, math.ceil((stop - start) / step))


def n_grid(step: float, stop: float, endpoint: bool) -> int:
    """len(fastcdpr.papers.cdfp.mechanism.grid_rad(step, stop, endpoint))."""
    return int(round(stop / step)) + (1 if endpoint else 0)


def bisections(span: float, tolerance: float) -> int:
    """Steps of fastcdpr.core.tilt_search._bisect from a bracket ``span`` to ``tolerance``."""
    return max(0, math.ceil(math.log2(max(span, tolerance) / tolerance)))


# --------------------------------------------------------------------------- ufm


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
    out.append(Estimate("ufm_optimize_restarts", [_design_evaluations(
        "the PSO swarms of eq. (16) (restarts per job x swarm x iterations)",
        Factor("designs", per_job * opt["pso"]["n_particles"] * opt["pso"]["iterations"],
               (*restart_keys, "ufm.optimize.pso.iterations", "ufm.optimize.pso.n_particles")), ds)],
        jobs=math.ceil(opt["restarts"] / per_job), jobs_keys=restart_keys))
    # the polish, the edge enumeration (2^(d-2) edges, each sampled and refined by a bounded
    # 1-D search of about 25 evaluations; 2^d corners) and the table
    n_eval = (opt["verify"]["polish_max_evaluations"] + 2 ** max(d - 2, 0) * (opt["verify"]["edge_samples"] + 25)
              + 2**d + 8)
    out.append(Estimate("ufm_optimize", [_design_evaluations(
        "the designs of the verification of eq. (16) (polish, edge enumeration)",
        Factor("designs", n_eval, ("ufm.optimize.verify.polish_max_evaluations", "ufm.optimize.verify.edge_samples",
                                   "ufm.optimize.parameters")), ds)]))

    tg = ufm["tension_grid"]
    cells = (Factor("azimuths", n_arange(0.0, 360.0 + tg["theta_step_deg"] / 2, tg["theta_step_deg"]),
                    ("ufm.tension_grid.theta_step_deg",)),
             Factor("tilts", n_arange(0.0, tg["phi_max_deg"] + tg["phi_step_deg"] / 2, tg["phi_step_deg"]),
                    ("ufm.tension_grid.phi_max_deg", "ufm.tension_grid.phi_step_deg")))
    # at most two designs: the paper's, and ours when the optimum differs from it
    rows = (Factor("designs (at most)", 2), *cells, Factor("cables", 6))
    out.append(Estimate("ufm_tension_grid", [Part("the tension table", rows, "rows", TENSION_ROW_S, TENSION_ROW_B)]))
    out.append(_read_back("ufm_figures_design", "Fig. 6", "the tension table read back", rows))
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


# --------------------------------------------------------------------------- aas


def aas_estimates(aas: dict) -> list[Estimate]:
    tr = aas["trajectories"]
    nodes = Factor("nodes", tr["nodes"], ("aas.trajectories.nodes",))
    reps = Factor("timing runs (repeats + warm-up)", aas["timing"]["repeats"] + 1, ("aas.timing.repeats",))
    out = [Estimate("aas_tables", [
        Part("the trajectories (2 paths x 2 attitudes x 2 methods x 6 cables)", (Factor("cable solves", 48), nodes),
             "catenary solves", CATENARY_S * 20, CATENARY_B),
        Part("the node-by-node timings (2 paths, 3 solvers)", (Factor("paths", 2), nodes, reps), "nodes solved alone",
             AAS_NODE_S),
    ])]
    fv = aas["force_vs_length"]
    out.append(Estimate("aas_force_vs_length", [Part(
        "the s_0 samples", (Factor("samples", fv["samples"], ("aas.force_vs_length.samples",)), Factor("cables", 6)),
        "catenary solves", CATENARY_S * 20, CATENARY_B)]))
    lin = aas["linearity"]
    zen = Factor("zeniths", n_arange(0.0, lin["zenith_max_deg"] + 1e-9, lin["zenith_step_deg"]),
                 ("aas.linearity.zenith_step_deg", "aas.linearity.zenith_max_deg"))
    az = Factor("azimuths", n_arange(0.0, 360.0 - 1e-9, lin["azimuth_step_deg"]), ("aas.linearity.azimuth_step_deg",))
    s0 = Factor("s_0 samples", lin["s0_samples"], ("aas.linearity.s0_samples",))
    ranges = Factor("s_0 ranges", len(lin["s0_factor_ranges"]), ("aas.linearity.s0_factor_ranges",))
    out.append(Estimate("aas_linearity", [Part("the R^2 study", (ranges, zen, az, Factor("cables", 6), s0),
                                               "catenary solves", CATENARY_S, CATENARY_B,
                                               held=zen.count * az.count * 6 * s0.count,
                                               held_what="one s_0 range's catenaries")]))
    out.append(_read_back("aas_figures", "the map of 1 - R^2", "the R^2 table read back", (ranges, zen, az, Factor("cables", 6))))
    return out


# --------------------------------------------------------------------------- cdfp


def _map_factors(maps: dict) -> tuple[Factor, Factor]:
    return (Factor("directions", n_grid(maps["theta_step_deg"], 360.0, False), ("cdfp.maps.theta_step_deg",)),
            Factor("zeniths", n_grid(maps["zenith_step_deg"], maps["zenith_max_deg"], True),
                   ("cdfp.maps.zenith_step_deg", "cdfp.maps.zenith_max_deg")))


def _read_back(rule: str, figure: str, what: str, factors: tuple[Factor, ...], row_bytes: float = READ_ROW_B,
               row_seconds: float = READ_ROW_S) -> Estimate:
    """One figure of a figure rule (workflow/rules/figures.smk): it reads a table back and
    draws it; :func:`estimates` joins the figures of one rule, made one after another in one job."""
    return Estimate(rule, [Part(f"{figure}: {what}", factors, "rows", row_seconds, row_bytes),
                           Part(f"{figure}: the drawing", (), "figure", FIGURE_S)])


def cdfp_estimates(cdfp: dict) -> list[Estimate]:
    out = []
    maps = cdfp["maps"]
    th, ze = _map_factors(maps)
    m1 = (Factor("method I directions", max(1, math.ceil(360.0 / maps["method1_theta_step_deg"] - 1e-9)),
                 ("cdfp.maps.method1_theta_step_deg",)),
          Factor("method I zeniths", math.floor(maps["zenith_max_deg"] / maps["method1_zenith_step_deg"] + 1e-9) + 1,
                 ("cdfp.maps.method1_zenith_step_deg",)))
    out.append(Estimate("cdfp_margins", [Part("the method II map", (th, ze), "poses", CDFP_POSE_S, CDFP_POSE_B),
                                         Part("the method I sub-grid", m1, "poses", CDFP_METHOD1_S)]))
    out.append(_read_back("cdfp_figures_maps", "Fig. 9", "the map read back", (th, ze)))
    timing = cdfp["timing"]
    out.append(Estimate("cdfp_timings", [
        Part("the timed map", (Factor("repeats", timing["repeats"], ("cdfp.timing.repeats",)), th, ze), "poses",
             CDFP_POSE_S, CDFP_POSE_B, held=th.count * ze.count, held_what="one map"),
        Part("the timed poses (method I once, method II 200 times)",
             (Factor("repeats x poses", timing["repeats"] * len(timing["poses_deg"]), ("cdfp.timing.repeats",
                                                                                      "cdfp.timing.poses_deg")),),
             "poses", CDFP_METHOD1_S + 200 * 5e-4)]))

    fit = cdfp["fit"]
    F = "cdfp.fit"
    fit_grid = (Factor("fit directions", n_grid(fit["theta_step_deg"], 360.0, False), (f"{F}.theta_step_deg",)),
                Factor("fit zeniths", n_grid(fit["zenith_step_deg"], maps["zenith_max_deg"], True),
                       (f"{F}.zenith_step_deg", "cdfp.maps.zenith_max_deg")))
    fit_cells = fit_grid[0].count * fit_grid[1].count
    free = sum(1 for lo, hi in fit["bounds"].values() if hi > lo)
    runs = Factor("layouts x starts", len(fit["layouts"]) * len(fit["starts"]), (f"{F}.layouts", f"{F}.starts"))
    # least_squares stops after max_nfev residuals; each Jacobian costs a map per free parameter:
    # at most max_nfev (1 + free) maps, 74 of 200 on average on the shipped config
    evals = Factor("maps per run (about)", fit["max_nfev"] * (1 + free) / 2.5, (f"{F}.max_nfev", f"{F}.bounds"))
    out.append(Estimate("cdfp_geometry_fit", [
        Part("the fit's maps", (runs, evals, *fit_grid), "poses", CDFP_POSE_S, CDFP_POSE_B, held=fit_cells,
             held_what="one map of the fit grid"),
        Part("the residual maps", (th, ze), "poses", CDFP_POSE_S, CDFP_POSE_B)]))
    prof = fit["profiles"]
    pts = Factor("profile points", free * prof["points"], (f"{F}.profiles.points", f"{F}.bounds"))
    pev = Factor("maps per refit (about)", prof["max_nfev"] * free / 2.5, (f"{F}.profiles.max_nfev", f"{F}.bounds"))
    out.append(Estimate("cdfp_geometry_profiles", [Part("the profile refits", (pts, pev, *fit_grid), "poses",
                                                        CDFP_POSE_S, CDFP_POSE_B, held=fit_cells,
                                                        held_what="one map of the fit grid")]))

    aux = cdfp["auxiliary"]
    rings = Factor("SLSQP zenith rings", len(aux["slsqp"]["zeniths_deg"]), ("cdfp.auxiliary.slsqp.zeniths_deg",))
    slsqp_s = SLSQP_POSE_S * max(0.2, min(aux["slsqp"]["maxiter"], 1000) / 100)
    out.append(Estimate("cdfp_aux_margins", [
        Part("the one-branch and three-branch LP maps", (th, ze), "poses", 2 * CDFP_POSE_S + LP_POSE_S,
             LP_POSE_B + 2 * CDFP_POSE_B),
        Part("the SLSQP rings", (th, rings), "poses", slsqp_s)]))
    out.append(Estimate("cdfp_aux_timings", [
        Part("the timed one-branch and LP maps", (Factor("repeats", aux["timing_repeats"],
                                                         ("cdfp.auxiliary.timing_repeats",)), th, ze),
             "poses", CDFP_POSE_S + LP_POSE_S, LP_POSE_B, held=th.count * ze.count, held_what="one map"),
        *_wind_parts(cdfp["wind"], cdfp["wind"]["ensemble_seeds"] + 1, ("cdfp.wind.ensemble_seeds",), keep=False,
                     repeats=aux["timing_repeats"])]))
    for fig in ("Fig. 12", "Fig. 14"):
        out.append(_read_back("cdfp_figures_maps", fig, "the branch maps read back", (Factor("maps", 2), th, ze)))
    pb = aux["planar_branch"]
    out.append(Estimate("cdfp_planar_aux", [Part(
        "the segment samples", (Factor("samples", pb["samples"], ("cdfp.auxiliary.planar_branch.samples",)),),
        "rows", 2e-5, 2000.0)]))

    sw = cdfp["sweep"]
    span = abs(sw["zenith_end_deg"] - sw["zenith_start_deg"])
    per_rate = [math.floor(span / r / sw["dt_s"] + 1e-9) + 1 for r in sw["rates_deg_s"]]
    steps = Factor("time steps (all rates)", sum(per_rate), ("cdfp.sweep.dt_s", "cdfp.sweep.rates_deg_s",
                                                             "cdfp.sweep.zenith_start_deg", "cdfp.sweep.zenith_end_deg"))
    jump = Factor("jump grid zeniths", int(round(span / sw["jump_grid_deg"])) + 1, ("cdfp.sweep.jump_grid_deg",))
    out.append(Estimate("cdfp_rotation_sweep", [
        Part("the sweep", (steps,), "time steps", SWEEP_STEP_S, SWEEP_STEP_B),
        Part("the force-jump grid", (jump,), "poses", CDFP_POSE_S, CDFP_POSE_B)]))
    out.append(_read_back("cdfp_figures_simulation", "Fig. 15(a-c)", "the sweep read back", (steps, Factor("schemes", 3))))

    w = cdfp["wind"]
    out.append(Estimate("cdfp_wind", _wind_parts(w, 1, (), keep=True)))
    for fig in ("Fig. 15(d-f)", "Fig. 16"):
        # every time step is drawn: the lines' vertices cost more than the table
        out.append(_read_back("cdfp_figures_simulation", fig, "the wind run read back and drawn",
                              (_wind_steps(w)[0], Factor("schemes", 3)), WIND_DRAWN_B, WIND_DRAWN_S))
    out.append(Estimate("cdfp_wind_ensemble", _wind_parts(w, w["ensemble_seeds"], ("cdfp.wind.ensemble_seeds",),
                                                          keep=False)))
    parts = []
    for k, reading in enumerate(w["readings"]):
        r = {**w, **{key: v for key, v in reading.items() if key in w}}
        seeds, where = reading.get("seeds", w["readings_seeds"]), f"cdfp.wind.readings[{k}]"
        keys = (f"{where}.seeds",) if "seeds" in reading else ("cdfp.wind.readings_seeds",)
        for p in _wind_parts(r, seeds, keys, keep=False, where=where if "dt_s" in reading else "cdfp.wind"):
            parts.append(Part(f"reading {k} ({reading['name']}), {p.what}", p.factors, p.unit, p.seconds_per_unit,
                              p.bytes_per_unit, p.held, p.held_what))
    out.append(Estimate("cdfp_wind_readings", parts))
    return out


def _wind_steps(w: dict, where: str = "cdfp.wind") -> tuple[Factor, int]:
    n = int(round(w["duration_s"] / w["dt_s"]))
    burn = int(round(w["burn_in_s"] / w["dt_s"]))
    return Factor("time steps", n, (f"{where}.dt_s", "cdfp.wind.duration_s")), burn


def _wind_parts(w: dict, seeds: int, seed_keys: tuple, keep: bool, repeats: int = 1,
                where: str = "cdfp.wind") -> list[Part]:
    """fastcdpr.papers.cdfp.wind.simulate_wind: seeds in chunks of 25, each chunk's noise, gust and
    wrenches vectorised over (burn-in +) time; the three schemes; with
    reoptimize_branch_forces an LP per step and seed; ``keep``: the histories of every step."""
    steps, burn = _wind_steps(w, where)
    seed_f = Factor("seeds", seeds * repeats, seed_keys)
    per_step = WIND_REOPT_STEP_S if w["reoptimize_branch_forces"] else WIND_STEP_S
    chunk = min(seeds, 25) * (steps.count + burn)
    parts = [Part("the wind runs", (seed_f, steps), "seed time steps", per_step, WIND_CHUNK_B,
                  held=chunk, held_what="a chunk of at most 25 seeds' time series, burn-in included")]
    if keep:
        parts.append(Part("the kept histories and the wind table", (steps,), "time steps", WIND_KEPT_S,
                          WIND_KEPT_B + min(seeds, 25) * (1 + burn / max(steps.count, 1)) * WIND_CHUNK_B))
    return parts


# --------------------------------------------------------------------------- all rules, limits


def estimates(config: dict, robot_cables: dict[str, int] | None = None) -> list[Estimate]:
    """The estimate of every rule whose work the config sets (rules of fixed, small work are
    left out), for the ``ufm``, ``aas`` and ``cdfp`` sections present, and for the robots of
    ``robots:`` whose cable counts ``robot_cables`` gives (their files, read by the caller)."""
    out = []
    if "ufm" in config:
        out += ufm_estimates(config["ufm"], config.get("shards"))
    if "aas" in config:
        out += aas_estimates(config["aas"])
    if "cdfp" in config:
        out += cdfp_estimates(config["cdfp"])
    if config.get("uncertainty", {}).get("enabled"):
        out += uncertainty_estimates(out, config["uncertainty"])
    out += robots_estimates(config.get("robots", {}), robot_cables or {})
    return _one_per_rule(out)


def _one_per_rule(estimates: list[Estimate]) -> list[Estimate]:
    """The estimates of one rule's parts (a figure rule's figures) joined into one, in order."""
    rules: dict[str, Estimate] = {}
    for e in estimates:
        if e.rule in rules:
            rules[e.rule].parts.extend(e.parts)
        else:
            rules[e.rule] = Estimate(e.rule, list(e.parts), e.jobs, e.jobs_keys, e.base_bytes)
    return list(rules.values())


def uncertainty_estimates(studies: list[Estimate], uncertainty: dict) -> list[Estimate]:
    """The uncertainty rules (workflow/rules/uncertainty.smk): each study an inferred value feeds,
    once per value x range end, with the study's work per job."""
    geometry = ("uncertainty.cdfp_geometry.parameters",)
    runs = {"ufm_phimax": (2, ()), "ufm_tension_grid": (2, ()), "cdfp_wind": (2, ()), "cdfp_wind_ensemble": (2, ()),
            "cdfp_margins": (2 * len(uncertainty["cdfp_geometry"]["parameters"]), geometry)}
    if uncertainty["ufm_design_search"]:
        runs |= {r: (2, ("uncertainty.ufm_design_search",)) for r in ("ufm_optimize_restarts", "ufm_optimize")}
    return [Estimate(f"uncertainty_{e.rule}", e.parts, e.jobs * runs[e.rule][0], (*e.jobs_keys, *runs[e.rule][1]),
                     e.base_bytes) for e in studies if e.rule in runs]


def _value_text(config: dict, key: str) -> str:
    node = config
    try:
        for p in key_path(key):
            node = node[p]
    except (KeyError, IndexError, TypeError):
        return key
    if isinstance(node, (list, dict)) and len(str(node)) > 40:
        return f"{key} ({len(node)} entries)"
    return f"{key} = {node}"


def _lead_key(part: Part, reference: Part | None, config: dict, reference_config: dict | None) -> str | None:
    """The key of the factor that grew most against the reference config's part (else of the
    largest factor): among that factor's keys, the first whose value differs from the
    reference's."""
    def growth(k, f):
        if reference is None or k >= len(reference.factors) or reference.factors[k].count <= 0:
            return (0.0, f.count)
        return (f.count / reference.factors[k].count, f.count)

    keyed = [(growth(k, f), f) for k, f in enumerate(part.factors) if f.keys]
    if not keyed:
        return None
    factor = max(keyed, key=lambda gf: gf[0])[1]
    if reference_config is not None:
        for key in factor.keys:
            if _value_text(config, key) != _value_text(reference_config, key):
                return key
    return factor.keys[0]


def _describe(part: Part, config: dict, held: bool) -> str:
    if not part.factors:
        return part.what
    factors = " x ".join(f"{format_count(f.count)} {f.what}" for f in part.factors)
    total = part.held if held and part.held is not None else part.count
    at_once = f" ({part.held_what}: {format_count(total)} at once)" if held and part.held is not None else ""
    return f"{part.what}, {factors} = {format_count(part.count)} {part.unit}{at_once}"


def limit_errors(config: dict, reference: dict | None = None, robot_cables: dict[str, int] | None = None) -> list[str]:
    """Messages for every rule whose estimate passes ``config['limits']``, each starting with
    the key whose value grew most against ``reference`` (the shipped config; without it, the
    largest factor), then the rule, the counts with the keys that set them and the estimate;
    ``robot_cables`` as for :func:`estimates`."""
    limits = config["limits"]
    mem_limit = limits["memory_gib"] * GIB
    job_limit = limits["job_hours"] * 3600
    run_limit = limits["run_hours"] * 3600
    mine = estimates(config, robot_cables)
    ref = {e.rule: e for e in estimates(reference)} if reference is not None else {}
    errors = []

    def keys_of(*parts):
        seen = []
        for part in parts:
            for f in part.factors:
                seen += [k for k in f.keys if k not in seen]
        return ", ".join(_value_text(config, k) for k in seen)

    def ref_part(e, part):
        r = ref.get(e.rule)
        if r is None:
            return None
        return next((p for p in r.parts if p.what == part.what), None)

    total = 0.0
    for e in mine:
        total += e.seconds * e.jobs
        over_memory, over_time = e.memory_bytes > mem_limit, e.seconds > job_limit
        if not (over_memory or over_time):
            continue
        part = e.largest("memory" if over_memory else "time")
        lead = _lead_key(part, ref_part(e, part), config, reference)
        verb = "holds" if over_memory else "computes"
        found = []
        if over_memory:
            found.append(f"about {format_bytes(e.memory_bytes)} of memory at its peak > limits.memory_gib = "
                         f"{limits['memory_gib']:g}")
        if over_time:
            extra = ""
            slow = e.largest("time")
            if slow is not part:
                extra = f" (mostly {_describe(slow, config, False)})"
            found.append(f"about {format_seconds(e.seconds)} of CPU{extra} > limits.job_hours = {limits['job_hours']:g}")
        keys = keys_of(part, e.largest("time")) if over_time else keys_of(part)
        errors.append(f"{_value_text(config, lead) if lead else e.rule}: rule {e.rule} {verb} "
                      f"{_describe(part, config, over_memory)}: {' and '.join(found)} (estimated) [set by {keys}]")
    if total > run_limit and not errors:
        worst = sorted(mine, key=lambda e: e.seconds * e.jobs, reverse=True)[:3]
        def named(e):  # the keys that set its number of jobs and its largest part
            keys = list(dict.fromkeys([*e.jobs_keys, *(k for f in e.largest("time").factors for k in f.keys)]))
            return ", ".join(_value_text(config, k) for k in keys)

        top = "; ".join(f"rule {e.rule}: {e.jobs} job(s) x {format_seconds(e.seconds)} ({named(e)})" for e in worst)
        errors.append(f"limits.run_hours: all jobs together need about {format_seconds(total)} of CPU (estimated) "
                      f"> limits.run_hours = {limits['run_hours']:g}; the largest: {top}")
    return errors


def summary(config: dict) -> str:
    """A table of every estimate (rule, jobs, CPU per job, peak memory), for the curious:
    ``python -m fastcdpr.workflow.work_estimate [config.yaml ...]``."""
    lines = [f"{'rule':28s} {'jobs':>4s} {'CPU/job':>10s} {'memory':>10s}  largest part"]
    for e in estimates(config):
        part = e.largest("time")
        lines.append(f"{e.rule:28s} {e.jobs:4d} {format_seconds(e.seconds):>10s} {format_bytes(e.memory_bytes):>10s}  "
                     f"{part.what}: {format_count(part.count)} {part.unit}")
    return "\n".join(lines)


def main(argv=None) -> int:
    import sys

    import yaml

    from fastcdpr.workflow.config_files import read_config_file

    paths = (argv if argv is not None else sys.argv[1:]) or ["config/config.yaml"]
    config: dict = {}
    for p in paths:
        data = read_config_file(p).data or {}
        merge_config(config, data)
    print(summary(config))
    if "limits" in config:
        errs = limit_errors(config)
        print("\n".join(errs) if errs else f"within limits: {yaml.safe_dump(config['limits'], default_flow_style=True).strip()}")
        return 1 if errs else 0
    return 0


def robots_estimates(robots: dict, cables: dict[str, int]) -> list[Estimate]:
    """The margins of rule robots_analysis (workflow/rules/robots.smk), one job per robot of
    config ``robots:`` whose cable count ``cables[name]`` is known (its file loads): the
    grid's poses by method II (:func:`margins_estimate`, six DOF)."""
    out = []
    for name, m in cables.items():
        grid = robots[name]["grid"]
        poses = math.prod(int(grid[k][2]) for k in ("x_m", "y_m", "z_m"))
        e = margins_estimate(m, 6, poses, (f"robots.{name}.grid",), (f"robots.{name}.file",))
        out.append(Estimate(f"robots_analysis ({name})", e.parts, base_bytes=BASE_MIB * MIB + e.base_bytes))
    return out


def merge_config(base: dict, new: dict) -> None:
    """Merge the overlay ``new`` into ``base`` in place, as Snakemake merges --configfile overlays."""
    for k, v in new.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            merge_config(base[k], v)
        else:
            base[k] = v


if __name__ == "__main__":
    raise SystemExit(main())
