"""Tension distribution: the closed form, the minimum-norm QP and the LP ranges checked
against each other, against an independent QP solver and against the square solve."""

import numpy as np
import pytest
from scipy.optimize import minimize

import fastcdpr as fc
from fastcdpr.core.robots import Poses, statics
from fastcdpr.core.tension_distribution import closed_form, minimum_norm, tension_range
from fastcdpr.core.wrench_sets import hyperplane_shifting, membership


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
    from fastcdpr.papers.cdfp.mechanism import CDFP, cdfp_poses

    robot = fc.load_robot(fc.shipped_robot("cdfp"))
    theta, zenith = np.meshgrid(np.radians(np.arange(0.0, 360.0, 30.0)), np.radians([0.0, 25.0, 50.0]), indexing="ij")
    p = cdfp_poses(CDFP.from_config(config["cdfp"]), theta, zenith)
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
    from fastcdpr.core.robots import robot_from_text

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


# CASPR's Example_spatial model, cable set alternative_7_cables (CASPR, BSD-3-Clause): a 1 kg
# platform, force_min 5 N and a force_max of 9 999 999 999 N that stands for "no bound".
EXAMPLE_SPATIAL_7 = """
name: example_spatial_alternative_7_cables
gravity_m_per_s2: 9.81
pose: {orientation: xyz}
frame_points_m: {B1: [0, 0, 1], B2: [1, 0, 1], B3: [1, 1, 1], B4: [0, 1, 1], B5: [0, 0.5, 0], B6: [1, 0, 0],
                 B7: [1, 1, 0]}
platform_points_m: {A1: [-0.15, -0.1, 0.05], A2: [0.15, -0.1, 0.05], A3: [0.15, 0.1, 0.05], A4: [-0.15, 0.1, 0.05],
                    A5: [-0.15, 0.0, -0.05], A6: [0.15, -0.1, -0.05], A7: [0.15, 0.1, -0.05]}
platform: {mass_kg: 1.0}
cable_defaults: {model: straight, tension_min_N: 5.0, tension_max_N: 9999999999.0}
cables:
- {name: cable 1, frame_point: B1, platform_point: A1}
- {name: cable 2, frame_point: B2, platform_point: A2}
- {name: cable 3, frame_point: B3, platform_point: A3}
- {name: cable 4, frame_point: B4, platform_point: A4}
- {name: cable 5, frame_point: B5, platform_point: A5}
- {name: cable 6, frame_point: B6, platform_point: A6}
- {name: cable 7, frame_point: B7, platform_point: A7}
"""
ISSUE_POSE = [0.6123, 0.4136, 0.5721, 0.0247, 0.2281, -0.0687]  # issue 22: negative tensions flagged feasible
Q_INITIAL = [0.5, 0.5, 0.5, 0.0, 0.0, 0.0]  # CASPR's q_initial: [5]*7 with |At - q| = 7.3 N
INFEASIBLE = [[0.5, 0.5, 0.5, 0.0, 0.0, 0.3], [0.5, 0.5, 0.5, 0.3, 0.0, 0.0]]  # the LP said feasible (7.3 N residual)


@pytest.fixture(scope="module")
def spatial7():
    from fastcdpr.core.robots import robot_from_text

    return robot_from_text(EXAMPLE_SPATIAL_7)


