"""eq. (16), the dimensional optimisation, as a client of the core's design search: the problem
is a design-space mapping over the ufm generator (:func:`design_mapping`, the schema and content
of the shipped ``ufm_eq16.yaml``) loaded by :func:`fastcdpr.core.design.load.design_of_mapping`,
searched by :class:`fastcdpr.core.design.search.Search` (PSO restarts, polish, grid check). What
only the paper study adds: the enumeration of the active edges as an independent check
(:func:`enumerate_active_edges`), the table beside the paper's design with both readings of
phi_Max (:func:`optimum_table`), and the PSO history in degrees (:func:`with_phi_Max`)."""

from collections.abc import Mapping
from itertools import product

import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from fastcdpr.core.design.load import design_of_mapping
from fastcdpr.core.design.search import Search
from fastcdpr.core.design.settings import SearchSettings
from fastcdpr.core.ties import first_minimum
from fastcdpr.papers.ufm.mechanism import SYMMETRY_SECTOR_DEG, UFM, UFMDesign
from fastcdpr.papers.ufm.settings import Optimization, TiltSearch
from fastcdpr.papers.ufm.study import phi_Max_many, with_design

NAME = "ufm_eq16"
PHI = "phi_max_deg"  # the measures of the mapping
SUSPENSION = "suspension_margin_m"
GAP = "radius_gap_m"


def design_mapping(ufm: UFM, bounds: Mapping[str, tuple[float, float]], opt: Optimization,
                   search: TiltSearch) -> dict:
    """eq. (16) as a design-file mapping: maximise phi_Max (eq. (15), the tilt capability over
    the symmetry sector's azimuths, every ``search.azimuth_step_deg`` from 30 deg as in
    :func:`~fastcdpr.papers.ufm.study.phi_Max_many`) over ``opt.parameters`` within ``bounds``,
    subject to r - r_p >= ``opt.min_radius_gap_m`` and the suspended configuration (the fixed
    anchors D_i above every pulley centre at the tilt limit); base robot the ufm generator at
    ``ufm``; search settings those of ``opt``."""
    lo, hi = SYMMETRY_SECTOR_DEG
    step = search.azimuth_step_deg
    azimuths = len(np.arange(lo, hi + step / 2, step))
    d = ufm.design
    pso = opt.pso
    return {
        "name": NAME,
        "description": "ufm paper eq. (16) over the UFM generator",
        "robot": {"generator": "ufm",
                  "arguments": {**{n: float(getattr(d, n)) for n in UFMDesign.names()}, "mass_kg": float(ufm.mass_kg),
                                "gravity": ufm.gravity, "tension_min_N": ufm.tension_min_N,
                                "tension_max_N": ufm.tension_max_N}},
        "parameters": [{"name": n, "kind": "argument", "argument": n, "bounds": [float(v) for v in bounds[n]]}
                       for n in opt.parameters],
        "measures": {
            PHI: {"kind": "tilt_capability", "azimuth_deg": [lo, lo + (azimuths - 1) * step, azimuths],
                  "upper_deg": search.tilt_upper_deg, "scan_step_deg": search.scan_step_deg,
                  "tolerance_deg": search.tolerance_deg},
            SUSPENSION: {"kind": "suspension_margin", "frame_points": [f"D{k}" for k in range(1, 7)], "tilt": PHI},
            GAP: {"kind": "linear", "terms": {"r": 1.0, "r_p": -1.0}},
        },
        "objective": {"goals": [{"measure": PHI, "sense": "max"}]},
        "constraints": [{"measure": GAP, "lower": opt.min_radius_gap_m}, {"measure": SUSPENSION, "lower": 0.0}],
        "search": {
            "pso": {"n_particles": pso.n_particles, "iterations": pso.iterations, "seed": pso.seed, "w": pso.w,
                    "c1": pso.c1, "c2": pso.c2, "bound_handling": pso.bound_handling},
            "restarts": opt.restarts,
            "polish": {"max_evaluations": opt.polish_max_evaluations},
            "check": {"points_per_axis": opt.check_points_per_axis, "span": opt.check_span},
        },
    }


def eq16_search(ufm: UFM, bounds: Mapping[str, tuple[float, float]], opt: Optimization,
                search: TiltSearch) -> Search:
    """The core's :class:`Search` of :func:`design_mapping` (refused naming config ufm.optimize
    and the key, as a design file is)."""
    mapping = design_mapping(ufm, bounds, opt, search)
    problem = design_of_mapping(mapping, "config ufm (ufm.optimize, the eq. (16) design)")
    return Search.of(problem, SearchSettings.from_mapping(mapping["search"]))


