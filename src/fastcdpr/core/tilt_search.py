"""Tilt limits of a mechanism: the largest tilt phi at each azimuth theta that keeps every
constraint margin non-negative (Definition 1 and eq (14) of the ufm paper).

Mechanism-agnostic: the mechanism enters as ``margins(theta, phi) -> (..., n_constraints)``,
feasible where every margin is >= 0 (see ``fastcdpr.papers.ufm.study.pose_margins``).
Angles in rad. :func:`tilt_limits` gives every azimuth's limits; :func:`lowest_tilt_limits`
only their minimum over groups of rows (a design's phi_Max, eq (15)), the same numbers from
far fewer poses.
"""

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from fastcdpr.core.pso import PSOSettings, particle_swarm
from fastcdpr.core.ties import first_minimum

Margins = Callable[[np.ndarray, np.ndarray], np.ndarray]
# What one margins call costs beyond its poses, in poses (a UFM call: about 240 us, a pose
# 1.2 us): the bisections of few rows ask for several steps per call, and the scan blocks of
# lowest_tilt_limits hold about five calls' worth of poses.
CALL_COST_POSES = 200
SEED_STRIDE = 4  # every fourth row of a group probes for its lowest row (_highest_or_above)
SCAN_BLOCK = 6  # fewest scan levels per row and call of lowest_tilt_limits (a few are wasted per row)


class TiltLimits(NamedTuple):
    """Per azimuth: the two readings of phi_max and the constraint that binds (rad, index)."""

    largest: np.ndarray  # largest feasible tilt in (0, upper]; NaN if none is feasible
    connected: np.ndarray  # end of the feasible interval that starts at phi = 0; NaN if phi = 0 is not
    binding: np.ndarray  # constraint violated just above ``largest``; -1 if feasible up to ``upper``


def _feasible(margins: Margins, theta, phi) -> np.ndarray:
    return np.all(margins(theta, phi) >= 0.0, axis=-1)


def _steps(width, tolerance: float) -> int:
    """Bisection steps that shrink brackets of ``width`` (the widest counts) to ``tolerance``."""
    return int(np.ceil(np.log2(max(np.max(width, initial=0.0), tolerance) / tolerance)))


