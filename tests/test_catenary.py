"""Elastic catenary of aas eqs (8)-(16): closed form, Jacobian, inverse problem."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import root

from fastcdpr.core.cables.catenary import (
    ConvergenceError,
    catenary_end_point,
    catenary_end_point_and_jacobian,
    catenary_jacobian,
    catenary_plane_end_point_and_jacobian,
    catenary_plane_partials,
    catenary_tensions,
    solve_catenary_force,
    solve_catenary_plane,
)

EA = 1.6e11 * 1.541e-4  # aas Table 1, N
RHO = 11.718  # kg/m
G = -9.8  # m/s^2, z up

# lower-end forces (N) and unstrained lengths (m): taut FAST-like, slack, a cable whose
# lowest point lies inside the span (F_z > 0 > F_z + rho g s), a vertical one, a flat one
CASES = [
    ((-1.0e5, -5.0e4, -1.2e5), 330.0),
    ((-3.0e4, 2.0e3, -1.0e3), 400.0),
    ((-3.0e4, 2.0e3, 2.0e4), 400.0),
    ((0.0, 0.0, -1.0e5), 100.0),
    ((-3.0e4, 0.0, -8.0e3), 200.0),
    ((-1.0e3, 0.0, 5.0e4), 100.0),
]


def _ode_end_point(force, s0, ea=EA, rho=RHO, g=G):
    """Independent reference: integrate eqs (8)-(10) from s = 0 to s0."""
    fx, fy, fz = force

    def rhs(s, _):
        t = np.sqrt(fx**2 + fy**2 + (fz + rho * g * s) ** 2)
        k = 1.0 / ea + 1.0 / t
        return [-fx * k, -fy * k, -(fz + rho * g * s) * k]

    return solve_ivp(rhs, (0.0, s0), [0.0, 0.0, 0.0], rtol=1e-12, atol=1e-12, method="DOP853").y[:, -1]


@pytest.mark.parametrize("force,s0", CASES)
def test_closed_form_matches_integrated_ode(force, s0):
    # the ODE solution is accurate to ~1e-11 m on spans of a few hundred metres
    np.testing.assert_allclose(catenary_end_point(np.array(force), s0, EA, RHO, G), _ode_end_point(force, s0), atol=1e-9)


def test_straight_cable_limit():
    rng = np.random.default_rng(3)
    f = rng.normal(size=(50, 3)) * 1e5
    s = rng.uniform(10.0, 400.0, 50)
    straight = -f * (s / EA + s / np.linalg.norm(f, axis=-1))[:, None]
    # rho = 0 exactly: the elastic straight cable, to round-off
    np.testing.assert_allclose(catenary_end_point(f, s, EA, 0.0, G), straight, rtol=1e-13, atol=1e-12)
    # rho -> 0: the deviation vanishes linearly in rho (|dZ| ~ |rho g| s^2 / (2 |F|) <~ 1e-5 m)
    dev6 = np.abs(catenary_end_point(f, s, EA, 1e-6, G) - straight)
    dev5 = np.abs(catenary_end_point(f, s, EA, 1e-5, G) - straight)
    bound = np.abs(1e-6 * G) * s[:, None] ** 2 / np.linalg.norm(f, axis=-1)[:, None]
    assert (dev6 <= bound).all()
    np.testing.assert_allclose(dev6[:, 2] / dev5[:, 2], 0.1, rtol=1e-3)
    # Jacobian of the straight cable: d/dF[-F s (1/EA + 1/|F|)] = -s (I/EA + I/|F| - F F^T/|F|^3)
    jac = catenary_jacobian(f, s, EA, 0.0, G)
    n = np.linalg.norm(f, axis=-1)[:, None, None]
    ref = -s[:, None, None] * (np.eye(3) / EA + np.eye(3) / n - f[:, :, None] * f[:, None, :] / n**3)
    np.testing.assert_allclose(jac[..., :3], ref, rtol=1e-12, atol=1e-20)


def test_jacobian_matches_finite_differences():
    rng = np.random.default_rng(4)
    f = np.array([c[0] for c in CASES] + list(rng.normal(size=(20, 3)) * 1e5))
    s = np.array([c[1] for c in CASES] + list(rng.uniform(50.0, 400.0, 20)))
    x = np.concatenate([f, s[:, None]], axis=1)
    jac = catenary_jacobian(f, s, EA, RHO, G)
    num = np.empty_like(jac)
    for j in range(4):
        h = 1e-5 * np.maximum(np.abs(x[:, j]), 1.0)
        xp, xm = x.copy(), x.copy()
        xp[:, j] += h
        xm[:, j] -= h
        num[..., j] = (catenary_end_point(xp[:, :3], xp[:, 3], EA, RHO, G) - catenary_end_point(xm[:, :3], xm[:, 3], EA, RHO, G)) / (2 * h[:, None])
    # central differences with h = 1e-5 |x| err ~ 1e-10 relative; compare column-wise
    scale = np.abs(jac).max(axis=-2, keepdims=True)
    assert (np.abs(jac - num) / scale).max() < 1e-7
    # the force block is a compliance matrix: symmetric (Maxwell-Betti)
    np.testing.assert_allclose(jac[..., :3], np.swapaxes(jac[..., :3], -1, -2), rtol=1e-12, atol=1e-18)
    point, jac2 = catenary_end_point_and_jacobian(f, s, EA, RHO, G)
    np.testing.assert_array_equal(jac, jac2)
    np.testing.assert_array_equal(point, catenary_end_point(f, s, EA, RHO, G))


def test_inverse_round_trip_batched():
    rng = np.random.default_rng(5)
    p = rng.uniform([-300.0, -300.0, 100.0], [300.0, 300.0, 270.0], (4, 250, 3))
    k = np.linalg.norm(p, axis=-1)
    s = k * rng.uniform(0.95, 1.05, k.shape)
    sol = solve_catenary_force(p, s, EA, RHO, G, tol=1e-10)
    assert sol.force.shape == (4, 250, 3) and sol.converged.all()
    assert np.abs(catenary_end_point(sol.force, s, EA, RHO, G) - p).max() < 1e-10
    assert sol.iterations.max() <= 10


@pytest.mark.parametrize("factor", [0.95, 0.99, 1.0, 1.01, 1.05])
def test_inverse_matches_scipy_root(factor):
    p = np.array([-250.0, 120.0, 150.0])
    s0 = factor * np.linalg.norm(p)
    ours = solve_catenary_force(p, s0, EA, RHO, G, tol=1e-11).force
    scale = 1e5
    ref = root(
        lambda x: catenary_end_point(x * scale, s0, EA, RHO, G) - p,
        np.array([250.0, -120.0, -100.0]) / np.linalg.norm([250, 120, 100]),
        method="hybr",
        options={"xtol": 1e-12},
    )
    assert ref.success
    np.testing.assert_allclose(ours, ref.x * scale, rtol=1e-8)


def test_in_plane_solve_equals_the_three_unknown_solve():
    """Two unknowns (F_l, F_z) in the chord's vertical plane against the 3-D Newton and the
    closed form; slack, taut and sagging cables."""
    rng = np.random.default_rng(7)
    p = rng.uniform([-300.0, -300.0, 50.0], [300.0, 300.0, 270.0], (300, 3))
    s = np.linalg.norm(p, axis=-1) * rng.uniform(0.95, 1.05, 300)
    lh = np.hypot(p[:, 0], p[:, 1])
    plane = solve_catenary_plane(lh, p[:, 2], s, EA, RHO, G, tol=1e-10)
    full = solve_catenary_force(p, s, EA, RHO, G, tol=1e-10).force
    assert plane.converged.all() and (plane.force[:, 0] > 0).all()
    np.testing.assert_allclose(plane.force[:, 0], np.hypot(full[:, 0], full[:, 1]), rtol=1e-9)
    np.testing.assert_allclose(plane.force[:, 1], full[:, 2], rtol=1e-9, atol=1e-6)
    f3 = np.stack([-p[:, 0] / lh * plane.force[:, 0], -p[:, 1] / lh * plane.force[:, 0], plane.force[:, 1]], -1)
    assert np.abs(catenary_end_point(f3, s, EA, RHO, G) - p).max() < 1e-10


def test_in_plane_jacobian_is_the_restricted_3d_jacobian():
    fl, fz, s = 8.0e4, -6.0e4, 320.0
    _, jac = catenary_plane_end_point_and_jacobian(fl, fz, s, EA, RHO, G)
    h = np.array([1.0, 1.0, 1e-3]) * 1e-3 * np.array([fl, abs(fz), s])
    for k in range(3):
        up, down = np.array([fl, fz, s]), np.array([fl, fz, s])
        up[k] += h[k]
        down[k] -= h[k]
        diff = (catenary_plane_end_point_and_jacobian(*up[:2], up[2], EA, RHO, G)[0]
                - catenary_plane_end_point_and_jacobian(*down[:2], down[2], EA, RHO, G)[0]) / (2 * h[k])
        np.testing.assert_allclose(jac[:, k], diff, rtol=1e-6, atol=1e-12)


def test_a_batch_equals_its_elements_one_by_one():
    """The branch tests run once per batch: a batch mixing cables whose lowest point lies
    beyond either end (q of either sign), cables with F_z crossing zero (the asinh branch)
    and weightless or almost weightless ones (|q|, |Delta| below the series thresholds) gives
    each cable the bits it gets alone, in 3-D and in the plane."""
    f = np.array([c[0] for c in CASES[:3] + CASES[4:]] + [(-2.0e4, 1.0e4, -3.0e4)] * 2)
    s = np.array([c[1] for c in CASES[:3] + CASES[4:]] + [150.0] * 2)
    rho = np.array([RHO] * (len(f) - 2) + [1e-12, 0.0])
    point, jac = catenary_end_point_and_jacobian(f, s, EA, rho, G)
    fl = np.hypot(f[:, 0], f[:, 1])
    plane = catenary_plane_partials(fl, f[:, 2], s, EA, rho, G)
    for i in range(len(f)):
        p_i, j_i = catenary_end_point_and_jacobian(f[i], s[i], EA, rho[i], G)
        assert np.isfinite(p_i).all() and np.isfinite(j_i).all()
        np.testing.assert_array_equal(point[i], p_i)
        np.testing.assert_array_equal(jac[i], j_i)
        for whole, alone in zip(plane, catenary_plane_partials(fl[i], f[i, 2], s[i], EA, rho[i], G)):
            np.testing.assert_array_equal(whole[i], alone)


def test_in_plane_partials_broadcast_their_arguments():
    """F_l, F_z, s and EA of different shapes broadcast as numpy does (the arithmetic runs
    in place on arrays of the whole batch)."""
    fl, fz = np.array([4.0e4, 8.0e4]), np.array([[-6.0e4], [-1.0e4], [2.0e3]])
    s, ea = 320.0, np.array([[[EA]], [[2.0 * EA]]])
    partials = catenary_plane_partials(fl, fz, s, ea, RHO, G)
    for k in np.ndindex(2, 3, 2):
        alone = catenary_plane_partials(fl[k[2]], fz[k[1], 0], s, ea[k[0], 0, 0], RHO, G)
        assert all(np.shape(v) == (2, 3, 2) for v in partials)
        np.testing.assert_array_equal([v[k] for v in partials], alone)


def test_tensions_are_end_force_magnitudes():
    f = np.array([-1.0e5, -5.0e4, -1.2e5])
    t0, t1 = catenary_tensions(f, 330.0, RHO, G)
    assert t0 == pytest.approx(np.linalg.norm(f), rel=1e-15)
    # vertical balance of the whole cable: upper-end force = -(F + weight)
    assert t1 == pytest.approx(np.linalg.norm(f + [0.0, 0.0, RHO * G * 330.0]), rel=1e-15)


def test_non_convergence_is_reported_with_indices():
    p = np.array([[-250.0, 120.0, 150.0], [-250.0, 120.0, 150.0]])
    s = np.array([1.0, 1.2]) * np.linalg.norm(p, axis=-1)
    exact = solve_catenary_force(p, s, EA, RHO, G).force
    start = np.array([exact[0], [1.0e3, 0.0, 0.0]])  # pose 0 starts at its solution
    with pytest.raises(ConvergenceError) as err:
        solve_catenary_force(p, s, EA, RHO, G, initial_force=start, max_iter=1)
    assert err.value.indices == [(1,)]
    assert "[(1,)]" in str(err.value)
    sol = solve_catenary_force(p, s, EA, RHO, G, initial_force=start, max_iter=1, raise_on_failure=False)
    np.testing.assert_array_equal(sol.converged, [True, False])


def test_per_cable_ea_and_density_through_backtracking_equal_one_cable_at_a_time():
    # a poor start makes the Newton steps backtrack on part of the batch, whose columns then
    # carry their own EA and density
    rng = np.random.default_rng(8)
    p = rng.uniform([-300.0, -300.0, 100.0], [300.0, 300.0, 270.0], (30, 3))
    s = np.linalg.norm(p, axis=-1) * rng.uniform(0.99, 1.03, 30)
    ea, rho = EA * rng.uniform(0.5, 2.0, 30), RHO * rng.uniform(0.5, 2.0, 30)
    start = np.tile([-1.0e3, 0.0, 1.0e5], (30, 1))
    batch = solve_catenary_force(p, s, ea, rho, G, initial_force=start, tol=1e-10)
    assert batch.converged.all() and batch.iterations.max() > 3
    for i in range(30):
        one = solve_catenary_force(p[i], s[i], ea[i], rho[i], G, initial_force=start[i], tol=1e-10)
        np.testing.assert_allclose(batch.force[i], one.force, rtol=1e-12, atol=1e-6)
    assert np.abs(catenary_end_point(batch.force, s, ea, rho, G) - p).max() < 1e-10


def test_a_singular_step_matrix_gives_nan_for_its_pose_only():
    from fastcdpr.core.cables.catenary import solve_batch_last

    rng = np.random.default_rng(9)
    m, b = rng.standard_normal((6, 6, 5)), rng.standard_normal((6, 5))
    m[:, :, 2] = 0.0
    x = solve_batch_last(m, b)
    assert np.isnan(x[:, 2]).all()
    keep = [0, 1, 3, 4]
    np.testing.assert_array_equal(x[:, keep], np.linalg.solve(m[:, :, keep].transpose(2, 0, 1), b[:, keep].T[..., None])[..., 0].T)


def test_a_level_span_is_symmetric():
    """Z = 0 (both ends at one height): each end carries half the cable weight, from the
    start force on (whose F_z = -H Z / L_h - w s / 2 must not divide by Z), in 3-D and in the
    cable's plane alike; the horizontal force is the same as the plane solve's."""
    from fastcdpr.core.cables.catenary import catenary_initial_force

    s = np.array([305.0, 320.0, 400.0])
    end = np.array([[300.0, 0.0, 0.0], [180.0, 240.0, 0.0], [0.0, 300.0, 0.0]])
    w = RHO * G
    start = catenary_initial_force(end, s, EA, RHO, G)
    assert np.isfinite(start).all()
    np.testing.assert_allclose(start[:, 2], -0.5 * w * s, rtol=1e-12)
    sol = solve_catenary_force(end, s, EA, RHO, G)
    assert sol.converged.all()
    np.testing.assert_allclose(sol.force[:, 2], -0.5 * w * s, rtol=1e-9)  # F_z(0) = -F_z(s) = -w s / 2
    np.testing.assert_allclose(catenary_end_point(sol.force, s, EA, RHO, G), end, atol=1e-8)
    horizontal = np.hypot(sol.force[:, 0], sol.force[:, 1])
    np.testing.assert_allclose(sol.force[:, :2] / horizontal[:, None], -end[:, :2] / 300.0, atol=1e-12)
    plane = solve_catenary_plane(np.hypot(end[:, 0], end[:, 1]), end[:, 2], s, EA, RHO, G)
    assert plane.converged.all()
    np.testing.assert_allclose(plane.force, np.stack([horizontal, sol.force[:, 2]], -1), rtol=1e-9)
    t = catenary_tensions(sol.force, s, RHO, G)
    np.testing.assert_allclose(t[..., 0], t[..., 1], rtol=1e-9)  # equal tensions at the two ends


def test_a_light_cable_takes_the_series_branch_to_ode_accuracy():
    """|rho g s / T| < 1e-8: log1p(q)/q is taken as its series 1 - q/2; still the ODE's end
    point to 1e-9 m (the series' error would be ~ s q, 1e-6 m, if it were wrong)."""
    rho = 2e-8  # kg/m: rho g s / |F| ~ 1e-9 on these spans
    for force, s in (((-1.0e5, -5.0e4, -1.2e5), 330.0), ((-3.0e4, 2.0e3, 2.0e4), 400.0)):
        assert abs(rho * G * s) / np.linalg.norm(force) < 1e-8
        np.testing.assert_allclose(catenary_end_point(np.array(force), s, EA, rho, G),
                                   _ode_end_point(force, s, rho=rho), rtol=0.0, atol=1e-9)


def test_a_vertical_cable_and_the_mirrored_gravity():
    """A vertical end point (L_h = 0: the start force has no horizontal part) is solved to the
    ODE's end point; with gravity and heights mirrored (z down) the forces mirror too."""
    from fastcdpr.core.cables.catenary import catenary_initial_force

    end = np.array([[0.0, 0.0, 100.5], [0.0, 0.0, -100.5], [120.0, -50.0, 30.0]])
    s = np.array([100.0, 100.0, 150.0])
    start = catenary_initial_force(end, s, EA, RHO, G)
    assert np.all(start[:2, :2] == 0.0) and np.isfinite(start).all()
    sol = solve_catenary_force(end, s, EA, RHO, G)
    assert sol.converged.all()
    assert np.all(sol.force[:2, :2] == 0.0)
    for f, s0, e in zip(sol.force, s, end):
        np.testing.assert_allclose(_ode_end_point(f, s0), e, atol=1e-8)
    flipped = end * [1.0, 1.0, -1.0]
    mirror = solve_catenary_force(flipped, s, EA, RHO, -G)
    np.testing.assert_allclose(mirror.force, sol.force * [1.0, 1.0, -1.0], rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(catenary_end_point(mirror.force, s, EA, RHO, -G), flipped, atol=1e-8)
    plane = solve_catenary_plane(np.hypot(flipped[2:, 0], flipped[2:, 1]), flipped[2:, 2], s[2:], EA, RHO, -G)
    np.testing.assert_allclose(plane.force[:, 1], mirror.force[2:, 2], rtol=1e-9)
