"""Six-tower FAST CDPR of paper aas on its generated robot: iteration method, AAS method
(fastcdpr.core.robots.catenary_solvers), attitude rule."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import root

import fastcdpr as fc
from fastcdpr.core.cables.catenary import ConvergenceError, catenary_end_point
from fastcdpr.core.cables.straight import cable_geometry, wrench_matrix
from fastcdpr.papers.aas.mechanism import SixTowerCDPR, attitude_towards_point, fit_attitude_factor, zenith_angle
from fastcdpr.core.robots import catenary_solvers as cat
from fastcdpr.core.robots.model import Poses, gravity_wrench, read_only


def solve_iteration(mech, position, rotation=None, **kwargs):
    return cat.solve_iteration(mech.robot, _poses(position, rotation), **kwargs)


def solve_aas(mech, position, rotation=None, **kwargs):
    return cat.solve_aas(mech.robot, _poses(position, rotation), **kwargs)


def _poses(position, rotation):
    return Poses(np.asarray(position, dtype=float), np.eye(3) if rotation is None else np.asarray(rotation))


def chords(mech, position, rotation=np.eye(3)):
    """Cable vectors P_i (anchor to tower top) and arms R r_A, written out from eqs (1)-(2)."""
    arms = np.einsum("...jk,ik->...ij", rotation, mech.anchor_points)
    return mech.tower_points - (arms + np.asarray(position)[..., None, :]), arms


def make_mech(pi_value=3.1415, rotate_mass_centre=False, mass_centre=(0.0, 0.0, 0.5)):
    """aas Table 1; pi = 3.1415 as used for the paper's tables (docs/inferences.md)."""
    return SixTowerCDPR(
        anchor_radius=7.5,
        tower_radius=300.0,
        tower_height=270.0,
        elastic_modulus=1.6e11,
        cross_section=1.541e-4,
        linear_density=11.718,
        gravity=-9.8,
        mass=30000.0,
        mass_centre=mass_centre,
        reflector_radius=300.0,
        pi_value=pi_value,
        rotate_mass_centre=rotate_mass_centre,
    )


K1 = np.array([0.0, 0.0, 140.0])
K2 = np.array([42.65, 33.73, 149.52])
# aas Table 2 and Table 3, lower-end cable forces in kN (reference values of the paper)
TABLE2_ITERATION = np.array([159.1762, 159.1670, 159.1587, 159.1587, 159.1670, 159.1762])
TABLE2_AAS = np.array([158.9899, 158.9808, 158.9725, 158.9725, 158.9808, 158.9899])
TABLE3_ITERATION = np.array([181.5009, 190.7462, 200.7024, 119.5531, 119.8599, 191.0149])
TABLE3_AAS = np.array([181.3146, 190.5478, 200.6720, 119.3861, 119.6912, 190.9943])
TABLE2_RELATIVE_ERROR = 0.001170  # "0.1170 %" for all six cables


@pytest.fixture(scope="module")
def mech():
    return make_mech()


@pytest.fixture(scope="module")
def k2_attitude():
    # inferred (docs/inferences.md): tilt towards (0, 0, 300 m) by ~0.392 x the zenith angle seen from there
    return attitude_towards_point(K2, [0.0, 0.0, 300.0], 0.392)


def test_geometry_eq_1_2(mech):
    b = mech.tower_points
    np.testing.assert_allclose(np.hypot(b[:, 0], b[:, 1]), 300.0, rtol=1e-15)
    np.testing.assert_allclose(np.degrees(np.arctan2(b[:, 1], b[:, 0])) % 360, np.arange(6) * 60.0, atol=0.01)
    a = mech.anchor_points
    np.testing.assert_allclose(np.degrees(np.arctan2(a[:, 1], a[:, 0])) % 360, [30, 30, 150, 150, 270, 270], atol=0.01)
    p, arms = chords(mech, K1)
    np.testing.assert_allclose(p + arms + K1, np.broadcast_to(b, (6, 3)), atol=1e-12)
    # the generated robot carries the same points, EA, weight per length and load
    robot = mech.robot
    np.testing.assert_array_equal(robot.frame_points, b)
    np.testing.assert_array_equal(robot.platform_points, a)
    geo = cable_geometry(robot.frame_points, robot.platform_points, K1, np.eye(3))
    np.testing.assert_array_equal(geo.vector, p)
    assert robot.models == ("catenary",) * 6 and (robot.ea == mech.ea).all()
    np.testing.assert_array_equal(-robot.weight_per_length, mech.linear_density * mech.gravity)
    assert robot.mass == mech.mass and robot.com_in_base is not mech.rotate_mass_centre


