"""The cost a search minimises: an :class:`~fastcdpr.core.design.problem.Objective` over the
:class:`~fastcdpr.core.design.problem.Measured` of a batch of designs, as one finite float per
design, in three tiers that never overlap:

- a feasible design (every bound met, inclusive): ``g / (1 + |g|)`` in (-1, 1), where ``g`` is
  the weighted goal sum ``sum_i (w_i / sum_j w_j) s_i (v_i - c_i) / d_i`` (``s_i`` +1 to
  minimise, -1 to maximise; ``c_i`` and ``d_i`` the median and the spread max - min of the
  measure over the reference designs, :func:`reference_scales`), so a weight is the worth of
  one spread of its measure over the design space; the squashing is strictly increasing, so it
  changes no comparison (which is all the swarm and the COBYLA polish use) and bounds the tier;
- an infeasible design (a bound missed): ``2 + V / (1 + V)`` in [2, 3), with ``V`` the sum over
  the bounds of the distance outside each, divided by the spread of its measure: any feasible
  design beats any infeasible one, and among infeasible ones less violation is better;
- a broken design (``broken`` not "", or a measure the objective needs not finite): ``BROKEN``,
  the worst, its reason kept for counting.

A lexicographic objective is not a cost: it is optimised in stages (:mod:`fastcdpr.core.design.search`).
"""

from typing import NamedTuple

import numpy as np
from scipy.stats import qmc

from fastcdpr.core.design.problem import Measured, Objective, Problem

REFERENCE_DESIGNS = 64  # the designs (the first of a Halton sequence over the box) that set the scales
BROKEN = 4.0  # the cost of a broken design, above the infeasible tier [2, 3)


class Costed(NamedTuple):
    """The costs (n,) of n designs, their bound violation V (n,) (0 where feasible, NaN where
    broken) and why each is broken (n,) str ("" for a sound design)."""

    cost: np.ndarray
    violation: np.ndarray
    broken: np.ndarray


def reference_designs(problem: Problem) -> np.ndarray:
    """The :data:`REFERENCE_DESIGNS` positions (n, d) that set the measures' scales: an
    unscrambled Halton sequence over the box, the same for every job and seed."""
    unit = qmc.Halton(d=len(problem.names), scramble=False).random(REFERENCE_DESIGNS)
    return problem.lower + unit * (problem.upper - problem.lower)


def reference_scales(measured: Measured) -> dict[str, tuple[float, float]]:
    """Per measure, (median, spread = max - min) over the sound reference designs whose value is
    finite; (0, 1) where fewer than two such values or no spread (the measure's own unit)."""
    sound = np.asarray(measured.broken) == ""
    scales = {}
    for name, values in measured.values.items():
        v = np.asarray(values, float)[sound]
        v = v[np.isfinite(v)]
        spread = float(v.max() - v.min()) if v.size >= 2 else 0.0
        scales[name] = (float(np.median(v)), spread) if spread > 0 else (0.0, 1.0)
    return scales


class Cost:
    """The costs of an ``objective`` (weighted) with the measures' ``scales``
    (:func:`reference_scales`), as the module describes."""

    def __init__(self, objective: Objective, scales: dict[str, tuple[float, float]]):
        if objective.combine != "weighted":
            raise ValueError(f"a {objective.combine} objective is optimised in stages, not by one cost")
        if not objective.goals or sum(g.weight for g in objective.goals) <= 0:
            raise ValueError("an objective needs at least one goal and a positive sum of weights")
        self.objective = objective
        named = [g.measure for g in objective.goals] + [b.measure for b in objective.bounds]
        self.measures = tuple(dict.fromkeys(named))
        missing = [m for m in self.measures if m not in scales]
        if missing:
            raise ValueError(f"no scale for measure {missing[0]!r}: the problem does not measure it")
        self.scales = scales

    def goal_sum(self, measured: Measured) -> np.ndarray:
        """g (n,): the normalised weighted goal sum (NaN where a goal's measure is not finite)."""
        total = sum(g.weight for g in self.objective.goals)
        g = 0.0
        for goal in self.objective.goals:
            centre, spread = self.scales[goal.measure]
            sign = 1.0 if goal.sense == "min" else -1.0
            g = g + goal.weight / total * sign * (self._values(measured, goal.measure) - centre) / spread
        return np.asarray(g, float)

    def violation(self, measured: Measured) -> np.ndarray:
        """V (n,): the bound violations, each over its measure's spread."""
        v = np.zeros(len(measured.broken))
        for bound in self.objective.bounds:
            value = self._values(measured, bound.measure)
            outside = np.maximum(bound.lower - value, 0.0) + np.maximum(value - bound.upper, 0.0)
            v = v + outside / self.scales[bound.measure][1]
        return v

    def margins(self, measured: Measured) -> np.ndarray:
        """(n, k): each finite side of each bound, how far inside it each design is, over the
        measure's spread (negative outside): the constraints of a constrained local search."""
        sides = []
        for bound in self.objective.bounds:
            value, spread = self._values(measured, bound.measure), self.scales[bound.measure][1]
            sides += [(value - bound.lower) / spread] if np.isfinite(bound.lower) else []
            sides += [(bound.upper - value) / spread] if np.isfinite(bound.upper) else []
        return np.stack(sides, axis=1) if sides else np.zeros((len(measured.broken), 0))

    def __call__(self, measured: Measured) -> Costed:
        broken = np.asarray(measured.broken, dtype=object).copy()
        for name in self.measures:
            bad = (broken == "") & ~np.isfinite(self._values(measured, name))
            broken[bad] = f"{name} is not finite"
        sound = broken == ""
        with np.errstate(invalid="ignore"):
            g, v = self.goal_sum(measured), self.violation(measured)
            cost = np.where(v > 0, 2.0 + v / (1.0 + v), g / (1.0 + np.abs(g)))
        cost = np.where(sound, cost, BROKEN)
        assert np.isfinite(cost).all(), "a cost is not finite"
        return Costed(cost, np.where(sound, v, np.nan), broken.astype(str))

    @staticmethod
    def _values(measured: Measured, name: str) -> np.ndarray:
        if name not in measured.values:
            raise ValueError(f"the problem did not measure {name!r}")
        return np.asarray(measured.values[name], float)
