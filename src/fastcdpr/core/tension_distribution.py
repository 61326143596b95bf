"""Tension distribution of redundant cable robots (m >= n cables), batched over poses.

Find tensions ``t_min <= t <= t_max`` with ``A t = q`` (structure matrix ``A`` (..., n, m),
state point ``q`` (..., n), the wrench the cables must supply; :mod:`fastcdpr.core.wrench_sets`
conventions). Three methods:

* :func:`closed_form`: the improved closed-form method of Pott (2014): the minimum-norm
  correction ``t = t_ref + A^+ (q - A t_ref)`` of the mean feasible tension
  ``t_ref = (t_min + t_max)/2``; while some tension is out of its bounds, the cable with the
  largest violation is fixed at that bound and the rest redistributed, until a solution is
  found or fewer than n cables are free (infeasible, or the method's limit).
* :func:`minimum_norm`: the minimum 2-norm feasible tensions (a QP), as the projection of
  0 onto {A t = q} intersected with the box (Dykstra's alternating projections), polished
  on the identified active set and checked against the KKT conditions; feasibility itself
  is decided exactly by the available wrench set.
* :func:`tension_range`: the smallest and largest feasible tension of each cable (LPs,
  HiGHS), which bracket every feasible distribution.

For m = n all three give the unique solution ``A^-1 q``.

Tolerances are the pose's own (:mod:`fastcdpr.core.balance`): a solution balances when
|A t - q| <= 1e-9 (|A| |t| + |q|), a tension is in its bounds to 1e-9 (|bound| + max |t|),
and accepted tensions are clipped into the box; so scaling every force by 10^k scales the
answers only, and a huge or infinite t_max is no bound for :func:`minimum_norm` and
:func:`tension_range`. (The closed form's reference is the mean of the bounds: with a huge
t_max its tensions are huge too, and with an infinite one it finds none.) A structure matrix
or load that is not finite makes its pose infeasible.

References: A. Pott, "An improved force distribution algorithm for over-constrained
cable-driven parallel robots", Computational Kinematics (Mechanisms and Machine Science 15),
Springer, 2014, pp. 139-146; R. L. Dykstra, "An algorithm for restricted least squares
regression", J. Amer. Statist. Assoc. 78 (1983) 837-842.
"""

from typing import NamedTuple

import numpy as np

from fastcdpr.core.balance import FEASIBILITY_TOL, balances, bound_tolerances, last_axis_max, solve_batched, within_bounds
from fastcdpr.core.wrench_sets import hyperplane_shifting, lp_solve, membership


class Distribution(NamedTuple):
    """Tensions (..., m) in N (NaN where no solution was found) and ``feasible`` (...)."""

    tension: np.ndarray
    feasible: np.ndarray


def _bounds(A, t_min, t_max):
    m = A.shape[-1]
    batch = A.shape[:-2]
    lo = np.broadcast_to(np.asarray(t_min, dtype=float), batch + (m,))
    hi = np.broadcast_to(np.asarray(t_max, dtype=float), batch + (m,))
    return lo, hi


def _accept(A, t, q, lo, hi) -> Distribution:
    """The tensions where they are within bounds and balance (clipped into the box, so a
    feasible tension never lies outside its bounds), NaN elsewhere."""
    with np.errstate(invalid="ignore", over="ignore"):
        feasible = within_bounds(t, lo, hi) & balances(A, t, q)
    return Distribution(np.where(feasible[..., None], np.clip(t, lo, hi), np.nan), feasible)


def _min_norm_update(A, free, rhs):
    """Least-norm ``x`` (..., m), zero on fixed cables, with ``A_free x = rhs``, via
    ``A_F^T (A_F A_F^T)^-1 rhs``; NaN where the free columns do not span."""
    af = A * free[..., None, :]
    y = solve_batched(af @ np.swapaxes(af, -1, -2), rhs)
    return (np.swapaxes(af, -1, -2) @ y[..., None])[..., 0]