def test_a_huge_upper_bound_is_no_bound(spatial7):
    from fastcdpr.core.wrench_sets import lp_feasible, margin_indices

    st = statics(spatial7, np.array([ISSUE_POSE, Q_INITIAL] + INFEASIBLE))
    lo = spatial7.tension_min
    results = {hi: minimum_norm(st.A, st.q, lo, hi) for hi in (9999999999.0, 1e15, 1e300, np.inf)}
    ref = results[np.inf]
    np.testing.assert_array_equal(ref.feasible, [True, True, False, False])
    assert ref.kkt[:2].all()
    for res in results.values():
        np.testing.assert_array_equal(res.feasible, ref.feasible)
        np.testing.assert_allclose(res.tension[:2], ref.tension[:2], rtol=1e-12)
    t = ref.tension[:2]
    assert np.all(t >= 5.0)  # the issue's pose gave [1.16, 0.73, 1.89, 2.24, -4.56, -1.34, -2.99]
    assert _residual(st.A[:2], t, st.q[:2]).max() < 1e-12 * spatial7.weight  # q_initial gave 7.3 N
    np.testing.assert_allclose(t[1], [8.7955, 8.7955, 8.7955, 8.7955, 8.1860, 5.0, 5.0], atol=1e-4)
    for i in range(4):  # the LP, scaled by the load, not by 1e10: the same verdict and tensions
        ok, t_lp = lp_feasible(st.A[i], st.q[i], lo, spatial7.tension_max)
        assert ok == ref.feasible[i]
        if ok:
            np.testing.assert_allclose(st.A[i] @ t_lp, st.q[i], atol=1e-9 * spatial7.weight)
            assert np.linalg.norm(t_lp) >= np.linalg.norm(ref.tension[i]) * (1 - 1e-9)  # the QP's is the least
    unbounded = margin_indices(st.A, st.q, lo, np.inf)
    assert np.isinf(unbounded.fmi[:2]).all()  # a fully constrained robot pulls any way without bound
    for hi in (9999999999.0, 1e15, 1e300):
        m = margin_indices(st.A, st.q, lo, hi)
        np.testing.assert_array_equal(m.feasible, ref.feasible)
        np.testing.assert_allclose(m.fmi[2:], unbounded.fmi[2:], rtol=1e-9)  # outside: set by t_min alone
        np.testing.assert_allclose(m.fmi[:2] / hi, margin_indices(st.A, st.q, lo, 1e300).fmi[:2] / 1e300, rtol=1e-6)


@pytest.mark.parametrize("hi", [9999999999.0, 1e15, 1e300, np.inf])
def test_auto_falls_back_to_the_qp_where_the_closed_form_fails(spatial7, hi):
    """fc.tensions' "auto" gives the QP's feasibility at any t_max: the closed form where it
    finds tensions, minimum_norm elsewhere (with an infinite t_max the closed form's
    reference, the mean of the bounds, is infinite and it finds none); ``method`` says which."""
    from dataclasses import replace

    robot = replace(spatial7, tension_max=np.full(spatial7.m, hi))
    rng = np.random.default_rng(21)
    x = np.concatenate([rng.uniform(0.3, 0.7, (400, 3)), rng.uniform(-0.3, 0.3, (400, 3))], axis=-1)
    cf, mn, auto = (fc.tensions(robot, x, method=k) for k in ("closed_form", "minimum_norm", "auto"))
    assert mn.feasible.sum() >= 30 and not np.any(cf.feasible & ~mn.feasible)
    np.testing.assert_array_equal(auto.feasible, mn.feasible)
    np.testing.assert_array_equal(auto.method, np.where(cf.feasible, "closed_form", "minimum_norm"))
    np.testing.assert_array_equal(auto.tension[cf.feasible], cf.tension[cf.feasible])
    np.testing.assert_array_equal(auto.tension[~cf.feasible], mn.tension[~cf.feasible])
    if np.isinf(hi):
        assert not cf.feasible.any()
    i = np.argmax(mn.feasible)  # one pose (no batch axis) the same way
    single = fc.tensions(robot, x[i])
    assert single.feasible and single.method == auto.method[i]
    np.testing.assert_array_equal(single.tension, auto.tension[i])