def test_table2_iteration_and_aas(mech):
    # the paper prints 7 significant digits (rounding <= 3.2e-7 relative); our values sit
    # 0.8-0.9e-6 above the iteration row (its own stopping tolerance is not stated) and within
    # 0.5e-6 of the AAS row, so 2e-6 relative (0.0002 %) is the tolerance
    it = solve_iteration(mech, K1)
    aas = solve_aas(mech, K1)
    np.testing.assert_allclose(it.tension / 1e3, TABLE2_ITERATION, rtol=2e-6)
    np.testing.assert_allclose(aas.tension / 1e3, TABLE2_AAS, rtol=2e-6)
    rel = (it.tension - aas.tension) / it.tension
    np.testing.assert_allclose(rel, TABLE2_RELATIVE_ERROR, atol=2e-6)


def test_exact_pi_gives_six_equal_forces():
    m = make_mech(pi_value=np.pi)
    it = solve_iteration(m, K1)
    aas = solve_aas(m, K1)
    np.testing.assert_allclose(it.tension, it.tension.mean(), rtol=1e-12)
    np.testing.assert_allclose(aas.tension, aas.tension.mean(), rtol=1e-12)
    # the paper's mean of Table 2 (159.1675 kN)
    assert it.tension.mean() / 1e3 == pytest.approx(TABLE2_ITERATION.mean(), rel=2e-6)


def _independent_balance(mech, position, rotation, force):
    """Net force and moment on the cabin from eqs (20)-(25) written with np.cross."""
    _, arms = chords(mech, position, rotation)
    e = np.asarray(mech.mass_centre)
    if mech.rotate_mass_centre:
        e = rotation @ e
    w = np.array([0.0, 0.0, mech.mass * mech.gravity])
    net_f = -force.sum(axis=-2) + w
    net_m = -np.cross(arms, force).sum(axis=-2) + np.cross(e, w)
    return net_f, net_m


@pytest.mark.parametrize("rotate", [False, True])
def test_iteration_solution_is_in_equilibrium(rotate, k2_attitude):
    m = make_mech(rotate_mass_centre=rotate, mass_centre=(0.22, 0.11, 0.5))
    sol = solve_iteration(m, K2, k2_attitude, tol_length=1e-11, tol_force=1e-8)
    net_f, net_m = _independent_balance(m, K2, k2_attitude, sol.force)
    # round-off of sums of ~2e5 N terms is ~1e-10 N; forces and moments (arms 7.5 m) balance
    assert np.abs(net_f).max() < 1e-8
    assert np.abs(net_m).max() < 1e-7
    p, _ = chords(m, K2, k2_attitude)
    np.testing.assert_allclose(catenary_end_point(sol.force, sol.unstrained_length, m.ea, m.linear_density, m.gravity), p, atol=1e-10)
    # each cable, integrated from its ODE (8)-(10), reaches its tower top
    fx, fy, fz = sol.force[2]

    def rhs(s, _):
        wz = fz + m.linear_density * m.gravity * s
        k = 1.0 / m.ea + 1.0 / np.sqrt(fx**2 + fy**2 + wz**2)
        return [-fx * k, -fy * k, -wz * k]

    end = solve_ivp(rhs, (0.0, sol.unstrained_length[2]), [0.0, 0.0, 0.0], rtol=1e-12, atol=1e-12).y[:, -1]
    np.testing.assert_allclose(end, p[2], atol=1e-7)


def test_iteration_matches_scipy_root(mech, k2_attitude):
    ours = solve_iteration(mech, K2, k2_attitude, tol_length=1e-11, tol_force=1e-8)
    poses = _poses(K2, k2_attitude)
    f0, s0 = cat.straight_cable_initial_guess(mech.robot, poses)
    x0 = np.concatenate([f0 / 1e5, s0[:, None]], axis=-1).ravel()

    def fun(x):
        x = x.reshape(6, 4)
        res, _ = cat.iteration_residual_and_jacobian(mech.robot, poses, x[:, :3] * 1e5, x[:, 3])
        return res * np.r_[np.ones(18), np.full(6, 1e-5)]

    ref = root(fun, x0, method="hybr", options={"xtol": 1e-13})
    assert np.abs(fun(ref.x)).max() < 1e-8
    ref = ref.x.reshape(6, 4)
    np.testing.assert_allclose(ours.force, ref[:, :3] * 1e5, rtol=1e-7)
    np.testing.assert_allclose(ours.unstrained_length, ref[:, 3], rtol=1e-11)


