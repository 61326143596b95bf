"""eq. (16) by independent PSO restarts (rule ufm_optimize, ``ufm.optimize.restarts``): restart
0 is the configured PSO run itself, each further restart the same swarm with its own seed
derived from the configured one; the best restart (lowest cost of eq. (16), ties to the lowest
restart index) is the PSO answer. Each restart is computed on its own, so any split of the
restarts into jobs gathers to the same answer."""

from dataclasses import replace

import numpy as np
import pandas as pd

from fastcdpr.core.pso import PSOSettings
from fastcdpr.papers.ufm.study import DesignProblem, optimise_pso


def restart_seed(seed: int, restart: int) -> int:
    """The PSO seed of ``restart``: the configured ``seed`` for restart 0, else a 32-bit seed
    drawn from numpy's SeedSequence of (seed, restart), so restarts of nearby configured
    seeds do not share streams."""
    if restart == 0:
        return int(seed)
    return int(np.random.SeedSequence([int(seed), int(restart)]).generate_state(1)[0])


def run_restarts(problem: DesignProblem, settings: PSOSettings, restarts: list[int]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The PSO runs of ``restarts``: one row each (restart, seed, best cost, best parameters
    by name) and their histories (restart, iteration, best cost, best phi_Max)."""
    rows, histories = [], []
    for restart in restarts:
        seed = restart_seed(settings.seed, restart)
        position, history = optimise_pso(problem, replace(settings, seed=seed))
        rows.append({"restart": restart, "seed": seed, "cost": float(history["best_cost"].iloc[-1]),
                     **{n: float(v) for n, v in zip(problem.names, position)}})
        histories.append(history.assign(restart=restart)[["restart", *history.columns]])
    return pd.DataFrame(rows), pd.concat(histories, ignore_index=True)


def best_restart(runs: pd.DataFrame, histories: pd.DataFrame, names: list[str]) -> tuple[np.ndarray, pd.DataFrame]:
    """The parameters and history (columns as :func:`fastcdpr.papers.ufm.study.optimise_pso`'s) of
    the restart with the lowest cost, ties broken by the lowest restart index."""
    best = runs.sort_values(["cost", "restart"], kind="stable").iloc[0]
    history = histories[histories["restart"] == best["restart"]].drop(columns="restart").reset_index(drop=True)
    return best[list(names)].to_numpy(dtype=float), history