def test_auto_is_feasible_exactly_where_the_weight_is_in_the_wrench_set(cogiro):
    """Beyond the closed form's limit (m - n fixed cables) "auto" asks the QP: feasible exactly
    where the weight lies in the available wrench set, at CoGiRo's own bounds."""
    axes = np.meshgrid(np.linspace(-6.0, 6.0, 25), np.linspace(-4.5, 4.5, 19), np.linspace(0.5, 3.5, 4), indexing="ij")
    x = np.concatenate([np.stack(axes, -1).reshape(-1, 3), np.zeros((1900, 3))], axis=-1)  # the workflow's grid
    cf, auto = fc.tensions(cogiro, x, method="closed_form"), fc.tensions(cogiro, x)
    inside = fc.workspace(cogiro, x).feasible
    np.testing.assert_array_equal(auto.feasible, inside)
    assert (inside & ~cf.feasible).any()  # poses the closed form alone calls infeasible
    np.testing.assert_array_equal(auto.method == "closed_form", cf.feasible)
    st = statics(cogiro, x)
    assert _residual(st.A[auto.feasible], auto.tension[auto.feasible], st.q[auto.feasible]).max() < 1e-9 * cogiro.weight


def test_tension_range_with_no_upper_bound(spatial7):
    st = statics(spatial7, np.array(Q_INITIAL))
    mn = minimum_norm(st.A, st.q, spatial7.tension_min, np.inf)
    lp = tension_range(st.A, st.q, spatial7.tension_min, np.inf)
    assert np.all(lp[:, 0] >= 5.0 - 1e-9) and np.all(lp[:, 0] <= mn.tension + 1e-9)
    assert np.all(np.isinf(lp[:, 1]))  # nothing but the (infinite) bound limits a cable: internal forces
    huge = tension_range(st.A, st.q, spatial7.tension_min, 1e300)
    np.testing.assert_allclose(huge[:, 0], lp[:, 0], rtol=1e-7, atol=1e-9)
    np.testing.assert_array_equal(huge[:, 1], 1e300)


def test_an_all_infeasible_batch_is_infeasible(cogiro):
    x = np.array([[9.0, 0.0, 2.0, 0.0, 0.0, 0.0], [9.0, 1.0, 2.0, 0.0, 0.0, 0.0]])  # issue 22: a zero-size max
    for method in ("closed_form", "minimum_norm"):
        t = fc.tensions(cogiro, x, method=method)
        assert not t.feasible.any() and np.isnan(t.tension).all()
    st = statics(cogiro, x)
    mn = minimum_norm(st.A, st.q, cogiro.tension_min, cogiro.tension_max)
    assert not mn.kkt.any() and mn.iterations == 0
    assert np.isnan(tension_range(st.A, st.q, cogiro.tension_min, cogiro.tension_max)).all()


def test_a_singular_batch_gets_no_tensions():
    from fastcdpr.core.robots import robot_from_text

    robot = robot_from_text(CUBE)
    st = statics(robot, np.array([[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]] * 3))  # rank 5 at the centre
    for res in (closed_form(st.A, st.q, robot.tension_min, robot.tension_max),
                minimum_norm(st.A, st.q, robot.tension_min, robot.tension_max)):
        assert not res.feasible.any() and np.isnan(res.tension).all()


def test_a_structure_matrix_that_is_not_finite_is_infeasible(cogiro, grid):
    """A NaN column (a zero-length cable's direction) or an infinite one (an overflow) makes
    its pose infeasible with NaN margins; the other poses of the batch are unchanged."""
    from fastcdpr.core.wrench_sets import hyperplane_shifting, lp_feasible, margin_indices

    A, q = grid.A[:6].copy(), grid.q[:6].copy()
    A[1, :, 2], A[2, 4, 5], q[3, 0] = np.nan, np.inf, np.nan
    lo, hi = cogiro.tension_min, cogiro.tension_max
    m = margin_indices(A, q, lo, hi)
    ref = margin_indices(grid.A[:6], grid.q[:6], lo, hi)
    bad = np.array([False, True, True, True, False, False])
    assert not m.feasible[bad].any() and np.isnan(m.fmi[bad]).all() and np.isnan(m.margin[bad]).all()
    np.testing.assert_array_equal(m.fmi[~bad], ref.fmi[~bad])
    assert m.singular[1] and m.singular[2]
    assert not membership(hyperplane_shifting(A, lo, hi), q).feasible[bad].any()
    for res in (closed_form(A, q, lo, hi), minimum_norm(A, q, lo, hi)):
        assert not res.feasible[bad].any() and np.isnan(res.tension[bad]).all()
    assert not any(lp_feasible(A[i], q[i], lo, hi)[0] for i in np.flatnonzero(bad))


