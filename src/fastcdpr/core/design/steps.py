"""A design search as steps, each one full search (restarts, polish, check) of one objective,
so that a workflow runs each step's restarts in jobs of their own: a weighted objective is one
step; a lexicographic one a step per goal, in order (step k holds the optima of the steps
before it, :func:`~fastcdpr.core.design.search.lexicographic_stage`); a Pareto sweep
(``search.pareto``) a step per epsilon, independent of each other
(:func:`~fastcdpr.core.design.pareto.epsilon_objective`). :func:`step_search` at step k, given
the earlier stages' optima, is the search :func:`~fastcdpr.core.design.search.optimise` and
:func:`~fastcdpr.core.design.pareto.pareto_front` run there, so the steps run in jobs give
their answers."""

import numpy as np
import pandas as pd

from fastcdpr.core.design.costs import reference_designs, reference_scales
from fastcdpr.core.design.pareto import epsilon_objective, weighted_only
from fastcdpr.core.design.problem import Measured, Objective, Problem
from fastcdpr.core.design.search import Search, lexicographic_stage
from fastcdpr.core.design.settings import SearchSettings


def step_count(problem: Problem, settings: SearchSettings) -> int:
    """The steps of ``problem``'s search: the epsilons of a Pareto sweep, the goals of a
    lexicographic objective, else 1 (a Pareto sweep of a lexicographic objective is refused)."""
    if settings.pareto is not None:
        weighted_only(problem.objective)
        return len(settings.pareto.epsilons)
    return len(problem.objective.goals) if problem.objective.combine == "lexicographic" else 1


def sequential(problem: Problem, settings: SearchSettings) -> bool:
    """Whether step k needs the optima of the steps before it (the stages of a lexicographic objective)."""
    return settings.pareto is None and problem.objective.combine == "lexicographic"


def step_objective(problem: Problem, settings: SearchSettings, step: int, optima, scales: dict) -> Objective:
    """The objective of step ``step``: epsilon ``step`` of the Pareto sweep, stage ``step``
    (holding the earlier stages' ``optima``), or the weighted objective itself."""
    if settings.pareto is not None:
        return epsilon_objective(problem.objective, settings.pareto, settings.pareto.epsilons[step])
    if sequential(problem, settings):
        return lexicographic_stage(problem.objective, step, list(optima), scales)
    return problem.objective


def step_search(problem: Problem, settings: SearchSettings, step: int, optima=(),
                reference: Measured | None = None) -> Search:
    """The :class:`~fastcdpr.core.design.search.Search` of step ``step`` (``optima``: the
    lexicographic stages' before it), with the scales of ``reference`` (default the
    :func:`~fastcdpr.core.design.costs.reference_designs`', as every step of one search)."""
    if not 0 <= step < step_count(problem, settings):
        raise ValueError(f"step {step}: the search has steps 0 to {step_count(problem, settings) - 1}")
    reference = problem.measure(reference_designs(problem)) if reference is None else reference
    objective = step_objective(problem, settings, step, optima, reference_scales(reference))
    return Search.of(problem, settings, objective, reference)


def chosen_step(optima: pd.DataFrame, front: pd.DataFrame) -> int:
    """The step whose polished point is the search's design: of a Pareto sweep (``front`` not
    empty), the non-dominated point best in the first objective (else the best first among
    all); otherwise the last step (a weighted search's only one, a lexicographic one's last
    stage). ``optima``: the steps' optimum tables, a ``step`` column first."""
    if front.empty:
        return int(optima["step"].max())
    ranked = front.assign(order=~front["non_dominated"].to_numpy(bool)).sort_values(["order", "first"], kind="stable")
    return int(ranked["step"].iloc[0])


def reference_table(problem: Problem) -> pd.DataFrame:
    """The reference designs (:func:`~fastcdpr.core.design.costs.reference_designs`) measured:
    a row per design, its parameters, every measure and ``broken``; the scales of every step's
    cost (:func:`reference_of` reads it back), measured once for a search split into jobs."""
    x = reference_designs(problem)
    measured = problem.measure(x)
    table = pd.DataFrame(x, columns=list(problem.names))
    for name, values in measured.values.items():
        table[name] = np.asarray(values, float)
    table["broken"] = measured.broken
    return table


def reference_of(table: pd.DataFrame, problem: Problem) -> Measured:
    """The :class:`~fastcdpr.core.design.problem.Measured` of a :func:`reference_table`."""
    measures = [c for c in table.columns if c not in (*problem.names, "broken")]
    return Measured({m: table[m].to_numpy(float) for m in measures}, table["broken"].to_numpy(str))


def with_step(table: pd.DataFrame, step: int) -> pd.DataFrame:
    """``table`` with the column ``step`` first."""
    return table.assign(step=np.int64(step))[["step", *table.columns]]
