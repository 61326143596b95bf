"""Elastic UFM stiffness (the core's, in [t_p; ZYX angles]), the disturbance increment method
and the exact worst case."""

from dataclasses import replace

import numpy as np
import pytest

from fastcdpr.papers.ufm import disturbance as D
from fastcdpr.core.elastic import critical_direction
from fastcdpr.papers.ufm.robot import ufm_model, ufm_poses
from fastcdpr.core.robots.model import statics
from fastcdpr.core.cables.pulley import (_forward_gradient, _tangent_gradient, _tangents, pulley_cable,
                                    pulley_cable_and_gradient, pulley_gradient)
from fastcdpr.papers.ufm.mechanism import anchors, pulley_offsets
from fastcdpr.core.rotations import elementary_matrix, skew, zyx_matrix_and_derivatives
from fastcdpr.core import disturbance_search as search
from fastcdpr.core.elastic import cable_lengths
from fastcdpr.core.rotations import zyx_angles
from fastcdpr.papers.ufm.platform_stiffness import ElasticUFM, RestState, cable_tensions, core_poses, rest_state, state, stiffness
from fastcdpr.core.ties import first_minimum

EA = 1.6e11 * 5.94e-5
RATIO = 0.2522
THETA = np.radians(np.array([0.0, 40.0, 90.0, 200.0]))


def net_wrench(model, rest, pose):
    """The net wrench (..., 6) in S about the moment point and the tensions at X = ``pose``."""
    el = state(model, rest, pose)
    return el.wrench, el.tension


def equilibrium(model, rest, load):
    """The core's Newton equilibrium under ``load`` from the rest poses, as X = [t_p; ZYX]."""
    at, el = search.equilibrium(model.robot, core_poses(rest, rest.pose), rest.unstrained, load, model.moment_about)
    return np.concatenate([at.position, zyx_angles(at.rotation)], axis=-1), el.tension


@pytest.fixture(scope="module", params=["platform", "star"])
def model(request, optimised):
    return ElasticUFM(optimised, EA, request.param)


@pytest.fixture(scope="module")
def rest(model):
    return rest_state(model, THETA, np.radians(50.0))


def test_rest_pose_is_in_equilibrium_with_the_rigid_tensions(model, rest):
    w, t = net_wrench(model, rest, rest.pose)
    assert np.abs(w).max() < 1e-9 * model.ufm.weight_N
    np.testing.assert_allclose(t, rest.tension, rtol=1e-9)


def test_zyx_derivatives_match_finite_differences():
    a = np.array([0.3, -0.4, 0.7])
    _, d = zyx_matrix_and_derivatives(a)
    for k in range(3):
        e = np.eye(3)[k] * 1e-6
        fd = (zyx_matrix_and_derivatives(a + e)[0] - zyx_matrix_and_derivatives(a - e)[0]) / 2e-6
        np.testing.assert_allclose(d[k], fd, atol=1e-9)
    np.testing.assert_allclose(zyx_matrix_and_derivatives(a)[0],
                               elementary_matrix("z", a[0]) @ elementary_matrix("y", a[1]) @ elementary_matrix("x", a[2]))


def test_stiffness_equals_full_finite_difference_of_the_wrench(model, rest):
    pose = rest.pose + np.random.default_rng(0).normal(size=rest.pose.shape) * 1e-3
    k_mat, dt, t = stiffness(model, rest, pose)
    h = 1e-6
    fd_w, fd_t = [], []
    for k in range(6):
        e = np.eye(6)[k] * h
        (wp, tp), (wm, tm) = net_wrench(model, rest, pose + e), net_wrench(model, rest, pose - e)
        fd_w.append((wp - wm) / (2 * h))
        fd_t.append((tp - tm) / (2 * h))
    np.testing.assert_allclose(k_mat, -np.stack(fd_w, -1), rtol=0, atol=1e-7 * np.abs(k_mat).max())
    np.testing.assert_allclose(dt, np.stack(fd_t, -1), rtol=0, atol=1e-7 * np.abs(dt).max())
    np.testing.assert_allclose(t, cable_tensions(model, rest, pose), rtol=1e-12)