def test_a_zero_length_cable_gives_that_pose_nan_margins(cogiro):
    """fc.margins raised LinAlgError 'SVD did not converge' for the batch (issue 22)."""
    from dataclasses import replace

    x = np.array([[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.5, 0.0, 0.0, 0.1]])
    points = np.array(cogiro.platform_points)
    points[0] = cogiro.frame_points[0] - x[0, :3]  # cable 1 has length 0 at the first pose
    robot = replace(cogiro, platform_points=points)
    with np.errstate(invalid="ignore", divide="ignore"):
        m = fc.margins(robot, x)
        t = fc.tensions(robot, x, method="minimum_norm")
    assert np.isnan(m.fmi[0]) and not m.feasible[0] and not t.feasible[0]
    assert np.isfinite(m.fmi[1]) and m.feasible[1] == t.feasible[1]


# --------------------------------------------------------------------------- code paths of issue 22's part 4


def test_closed_form_and_minimum_norm_with_a_cable_at_t_max(cogiro, grid):
    """With t_max = 1000 N some poses need a cable at its upper bound: both methods put it
    exactly there, the tensions balance, and the two agree where the closed form fixes the
    same cables as the QP's active set."""
    lo, hi = cogiro.tension_min, 1000.0
    cf, mn = closed_form(grid.A, grid.q, lo, hi), minimum_norm(grid.A, grid.q, lo, hi)
    for res in (cf, mn):
        top = res.feasible & np.any(res.tension == hi, axis=-1)
        assert top.sum() >= 2
        assert _residual(grid.A[top], res.tension[top], grid.q[top]).max() < 1e-9 * cogiro.weight
        assert np.all(res.tension[res.feasible] <= hi) and np.all(res.tension[res.feasible] >= lo)
    assert not np.any(cf.feasible & ~mn.feasible)
    np.testing.assert_array_equal(mn.kkt, mn.feasible)  # optimal wherever feasible, never elsewhere


def test_a_slight_overshoot_of_t_max_is_clipped_and_a_real_one_refused(config):
    """A square robot has one solution; with t_max a hair (1e-12) below its largest tension
    the closed form accepts it at the bound (round-off), with t_max 1e-6 below it refuses it.
    (minimum_norm's gate, the wrench set's facets, has no tolerance: it refuses both.)"""
    from fastcdpr.papers.cdfp.mechanism import CDFP, cdfp_poses

    robot = fc.load_robot(fc.shipped_robot("cdfp"))
    st = statics(robot, cdfp_poses(CDFP.from_config(config["cdfp"]), np.radians([0.0, 90.0]), np.radians([10.0, 30.0])))
    exact = np.linalg.solve(st.A, st.q[..., None])[..., 0]
    top = exact.max(axis=-1, keepdims=True)
    for hi, ok in ((top * (1 - 1e-12), True), (top * (1 - 1e-6), False)):
        res = closed_form(st.A, st.q, robot.tension_min, hi)
        assert res.feasible.all() == ok and res.feasible.any() == ok
        if ok:
            assert np.all(res.tension <= hi) and np.all(res.tension.max(axis=-1, keepdims=True) == hi)
            np.testing.assert_allclose(res.tension, np.minimum(exact, hi), rtol=1e-11)
        assert not minimum_norm(st.A, st.q, robot.tension_min, hi).feasible.any()


