"""Property-based tests (Hypothesis) of the tension solvers and the wrench set over random
robots whose forces span 10^-3 ... 10^9 N: balance, bounds and KKT; agreement between methods
(closed form feasible implies LP feasible; margins feasible exactly when the LP is); scaling
every force by 10^k scales the answers and changes nothing else; all-infeasible and singular
batches.

Deterministic for CI: :data:`PROFILE` derandomizes Hypothesis (the examples depend only on the
test's code) and bounds the examples; no example database is written."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fastcdpr.core.cables.straight import wrench_matrix
from fastcdpr.core.tension_distribution import closed_form, minimum_norm
from fastcdpr.core.wrench_sets import lp_feasible, margin_indices

from .test_tension_distribution import _residual

PROFILE = dict(derandomize=True, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
POSES = 6  # poses per random robot
BORDER = 1e-7  # |margin| / force scale below which two exact methods may round a pose differently


def random_robot(seed: int, m: int, k: int, ratio: float):
    """Structure matrices (POSES, 6, m), loads (POSES, 6) and bounds (m,) of a random
    spatial robot of m cables: frame points around a 10 m x 8 m frame (all 5 m up for six or
    seven cables, a suspended robot; else two in three up, one down), crossed to platform
    points on a 1 m x 0.8 m platform; a weight of 10^k N and a random external wrench of up
    to 30 % of it; t_min 1 % to 5 % of the weight, t_max ``ratio`` times it (1e12: no bound)."""
    rng = np.random.default_rng(seed)
    theta = 2 * np.pi * (np.arange(m) + rng.uniform(-0.2, 0.2, m)) / m
    upper = (np.arange(m) % 3 != 2) | (m < 8)
    frame = np.stack([5 * np.cos(theta), 4 * np.sin(theta), np.where(upper, 5.0, 0.0)], -1) + rng.uniform(-0.5, 0.5, (m, 3))
    phi = theta + np.where(np.arange(m) % 2, 1, -1) * rng.uniform(0.3, 1.0, m)
    platform = np.stack([0.5 * np.cos(phi), 0.4 * np.sin(phi), np.where(upper, 0.2, -0.2)], -1)
    position = rng.uniform([-1.0, -1.0, 1.5], [1.0, 1.0, 3.5], (POSES, 3))
    chords = frame - (position[:, None] + platform)
    A = wrench_matrix(chords / np.linalg.norm(chords, axis=-1, keepdims=True), np.broadcast_to(platform, chords.shape))
    weight = 10.0**k
    q = weight * (np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]) + rng.uniform(-0.3, 0.3, (POSES, 6)) * [1, 1, 1, 0.2, 0.2, 0.2])
    return A, q, weight * rng.uniform(0.01, 0.05, m), np.full(m, weight * ratio), weight


robots = st.tuples(st.integers(0, 2**32 - 1), st.integers(6, 9), st.integers(-3, 9),
                   st.sampled_from([3.0, 10.0, 100.0, 1e12]))  # fmt: skip


@settings(max_examples=150, **PROFILE)
@given(robots)
def test_minimum_norm_balances_stays_in_bounds_and_is_optimal(spec):
    A, q, lo, hi, weight = random_robot(*spec)
    mn = minimum_norm(A, q, lo, hi)
    ok = mn.feasible
    assert np.array_equal(mn.kkt, ok)
    t = mn.tension[ok]
    assert np.isnan(mn.tension[~ok]).all()
    assert np.all((t >= lo) & (t <= hi))
    scale = np.einsum("kij,kj->ki", np.abs(A[ok]), np.abs(t)).max(axis=-1) + np.abs(q[ok]).max(axis=-1)
    assert np.all(_residual(A[ok], t, q[ok]) <= 1e-9 * scale)
    for A_i, t_i in zip(A[ok], t):  # KKT, independently: t = A^T y + nu, nu >= 0 at t_min, <= 0 at t_max, 0 free
        size = np.abs(t_i).max()
        at_lo, at_hi = t_i <= lo + 1e-9 * size, t_i >= hi - 1e-9 * size
        free = ~(at_lo | at_hi)
        y = np.linalg.lstsq(A_i[:, free].T, t_i[free], rcond=None)[0]
        nu = t_i - A_i.T @ y
        assert np.abs(nu[free]).max(initial=0.0) <= 1e-6 * size
        assert nu[at_lo].min(initial=0.0) >= -1e-6 * size and nu[at_hi].max(initial=0.0) <= 1e-6 * size


@settings(max_examples=100, **PROFILE)
@given(robots)
def test_the_methods_agree_on_feasibility(spec):
    """Closed form feasible implies LP feasible; margins (the wrench set) feasible exactly when
    the LP is (away from the boundary, where the two round differently); minimum_norm's
    feasibility is the wrench set's."""
    A, q, lo, hi, weight = random_robot(*spec)
    cf = closed_form(A, q, lo, hi)
    mg = margin_indices(A, q, lo, hi)
    mn = minimum_norm(A, q, lo, hi)
    assert np.array_equal(mn.feasible, mg.feasible)
    for i in range(POSES):
        lp, t = lp_feasible(A[i], q[i], lo, hi)
        if cf.feasible[i]:
            assert lp
        if abs(mg.margin[i]) > BORDER * weight:
            assert lp == mg.feasible[i]
        if lp:
            assert np.all((t >= lo) & (t <= hi)) or np.allclose(np.clip(t, lo, hi), t, rtol=1e-9)