def test_dense_jacobian_and_in_plane_newton_step(mech, k2_attitude):
    poses = _poses(K2, k2_attitude)
    f0, s0 = cat.straight_cable_initial_guess(mech.robot, poses)
    res, jac = cat.iteration_residual_and_jacobian(mech.robot, poses, f0, s0)
    np.testing.assert_array_equal(cat.iteration_residual(mech.robot, poses)(f0, s0), res)
    x = np.concatenate([f0, s0[:, None]], axis=-1).ravel()
    num = np.empty_like(jac)
    for j in range(24):
        h = 1e-6 * max(abs(x[j]), 1.0)
        xp, xm = x.copy(), x.copy()
        xp[j] += h
        xm[j] -= h
        rp = cat.iteration_residual_and_jacobian(mech.robot, poses, xp.reshape(6, 4)[:, :3], xp.reshape(6, 4)[:, 3])[0]
        rm = cat.iteration_residual_and_jacobian(mech.robot, poses, xm.reshape(6, 4)[:, :3], xm.reshape(6, 4)[:, 3])[0]
        num[:, j] = (rp - rm) / (2 * h)
    scale = np.abs(jac).max(axis=0, keepdims=True)
    assert (np.abs(jac - num) / scale).max() < 1e-6
    # the start lies in the chords' vertical planes, and so does the dense 24-unknown Newton
    # step from it: the in-plane (18-unknown) Newton of solve_iteration takes the same steps
    p, _ = chords(mech, K2, k2_attitude)
    across = np.stack([-p[:, 1], p[:, 0]], axis=-1) / np.hypot(p[:, 0], p[:, 1])[:, None]
    assert np.abs((f0[:, :2] * across).sum(-1)).max() < 1e-9 * np.abs(f0).max()
    dense = np.linalg.solve(jac, -res).reshape(6, 4)
    assert np.abs((dense[:, :2] * across).sum(-1)).max() < 1e-9 * np.abs(dense[:, :3]).max()
    one = solve_iteration(mech, K2, k2_attitude, max_iter=1, raise_on_failure=False)
    np.testing.assert_allclose(one.force, f0 + dense[:, :3], rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(one.unstrained_length, s0 + dense[:, 3], rtol=1e-12)


def test_chord_plane_matrices_are_the_structure_matrices(mech, k2_attitude):
    """The solvers' written-out matrices (batch last) against wrench_matrix of the directions
    h_i, -e_z and the chords, and against the chords of eqs (1)-(2)."""
    poses = Poses(np.stack([K1, K2, K2]), np.stack([np.eye(3), np.eye(3), k2_attitude]))
    plane = cat._plane(cat._setup(mech.robot, poses))
    p, arms = chords(mech, poses.position[:, None, :], poses.rotation[:, None])
    p, arms = p[:, 0], arms[:, 0]
    h = p * [1.0, 1.0, 0.0] / np.hypot(p[..., 0], p[..., 1])[..., None]
    down = np.broadcast_to([0.0, 0.0, -1.0], p.shape)
    batch_first = lambda a: np.moveaxis(a, -1, 0)  # noqa: E731
    np.testing.assert_allclose(batch_first(plane.lh), np.hypot(p[..., 0], p[..., 1]), rtol=1e-14)
    np.testing.assert_allclose(batch_first(plane.height), p[..., 2], rtol=1e-14)
    np.testing.assert_allclose(batch_first(plane.k), np.linalg.norm(p, axis=-1), rtol=1e-14)
    np.testing.assert_allclose(batch_first(plane.g[:, :6]), wrench_matrix(h, arms), atol=1e-13)
    np.testing.assert_allclose(batch_first(plane.g[:, 6:]), wrench_matrix(down, arms), atol=1e-13)
    unit = p / np.linalg.norm(p, axis=-1, keepdims=True)
    np.testing.assert_allclose(batch_first(cat._chord_matrix(plane)), wrench_matrix(unit, arms), atol=1e-13)
    np.testing.assert_allclose(batch_first(plane.gravity), gravity_wrench(mech.robot, poses), rtol=1e-14)


def test_aas_agrees_with_iteration(mech, k2_attitude):
    # the linear F_z(F_l) law of eq (19) makes AAS ~0.1 % low (Tables 2-5 report 0.01-0.14 %)
    it = solve_iteration(mech, K1)
    aas = solve_aas(mech, K1)
    assert np.abs(aas.tension / it.tension - 1).max() < 0.0012
    # AAS satisfies the equilibrium exactly (eqs (26)-(30) are the balance equations)
    net_f, net_m = _independent_balance(mech, K2, k2_attitude, solve_aas(mech, K2, k2_attitude).force)
    assert np.abs(net_f).max() < 1e-8 and np.abs(net_m).max() < 1e-7
    # with a mass-centre offset, both treat the moment of gravity (eq (24) sign) alike
    m = make_mech(mass_centre=(0.22, 0.11, 0.5))
    it = solve_iteration(m, K2, k2_attitude)
    aas = solve_aas(m, K2, k2_attitude)
    assert np.abs(aas.tension / it.tension - 1).max() < 0.0016


def test_batched_equals_one_by_one(mech):
    pos = np.array([[[0.0, 0.0, 140.0], [42.65, 33.73, 149.52]], [[50.0, 0.0, 150.0], [-30.0, -60.0, 160.0]]])
    rot = attitude_towards_point(pos, [0.0, 0.0, 300.0], 0.392)
    it = solve_iteration(mech, pos, rot)
    aas = solve_aas(mech, pos, rot)
    assert it.tension.shape == (2, 2, 6) and aas.force.shape == (2, 2, 6, 3)
    for i in range(2):
        for j in range(2):
            np.testing.assert_allclose(it.tension[i, j], solve_iteration(mech, pos[i, j], rot[i, j]).tension, rtol=1e-10)
            np.testing.assert_allclose(aas.tension[i, j], solve_aas(mech, pos[i, j], rot[i, j]).tension, rtol=1e-12)


def test_non_convergence_names_the_pose(mech):
    # a cabin above the tower tops cannot be held by cables
    pos = np.array([[0.0, 0.0, 140.0], [0.0, 0.0, 400.0]])
    with pytest.raises(ConvergenceError) as err:
        solve_iteration(mech, pos, max_iter=20)
    assert err.value.indices == [(1,)]
    sol = solve_iteration(mech, pos, max_iter=20, raise_on_failure=False)
    np.testing.assert_array_equal(sol.converged, [True, False])
    # AAS has nothing to converge, but flags the pose whose cables would have to push
    np.testing.assert_array_equal(solve_aas(mech, pos).valid, [True, False])


def test_attitude_rule():
    c = np.array([0.0, 0.0, 300.0])
    theta = zenith_angle(K2, c)
    assert np.degrees(theta) == pytest.approx(np.degrees(np.arctan2(np.hypot(42.65, 33.73), 300 - 149.52)), rel=1e-14)
    r = attitude_towards_point(K2, c, 0.392)
    z = r[:, 2]
    assert np.arccos(z[2]) == pytest.approx(0.392 * theta, rel=1e-12)
    # leans towards the centre: horizontal part of z parallel to the horizontal of (c - K2)
    h = (c - K2)[:2]
    assert z[0] * h[1] - z[1] * h[0] == pytest.approx(0.0, abs=1e-15) and z[:2] @ h > 0
    # zero torsion: the rotation axis is horizontal
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-15)
    full = attitude_towards_point(K2, c, 1.0)[:, 2]
    np.testing.assert_allclose(full, (c - K2) / np.linalg.norm(c - K2), atol=1e-15)
    np.testing.assert_allclose(attitude_towards_point(K1, c, 0.392), np.eye(3), atol=1e-15)