def test_the_exhaustive_fallback_finds_the_optimum_at_t_max(cogiro, grid, monkeypatch):
    from fastcdpr.core import tension_distribution as td

    lo, hi = np.full(8, cogiro.tension_min[0]), np.full(8, 1000.0)
    mn = minimum_norm(grid.A, grid.q, lo, hi)
    for i in np.flatnonzero(mn.feasible & np.any(mn.tension == hi, axis=-1))[:2]:
        t, kkt = td._enumerate_active_sets(grid.A[i], grid.q[i], lo, hi)
        assert kkt
        np.testing.assert_allclose(t, mn.tension[i], rtol=1e-9, atol=1e-9)
        assert np.any(np.abs(t - hi) <= 1e-9 * hi)
        monkeypatch.setattr(td, "ENUMERATION_LIMIT", 2 * 8 + 1)  # below the 1 + 16 + 112 sets of m - n = 2
        assert td._enumerate_active_sets(grid.A[i], grid.q[i], lo, hi) == (None, False)
        monkeypatch.undo()
    outside = np.flatnonzero(~mn.feasible)[0]  # no feasible candidate at all
    assert td._enumerate_active_sets(grid.A[outside], grid.q[outside], lo, hi) == (None, False)


def test_the_fallback_repairs_poses_the_polish_leaves(cogiro, grid, monkeypatch):
    """minimum_norm with the active-set polish made useless (every pose left non-KKT) still
    returns the optimum, through the enumeration."""
    from fastcdpr.core import tension_distribution as td

    k = slice(0, 12)
    ref = minimum_norm(grid.A[k], grid.q[k], cogiro.tension_min, cogiro.tension_max)
    original = td._reduced_least_norm
    monkeypatch.setattr(td, "_minimum_norm_flat", lambda A, q, lo, hi, max_iter, rtol: _no_polish(td, A, q, lo, hi))
    res = minimum_norm(grid.A[k], grid.q[k], cogiro.tension_min, cogiro.tension_max)
    np.testing.assert_array_equal(res.feasible, ref.feasible)
    np.testing.assert_allclose(res.tension, ref.tension, rtol=1e-9)
    assert res.kkt[res.feasible].all() and original is td._reduced_least_norm


def _no_polish(td, A, q, lo, hi):
    t = np.full(lo.shape, np.nan)
    ok, kkt = np.zeros(len(A), bool), np.zeros(len(A), bool)
    for i in range(len(A)):
        t_i, kkt[i] = td._enumerate_active_sets(A[i], q[i], lo[i], hi[i])
        if t_i is not None:
            t[i], ok[i] = t_i, True
    return t, ok, kkt, 0


def test_dykstra_alone_converges_to_the_minimum_norm_tensions(cogiro, grid):
    """The alternating projections themselves, without the polish: in the box, on A t = q to
    round-off of the step, and at the QP optimum; iterations counted and bounded."""
    from fastcdpr.core.tension_distribution import _dykstra

    mn = minimum_norm(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max)
    ok = mn.feasible
    lo, hi = np.full((ok.sum(), 8), 100.0), np.full((ok.sum(), 8), 5000.0)
    x, sweeps = _dykstra(grid.A[ok], grid.q[ok], lo, hi, 20000, 1e-10)
    assert np.all((x >= lo) & (x <= hi))
    close = np.all(np.abs(x - mn.tension[ok]) <= 1e-4 * mn.tension[ok], axis=-1)
    assert close.mean() > 0.95  # the others are slower than 20000 sweeps: the polish finishes them
    assert np.median(_residual(grid.A[ok], x, grid.q[ok])) < 1e-6 * cogiro.weight
    assert 10 < sweeps <= 20000 and mn.iterations == sweeps
    x5, five = _dykstra(grid.A[ok], grid.q[ok], lo, hi, 5, 1e-10)
    assert five == 5 and np.abs(x5 - mn.tension[ok]).max() > np.abs(x - mn.tension[ok]).max()
    assert minimum_norm(grid.A[:40], grid.q[:40], cogiro.tension_min, cogiro.tension_max, max_iter=5).iterations == 5


