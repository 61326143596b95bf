"""Anti-disturbance analysis of the UFM: the disturbance increment method of the ufm paper
(sec. IV.A, steps 1-5) in its coordinates X = [t_p; ZYX angles], and the exact worst case over
all disturbance directions (the core's, :mod:`fastcdpr.core.disturbance_search`).

A disturbance is Delta F = s [f; N_r m] in S with unit f and m (eqs (20)-(21)): s is the
force norm ||F_ext|| (N). A cable is slack when T_i <= 0 (Definition 3). Batched over poses
(leading axis P) and wrench directions (axis k).
"""

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fastcdpr.core import disturbance_search as search
from fastcdpr.core.disturbance_search import WorstCase
from fastcdpr.core.ties import first_minimum
from fastcdpr.papers.ufm.platform_stiffness import ElasticUFM, RestState, cable_tensions, core_poses, stiffness

SAMPLINGS = ("angles", "sphere")


def unit_vectors(rng: np.random.Generator, shape: tuple, sampling: str) -> np.ndarray:
    """Random unit vectors [sin b cos a, sin b sin a, cos b] (shape + (3,)). ``'angles'`` draws
    a in [0, 2 pi) and b in [0, pi] uniformly, as the paper's parametrisation reads;
    ``'sphere'`` draws uniformly on the sphere (cos b uniform)."""
    if sampling not in SAMPLINGS:
        raise ValueError(f"sampling must be one of {SAMPLINGS}, got {sampling!r}")
    a = rng.uniform(0.0, 2 * np.pi, shape)
    b = rng.uniform(0.0, np.pi, shape) if sampling == "angles" else np.arccos(rng.uniform(-1.0, 1.0, shape))
    return np.stack([np.sin(b) * np.cos(a), np.sin(b) * np.sin(a), np.cos(b)], axis=-1)


def wrench_directions(seeds: np.ndarray, k: int, ratio: float, sampling: str) -> np.ndarray:
    """k disturbance directions [f; N_r m] per pose (P, k, 6), one random stream per seed
    sequence in ``seeds`` (P, n_words), so a pose's set does not depend on the other poses."""
    out = np.empty((len(seeds), k, 6))
    for p, words in enumerate(seeds):
        rng = np.random.default_rng([int(w) for w in words])
        out[p, :, :3] = unit_vectors(rng, (k,), sampling)
        out[p, :, 3:] = ratio * unit_vectors(rng, (k,), sampling)
    return out


def _take(rest: RestState, index) -> RestState:
    return RestState(*(a[index] for a in rest))


class LevelOutcome(NamedTuple):
    """Per pose, what one rung of the norm ladder did (steps 2-4)."""

    slack: np.ndarray  # bool: some wrench slackened a cable within the n sub-increments
    wrench: np.ndarray  # index of the first wrench (in test order) that did; -1 if none
    step: np.ndarray  # its sub-increment j (1..n); 0 if none
    cable: np.ndarray  # the cable that went slack (0-5); -1 if none


def apply_level(model: ElasticUFM, rest: RestState, directions: np.ndarray, norms: np.ndarray, n: int) -> LevelOutcome:
    """Steps 2-4 at force norms ``norms`` (P,) N: every wrench norms * directions, divided into
    n sub-increments, each moving the pose by dX = K(X)^-1 dF with K updated each step
    (eq (22)); the first sub-increment with some T_i <= 0 (eq (19)) ends that wrench.

    Each sub-increment evaluates the cables once: the stiffness at the new pose gives both its
    tensions (the slack test of this step) and the K of the next step; K at the rest pose is
    shared by the k wrenches of a pose, and the last step needs the tensions only."""
    n_pose, k = directions.shape[:2]
    owner = np.repeat(np.arange(n_pose), k)  # pose of each (pose, wrench) pair
    k_mat = stiffness(model, rest, rest.pose, tension_gradient=False)[0][owner]
    live = np.arange(owner.size)  # the pairs not yet slack, and their state:
    sub = _take(rest, owner)
    pose = sub.pose.copy()
    increment = (directions * (norms / n)[:, None, None]).reshape(-1, 6)
    first = np.zeros(owner.size, dtype=int)
    cable = np.full(owner.size, -1)
    for j in range(1, n + 1):
        pose += np.linalg.solve(k_mat, increment[..., None])[..., 0]
        if j < n:
            k_mat, _, t = stiffness(model, sub, pose, tension_gradient=False)
        else:
            t = cable_tensions(model, sub, pose)
        slack = np.any(t <= 0.0, axis=-1)
        if slack.any():
            first[live[slack]] = j
            cable[live[slack]] = first_minimum(t[slack])
            taut = ~slack
            live, sub, pose = live[taut], _take(sub, taut), pose[taut]
            increment, k_mat = increment[taut], k_mat[taut]
            if live.size == 0:
                break
    first, cable = first.reshape(n_pose, k), cable.reshape(n_pose, k)
    hit = first > 0
    wrench = np.where(hit.any(axis=1), np.argmax(hit, axis=1), -1)
    rows = np.arange(n_pose)
    step = np.where(wrench >= 0, first[rows, wrench], 0)
    return LevelOutcome(wrench >= 0, wrench, step, np.where(wrench >= 0, cable[rows, wrench], -1))