def closed_form(A, q, t_min, t_max, max_fixed: int | None = None, chunk: int = 4096) -> Distribution:
    """Improved closed-form method (Pott 2014; see the module docstring), batched.

    ``A`` (..., n, m), ``q`` (..., n), bounds scalars or (..., m) N. At most
    ``max_fixed`` (default m - n) cables are fixed at a bound. Poses are solved in chunks
    of ``chunk`` (cache-sized temporaries), and each redistribution only for the poses
    that still violate a bound."""
    A = np.asarray(A, dtype=float)
    q = np.asarray(q, dtype=float)
    n, m = A.shape[-2:]
    lo, hi = _bounds(A, t_min, t_max)
    batch = A.shape[:-2]
    flat = [x.reshape((-1,) + x.shape[len(batch):]) for x in (A, np.broadcast_to(q, batch + (n,)), lo, hi)]
    max_fixed = m - n if max_fixed is None else max_fixed
    t = np.empty(flat[2].shape)
    with np.errstate(invalid="ignore", over="ignore"):  # infinite bounds: NaN tensions, infeasible
        for start in range(0, len(t), chunk):
            part = slice(start, start + chunk)
            t[part] = _closed_form_flat(*(x[part] for x in flat), max_fixed)
    return _accept(A, t.reshape(batch + (m,)), q, lo, hi)


def _closed_form_flat(A, q, lo, hi, max_fixed):
    ref = 0.5 * (lo + hi)
    t = ref + _min_norm_update(A, np.ones(lo.shape, bool), q - (A @ ref[..., None])[..., 0])
    tol_lo, tol_hi = bound_tolerances(t, lo, hi)  # the first solution's scale: that of every redistribution
    free = np.ones(lo.shape, dtype=bool)
    fixed_value = np.zeros(lo.shape)
    active = np.arange(len(t))
    for _ in range(max_fixed):
        over, under = t[active] - hi[active], lo[active] - t[active]
        violation = np.where(free[active], np.maximum(over, under), -np.inf)
        worst = np.argmax(violation, axis=-1)
        rows = np.arange(len(active))
        tol = np.where(over[rows, worst] > 0, tol_hi[active, worst], tol_lo[active, worst])
        bad = violation[rows, worst] > tol
        if not bad.any():
            break
        active, worst, rows = active[bad], worst[bad], rows[bad]
        fixed_value[active, worst] = np.where(over[rows, worst] > 0, hi[active, worst], lo[active, worst])
        free[active, worst] = False
        base = np.where(free[active], ref[active], fixed_value[active])
        a = A[active]
        t[active] = base + _min_norm_update(a, free[active], q[active] - (a @ base[..., None])[..., 0])
    return t


class MinimumNorm(NamedTuple):
    """:func:`minimum_norm` result: tensions (..., m) N (NaN where infeasible), ``feasible``,
    ``kkt`` (...) True where the polished solution satisfies the KKT conditions (optimal),
    and the Dykstra ``iterations`` used."""

    tension: np.ndarray
    feasible: np.ndarray
    kkt: np.ndarray
    iterations: int


def _reduced_least_norm(A, q, lo, hi, at_lo, at_hi):
    """Tensions with the cables ``at_lo`` / ``at_hi`` fixed at their bounds and the free ones
    the least-norm solution of the rest of A t = q; returns (t, multipliers y)."""
    free = ~(at_lo | at_hi)
    base = np.where(free, 0.0, np.where(at_lo, lo, hi))
    af = A * free[..., None, :]
    y = (np.linalg.pinv(af @ np.swapaxes(af, -1, -2)) @ (q - (A @ base[..., None])[..., 0])[..., None])[..., 0]
    return base + (np.swapaxes(af, -1, -2) @ y[..., None])[..., 0], y


ENUMERATION_LIMIT = 5000  # reduced solves allowed per pose for the exact fallback