def _vertex_ranges(A, q, lo, hi):
    """Independent tension ranges of an m = n + 2 pose: the feasible set {A t = q} in the box
    is a polygon whose vertices have two cables at a bound; the extremes of each cable are at
    its vertices. (m, 2), NaN if no vertex is feasible."""
    from itertools import combinations, product

    m = A.shape[-1]
    vertices = []
    for pair in combinations(range(m), 2):
        for sides in product((0, 1), repeat=2):
            fixed = np.array([(lo, hi)[s][c] for c, s in zip(pair, sides)])
            free = [j for j in range(m) if j not in pair]
            try:
                t_free = np.linalg.solve(A[:, free], q - A[:, list(pair)] @ fixed)
            except np.linalg.LinAlgError:
                continue
            t = np.empty(m)
            t[list(pair)], t[free] = fixed, t_free
            if np.all((t >= lo - 1e-9 * hi) & (t <= hi + 1e-9 * hi)):
                vertices.append(t)
    if not vertices:
        return np.full((m, 2), np.nan)
    v = np.array(vertices)
    return np.stack([v.min(axis=0), v.max(axis=0)], axis=-1)


def test_tension_ranges_equal_the_vertices_of_the_feasible_polygon(cogiro, grid):
    k = slice(0, 12)
    lp = tension_range(grid.A[k], grid.q[k], cogiro.tension_min, cogiro.tension_max)
    for i in range(12):
        ref = _vertex_ranges(grid.A[i], grid.q[i], cogiro.tension_min, cogiro.tension_max)
        np.testing.assert_allclose(lp[i], ref, atol=1e-6 * cogiro.tension_max[0])
    assert np.isfinite(lp).all(axis=(1, 2)).sum() >= 8 and np.isnan(lp).all(axis=(1, 2)).sum() >= 1


@pytest.mark.parametrize("t_max", [1e15, 1e300])
def test_no_feasible_tension_below_t_min_whatever_t_max(cogiro, t_max):
    """Issue 22's fuzz cases: CoGiRo with t_max 1e15 gave a feasible 74.9 N (t_min 100 N), with
    1e300 feasible tensions of -1.5e284 N. Now every feasible tension is in its bounds and
    balances; the QP's tensions do not depend on the huge bound."""
    from dataclasses import replace

    from fastcdpr.core.robots.model import read_only

    robot = replace(cogiro, tension_max=read_only(np.full(8, t_max)))
    x = np.array([[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.5, 0.0, 0.0, 0.1], [-3.0, 2.0, 1.0, 0.1, 0.0, 0.0]])
    st = statics(robot, x)
    for method in ("closed_form", "minimum_norm", "auto"):  # the closed form finds none here (docs/solvers.md)
        t = fc.tensions(robot, x, method=method)
        ok = t.feasible
        assert method == "closed_form" or ok.all(), (method, ok)  # the QP, and "auto" through it, at every pose
        assert np.all(t.tension[ok] >= 100.0) and np.all(t.tension[ok] <= t_max)
        scale = np.einsum("kij,kj->ki", np.abs(st.A[ok]), t.tension[ok]).max(-1) + np.abs(st.q[ok]).max(-1)
        assert np.all(_residual(st.A[ok], t.tension[ok], st.q[ok]) <= 1e-9 * scale)
    unbounded = minimum_norm(st.A, st.q, 100.0, np.inf)
    assert unbounded.feasible.all()
    np.testing.assert_allclose(fc.tensions(robot, x, method="minimum_norm").tension, unbounded.tension, rtol=1e-12)


def test_the_polish_alone_finds_the_optimum(cogiro, grid, monkeypatch):
    """Without the exhaustive fallback the active-set polish itself must give the optimum
    (the fallback would hide a broken polish): the same tensions and KKT on nearly every pose."""
    from fastcdpr.core import tension_distribution as td

    ref = minimum_norm(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max)
    monkeypatch.setattr(td, "_enumerate_active_sets", lambda A, q, lo, hi: (None, False))
    alone = minimum_norm(grid.A, grid.q, cogiro.tension_min, cogiro.tension_max)
    both = alone.kkt & ref.feasible
    assert both.sum() >= 0.99 * ref.feasible.sum()
    np.testing.assert_allclose(alone.tension[both], ref.tension[both], rtol=1e-9, atol=1e-9)
    assert not np.any(alone.feasible & ~ref.feasible)


