"""Tension distribution: the closed form, the minimum-norm QP and the LP ranges checked
against each other, against an independent QP solver and against the square solve."""

import numpy as np
import pytest
from scipy.optimize import minimize

import fastcdpr as fc
from fastcdpr.robots import Poses, statics
from fastcdpr.tension_distribution import closed_form, minimum_norm, tension_range
from fastcdpr.wrench_sets import hyperplane_shifting, membership


@pytest.fixture(scope="module")
def cogiro():
    return fc.load_robot(fc.shipped_robot("cogiro"))


@pytest.fixture(scope="module")
def grid(cogiro):
    rng = np.random.default_rng(7)
    n = 400
    position = np.stack([rng.uniform(-6.0, 6.0, n), rng.uniform(-4.5, 4.5, n), rng.uniform(0.3, 3.5, n)], -1)
    angles = rng.uniform(-0.2, 0.2, (n, 3))
    return statics(cogiro, fc.poses(cogiro, np.concatenate([position, angles], -1)))


def _residual(A, t, q):
    return np.max(np.abs((A @ t[..., None])[..., 0] - q), axis=-1)


def test_every_method_satisfies_equilibrium_and_bounds(cogiro, grid):
    cf = closed_form(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max)
    mn = minimum_norm(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max)
    assert 0.3 < cf.feasible.mean() < 1.0  # the grid reaches out of the workspace
    inside = membership(hyperplane_shifting(grid.A, cogiro.tension_min, cogiro.tension_max), grid.q).feasible
    assert not np.any(cf.feasible & ~inside) and np.sum(inside & ~cf.feasible) <= 2
    np.testing.assert_array_equal(mn.feasible, inside)
    for res in (cf, mn):
        ok = res.feasible
        assert _residual(grid.A[ok], res.tension[ok], grid.q[ok]).max() < 1e-8 * cogiro.weight
        assert np.all(res.tension[ok] >= cogiro.tension_min - 1e-6) and np.all(res.tension[ok] <= cogiro.tension_max + 1e-6)
        assert np.all(np.isnan(res.tension[~ok]))


def test_lp_ranges_decide_feasibility_and_bracket_every_solution(cogiro, grid):
    k = slice(0, 40)
    lp = tension_range(grid.A[k], grid.q[k], cogiro.tension_min, cogiro.tension_max)
    feasible = ~np.isnan(lp[:, 0, 0])
    cf = closed_form(grid.A[k], grid.q[k], cogiro.tension_min, cogiro.tension_max)
    mn = minimum_norm(grid.A[k], grid.q[k], cogiro.tension_min, cogiro.tension_max)
    np.testing.assert_array_equal(mn.feasible, feasible)
    assert not np.any(cf.feasible & ~feasible)  # the closed form never invents a solution
    assert np.sum(feasible & ~cf.feasible) <= 1  # and rarely misses one (it fixes at most m - n cables)
    tol = 1e-6 * cogiro.tension_max
    for res in (cf, mn):
        ok = res.feasible
        assert np.all(res.tension[ok] >= lp[ok, :, 0] - tol) and np.all(res.tension[ok] <= lp[ok, :, 1] + tol)


def test_minimum_norm_is_optimal(cogiro, grid):
    mn = minimum_norm(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max)
    cf = closed_form(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max)
    assert mn.kkt[mn.feasible].all()
    both = mn.feasible & cf.feasible
    norm_mn, norm_cf = np.linalg.norm(mn.tension[both], axis=-1), np.linalg.norm(cf.tension[both], axis=-1)
    assert np.all(norm_mn <= norm_cf * (1 + 1e-12))
    # an independent QP solver (SLSQP) on a few poses
    bounds = list(zip(cogiro.tension_min, cogiro.tension_max))
    for i in np.flatnonzero(mn.feasible)[:8]:
        A, q = grid.A[i], grid.q[i]
        ref = minimize(lambda t: t @ t / 2e6, cf.tension[i] if cf.feasible[i] else mn.tension[i], jac=lambda t: t / 1e6,
                       constraints=[{"type": "eq", "fun": lambda t: (A @ t - q) / 1e3, "jac": lambda t: A / 1e3}],
                       bounds=bounds, method="SLSQP", options={"ftol": 1e-14, "maxiter": 500})
        assert ref.success
        np.testing.assert_allclose(mn.tension[i], ref.x, rtol=1e-5, atol=1e-3)
        assert np.linalg.norm(mn.tension[i]) <= np.linalg.norm(ref.x) * (1 + 1e-9)