@settings(max_examples=60, **PROFILE)
@given(robots, st.integers(-3, 9))
def test_scaling_every_force_scales_the_answers_only(spec, k):
    """The same robot with every force (weight, external wrench, bounds) times 10^k: the
    same feasible poses and cables at bounds, tensions and margins times 10^k."""
    A, q, lo, hi, weight = random_robot(*spec[:2], 0, spec[3])
    f = 10.0**k
    clear = np.abs(margin_indices(A, q, lo, hi).margin) > BORDER * weight
    for solve in (closed_form, minimum_norm):
        one, scaled = solve(A, q, lo, hi), solve(A, f * q, f * lo, f * hi)
        assert np.array_equal(one.feasible[clear], scaled.feasible[clear])
        both = one.feasible & scaled.feasible & clear
        np.testing.assert_allclose(scaled.tension[both], f * one.tension[both], rtol=1e-7)
        at_bound = lambda t, lo, hi: (t <= lo * (1 + 1e-9)) | (t >= hi * (1 - 1e-9))  # noqa: E731
        assert np.array_equal(at_bound(one.tension[both], lo, hi), at_bound(scaled.tension[both], f * lo, f * hi))
    m1, mf = margin_indices(A, q, lo, hi), margin_indices(A, f * q, f * lo, f * hi)
    assert np.array_equal(m1.feasible[clear], mf.feasible[clear])
    for a, b in ((m1.fmi, mf.fmi), (m1.mmi, mf.mmi), (m1.margin, mf.margin)):
        np.testing.assert_allclose(b, f * a, rtol=1e-9, atol=1e-12 * f * weight)


@settings(max_examples=40, **PROFILE)
@given(robots)
def test_all_infeasible_and_singular_batches(spec):
    A, q, lo, hi, weight = random_robot(*spec)
    lo = np.minimum(lo, hi / 2)
    far = q * 0 + [0.0, 0.0, -1e3 * hi[0] * A.shape[-1], 0.0, 0.0, 0.0]  # pushing down harder than every cable pulls
    flat = A.copy()
    flat[:, 5] = 0.0  # no cable has a moment about z: rank 5, a flat wrench set
    for A_b, q_b in ((A, far), (flat, q * [1, 1, 1, 1, 1, 0])):
        mg = margin_indices(A_b, q_b, lo, hi)
        assert not mg.feasible.any()
        for res in (closed_form(A_b, q_b, lo, hi), minimum_norm(A_b, q_b, lo, hi)):
            assert not res.feasible.any() and np.isnan(res.tension).all()
    assert margin_indices(flat, q, lo, hi).singular.all()


@pytest.mark.parametrize("k", [-3, 0, 9])
def test_a_fixed_robot_at_three_scales(k):
    """One robot outside Hypothesis, so a failure here names the scale directly."""
    A, q, lo, hi, weight = random_robot(2, 8, k, 1e12)
    mn, mg = minimum_norm(A, q, lo, hi), margin_indices(A, q, lo, hi)
    assert np.array_equal(mn.feasible, mg.feasible) and mn.feasible.any()
    assert all(lp_feasible(A[i], q[i], lo, hi)[0] == mg.feasible[i] for i in range(POSES))