def test_dykstra_stops_when_its_steps_stop(config):
    """A square robot: the first projection is the solution, the next steps are 0, and each
    pose stops at the first convergence test (after 10 sweeps), not at max_iter."""
    from fastcdpr.papers.cdfp.mechanism import CDFP, cdfp_poses
    from fastcdpr.core.tension_distribution import _dykstra

    robot = fc.load_robot(fc.shipped_robot("cdfp"))
    st = statics(robot, cdfp_poses(CDFP.from_config(config["cdfp"]), np.radians([0.0, 90.0, 200.0]), np.radians([10.0, 30.0, 45.0])))
    res = minimum_norm(st.A, st.q, robot.tension_min, robot.tension_max)
    assert res.feasible.all() and res.iterations == 11
    lo, hi = np.broadcast_to(robot.tension_min, (3, 6)), np.broadcast_to(robot.tension_max, (3, 6))
    x, sweeps = _dykstra(st.A, st.q, lo, hi, 20000, 1e-10)
    assert sweeps == 11
    np.testing.assert_allclose(x, np.linalg.solve(st.A, st.q[..., None])[..., 0], rtol=1e-12)


def test_every_wrench_set_call_takes_the_callers_limits(cogiro, monkeypatch):
    """fc.wrench_set, fc.workspace, fc.tensions (minimum_norm, and auto where the QP decides),
    fc.stiffness and minimum_norm use the ``limits`` they are given, as fc.margins does:
    tight ones refuse CoGiRo's 112 facets, and generous ones pass even when the default
    (the shipped config's) would refuse, also on margin_indices' cofactor path (rank 5)."""
    from fastcdpr.core import work_limits
    from fastcdpr.core.robots import robot_from_text
    from fastcdpr.core.work_limits import WorkLimitError
    from fastcdpr.core.wrench_sets import margin_indices

    x = np.array([[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [9.0, 0.0, 2.0, 0.0, 0.0, 0.0]])  # the second: closed form fails
    st = statics(cogiro, x)
    calls = {
        "wrench_set": lambda lim: fc.wrench_set(cogiro, x, limits=lim),
        "workspace": lambda lim: fc.workspace(cogiro, x, limits=lim),
        "tensions minimum_norm": lambda lim: fc.tensions(cogiro, x, method="minimum_norm", limits=lim),
        "tensions auto": lambda lim: fc.tensions(cogiro, x, limits=lim),
        "stiffness": lambda lim: fc.stiffness(cogiro, x, method="minimum_norm", ea_N=1e5, limits=lim),
        "disturbance": lambda lim: fc.disturbance_worst_case(cogiro, x, 0.1, "minimum_norm", 1e5, limits=lim),
        "minimum_norm": lambda lim: minimum_norm(st.A, st.q, cogiro.tension_min, cogiro.tension_max, limits=lim),
    }
    tight = {"memory_gib": 1e-3}
    for name, call in calls.items():
        with pytest.raises(WorkLimitError, match="8 cables has 112 facets"):
            call(tight)
    monkeypatch.setattr(work_limits, "LIBRARY_LIMITS", work_limits.WorkLimits(memory_gib=1e-3, job_hours=1e-9))
    generous = {"memory_gib": 4.0, "job_hours": 2.0}
    for name, call in calls.items():
        call(generous)
        with pytest.raises(WorkLimitError):  # the (patched) default applies without limits
            call(None)
    cube = statics(robot_from_text(CUBE), np.array([[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]]))  # rank 5: cofactor facets
    assert margin_indices(cube.A, cube.q, 10.0, 1000.0, limits=generous).singular.all()