def test_closed_form_without_active_bounds_is_the_mean_plus_pseudo_inverse(cogiro, grid):
    cf = closed_form(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max, max_fixed=0)
    ref = 0.5 * (cogiro.tension_min + cogiro.tension_max)
    direct = ref + (np.linalg.pinv(grid.A) @ (grid.q - grid.A @ ref)[..., None])[..., 0]
    ok = cf.feasible
    np.testing.assert_allclose(cf.tension[ok], direct[ok], rtol=1e-10)


def test_square_robots_have_one_solution_every_method_finds(config):
    from fastcdpr.robots.generate import cdfp_poses

    robot = fc.load_robot(fc.shipped_robot("cdfp"))
    theta, zenith = np.meshgrid(np.radians(np.arange(0.0, 360.0, 30.0)), np.radians([0.0, 25.0, 50.0]), indexing="ij")
    p = cdfp_poses(config["cdfp"], theta, zenith)
    square = fc.tensions(robot, p, method="square")
    assert square.feasible.all()
    for method in ("closed_form", "minimum_norm"):
        np.testing.assert_allclose(fc.tensions(robot, p, method=method).tension, square.tension, rtol=1e-9)
    st = statics(robot, p)
    lp = tension_range(st.A[0], st.q[0], robot.tension_min, robot.tension_max)
    np.testing.assert_allclose(lp[..., 0], square.tension[0], rtol=1e-7)
    np.testing.assert_allclose(lp[..., 1], square.tension[0], rtol=1e-7)


def test_batches_keep_their_shape(cogiro):
    x = np.zeros((2, 3, 6))
    x[..., 2] = 2.0
    t = fc.tensions(cogiro, x)
    assert t.tension.shape == (2, 3, 8) and t.feasible.shape == (2, 3) and t.feasible.all()
    np.testing.assert_allclose(t.tension[0, 0], t.tension[1, 2])
    single = fc.tensions(cogiro, Poses(np.array([0.0, 0.0, 2.0]), np.eye(3)))
    np.testing.assert_allclose(single.tension, t.tension[0, 0])


CUBE = """
name: crossed_cube
gravity_m_per_s2: 9.81
pose: {orientation: zyx}
frame_points_m: {U1: [1, 1, 2.0], U2: [-1, 1, 2.0], U3: [-1, -1, 2.0], U4: [1, -1, 2.0],
                 L1: [1, 1, 0.0], L2: [-1, 1, 0.0], L3: [-1, -1, 0.0], L4: [1, -1, 0.0]}
platform_points_m: {t1: [0.1, 0.1, 0.05], t2: [-0.1, 0.1, 0.05], t3: [-0.1, -0.1, 0.05], t4: [0.1, -0.1, 0.05],
                    b1: [0.1, 0.1, -0.05], b2: [-0.1, 0.1, -0.05], b3: [-0.1, -0.1, -0.05], b4: [0.1, -0.1, -0.05]}
platform: {mass_kg: 2.0}
cable_defaults: {model: straight, tension_min_N: 10.0, tension_max_N: 500.0}
cables:
- {name: u1, frame_point: U1, platform_point: t2}
- {name: u2, frame_point: U2, platform_point: t3}
- {name: u3, frame_point: U3, platform_point: t4}
- {name: u4, frame_point: U4, platform_point: t1}
- {name: l1, frame_point: L1, platform_point: b4}
- {name: l2, frame_point: L2, platform_point: b1}
- {name: l3, frame_point: L3, platform_point: b2}
- {name: l4, frame_point: L4, platform_point: b3}
"""


def test_singular_poses_get_no_tensions():
    """At the centre the crossed cube cannot resist torsion (rank 5): the weight is not
    in the range of A, and no method may return tensions whose wrench is not the weight."""
    from fastcdpr.robots import robot_from_text

    robot = robot_from_text(CUBE)
    x = np.array([[0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.1, 0.1, 0.9, 0.1, 0.05, 0.1]])
    m = fc.margins(robot, x)
    np.testing.assert_array_equal(m.singular, [True, False])
    for method in ("closed_form", "minimum_norm"):
        t = fc.tensions(robot, x, method=method)
        np.testing.assert_array_equal(t.feasible, [False, True])
        assert np.isnan(t.tension[0]).all()
        st = statics(robot, x[1])
        np.testing.assert_allclose(st.A @ t.tension[1], st.q, atol=1e-9)