@dataclass(frozen=True)
class Ladder:
    """Step 5's norm ladder: start, step d and a cap on the number of rungs (N)."""

    start_N: float
    step_N: float
    max_levels: int

    def norm(self, level: np.ndarray) -> np.ndarray:
        return self.start_N + self.step_N * np.asarray(level, dtype=float)


class IncrementResult(NamedTuple):
    """The paper's answer per pose: the maximum disturbance j dF and what caused it."""

    level: np.ndarray  # rung of the ladder (0 = start); -1 if none up to max_levels
    force_norm_N: np.ndarray  # ||j dF|| of the force part, N; NaN if not found
    direction: np.ndarray  # the critical wrench direction [f; N_r m] (P, 6)
    cable: np.ndarray  # the cable that went slack (0-5)


def increment_method(model: ElasticUFM, rest: RestState, directions: np.ndarray, ladder: Ladder, n: int,
                     search: str = "linear", guess_level: np.ndarray | None = None) -> IncrementResult:
    """The disturbance increment method (steps 1-5) for P poses with their wrench sets
    ``directions`` (P, k, 6). ``search='linear'`` climbs the ladder rung by rung from the
    start as the paper does; ``'bracket'`` starts at ``guess_level`` (per pose) and brackets
    then bisects the first rung with a slack cable, which gives the same rung whenever
    slackening is monotone in the norm (checked in the tests) at a fraction of the cost."""
    n_pose = directions.shape[0]
    outcomes: dict[int, LevelOutcome] = {}
    found_level = np.full(n_pose, -1)

    def run(levels: np.ndarray, poses: np.ndarray) -> np.ndarray:
        o = apply_level(model, _take(rest, poses), directions[poses], ladder.norm(levels), n)
        for p, lev, *vals in zip(poses, levels, *o):
            outcomes[(int(p), int(lev))] = LevelOutcome(*vals)
        return o.slack

    if search == "linear":
        active = np.arange(n_pose)
        for level in range(ladder.max_levels):
            if active.size == 0:
                break
            slack = run(np.full(active.size, level), active)
            found_level[active[slack]] = level
            active = active[~slack]
    elif search == "bracket":
        lo = np.full(n_pose, -1)  # highest rung known without slack (-1: below the ladder)
        hi = np.full(n_pose, ladder.max_levels)  # lowest rung known with slack
        guess = np.clip(np.asarray(guess_level, dtype=int), 0, ladder.max_levels - 1)
        slack = run(guess, np.arange(n_pose))
        hi = np.where(slack, guess, hi)
        lo = np.where(slack, lo, guess)
        stride = np.ones(n_pose, dtype=int)
        while True:  # expand each bracket away from the guess, doubling the stride
            open_up = (hi == ladder.max_levels) & (lo < ladder.max_levels - 1)
            open_down = (lo == -1) & (hi > 0)
            todo = np.flatnonzero(open_up | open_down)
            if todo.size == 0:
                break
            probe = np.where(open_up[todo], np.minimum(lo[todo] + stride[todo], ladder.max_levels - 1),
                             np.maximum(hi[todo] - stride[todo], 0))
            s = run(probe, todo)
            hi[todo] = np.where(s, np.minimum(hi[todo], probe), hi[todo])
            lo[todo] = np.where(s, lo[todo], np.maximum(lo[todo], probe))
            lo[todo] = np.where(open_down[todo] & ~s, probe, lo[todo])
            stride[todo] *= 2
        while True:  # bisect
            todo = np.flatnonzero((hi - lo > 1) & (hi < ladder.max_levels))
            if todo.size == 0:
                break
            mid = (lo[todo] + hi[todo]) // 2
            s = run(mid, todo)
            hi[todo] = np.where(s, mid, hi[todo])
            lo[todo] = np.where(s, lo[todo], mid)
        found_level = np.where(hi < ladder.max_levels, hi, -1)
    else:
        raise ValueError(f"search must be 'linear' or 'bracket', got {search!r}")

    force = np.full(n_pose, np.nan)
    direction = np.full((n_pose, 6), np.nan)
    cable = np.full(n_pose, -1)
    for p in np.flatnonzero(found_level >= 0):
        o = outcomes[(int(p), int(found_level[p]))]
        force[p] = o.step / n * ladder.norm(found_level[p])
        direction[p] = directions[p, o.wrench]
        cable[p] = o.cable
    return IncrementResult(found_level, force, direction, cable)


def worst_case(model: ElasticUFM, rest: RestState, ratio: float, iterations: int = 4) -> WorstCase:
    """Beyond the paper: the exact worst case over all directions with ||M|| = N_r ||F||
    (:func:`fastcdpr.core.disturbance_search.worst_case` on the UFM's robot, moments about the
    model's moment point)."""
    return search.worst_case(model.robot, core_poses(rest, rest.pose), rest.unstrained, ratio, iterations, model.moment_about)