def _bisect(margins: Margins, theta, lo, hi, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """Shrink brackets [lo feasible, hi infeasible] to ``tolerance``; returns (lo, hi)."""
    theta = np.asarray(theta)[:, None]
    return _halve(lambda phi: _feasible(margins, theta, phi), lo, hi, _steps(hi - lo, tolerance))


def _halve(feasible: Callable[[np.ndarray], np.ndarray], lo, hi, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """``steps`` bisections of the brackets [lo feasible, hi infeasible] (k,); returns (lo, hi).

    ``feasible`` takes tilts (k, j), row by row. Each call asks for the mid-points of the next
    few steps on every branch they can take (2^depth - 1 per row, the depth of the least cost
    per step with :data:`CALL_COST_POSES`), so a few rows need few calls; the steps then
    taken are those of one bisection at a time, the same numbers."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    depths = np.arange(1, 11)
    best = int(depths[np.argmin((CALL_COST_POSES + lo.size * (2.0**depths - 1)) / depths)])
    while steps > 0:
        depth = min(steps, best)
        los, his, mids = lo[:, None], hi[:, None], []
        for _ in range(depth):  # the tree of brackets: child 2i of [lo, hi] is [lo, mid], child 2i + 1 is [mid, hi]
            mid = 0.5 * (los + his)
            mids.append(mid)
            los, his = np.stack([los, mid], -1).reshape(lo.size, -1), np.stack([mid, his], -1).reshape(lo.size, -1)
        ok = np.split(feasible(np.concatenate(mids, axis=1)), np.cumsum([m.shape[1] for m in mids])[:-1], axis=1)
        node, each = np.zeros(lo.size, dtype=int), np.arange(lo.size)
        for mid, good in zip(mids, ok):
            here, yes = mid[each, node], good[each, node]
            lo, hi = np.where(yes, here, lo), np.where(yes, hi, here)
            node = 2 * node + yes
        steps -= depth
    return lo, hi


def _scan_grid(upper: float, scan_step: float, tolerance: float) -> np.ndarray:
    """The scan tilts 0..upper (rad) of :func:`tilt_limits`, after checking the settings."""
    if not 0 < tolerance <= scan_step <= upper:
        raise ValueError(f"need 0 < tolerance <= scan_step <= upper, got {tolerance}, {scan_step}, {upper}")
    return np.linspace(0.0, upper, int(np.ceil(upper / scan_step)) + 1)


def tilt_limits(margins: Margins, azimuth, upper: float, scan_step: float, tolerance: float) -> TiltLimits:
    """Exact tilt limits at each azimuth: a scan of phi in [0, upper] with ``scan_step``, then
    bisection of every feasible/infeasible bracket to ``tolerance`` (all rad).

    Feasible islands narrower than ``scan_step`` can be missed; margins of cable robots are
    smooth in phi, so a step of a fraction of a degree resolves them."""
    grid = _scan_grid(upper, scan_step, tolerance)
    azimuth = np.atleast_1d(np.asarray(azimuth, dtype=float))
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
    binding = first_minimum(margins(azimuth, hi))
    binding = np.where(any_ok & ~at_top, binding, -1)

    # Connected: the first infeasible scan point, bisected back towards the one before it.
    first_bad = np.where(~ok, index, grid.size).min(axis=1)
    start = grid[np.clip(first_bad - 1, 0, grid.size - 1)]
    stop = grid[np.clip(first_bad, 0, grid.size - 1)]
    lo, _ = _bisect(margins, azimuth, start, stop, tolerance)
    connected = np.where(first_bad == 0, np.nan, np.where(first_bad == grid.size, upper, lo))
    return TiltLimits(largest, connected, binding)


class LowestTiltLimits(NamedTuple):
    """Per group of rows: the smallest of each reading of :func:`tilt_limits` over the group
    (a row with no feasible tilt counts as 0, rad) and the first row of the smallest ``largest``."""

    largest: np.ndarray
    connected: np.ndarray  # NaN when not asked for
    row: np.ndarray  # index within the group


RowMargins = Callable[[np.ndarray, np.ndarray], np.ndarray]  # (rows (k,), phi (k,)) -> (k, n_constraints)


class _Scan:
    """Feasibility of (row, scan level) pairs, each pair evaluated once, many pairs per call."""

    def __init__(self, margins: RowMargins, grid: np.ndarray, rows: int):
        self.margins, self.grid = margins, grid
        self.known = np.zeros((rows, grid.size), dtype=bool)
        self.ok = np.zeros((rows, grid.size), dtype=bool)

    def at(self, rows: np.ndarray, levels: np.ndarray, wanted: np.ndarray) -> np.ndarray:
        """ok (k, b) at ``rows`` (k,) x ``levels`` (k, b) (in range where ``wanted``); False elsewhere."""
        rows = np.broadcast_to(rows[:, None], levels.shape)
        new = wanted & ~self.known[rows, levels]
        if new.any():
            r, lv = rows[new], levels[new]
            self.ok[r, lv] = _feasible(self.margins, r, self.grid[lv])
            self.known[r, lv] = True
        return wanted & self.ok[rows, levels]


def _highest_feasible(scan: _Scan, rows: np.ndarray, floor: np.ndarray | None = None) -> np.ndarray:
    """The highest feasible scan level of each of ``rows`` (-1: none), scanning down from the
    top, but not below level ``floor`` (per row; default 0)."""
    n = scan.grid.size
    floor = np.zeros(rows.size, dtype=int) if floor is None else np.asarray(floor)
    last, todo, top = np.full(rows.size, -1), np.arange(rows.size), n - 1
    while top >= 0 and todo.size:
        block = max(SCAN_BLOCK, 5 * CALL_COST_POSES // todo.size)
        levels = np.arange(top, max(top - block, -1), -1)[None, :].repeat(todo.size, 0)
        top -= block
        ok = scan.at(rows[todo], levels, levels >= floor[todo, None])
        hit = ok.any(axis=1)
        last[todo[hit]] = levels[hit, np.argmax(ok[hit], axis=1)]
        todo = todo[~hit & (top >= floor[todo])]
    return last


def _highest_or_above(scan: _Scan, rows: np.ndarray, per: int,
                      first: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_highest_feasible` of the rows that can hold their group's lowest level, and for
    every other row a level that shows it no lower (all the minimum needs; one or two poses
    instead of a scan from the top); returns (level, unsure). Each group's seed row,
    ``first[g]`` (-1: none) or else the first row infeasible at the lowest level at which a
    bisection over levels finds one of the group's rows infeasible (a guess at the lowest row;
    any guess gives the same numbers), is scanned from the top, giving the group's lowest L so
    far. A row feasible at max(L + 1, 1) is above it (level L + 1): no lower row found later can
    make it a candidate for the minimum or its row in :func:`lowest_tilt_limits`. With
    0 <= L < n - 1, a row infeasible at L + 1 but feasible at L is at level L or at least two
    levels higher (level L, ``unsure``: :func:`_lowest_bisected` decides, scanning from the top
    only the rows whose bisection could hold the minimum). The others are scanned from the top."""
    n, group = scan.grid.size, rows // per
    groups = np.unique(group)
    at = lambda r, lv: scan.at(r, np.asarray(lv)[:, None], np.ones((len(r), 1), dtype=bool))[:, 0]  # noqa: E731
    slot = np.full(group.max(initial=0) + 1, -1)
    slot[groups] = np.arange(groups.size)
    lo, hi = np.full(groups.size, -1), np.full(groups.size, n - 1)  # bisect the lowest level with an infeasible
    probe = np.flatnonzero(rows % per % SEED_STRIDE == 0)  # probe row: f(lo) false, f(hi) true (or hi the top)
    while np.any(hi - lo > 1):
        narrow = hi - lo > 1
        mid, open_ = (lo + hi) // 2, probe[narrow[slot[group[probe]]]]
        hit = np.zeros(groups.size, dtype=bool)
        np.logical_or.at(hit, slot[group[open_]], ~at(rows[open_], mid[slot[group[open_]]]))
        hi, lo = np.where(narrow & hit, mid, hi), np.where(narrow & ~hit, mid, lo)
    bad = np.zeros(rows.size, dtype=bool)
    bad[probe] = ~at(rows[probe], hi[slot[group[probe]]])  # evaluated already (cached)
    pick = np.full(groups.size, rows.size)
    np.minimum.at(pick, slot[group], np.where(bad, np.arange(rows.size), rows.size))
    first_row = np.full(groups.size, rows.size)
    np.minimum.at(first_row, slot[group], np.arange(rows.size))
    pick = np.where(pick < rows.size, pick, first_row)
    if first is not None:  # a caller's guess (a swarm's last azimuth; -1: none)
        hint = np.asarray(first)[group]
        given = (hint >= 0) & (group * per + hint == rows)
        pick[slot[group[given]]] = np.flatnonzero(given)
    seed = np.zeros(rows.size, dtype=bool)
    seed[pick] = True
    out = np.full(rows.size, -1)
    out[seed] = _highest_feasible(scan, rows[seed])
    lowest = np.full(groups.size, n - 1)
    np.minimum.at(lowest, slot[group[seed]], out[seed])
    others = np.flatnonzero(~seed)
    level = np.minimum(np.maximum(lowest[slot[group[others]]] + 1, 1), n - 1)
    above = at(rows[others], level)
    out[others[above]] = level[above]
    rest = others[~above]
    tied = lowest[slot[group[rest]]]
    maybe = (tied >= 0) & (tied < n - 1)
    at_tied = np.zeros(rest.size, dtype=bool)
    at_tied[maybe] = at(rows[rest[maybe]], tied[maybe])
    unsure = np.zeros(rows.size, dtype=bool)
    unsure[rest[at_tied]] = True
    out[rest[at_tied]] = tied[at_tied]
    out[rest[~at_tied]] = _highest_feasible(scan, rows[rest[~at_tied]])
    return out, unsure


def _halve_lowest(feasible: Callable[[np.ndarray], Callable], rows: np.ndarray, group: np.ndarray, lo, hi,
                  steps: int) -> np.ndarray:
    """The bisected ``lo`` of :func:`_halve` of ``rows`` (k,) where it is its group's smallest
    (``group`` (k,) labels; the rows of a group share their bracket [lo, hi]), inf elsewhere.
    While a group holds several rows, one step at a time: at a mid-point where some of a
    group's rows are infeasible, those that are feasible end at or above it and the others
    below it, so the feasible ones are dropped (the rows left share their bracket); then
    :func:`_halve` of the rows left, which a group's smallest can still be among."""
    label = np.unique(group, return_inverse=True)[1]
    lo, hi = np.array(lo, dtype=float), np.array(hi, dtype=float)
    alive = np.ones(rows.size, dtype=bool)
    while steps > 0 and np.count_nonzero(alive) > 2 * np.unique(label[alive]).size:
        idx = np.flatnonzero(alive)
        mid = 0.5 * (lo[idx] + hi[idx])
        ok = feasible(rows[idx])(mid[:, None])[:, 0]
        bad = np.zeros(label.max() + 1, dtype=bool)
        bad[label[idx[~ok]]] = True
        drop = ok & bad[label[idx]]
        alive[idx[drop]] = False
        keep, ok, mid = idx[~drop], ok[~drop], mid[~drop]
        lo[keep], hi[keep] = np.where(ok, mid, lo[keep]), np.where(ok, hi[keep], mid)
        steps -= 1
    idx = np.flatnonzero(alive)
    value = np.full(rows.size, np.inf)
    value[idx] = _halve(feasible(rows[idx]), lo[idx], hi[idx], steps)[0]
    smallest = np.full(label.max() + 1, np.inf)
    np.minimum.at(smallest, label, value)
    return np.where(value == smallest[label], value, np.inf)


def _lowest_bisected(scan: _Scan, feasible: Callable[[np.ndarray], Callable], rows: np.ndarray, per: int,
                     last: np.ndarray, unsure: np.ndarray, steps: int) -> np.ndarray:
    """The limits of the candidate ``rows`` (k,), all with a bracket at their group's level
    ``last`` (one per group; ``unsure``: at that level or at least two above it, see
    :func:`_highest_or_above`), where they can hold their group's smallest, inf elsewhere;
    each group's smallest limit and its first row are those of bisecting every row that is at
    that level. The rows left by :func:`_halve_lowest` that are unsure are scanned from the
    top down to two levels above: one feasible there is higher (dropped; its group is then
    bisected again without it), none makes it sure; a sure row is always left (the seed)."""
    grid, group = scan.grid, rows // per
    value, todo, sure = np.full(rows.size, np.inf), np.ones(rows.size, dtype=bool), ~unsure
    while todo.any():
        idx = np.flatnonzero(todo)
        low = _halve_lowest(feasible, rows[idx], group[idx], grid[last[idx]], grid[last[idx] + 1], steps)
        check = idx[np.isfinite(low) & ~sure[idx]]
        higher = _highest_feasible(scan, rows[check], last[check] + 2) >= 0
        sure[check[~higher]] = True
        todo[check[higher]] = False
        kept = np.isfinite(low) & sure[idx]
        value[idx[kept]] = low[kept]
        todo[np.isin(group, group[idx[kept]])] = False
    return value


def lowest_tilt_limits(margins: RowMargins, shape: tuple[int, int], upper: float, scan_step: float, tolerance: float,
                       connected: bool = True, below: np.ndarray | None = None,
                       first: np.ndarray | None = None) -> LowestTiltLimits:
    """For ``shape`` = (groups, rows per group) rows (e.g. designs x azimuths; ``margins``
    takes flat row indices g * rows + a): the minimum over each group's rows of
    :func:`tilt_limits`' readings (NaN read as 0) and the row of the smallest ``largest``,
    the same numbers bit for bit, with far fewer margins calls:

    * ``largest``: each row's scan runs down from ``upper`` to its highest feasible level
      (the levels above it are all infeasible, as the full scan would find), and only the
      rows whose highest level is the group's lowest are bisected (any other row's limit is
      at least one scan step higher); a seed row per group is scanned first, any other row
      feasible one level above the seed's is no lower, one feasible at the seed's level but
      not above is bisected with the group's other candidates, dropped as soon as a
      group-mate is seen below it, and scanned from the top only if it holds the minimum
      (:func:`_highest_or_above`, :func:`_lowest_bisected`);
    * ``connected``: each row's scan runs up from 0 to its first infeasible level, but not
      beyond the level above the group's lowest ``largest`` (a row feasible up to there is
      no lower than that), and only the rows with the group's first failure are bisected.

    The bisections take the step count of the full search; when that count could depend on
    the levels of the brackets (``scan_step / tolerance`` at a power of two), every row is
    scanned up to its first failure, as the full search does.

    ``below`` (groups,) rad, optional (NaN: none): a group whose row ``first[g]`` alone shows
    its minimum ``largest`` to lie below ``below[g]`` (that row's own ``largest``, searched
    first, is below it) is not searched further; its readings are NaN and its row is
    ``first[g]`` (for a caller that only needs the groups that beat a bound, as a swarm's
    personal bests)."""
    grid = _scan_grid(upper, scan_step, tolerance)
    n, (groups, per) = grid.size, shape
    rows = groups * per
    scan = _Scan(margins, grid, rows)
    steps = np.array([_steps(w, tolerance) for w in np.diff(grid)])  # per bracket level
    uniform = steps.min() == steps.max()

    def feasible(r):
        def at(phi):
            return _feasible(margins, np.repeat(r, phi.shape[1]), phi.ravel()).reshape(phi.shape)
        return at

    pruned = np.zeros(groups, dtype=bool)
    if below is not None and uniform:  # (a prune must not change the step count of the others)
        hope = np.flatnonzero(np.isfinite(below))
        r = hope * per + np.asarray(first)[hope]
        last = _highest_feasible(scan, r)
        value, inner = np.where(last == n - 1, upper, 0.0), (last >= 0) & (last < n - 1)
        if inner.any():  # that row's own limit, as the full search finds it
            value[inner] = _halve(feasible(r[inner]), grid[last[inner]], grid[last[inner] + 1], int(steps[0]))[0]
        pruned[hope] = value < below[hope]
    searched = np.flatnonzero(~pruned.repeat(per))
    last = np.full(rows, -1)  # highest feasible level, from the top down (or a level shown below it)
    unsure = np.zeros(rows, dtype=bool)  # rows at that level or two levels above (_highest_or_above)
    hinted = None if below is None else np.where(np.isfinite(below), first, -1)  # first is a guess where below is given
    if uniform:
        last[searched], unsure[searched] = _highest_or_above(scan, searched, per, hinted)
    else:
        last[searched] = _highest_feasible(scan, searched)
    lowest = last.reshape(groups, per).min(axis=1)
    candidate = last <= np.maximum(lowest, 0).repeat(per)  # the rows that can hold the minimum
    bracket = (last >= 0) & (last < n - 1)
    value = np.where(candidate, np.where(last == n - 1, upper, 0.0), np.inf)
    if (candidate & bracket).any():
        r = np.flatnonzero(candidate & bracket)
        value[r] = _lowest_bisected(scan, feasible, r, per, last[r], unsure[r], int(steps[last[bracket]].max()))
    value = value.reshape(groups, per)
    largest, row = np.where(pruned, np.nan, value.min(axis=1)), value.argmin(axis=1)
    if pruned.any():
        row[pruned] = np.asarray(first)[pruned]
    if not connected:
        return LowestTiltLimits(largest, np.full(groups, np.nan), row)

    limit = (np.minimum(lowest + 1, n - 1) if uniform else np.full(groups, n - 1)).repeat(per)
    first_bad = np.full(rows, n)  # first infeasible level, from the bottom up (n: none up to ``limit``)
    alive = searched
    bottom = 0
    while bottom < n and alive.size:
        block = max(SCAN_BLOCK, 5 * CALL_COST_POSES // alive.size)
        levels = np.arange(bottom, min(bottom + block, n))[None, :].repeat(alive.size, 0)
        bottom += block
        wanted = levels <= limit[alive, None]
        bad = wanted & ~scan.at(alive, levels, wanted)
        hit = bad.any(axis=1)
        first_bad[alive[hit]] = levels[hit, np.argmax(bad[hit], axis=1)]
        alive = alive[~hit & (levels[:, -1] < limit[alive])]
    lowest_bad = first_bad.reshape(groups, per).min(axis=1).repeat(per)
    conn = np.where(first_bad == n, upper, 0.0)
    pick = (first_bad == lowest_bad) & (first_bad > 0) & (first_bad < n)
    if pick.any():
        r = np.flatnonzero(pick)
        inner = (first_bad > 0) & (first_bad < n)
        conn[r] = _halve(feasible(r), grid[first_bad[r] - 1], grid[first_bad[r]], int(steps[first_bad[inner] - 1].max()))[0]
    conn = np.where(first_bad == lowest_bad, conn, np.inf).reshape(groups, per)
    return LowestTiltLimits(largest, np.where(pruned, np.nan, conn.min(axis=1)), row)


def tilt_limit_pso(margins: Margins, azimuth: float, upper: float, settings: PSOSettings) -> float:
    """phi_max at one azimuth by particle swarm on eq (14): minimise -phi subject to the
    margins, with a feasibility-first cost (any feasible phi beats any infeasible one)."""

    def cost(x: np.ndarray) -> np.ndarray:
        m = margins(np.full(x.shape[0], azimuth), x[:, 0])
        violation = np.sum(np.maximum(-m, 0.0), axis=-1)
        return np.where(violation > 0, np.minimum(violation, 1e12), -x[:, 0])

    result = particle_swarm(cost, np.array([0.0]), np.array([upper]), settings)
    return float(result.position[0]) if result.cost < 0 else float("nan")
