"""The search of a design :class:`~fastcdpr.core.design.problem.Problem`: PSO with seeded
restarts on the cost of :mod:`fastcdpr.core.design.costs`, the best restart polished and then
checked by a grid of its neighbours (:mod:`fastcdpr.core.design.refinement`), all as tidy
tables. A restart is a function of (problem, settings, objective, restart index) alone, so
restarts split into any jobs (:meth:`Search.restarts`) gather (:func:`gather`) to the answer
of one job. A lexicographic objective is searched in stages (:func:`optimise`)."""

from collections import Counter
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pandas as pd

from fastcdpr.core import pso
from fastcdpr.core.design.columns import RESERVED, STAGE_COLUMNS, reserved_refusal
from fastcdpr.core.design.costs import Cost, Costed, reference_designs, reference_scales
from fastcdpr.core.design.problem import Bound, Goal, Measured, Objective, Problem
from fastcdpr.core.design.refinement import grid_check, polish
from fastcdpr.core.design.settings import SearchSettings

LEXICOGRAPHIC_TOLERANCE = 1e-3  # a later stage holds an earlier goal within this fraction of its spread of its optimum


class Restarts(NamedTuple):
    """PSO restarts: ``runs`` (restart, seed, cost, parameters by name), ``histories`` (restart,
    iteration, best_cost) and ``broken`` (phase 'pso', restart, reason, designs: how many
    evaluations of the restart's swarm were broken for that reason)."""

    runs: pd.DataFrame
    histories: pd.DataFrame
    broken: pd.DataFrame


class SearchResult(NamedTuple):
    """A finished search. ``optimum``: a row per point ('pso': the best restart, 'polished'),
    with cost, feasible, violation, broken (reason or ""), the parameters and every measure by
    name; ``check``: one row (points, optimum_cost, neighbour_cost, improvement, beaten, the best
    neighbour's parameters by name); ``history``: the best restart's; ``broken``: phase ('pso',
    'polish', 'check'), restart (NA outside the swarm), reason, designs; ``stages``: a row per
    lexicographic stage (stage, measure, sense, feasible, optimum, held_lower, held_upper), else empty;
    ``names``: the parameters'."""

    runs: pd.DataFrame
    histories: pd.DataFrame
    history: pd.DataFrame
    optimum: pd.DataFrame
    check: pd.DataFrame
    broken: pd.DataFrame
    stages: pd.DataFrame
    names: tuple[str, ...]

    @property
    def position(self) -> np.ndarray:
        """The polished optimum's parameters."""
        return self.optimum.set_index("point").loc["polished", list(self.names)].to_numpy(float)


@dataclass(frozen=True)
class Search:
    """One search of ``problem`` for ``cost`` (its objective, or a stage's) with ``settings``."""

    problem: Problem
    settings: SearchSettings
    cost: Cost

    @classmethod
    def of(cls, problem: Problem, settings: SearchSettings, objective: Objective | None = None,
           reference: Measured | None = None) -> "Search":
        """The search of ``objective`` (default the problem's, which must be weighted) with the
        measures' scales from ``reference`` (default: measured at :func:`reference_designs`)."""
        if not np.all(np.asarray(problem.upper) > np.asarray(problem.lower)):
            raise ValueError(f"every parameter needs upper > lower: {list(problem.names)}")
        reference = problem.measure(reference_designs(problem)) if reference is None else reference
        columns = [*problem.names, *reference.values]
        for k, name in enumerate(columns):
            if name in RESERVED:
                raise ValueError(f"{'parameter' if k < len(problem.names) else 'measure'} {reserved_refusal(name)}")
            if name in columns[:k]:
                raise ValueError(f"{name!r} names two parameters or measures (their columns would merge); rename one")
        return cls(problem, settings, Cost(problem.objective if objective is None else objective,
                                           reference_scales(reference)))

    def evaluate(self, x: np.ndarray) -> tuple[Costed, Measured]:
        """The costs and measures of positions ``x`` (n, d), in one call of ``measure``."""
        measured = self.problem.measure(np.asarray(x, float))
        return self.cost(measured), measured

    def restarts(self, indices) -> Restarts:
        """The PSO restarts ``indices`` (:func:`fastcdpr.core.pso.run_restarts`); no NaN reaches
        the swarm (a broken design costs :data:`~fastcdpr.core.design.costs.BROKEN`)."""
        reasons: dict[int, Counter] = {}

        def swarm_cost(restart: int):
            seen = reasons.setdefault(restart, Counter())

            def cost(x: np.ndarray) -> np.ndarray:
                costed, _ = self.evaluate(x)
                seen.update(costed.broken[costed.broken != ""])
                assert np.isfinite(costed.cost).all(), "a non-finite cost would reach the swarm"
                return costed.cost

            return cost

        runs, histories = pso.run_restarts(swarm_cost, self.problem.lower, self.problem.upper, self.problem.names,
                                           self.settings.pso, list(indices))
        return Restarts(runs, histories, _counted({("pso", r): reasons[r] for r in runs["restart"]}))

    def run(self) -> SearchResult:
        """All the restarts in one job, finished."""
        return self.finish(self.restarts(range(self.settings.restarts)))

    def finish(self, restarts: Restarts) -> SearchResult:
        """The best of ``restarts`` (:func:`fastcdpr.core.pso.best_restart`), polished, checked."""
        names, lower, upper = list(self.problem.names), self.problem.lower, self.problem.upper
        best, history = pso.best_restart(restarts.runs, restarts.histories)
        start = best[names].to_numpy(float)
        seen = {"polish": Counter(), "check": Counter()}

        def counted(phase: str):
            def evaluate(x: np.ndarray) -> tuple[Costed, Measured]:
                costed, measured = self.evaluate(x)
                seen[phase].update(costed.broken[costed.broken != ""])
                return costed, measured
            return evaluate

        polished = polish(counted("polish"), self.cost, lower, upper, start, self.settings.polish_max_evaluations)
        check = grid_check(lambda x: counted("check")(x)[0].cost, lower, upper, polished, self.settings.check)
        neighbour = check.pop("neighbour")
        broken = pd.concat([restarts.broken, _counted({(phase, None): c for phase, c in seen.items()})],
                           ignore_index=True)
        return SearchResult(restarts.runs, restarts.histories, history,
                            self._points({"pso": start, "polished": polished}),
                            pd.DataFrame([check | dict(zip(names, map(float, neighbour)))]),
                            broken.astype({"restart": "Int64"}),
                            _no_stages(), tuple(names))

    def _points(self, points: dict[str, np.ndarray]) -> pd.DataFrame:
        """A row per named point: cost, feasible, violation, broken, parameters, measures."""
        costed, measured = self.evaluate(np.vstack(list(points.values())))
        names = list(self.problem.names)
        table = pd.DataFrame({"point": list(points), "cost": costed.cost,
                              "feasible": costed.violation == 0,  # NaN where broken
                              "violation": costed.violation, "broken": costed.broken})
        table[names] = np.vstack(list(points.values()))
        for name, values in measured.values.items():
            table[name] = np.asarray(values, float)
        return table