def test_table3_needs_the_tilted_attitude(mech):
    # level cabin: 18-56 % off the paper's Table 3
    level = solve_iteration(mech, K2).tension / 1e3
    assert np.abs(level / TABLE3_ITERATION - 1).min() > 0.15
    fit = fit_attitude_factor(mech, K2, TABLE3_ITERATION * 1e3)
    # fitted factor 0.3920; residuals <= 0.05 % (K2 printed to 1 cm moves forces ~15 N = 0.01 %)
    assert fit.factor == pytest.approx(0.392, abs=5e-4)
    assert np.abs(fit.relative_residual).max() < 5e-4
    r = attitude_towards_point(K2, mech.curvature_centre, fit.factor)
    it = solve_iteration(mech, K2, r)
    aas = solve_aas(mech, K2, r)
    np.testing.assert_allclose(aas.tension / 1e3, TABLE3_AAS, rtol=5e-4)
    # the AAS-iteration relative errors of Table 3 (0.01-0.14 %) to within 0.003 points
    paper = (TABLE3_AAS - TABLE3_ITERATION) / TABLE3_ITERATION
    np.testing.assert_allclose((aas.tension - it.tension) / it.tension, paper, atol=3e-5)


def test_a_robot_with_its_own_cable_per_cable_is_solved_cable_by_cable(mech, k2_attitude):
    # a user's catenary robot may give every cable its own EA and weight per length: each
    # cable then reaches its frame point under its own parameters, and the platform balances
    robot = dataclasses.replace(
        mech.robot,
        ea=read_only(mech.ea * np.array([1.0, 0.5, 2.0, 1.0, 0.8, 1.5])),
        cables=(dataclasses.replace(mech.robot.cables[0], weight_per_length=read_only(
            mech.robot.weight_per_length * np.array([1.0, 1.3, 0.7, 2.0, 1.0, 0.5]))),),
    )
    poses = _poses(K2, k2_attitude)
    sol = cat.solve_iteration(robot, poses, tol_length=1e-11, tol_force=1e-8)
    same = cat.solve_iteration(robot, poses, tol_length=np.array(1e-11), tol_force=np.array(1e-8))  # 0-d arrays too
    np.testing.assert_array_equal(same.force, sol.force)
    p, arms = chords(mech, K2, k2_attitude)
    for i in range(6):
        end = catenary_end_point(sol.force[i], sol.unstrained_length[i], robot.ea[i], robot.weight_per_length[i], -1.0)
        np.testing.assert_allclose(end, p[i], atol=1e-10)
    w = np.array([0.0, 0.0, -robot.mass * robot.gravity])
    assert np.abs(w - sol.force.sum(axis=0)).max() < 1e-8
    assert np.abs(np.cross(mech.mass_centre, w) - np.cross(arms, sol.force).sum(axis=0)).max() < 1e-7
    # the uniform robot's forces differ: the parameters are really used per cable
    assert np.abs(sol.tension / solve_iteration(mech, K2, k2_attitude).tension - 1).max() > 1e-3
    aas = cat.solve_aas(robot, poses)
    assert aas.valid and np.abs(aas.tension / sol.tension - 1).max() < 3e-3