def _plain_stiffness(model, rest, pose):
    """K = -dW/dX assembled cable by cable: dF_i/dX = J_i [I | darm_i] with J_i = dF_i/dp_i,
    dM_i/dX = [lever_i]x dF_i/dX - [F_i]x dlever_i/dX (the straightforward chain rule)."""
    design = model.ufm.design
    r, dr = zyx_matrix_and_derivatives(pose[3:])
    b, d = anchors(design)
    k_mat = np.zeros((6, 6))
    for i, offset in enumerate(pulley_offsets(design)):
        arm = r @ offset
        centre = pose[:3] + arm
        cable = pulley_cable(b[i], d[i], centre, design.r_u)
        grad = pulley_gradient(b[i], d[i], centre, design.r_u)
        t = model.ea_N * (cable.length / rest.unstrained[i] - 1.0)
        jac = np.outer(cable.direction, model.ea_N / rest.unstrained[i] * grad.length) + t * grad.direction
        d_centre = np.hstack([np.eye(3), np.stack([dr[k] @ offset for k in range(3)], axis=-1)])
        if model.moment_point == "platform":
            lever, d_lever = arm, np.hstack([np.zeros((3, 3)), d_centre[:, 3:]])
        else:
            lever, d_lever = centre, d_centre
        d_force = jac @ d_centre
        k_mat[:3] -= d_force
        k_mat[3:] -= skew(lever) @ d_force - skew(t * cable.direction) @ d_lever
    if model.moment_point == "star":
        k_mat[3:, :3] += skew(-model.ufm.weight_N * rest.base_rotation[2])  # the weight in S, about the origin of S
    return k_mat


def test_stiffness_equals_the_cable_by_cable_chain_rule(model, rest):
    """The weighted cable sums of ``stiffness`` against the plain per-cable assembly."""
    poses = rest.pose + np.random.default_rng(1).normal(size=rest.pose.shape) * 1e-2
    k_mat, _, t = stiffness(model, rest, poses)
    # the increment method's slack test reads these tensions: exactly those of eq (19)
    np.testing.assert_array_equal(t, cable_tensions(model, rest, poses))
    for p in range(poses.shape[0]):
        one = RestState(*(a[p] for a in rest))
        plain = _plain_stiffness(model, one, poses[p])
        np.testing.assert_allclose(k_mat[p], plain, rtol=0, atol=1e-12 * np.abs(plain).max())


def test_tangent_gradient_equals_forward_mode_where_b_is_above_d():
    """pulley_gradient's tangent-geometry path (B above D) against the forward-mode path."""
    rng = np.random.default_rng(5)
    b = rng.normal(size=(200, 3)) + [0.0, 0.0, 1.0]
    d = b - np.stack([np.zeros(200), np.zeros(200), rng.uniform(0.1, 2.0, 200)], -1)
    g = _tangents(b, d, rng.normal(size=(200, 3)) * 0.5 + [0.0, 0.0, -1.0], 0.1)
    tangent, forward = _tangent_gradient(g), _forward_gradient(g)
    np.testing.assert_allclose(tangent.length, forward.length, rtol=0, atol=1e-13)
    np.testing.assert_allclose(tangent.direction, forward.direction, rtol=0, atol=1e-12)


@pytest.mark.parametrize("shift", [-1.0, 1.0, "mixed"])  # D below B (tangent path), above it (forward mode), both
def test_cable_and_gradient_in_one_pass_equal_the_separate_calls(shift):
    rng = np.random.default_rng(6)
    b = rng.normal(size=(50, 3)) + [0.0, 0.0, 1.0]
    sign = np.where(np.arange(50) % 2, 1.0, -1.0) if shift == "mixed" else shift
    d = b + np.stack([np.zeros(50), np.zeros(50), sign * rng.uniform(0.1, 2.0, 50)], -1)
    p = rng.normal(size=(50, 3)) * 0.5 + [0.0, 0.0, -1.0]
    cable, grad = pulley_cable_and_gradient(b, d, p, 0.1)
    for a, e in zip((*cable, *grad), (*pulley_cable(b, d, p, 0.1), *pulley_gradient(b, d, p, 0.1))):
        np.testing.assert_array_equal(a, e)
    for i in (0, 1):  # each cable's numbers do not depend on the other cables of the batch
        alone = pulley_gradient(b[i:i + 1], d[i:i + 1], p[i:i + 1], 0.1)
        np.testing.assert_array_equal(grad.length[i:i + 1], alone.length)
        np.testing.assert_array_equal(grad.direction[i:i + 1], alone.direction)


