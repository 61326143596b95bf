"""Two objectives by an epsilon-constraint sweep: at each epsilon of ``search.pareto``, the
problem's (weighted) objective is optimised with the second measure bounded by epsilon (above
to minimise it, below to maximise it); the points found are marked non-dominated or not."""

from typing import NamedTuple

import numpy as np
import pandas as pd

from fastcdpr.core.design.costs import Cost, reference_designs, reference_scales
from fastcdpr.core.design.problem import Bound, Measured, Objective, Problem
from fastcdpr.core.design.search import Search, SearchResult
from fastcdpr.core.design.settings import ParetoSettings, SearchSettings
from fastcdpr.core.ties import exceeds


class ParetoFront(NamedTuple):
    """``front``: a row per epsilon (step, epsilon, feasible, first: the objective's normalised goal
    sum, to minimise; second: the second measure; the goal measures, the parameters by name,
    check_beaten, non_dominated); ``searches``: the search at each epsilon."""

    front: pd.DataFrame
    searches: tuple[SearchResult, ...]


def weighted_only(objective: Objective) -> None:
    """Refuse a Pareto sweep of a lexicographic ``objective`` (the sweep bounds a weighted one)."""
    if objective.combine != "weighted":
        raise ValueError("search.pareto: a Pareto sweep needs a weighted objective, not a lexicographic one")


def epsilon_objective(objective: Objective, pareto: ParetoSettings, epsilon: float) -> Objective:
    """``objective`` with the second measure bounded by ``epsilon``."""
    bound = Bound(pareto.measure, upper=epsilon) if pareto.sense == "min" else Bound(pareto.measure, lower=epsilon)
    return objective._replace(bounds=tuple(objective.bounds) + (bound,))


def pareto_front(problem: Problem, settings: SearchSettings) -> ParetoFront:
    """The epsilon-constraint sweep of ``settings.pareto`` in one job (each epsilon a full
    search: restarts, polish, check), all with the scales of one reference."""
    pareto = settings.pareto
    if pareto is None:
        raise ValueError("search.pareto: missing; a Pareto sweep needs it (one search: fastcdpr.core.design.search.optimise)")
    weighted_only(problem.objective)
    reference = problem.measure(reference_designs(problem))
    searches = tuple(Search.of(problem, settings, epsilon_objective(problem.objective, pareto, e), reference).run()
                     for e in pareto.epsilons)
    front = front_table(problem, pareto, [s.optimum for s in searches], [s.check for s in searches], reference)
    return ParetoFront(front, searches)


def front_table(problem: Problem, pareto: ParetoSettings, optima: list[pd.DataFrame], checks: list[pd.DataFrame],
                reference: Measured) -> pd.DataFrame:
    """The ``front`` of :class:`ParetoFront` from the optimum and check tables of the searches
    at each epsilon of ``pareto`` (in order; ``step`` is the epsilon's index), the first
    objective scaled by ``reference``."""
    base = Cost(problem.objective, reference_scales(reference))
    goals = list(dict.fromkeys(g.measure for g in problem.objective.goals))
    rows = []
    for step, (epsilon, optimum, check) in enumerate(zip(pareto.epsilons, optima, checks)):
        point = optimum.set_index("point").loc["polished"]
        first = base.goal_sum(Measured({m: np.array([point[m]]) for m in goals}, np.array([""])))[0]
        rows.append({"step": step, "epsilon": epsilon, "feasible": bool(point["feasible"]), "first": float(first),
                     "second": float(point[pareto.measure]),
                     **{m: float(point[m]) for m in goals if m != pareto.measure},
                     **{n: float(point[n]) for n in problem.names},
                     "check_beaten": bool(check["beaten"].iloc[0])})
    front = pd.DataFrame(rows)
    sign = 1.0 if pareto.sense == "min" else -1.0
    front["non_dominated"] = non_dominated(front["first"].to_numpy(), sign * front["second"].to_numpy(),
                                           front["feasible"].to_numpy())
    return front


def non_dominated(a: np.ndarray, b: np.ndarray, eligible: np.ndarray) -> np.ndarray:
    """Mask of the eligible points (both coordinates to minimise) that no other eligible point
    dominates: none is no worse in both and better in one, by more than round-off
    (:func:`fastcdpr.core.ties.exceeds`); of points equal within round-off, all are kept."""
    keep = np.asarray(eligible, bool).copy()
    for i in np.flatnonzero(keep):
        for j in np.flatnonzero(eligible):
            no_worse = not exceeds(a[j], a[i]) and not exceeds(b[j], b[i])
            if j != i and no_worse and (exceeds(a[i], a[j]) or exceeds(b[i], b[j])):
                keep[i] = False
                break
    return keep