def test_each_robot_balances_its_own_weight(mech, k2_attitude):
    # the solvers keep a robot's pose-independent terms (gravity wrench, points) per robot: a
    # heavier copy solved after the original balances its own weight, not the original's
    poses = _poses(K2, k2_attitude)
    light = cat.solve_iteration(mech.robot, poses)
    heavy_robot = dataclasses.replace(mech.robot, mass=2.0 * mech.robot.mass)
    heavy = cat.solve_iteration(heavy_robot, poses, tol_length=1e-11, tol_force=1e-8)
    p, arms = chords(mech, K2, k2_attitude)
    w = np.array([0.0, 0.0, -heavy_robot.mass * heavy_robot.gravity])
    assert np.abs(w - heavy.force.sum(axis=0)).max() < 1e-8
    assert np.abs(np.cross(mech.mass_centre, w) - np.cross(arms, heavy.force).sum(axis=0)).max() < 1e-7
    assert heavy.tension.sum() > 1.5 * light.tension.sum()
    np.testing.assert_array_equal(cat.solve_iteration(mech.robot, poses).force, light.force)


def test_catenary_solvers_refuse_other_robots():
    cogiro = fc.load_robot(fc.shipped_robot("cogiro"))
    for solve in (cat.solve_iteration, cat.solve_aas):
        with pytest.raises(ValueError, match="cogiro: the catenary solvers need six catenary cables"):
            solve(cogiro, np.zeros(6))


def test_poses_that_stop_early_leave_the_others_unchanged(mech):
    # level cabin: these poses converge after 3, 4 and 6 steps, and the one above the towers
    # never; each converged pose of the batch equals its own solve
    pos = np.array([[0.0, -29.9, 174.3], [0.0, 0.0, 400.0], [46.2, -46.5, 119.0], [69.3, 27.3, 160.4]])
    batch = solve_iteration(mech, pos, raise_on_failure=False, max_iter=20)
    assert batch.converged.tolist() == [True, False, True, True]
    assert batch.iterations[[0, 2, 3]].tolist() == [3, 4, 6]
    for i in (0, 2, 3):
        one = solve_iteration(mech, pos[i])
        np.testing.assert_allclose(batch.tension[i], one.tension, rtol=1e-12)
        np.testing.assert_allclose(batch.unstrained_length[i], one.unstrained_length, rtol=1e-14)
        assert batch.iterations[i] == one.iterations