def _enumerate_active_sets(A, q, lo, hi):
    """The minimum-norm feasible tensions of one pose by trying every set of at most m - n
    cables at a bound (the QP optimum has such an active set when A has full rank): the
    feasible candidate of least norm. Returns (t, kkt) or (None, False) if none is
    feasible or there are more than :data:`ENUMERATION_LIMIT` sets."""
    from itertools import combinations
    from math import comb

    n, m = A.shape
    r = m - n
    if sum(comb(m, k) * 2**k for k in range(r + 1)) > ENUMERATION_LIMIT:
        return None, False
    best, best_kkt = None, False
    for k in range(r + 1):
        for fixed in combinations(range(m), k):
            for sides in np.ndindex(*(2,) * k):
                at_lo, at_hi = np.zeros(m, bool), np.zeros(m, bool)
                for cable, side in zip(fixed, sides):
                    (at_hi if side else at_lo)[cable] = True
                if np.isinf(hi[at_hi]).any():
                    continue  # no tension at an infinite bound
                t, y = _reduced_least_norm(A, q, lo, hi, at_lo, at_hi)
                with np.errstate(over="ignore"):  # a candidate at a bound of 1e300: its squared norm is inf
                    better = best is None or t @ t < best @ best
                if within_bounds(t, lo, hi) and balances(A, t, q) and better:
                    nu, tol = t - A.T @ y, _multiplier_tol(t)
                    best, best_kkt = t, bool(np.all(nu[at_lo] >= -tol) and np.all(nu[at_hi] <= tol))
    return best, best_kkt


def _multiplier_tol(t):
    """Tolerance of the bound multipliers nu (N, as the tensions): :data:`FEASIBILITY_TOL`
    times the pose's largest tension, (...) -> (..., 1)."""
    return FEASIBILITY_TOL * last_axis_max(np.abs(t))[..., None]


def minimum_norm(A, q, t_min, t_max, max_iter: int = 20000, rtol: float = 1e-10,
                 limits: dict | None = None) -> MinimumNorm:
    """Minimum 2-norm feasible tensions (QP: min |t| s.t. A t = q, t_min <= t <= t_max).

    Poses whose state point is outside the available wrench set (exact test by hyperplane
    shifting, :func:`fastcdpr.core.wrench_sets.membership`; a structure matrix or load that is not
    finite is outside) are infeasible. On the others, Dykstra's alternating projections onto
    the affine set and the box converge to the projection of 0 onto their intersection (each
    pose until its step is below ``rtol`` times its own largest tension); the cables at a
    bound then are fixed there and the free ones get the least-norm solution of the reduced
    system, repeated as an active-set method (free cables out of bounds are fixed, fixed ones
    with a multiplier of the wrong sign freed) until the KKT conditions hold; where that
    cycles (nearly degenerate poses) every active set of at most m - n cables is tried.
    Tolerances are relative to each pose's own tensions and bounds (:func:`fastcdpr.core.balance.within_bounds`,
    :func:`fastcdpr.core.balance.balances`), so a huge or infinite t_max is no bound.
    ``kkt`` says where the KKT conditions hold (optimal). ``iterations`` is the largest
    number of sweeps any pose needed. ``limits`` are the work-size limits of the membership
    test's facets (:func:`fastcdpr.core.wrench_sets.hyperplane_shifting`; default the shipped config's)."""
    A = np.asarray(A, dtype=float)
    q = np.asarray(q, dtype=float)
    n, m = A.shape[-2:]
    lo, hi = _bounds(A, t_min, t_max)
    batch = A.shape[:-2]
    inside = membership(hyperplane_shifting(A, lo, hi, limits=limits), q).feasible.reshape(-1)
    lo_all, hi_all = lo.reshape(-1, m), hi.reshape(-1, m)
    out_t = np.full(lo_all.shape, np.nan)
    out_ok, out_kkt = np.zeros(len(lo_all), bool), np.zeros(len(lo_all), bool)
    sweeps = 0
    if inside.any():
        A, q = A.reshape(-1, n, m)[inside], np.broadcast_to(q, batch + (n,)).reshape(-1, n)[inside]
        t, out_ok[inside], out_kkt[inside], sweeps = _minimum_norm_flat(A, q, lo_all[inside], hi_all[inside],
                                                                        max_iter, rtol)
        out_t[inside] = t
    return MinimumNorm(out_t.reshape(batch + (m,)), out_ok.reshape(batch), out_kkt.reshape(batch), sweeps)


