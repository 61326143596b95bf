"""The objective map of a design beside another: each parameter swept over its bounds with the
others held at the design, every measure and the cost at each value, in one batched call. It is
generic (any design file, any measure): a design space's map (the map over the task's poses is
:mod:`fastcdpr.core.design.pose_maps`)."""

import numpy as np
import pandas as pd

from fastcdpr.core.design.search import Search

SWEEP_POINTS = 21  # values of each parameter across its bounds


def parameter_sweeps(search: Search, designs: dict[str, np.ndarray], points: int = SWEEP_POINTS) -> pd.DataFrame:
    """A row per (design, parameter, value): ``design`` (a name of ``designs``, e.g. 'initial',
    'optimised'), ``parameter``, ``value``, ``at_design`` (the value is the design's own), cost,
    broken, and every measure; each parameter takes ``points`` values over its bounds and then
    the design's own (its own row even where it equals a grid value, so that the rows never
    depend on round-off: a design on a bound gives ``points`` + 1 rows like any other), the
    others held at the design's."""
    problem, rows, xs = search.problem, [], []
    for design, position in designs.items():
        position = np.asarray(position, float).ravel()
        for k, name in enumerate(problem.names):
            values = np.append(np.linspace(problem.lower[k], problem.upper[k], points), position[k])
            x = np.repeat(position[None, :], len(values), axis=0)
            x[:, k] = values
            xs.append(x)
            rows += [{"design": design, "parameter": name, "value": float(v), "at_design": j == points}
                     for j, v in enumerate(values)]
    costed, measured = search.evaluate(np.vstack(xs))
    table = pd.DataFrame(rows)
    table["cost"], table["broken"] = costed.cost, costed.broken
    for name, values in measured.values.items():
        table[name] = np.asarray(values, float)
    return table
