"""Tilt limits of a mechanism: the largest tilt phi at each azimuth theta that keeps every
constraint margin non-negative (Definition 1 and eq (14) of the ufm paper).

Mechanism-agnostic: the mechanism enters as ``margins(theta, phi) -> (..., n_constraints)``,
feasible where every margin is >= 0 (see ``fastcdpr.studies.ufm.pose_margins``).
Angles in rad.
"""

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from fastcdpr.optimize import PSOSettings, particle_swarm

Margins = Callable[[np.ndarray, np.ndarray], np.ndarray]


class TiltLimits(NamedTuple):
    """Per azimuth: the two readings of phi_max and the constraint that binds (rad, index)."""

    largest: np.ndarray  # largest feasible tilt in (0, upper]; NaN if none is feasible
    connected: np.ndarray  # end of the feasible interval that starts at phi = 0; NaN if phi = 0 is not
    binding: np.ndarray  # constraint violated just above ``largest``; -1 if feasible up to ``upper``


def _feasible(margins: Margins, theta, phi) -> np.ndarray:
    return np.all(margins(theta, phi) >= 0.0, axis=-1)


def _bisect(margins: Margins, theta, lo, hi, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """Shrink brackets [lo feasible, hi infeasible] to ``tolerance``; returns (lo, hi)."""
    steps = int(np.ceil(np.log2(max(np.max(hi - lo, initial=0.0), tolerance) / tolerance)))
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        ok = _feasible(margins, theta, mid)
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    return lo, hi


def tilt_limits(margins: Margins, azimuth, upper: float, scan_step: float, tolerance: float) -> TiltLimits:
    """Exact tilt limits at each azimuth: a scan of phi in [0, upper] with ``scan_step``, then
    bisection of every feasible/infeasible bracket to ``tolerance`` (all rad).

    Feasible islands narrower than ``scan_step`` can be missed; margins of cable robots are
    smooth in phi, so a step of a fraction of a degree resolves them."""
    if not 0 < tolerance <= scan_step <= upper:
        raise ValueError(f"need 0 < tolerance <= scan_step <= upper, got {tolerance}, {scan_step}, {upper}")
    azimuth = np.atleast_1d(np.asarray(azimuth, dtype=float))
    grid = np.linspace(0.0, upper, int(np.ceil(upper / scan_step)) + 1)
    ok = _feasible(margins, azimuth[:, None], grid[None, :])
    index = np.arange(grid.size)
    any_ok = ok.any(axis=1)

    # Largest feasible: the last feasible scan point, then bisect towards the next one.
    last = np.where(ok, index, -1).max(axis=1)
    below = grid[np.clip(last, 0, grid.size - 1)]
    above = grid[np.clip(last + 1, 0, grid.size - 1)]
    lo, hi = _bisect(margins, azimuth, below, above, tolerance)
    at_top = last == grid.size - 1
    largest = np.where(any_ok, np.where(at_top, upper, lo), np.nan)
    binding = np.argmin(margins(azimuth, hi), axis=-1)
    binding = np.where(any_ok & ~at_top, binding, -1)

    # Connected: the first infeasible scan point, bisected back towards the one before it.
    first_bad = np.where(~ok, index, grid.size).min(axis=1)
    start = grid[np.clip(first_bad - 1, 0, grid.size - 1)]
    stop = grid[np.clip(first_bad, 0, grid.size - 1)]
    lo, _ = _bisect(margins, azimuth, start, stop, tolerance)
    connected = np.where(first_bad == 0, np.nan, np.where(first_bad == grid.size, upper, lo))
    return TiltLimits(largest, connected, binding)


def tilt_limit_pso(margins: Margins, azimuth: float, upper: float, settings: PSOSettings) -> float:
    """phi_max at one azimuth by particle swarm on eq (14): minimise -phi subject to the
    margins, with a feasibility-first cost (any feasible phi beats any infeasible one)."""

    def cost(x: np.ndarray) -> np.ndarray:
        m = margins(np.full(x.shape[0], azimuth), x[:, 0])
        violation = np.sum(np.maximum(-m, 0.0), axis=-1)
        return np.where(violation > 0, np.minimum(violation, 1e12), -x[:, 0])

    result = particle_swarm(cost, np.array([0.0]), np.array([upper]), settings)
    return float(result.position[0]) if result.cost < 0 else float("nan")
