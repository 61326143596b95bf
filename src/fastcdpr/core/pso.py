"""Particle swarm optimisation (pyswarms ``GlobalBestPSO``), seeded and quiet, and independent
seeded restarts of it: restart 0 is the configured run itself, each further restart the same
swarm with its own seed derived from the configured one, and the best restart (lowest cost,
ties to the lowest restart index by :mod:`fastcdpr.core.ties`) is the answer. Each restart is
computed on its own, so any split of the restarts into jobs gathers to the same answer.

pyswarms 1.3 draws from numpy's global random state and, unless told otherwise, writes a
``report.log`` into the working folder and reconfigures the root logger. ``particle_swarm``
seeds and restores that state and points pyswarms at a logging config that changes nothing.
"""

import os
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass, replace
from importlib.resources import files
from typing import NamedTuple

import numpy as np
import pandas as pd

from fastcdpr.core.ties import first_minimum

_QUIET_LOGGING = str(files("fastcdpr") / "pyswarms_logging.yaml")


@dataclass(frozen=True)
class PSOSettings:
    """Swarm size, iterations, seed, inertia w, cognitive c1 and social c2 weights, and the
    pyswarms bound handling ('nearest', 'reflective', ...) that keeps particles in bounds."""

    n_particles: int
    iterations: int
    seed: int
    w: float
    c1: float
    c2: float
    bound_handling: str = "nearest"


RUN_COLUMNS = ("restart", "seed", "cost")  # of run_restarts' runs, before the parameters
HISTORY_COLUMNS = ("restart", "iteration", "best_cost")
BOUND_HANDLINGS = ("nearest", "random", "shrink", "reflective", "intermediate", "periodic")  # pyswarms 1.3's


class PSOResult(NamedTuple):
    cost: float
    position: np.ndarray
    history: np.ndarray  # best cost after each iteration


@contextmanager
def _seeded_quiet_pyswarms(seed: int):
    state = np.random.get_state()
    previous = os.environ.get("LOG_CFG")
    os.environ["LOG_CFG"] = _QUIET_LOGGING
    np.random.seed(seed)
    try:
        yield
    finally:
        np.random.set_state(state)
        if previous is None:
            os.environ.pop("LOG_CFG", None)
        else:
            os.environ["LOG_CFG"] = previous


def particle_swarm(
    cost: Callable[[np.ndarray], np.ndarray], lower: np.ndarray, upper: np.ndarray, settings: PSOSettings
) -> PSOResult:
    """Minimise ``cost`` (a batched function of positions (n_particles, dims)) over the box
    [lower, upper] with a global-best swarm. Same settings, same answer."""
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    with _seeded_quiet_pyswarms(settings.seed):
        from pyswarms.single import GlobalBestPSO  # its import already sets up logging

        optimizer = GlobalBestPSO(
            n_particles=settings.n_particles,
            dimensions=lower.size,
            options={"w": settings.w, "c1": settings.c1, "c2": settings.c2},
            bounds=(lower, upper),
            bh_strategy=settings.bound_handling,
        )
        best_cost, best_position = optimizer.optimize(cost, iters=settings.iterations, verbose=False)
    return PSOResult(float(best_cost), np.asarray(best_position), np.asarray(optimizer.cost_history))


def restart_seed(seed: int, restart: int) -> int:
    """The PSO seed of ``restart``: the configured ``seed`` for restart 0, else a 32-bit seed
    drawn from numpy's SeedSequence of (seed, restart), so restarts of nearby configured
    seeds do not share streams."""
    if restart == 0:
        return int(seed)
    return int(np.random.SeedSequence([int(seed), int(restart)]).generate_state(1)[0])


def run_restarts(swarm_cost: Callable[[int], Callable[[np.ndarray], np.ndarray]], lower: np.ndarray,
                 upper: np.ndarray, names, settings: PSOSettings, restarts) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The PSO runs of ``restarts`` (indices), each minimising ``swarm_cost(restart)`` (a fresh
    batched cost per run) over [lower, upper] with the seed :func:`restart_seed`: one row each
    (restart, seed, best cost, best parameters by ``names``) and their histories (restart,
    iteration, best cost after it)."""
    rows, histories = [], []
    for restart in restarts:
        seed = restart_seed(settings.seed, restart)
        result = particle_swarm(swarm_cost(restart), lower, upper, replace(settings, seed=seed))
        rows.append({"restart": restart, "seed": seed, "cost": result.cost,
                     **{n: float(v) for n, v in zip(names, result.position)}})
        histories.append(pd.DataFrame({"restart": restart, "iteration": np.arange(1, len(result.history) + 1),
                                       "best_cost": result.history}))
    return pd.DataFrame(rows), pd.concat(histories, ignore_index=True)


def best_restart(runs: pd.DataFrame, histories: pd.DataFrame) -> tuple[pd.Series, pd.DataFrame]:
    """The run (row of ``runs``) with the lowest cost, ties (:func:`fastcdpr.core.ties.first_minimum`)
    to the lowest restart index, and its history without the restart column; ``runs`` and
    ``histories`` as :func:`run_restarts`' or gathered from several calls in any order."""
    ordered = runs.sort_values("restart", kind="stable")
    best = ordered.iloc[int(first_minimum(ordered["cost"].to_numpy(float)))]
    history = histories[histories["restart"] == best["restart"]].drop(columns="restart").reset_index(drop=True)
    return best, history
