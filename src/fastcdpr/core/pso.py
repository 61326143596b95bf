"""Particle swarm optimisation (pyswarms ``GlobalBestPSO``), seeded and quiet.

pyswarms 1.3 draws from numpy's global random state and, unless told otherwise, writes a
``report.log`` into the working folder and reconfigures the root logger. ``particle_swarm``
seeds and restores that state and points pyswarms at a logging config that changes nothing.
"""

import os
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass
from importlib.resources import files
from typing import NamedTuple

import numpy as np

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