def test_rung_outcomes_equal_the_plain_loop_as_wrenches_slacken_at_different_steps(optimised):
    """One wrench per pose (its exact worst direction), norms spread so that cables slacken at
    different sub-increments or not at all: the live set shrinks step by step, and each pose's
    step and cable must match a plain loop."""
    model = ElasticUFM(optimised, EA)
    theta = np.radians(np.repeat([30.0, 100.0, 250.0], 8))
    rest = rest_state(model, theta, np.radians(50.0))
    wc = D.worst_case(model, rest, RATIO, iterations=1)
    directions = wc.direction[:, None, :]  # slack at about norm * j / n = the exact worst case
    norms = wc.exact_N * np.tile([0.9, 1.05, 1.3, 1.6, 2.1, 2.6, 3.5, 5.5], 3)
    n = 6
    out = D.apply_level(model, rest, directions, norms, n)
    steps = []
    for p in range(theta.size):
        one = RestState(*(a[p] for a in rest))
        pose, step, cable = one.pose.copy(), 0, -1
        for j in range(1, n + 1):
            pose = pose + np.linalg.solve(stiffness(model, one, pose)[0], directions[p, 0] * norms[p] / n)
            t = cable_tensions(model, one, pose)
            if np.any(t <= 0):
                step, cable = j, int(first_minimum(t))
                break
        steps.append(step)
        assert (out.step[p], out.cable[p], out.wrench[p], out.slack[p]) == (step, cable, 0 if step else -1, step > 0)
    assert len(set(steps) - {0}) >= 3  # slack at several different sub-increments


def test_stiffness_predicts_the_equilibrium_shift(model, rest):
    """K^-1 is the derivative of the equilibrium pose with respect to the disturbance."""
    one = RestState(*(a[:1] for a in rest))
    k_mat, _, _ = stiffness(model, one, one.pose)
    eps = 1e-3 * model.ufm.weight_N
    for k in range(6):
        load = np.eye(6)[k][None] * eps
        plus, _ = equilibrium(model, one, load)
        minus, _ = equilibrium(model, one, -load)
        np.testing.assert_allclose((plus - minus)[0] / (2 * eps), np.linalg.solve(k_mat[0], np.eye(6)[k]),
                                   rtol=1e-4, atol=1e-12)


def test_translational_stiffness_turns_with_the_mechanism(optimised):
    model = ElasticUFM(optimised, EA)
    rest = rest_state(model, np.radians([10.0, 130.0]), np.radians(30.0))
    k_mat, _, _ = stiffness(model, rest, rest.pose)
    rz = elementary_matrix("z", np.radians(120.0))
    np.testing.assert_allclose(k_mat[1, :3, :3], rz @ k_mat[0, :3, :3] @ rz.T, rtol=0, atol=1e-6 * np.abs(k_mat).max())


def test_first_order_worst_case_tends_to_the_rigid_cable_limit(optimised):
    """Stiff cables: the disturbance only changes the tensions, T = -N^-1 (W + Delta F)."""
    stiff = ElasticUFM(optimised, EA * 1e3)
    theta, phi = np.radians([20.0, 90.0]), np.radians(50.0)
    rest = rest_state(stiff, theta, phi)
    wc = D.worst_case(stiff, rest, RATIO, iterations=1)
    a = statics(ufm_model(optimised), ufm_poses(optimised.design.z_p, theta, phi)).A
    inv = np.linalg.inv(a)  # dT/dDeltaF = -N^-1
    s_rigid, _, _ = critical_direction(-inv, rest.tension, RATIO)
    np.testing.assert_allclose(wc.first_order_N, s_rigid, rtol=1e-4)
    np.testing.assert_allclose(wc.exact_N, s_rigid, rtol=1e-3)
    nominal = D.worst_case(ElasticUFM(optimised, EA), rest_state(ElasticUFM(optimised, EA), theta, phi), RATIO, 1)
    assert np.all(np.abs(nominal.first_order_N / s_rigid - 1) > 1e-3)  # the elastic terms matter at nominal EA