def _dykstra(A, q, lo, hi, max_iter, rtol):
    """Dykstra's alternating projections of 0 onto {A t = q} and the box, flat (k, m); each pose
    until its step is at most ``rtol`` times its largest tension. Returns (x, sweeps)."""
    proj = np.swapaxes(A, -1, -2) @ np.linalg.pinv(A @ np.swapaxes(A, -1, -2))  # A^T (A A^T)^+, (k, m, n)
    x, p = np.zeros(lo.shape), np.zeros(lo.shape)
    active = np.arange(len(x))
    sweeps = 0
    while active.size and sweeps < max_iter:
        sweeps += 1
        xa, pa = x[active], p[active]
        y = xa + (proj[active] @ (q[active] - (A[active] @ xa[..., None])[..., 0])[..., None])[..., 0]
        new = np.clip(y + pa, lo[active], hi[active])
        p[active] = y + pa - new
        x[active] = new
        if sweeps > 10:
            active = active[last_axis_max(np.abs(new - xa)) > rtol * last_axis_max(np.abs(new))]
    return x, sweeps


def _minimum_norm_flat(A, q, lo, hi, max_iter, rtol):
    """:func:`minimum_norm` of flat poses inside the wrench set: (t, feasible, kkt, sweeps)."""
    x, sweeps = _dykstra(A, q, lo, hi, max_iter, rtol)
    tol_lo, tol_hi = bound_tolerances(x, lo, hi)
    at_lo, at_hi = x <= lo + tol_lo, x >= hi - tol_hi
    for _ in range(2 * A.shape[-1]):  # active-set polish from Dykstra's guess: fix violators, free wrong-sign multipliers
        t, y_mult = _reduced_least_norm(A, q, lo, hi, at_lo, at_hi)
        tol_lo, tol_hi = bound_tolerances(t, lo, hi)
        tol = _multiplier_tol(t)
        free = ~(at_lo | at_hi)
        nu = t - (np.swapaxes(A, -1, -2) @ y_mult[..., None])[..., 0]  # t = A^T y + nu_lo - nu_hi
        below, above = free & (t < lo - tol_lo), free & (t > hi + tol_hi)
        wrong_lo, wrong_hi = at_lo & (nu < -tol), at_hi & (nu > tol)
        if not (below.any() or above.any() or wrong_lo.any() or wrong_hi.any()):
            break
        at_lo, at_hi = (at_lo & ~wrong_lo) | below, (at_hi & ~wrong_hi) | above
    ok = within_bounds(t, lo, hi) & balances(A, t, q)
    kkt = ok & np.all(np.where(at_lo, nu >= -tol, True) & np.where(at_hi, nu <= tol, True), axis=-1)
    for i in np.flatnonzero(~kkt):  # nearly degenerate poses where the active set cycled
        t_i, kkt_i = _enumerate_active_sets(A[i], q[i], lo[i], hi[i])
        if t_i is not None:
            t[i], ok[i], kkt[i] = t_i, True, kkt_i
    return np.where(ok[:, None], np.clip(t, lo, hi), np.nan), ok, kkt, sweeps


def tension_range(A, q, t_min, t_max) -> np.ndarray:
    """Smallest and largest feasible tension of every cable, (..., m, 2) N (NaN where the
    pose is infeasible): 2 m linear programs per pose (HiGHS, scaled by the pose's own
    tension scale, :func:`fastcdpr.core.wrench_sets.lp_scale`). A largest tension that no
    constraint but a huge bound (beyond HiGHS's infinity, 1e20 times that scale) limits is
    that bound."""
    A = np.asarray(A, dtype=float)
    q = np.asarray(q, dtype=float)
    n, m = A.shape[-2:]
    lo, hi = _bounds(A, t_min, t_max)
    flat_a, flat_q = A.reshape(-1, n, m), np.broadcast_to(q, A.shape[:-1]).reshape(-1, n)
    flat_lo, flat_hi = lo.reshape(-1, m), hi.reshape(-1, m)
    out = np.full((len(flat_a), m, 2), np.nan)
    for k in range(len(flat_a)):
        for i in range(m):
            for j, sign in enumerate((1.0, -1.0)):
                cost = np.zeros(m)
                cost[i] = sign
                res = lp_solve(flat_a[k], flat_q[k], flat_lo[k], flat_hi[k], cost)
                if res.status == 3 and sign < 0:  # unbounded above but for a bound HiGHS takes as infinite
                    out[k, i, j] = flat_hi[k, i]
                elif res.status == 0:
                    out[k, i, j] = res.x[i]
    return out.reshape(A.shape[:-2] + (m, 2))