def with_phi_Max(search: Search, history: pd.DataFrame) -> pd.DataFrame:
    """A PSO history (iteration, best_cost) of eq. (16) with its best phi_Max (deg) after each
    iteration, read back from the normalised cost (:mod:`fastcdpr.core.design.costs`: a feasible
    cost is g / (1 + |g|) with g = -(phi_Max - centre) / spread); NaN while no design was
    feasible (cost >= 1)."""
    cost = history["best_cost"].to_numpy(float)
    centre, spread = search.cost.scales[PHI]
    feasible = np.abs(cost) < 1.0
    c = np.where(feasible, cost, 0.0)
    g = c / (1.0 - np.abs(c))
    return history.assign(best_phi_Max_deg=np.where(feasible, centre - g * spread, np.nan))


def enumerate_active_edges(search: Search, min_gap: float, samples: int) -> np.ndarray:
    """Independent check of eq. (16): every box corner, and every edge on which r - r_p equals
    ``min_gap`` with the other parameters at their bounds, sampled along r (``samples``) and
    refined by a bounded 1-D search, on the cost of ``search``. Returns the best parameters."""
    names, lower, upper = list(search.problem.names), search.problem.lower, search.problem.upper
    cost_of = lambda x: search.evaluate(np.atleast_2d(x))[0].cost  # noqa: E731
    ir, irp = names.index("r"), names.index("r_p")
    others = [k for k in range(len(names)) if k not in (ir, irp)]
    r_lo = max(lower[ir], lower[irp] + min_gap)
    r_hi = min(upper[ir], upper[irp] + min_gap)

    def on_edge(corner, r):
        x = np.array(corner, dtype=float)
        x[ir], x[irp] = r, r - min_gap
        return x

    best, best_cost = None, np.inf
    for choice in product(*[(lower[k], upper[k]) for k in others]):
        corner = np.zeros(len(names))
        corner[others] = choice
        rs = np.linspace(r_lo, r_hi, samples)
        costs = cost_of(np.array([on_edge(corner, r) for r in rs]))
        k = int(np.argmin(costs))
        refined = minimize_scalar(lambda r: float(cost_of(on_edge(corner, r))[0]),
                                  bounds=(rs[max(k - 1, 0)], rs[min(k + 1, samples - 1)]), method="bounded",
                                  options={"xatol": 1e-5})
        for r, c in ((rs[k], costs[k]), (refined.x, refined.fun)):
            if c < best_cost:
                best, best_cost = on_edge(corner, r), c
    corners = np.array(list(product(*zip(lower, upper))), dtype=float)
    for x, c in zip(corners, cost_of(corners)):
        if c < best_cost:
            best, best_cost = x, c
    return best


def optimum_table(search: Search, ufm: UFM, tilt: TiltSearch, min_gap: float,
                  points: dict[str, np.ndarray]) -> pd.DataFrame:
    """One row per method (``points``: name -> parameters of ``search``'s problem): the design,
    the constraint margins and phi_Max by the search's measures, its connected reading by the
    ufm study's exact search (:func:`~fastcdpr.papers.ufm.study.phi_Max_many`), and ``best``:
    the lowest cost of the search among the methods other than 'paper' (ties to the first)."""
    names = list(search.problem.names)
    x = np.vstack([np.asarray(v, float) for v in points.values()])
    costed, measured = search.evaluate(x)
    designs = [with_design(ufm, **{n: float(v) for n, v in zip(names, row)}) for row in x]
    _, connected, _ = phi_Max_many(designs, tilt)
    frame = pd.DataFrame({"method": list(points),
                          **{n: [float(getattr(u.design, n)) for u in designs] for n in UFMDesign.names()},
                          "radius_gap_margin_m": np.asarray(measured.values[GAP], float) - min_gap,
                          "phi_Max_deg": np.asarray(measured.values[PHI], float),
                          "phi_Max_connected_deg": connected,
                          "suspension_margin_m": np.asarray(measured.values[SUSPENSION], float)})
    candidates = np.flatnonzero(frame["method"] != "paper")
    frame["best"] = frame.index == candidates[int(first_minimum(costed.cost[candidates]))]
    return frame