def test_exact_worst_case_slackens_a_cable_and_beats_sampling(optimised):
    model = ElasticUFM(optimised, EA)
    theta = np.radians(np.arange(0.0, 360.0, 60.0))
    rest = rest_state(model, theta, np.radians(50.0))
    wc = D.worst_case(model, rest, RATIO)
    at, el = search.equilibrium(model.robot, core_poses(rest, rest.pose), rest.unstrained,
                                wc.exact_N[:, None] * wc.direction, model.moment_about)
    t = el.tension  # those of eq (19) at the equilibrium pose, bit for bit
    np.testing.assert_array_equal(t, model.ea_N * (cable_lengths(model.robot, at) / rest.unstrained - 1.0))
    assert np.abs(t.min(axis=-1)).max() < 1e-4 * optimised.tension_min_N
    np.testing.assert_allclose(np.linalg.norm(wc.direction[:, :3], axis=1), 1.0)
    np.testing.assert_allclose(np.linalg.norm(wc.direction[:, 3:], axis=1), RATIO)
    # no sampled direction slackens a cable at a norm just below it
    dirs = D.wrench_directions(np.array([[7, i] for i in range(theta.size)]), 300, RATIO, "sphere")
    for i in range(theta.size):
        one = RestState(*(np.repeat(a[i:i + 1], 300, 0) for a in rest))
        _, below = equilibrium(model, one, dirs[i] * wc.exact_N[i] * (1 - 1e-4))
        assert below.min() > 0
    # three-fold symmetry of the map
    np.testing.assert_allclose(wc.exact_N[::2], wc.exact_N[0], rtol=1e-6)


def _oracle(model, rest, directions, ladder, n):
    """The paper's steps 1-5 written plainly: one pose, one wrench, one sub-increment at a time."""
    for level in range(ladder.max_levels):
        norm = ladder.norm(level)
        for w, direction in enumerate(directions):
            pose = rest.pose.copy()
            for j in range(1, n + 1):
                k_mat, _, _ = stiffness(model, rest, pose)
                pose = pose + np.linalg.solve(k_mat, direction * norm / n)
                if np.any(cable_tensions(model, rest, pose) <= 0):
                    return level, j, w
    return -1, 0, -1


def test_batched_increment_method_equals_the_plain_loop(optimised):
    model = ElasticUFM(optimised, EA)
    mg = optimised.weight_N
    rest = rest_state(model, np.radians([30.0, 100.0]), np.radians(50.0))
    directions = D.wrench_directions(np.array([[3, 0], [3, 1]]), 6, RATIO, "angles")
    ladder = D.Ladder(0.05 * mg, 0.005 * mg, 40)
    n = 4
    linear = D.increment_method(model, rest, directions, ladder, n, "linear")
    bracket = D.increment_method(model, rest, directions, ladder, n, "bracket", guess_level=np.array([0, 30]))
    for p in range(2):
        one = RestState(*(a[p] for a in rest))
        level, j, w = _oracle(model, one, directions[p], ladder, n)
        assert linear.level[p] == level == bracket.level[p]
        assert linear.force_norm_N[p] == pytest.approx(j / n * ladder.norm(level))
        np.testing.assert_array_equal(linear.direction[p], directions[p, w])
        np.testing.assert_array_equal(bracket.direction[p], directions[p, w])


def test_sampling_is_seeded_and_unit():
    a = D.wrench_directions(np.array([[1, 2, 3]]), 50, RATIO, "angles")
    b = D.wrench_directions(np.array([[1, 2, 3]]), 50, RATIO, "angles")
    c = D.wrench_directions(np.array([[1, 2, 4]]), 50, RATIO, "sphere")
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    np.testing.assert_allclose(np.linalg.norm(c[..., :3], axis=-1), 1.0)
    np.testing.assert_allclose(np.linalg.norm(c[..., 3:], axis=-1), RATIO)
    with pytest.raises(ValueError, match="sampling"):
        D.unit_vectors(np.random.default_rng(0), (3,), "cube")