def gather(parts: list[Restarts]) -> Restarts:
    """Restarts computed in several jobs as one :class:`Restarts`, by restart index."""
    def joined(tables, keys):
        return pd.concat(tables, ignore_index=True).sort_values(keys, kind="stable").reset_index(drop=True)
    return Restarts(joined([p.runs for p in parts], ["restart"]),
                    joined([p.histories for p in parts], ["restart", "iteration"]),
                    joined([p.broken for p in parts], ["restart", "reason"]))


def optimise(problem: Problem, settings: SearchSettings) -> SearchResult:
    """The search of ``problem``'s objective in one job: weighted, one :class:`Search`;
    lexicographic, one stage per goal (:func:`lexicographic_stage`), the result the last
    stage's with the ``stages`` table (:func:`stage_row`). Settings with ``pareto`` are refused
    (:func:`fastcdpr.core.design.pareto.pareto_front` sweeps them)."""
    if settings.pareto is not None:
        raise ValueError("search.pareto: optimise runs one search, not a Pareto sweep; "
                         "use fastcdpr.core.design.pareto.pareto_front")
    reference = problem.measure(reference_designs(problem))
    objective = problem.objective
    if objective.combine == "weighted":
        return Search.of(problem, settings, objective, reference).run()
    scales, rows, result = reference_scales(reference), [], None
    for k in range(len(objective.goals)):
        optima = [row["optimum"] for row in rows]
        result = Search.of(problem, settings, lexicographic_stage(objective, k, optima, scales), reference).run()
        rows.append(stage_row(objective, k, result.optimum, scales))
    return result._replace(stages=pd.DataFrame(rows))


def stage_row(objective: Objective, k: int, optimum: pd.DataFrame, scales: dict) -> dict:
    """The row of the ``stages`` table of stage ``k`` of a lexicographic ``objective`` whose
    search found ``optimum`` (a :class:`SearchResult`'s): its goal's value at the polished
    point, and the bound that holds it in the later stages. A stage whose optimum is not
    feasible is marked so; the later stages still run (they minimise the violation)."""
    goal = objective.goals[k]
    point = optimum.set_index("point").loc["polished"]
    value = float(point[goal.measure])
    held = _held(goal, value, scales)
    return {"stage": k, "measure": goal.measure, "sense": goal.sense, "feasible": bool(point["feasible"]),
            "optimum": value, "held_lower": held.lower, "held_upper": held.upper}


def lexicographic_stage(objective: Objective, k: int, optima: list[float], scales: dict) -> Objective:
    """Stage ``k`` of a lexicographic ``objective``: its goal ``k`` alone, subject to the
    objective's bounds and to each earlier goal j held within :data:`LEXICOGRAPHIC_TOLERANCE` of
    its spread of its stage optimum ``optima[j]`` (no worse than that)."""
    held = tuple(_held(goal, value, scales) for goal, value in zip(objective.goals[:k], optima))
    goal = objective.goals[k]
    return Objective((Goal(goal.measure, goal.sense),), "weighted", tuple(objective.bounds) + held)


def _held(goal: Goal, optimum: float, scales: dict) -> Bound:
    slack = LEXICOGRAPHIC_TOLERANCE * scales[goal.measure][1]
    if goal.sense == "max":
        return Bound(goal.measure, lower=optimum - slack)
    return Bound(goal.measure, upper=optimum + slack)


def _counted(counts: dict[tuple, Counter]) -> pd.DataFrame:
    rows = [{"phase": phase, "restart": restart, "reason": reason, "designs": n}
            for (phase, restart), c in counts.items() for reason, n in sorted(c.items())]
    return pd.DataFrame(rows, columns=["phase", "restart", "reason", "designs"]).astype({"designs": "int64"})


def _no_stages() -> pd.DataFrame:
    return pd.DataFrame(columns=list(STAGE_COLUMNS))