def test_bad_model_arguments_are_rejected(optimised):
    with pytest.raises(ValueError, match="moment_point"):
        ElasticUFM(optimised, EA, "elsewhere")
    with pytest.raises(ValueError, match="ea_N"):
        ElasticUFM(replace(optimised), -1.0)
    many = replace(optimised, design=replace(optimised.design, r_p=np.array([1.6, 1.7])))
    with pytest.raises(ValueError, match="one design"):
        ElasticUFM(many, EA).robot


def test_zyx_rate_matrix_is_the_angular_velocity_of_the_angle_rates():
    from fastcdpr.core.rotations import zyx_rate_matrix

    angles = np.random.default_rng(3).uniform(-1.5, 1.5, (20, 3))
    r, d = zyx_matrix_and_derivatives(angles)
    spin = d @ np.swapaxes(r, -1, -2)[:, None]  # [omega_k]x = dR/dangle_k R^T
    omega = np.stack([spin[..., 2, 1], spin[..., 0, 2], spin[..., 1, 0]], axis=-1)  # (20, k, 3)
    np.testing.assert_allclose(zyx_rate_matrix(angles), np.swapaxes(omega, -1, -2), atol=1e-15)


@pytest.mark.parametrize("displaced", [False, True])
def test_the_generic_stiffness_in_zyx_angles_is_the_platform_stiffness(model, rest, displaced):
    """The core's K (any robot, small rotations) of the UFM's robot, taken to [t_p; ZYX angles]
    by :func:`fastcdpr.core.elastic.in_zyx_angles`, is the UFM's eq (22) K and dT/dX, at the
    rest poses and at displaced ones (tensions eq (19) of the pose). (Before issue 23 this
    compared it with the UFM's hand-written kernel, to 1e-12, which it then replaced; the
    finite-difference and cable-by-cable tests above check that kernel's replacement.) About the
    star origin (moment point 'star') the moment is m_M + t_p x F: K_S = K_M + [t_p]x K_F, plus
    [F]x on the translation columns where the net force F is not zero (displaced poses),
    written out here against :func:`fastcdpr.core.elastic.about_point`."""
    from fastcdpr.core.elastic import elastic_stiffness, in_zyx_angles
    from fastcdpr.core.robots.model import Poses
    from fastcdpr.core.rotations import euler_matrix

    pose = rest.pose + displaced * np.random.default_rng(5).normal(0.0, [0.02] * 3 + [0.01] * 3, rest.pose.shape)
    k_zyx, dt_zyx, t = stiffness(model, rest, pose)
    robot = replace(ufm_model(model.ufm), ea=np.full(6, model.ea_N))
    base = ufm_poses(model.ufm.design.z_p, THETA, np.radians(50.0)).base_rotation
    small = elastic_stiffness(robot, Poses(pose[:, :3], euler_matrix("ZYX", pose[:, 3:]), base), t)
    el = in_zyx_angles(small, pose[:, 3:])
    k = el.stiffness.copy()
    if model.moment_point == "star":
        k[:, 3:] += skew(pose[:, :3]) @ el.stiffness[:, :3]
        k[:, 3:, :3] += skew(net_wrench(model, rest, pose)[0][:, :3])
        assert displaced or np.abs(net_wrench(model, rest, pose)[0][:, :3]).max() < 1e-6 * model.ufm.weight_N
    np.testing.assert_allclose(k, k_zyx, rtol=0, atol=1e-12 * np.abs(k_zyx).max())
    np.testing.assert_allclose(el.tension_gradient, dt_zyx, rtol=0, atol=1e-12 * np.abs(dt_zyx).max())
    assert not np.allclose(small.stiffness[:, :, 3:], k_zyx[:, :, 3:], rtol=1e-3)  # the change of coordinates matters
