"""The UFM static model, eqs (1)-(13), through its generated robot: balance, frames,
symmetry, limits, and the one pulley cable model against eqs (7)-(11) as printed."""

import numpy as np
import pytest

from fastcdpr.core.cables.pulley import pulley_cable
from fastcdpr.papers.ufm import mechanism as U
from fastcdpr.papers.ufm.robot import ufm_model, ufm_poses
from fastcdpr.core.robots.model import statics
from fastcdpr.papers.ufm import study as S

DEG = np.pi / 180
rng = np.random.default_rng(11)
THETA = rng.uniform(0, 2 * np.pi, 200)
PHI = rng.uniform(0, 50 * DEG, 200)


def test_star_tilt_eq1_is_continuous_and_as_printed():
    at = lambda deg: np.degrees(U.star_tilt(np.radians(deg)))  # noqa: E731
    assert at(30 - 1e-9) == pytest.approx(at(30 + 1e-9), abs=1e-6)
    assert at(30) == pytest.approx(11.25)
    assert at(20) == pytest.approx(7.5)
    assert at(50) == pytest.approx(-21 * 2500 / 1600 + 93 * 50 / 80 - 189 / 16)
    assert np.all(at(np.linspace(0.1, 89.9, 500)) < np.linspace(0.1, 89.9, 500))  # phi_s < phi


def _printed_cables(design: U.UFMDesign, s_R_m):
    """Pulley centres sp_i (..., 6, 3) and force directions su_i in S by eqs (6)-(11) as
    printed: the law of cosines for alpha and beta, their cosines and sines for eq (10)."""
    b, d = U.anchors(design)
    p = U.pulley_offsets(design) @ np.swapaxes(s_R_m, -1, -2) + [0.0, 0.0, design.z_p]
    bp, dp, bd = b - p, d - p, b - d
    nbp, ndp, nbd = (np.linalg.norm(v, axis=-1) for v in (bp, dp, bd))
    r_u = design.r_u
    alpha = np.arcsin(r_u / nbp) + np.arccos((nbd**2 + nbp**2 - ndp**2) / (2 * nbd * nbp))
    beta = np.arcsin(r_u / ndp) + np.arccos((nbd**2 + ndp**2 - nbp**2) / (2 * nbd * ndp))
    lam = bp[..., :2] / np.linalg.norm(bp[..., :2], axis=-1, keepdims=True)  # eq (10)
    t_a = np.concatenate([-r_u * np.cos(alpha)[..., None] * lam, r_u * np.sin(alpha)[..., None]], -1)
    t_b = np.concatenate([-r_u * np.cos(beta)[..., None] * lam, -r_u * np.sin(beta)[..., None]], -1)
    u, v = bp - t_a, dp - t_b  # tangent point -> B and -> D, eq (11)
    return p, u / np.linalg.norm(u, axis=-1, keepdims=True) + v / np.linalg.norm(v, axis=-1, keepdims=True)


def _balance_in_g(ufm: U.UFM, theta, phi, tension):
    """Net force and moment about M on the platform, built from positions in G by eqs
    (6)-(11) as printed (not from the robot the model uses)."""
    rot = U.orientation(theta, phi)
    pulleys, directions = _printed_cables(ufm.design, rot.s_R_m)
    to_g = lambda v: np.einsum("...ij,...cj->...ci", rot.g_R_s, v)  # noqa: E731
    centre = np.einsum("...ij,j->...i", rot.g_R_s, [0.0, 0.0, ufm.design.z_p])
    forces = to_g(directions) * tension[..., None]
    weight = np.array([0.0, 0.0, -ufm.weight_N])
    net_force = forces.sum(-2) + weight
    net_moment = np.cross(to_g(pulleys) - centre[..., None, :], forces).sum(-2)
    # the same balance about the origin of S must close too (weight acts at M)
    net_moment_origin = np.cross(to_g(pulleys), forces).sum(-2) + np.cross(centre, weight)
    return net_force, net_moment, net_moment_origin


@pytest.mark.parametrize("h_B", [0.0, -0.9])  # above and below the fixed anchors D_i
def test_tensions_balance_the_platform_in_g(preliminary, h_B):
    from dataclasses import replace

    ufm = replace(preliminary, design=replace(preliminary.design, h_B=h_B))
    t = S.tensions(ufm, THETA, PHI)
    f, m, m0 = _balance_in_g(ufm, THETA, PHI, t)
    scale = ufm.weight_N
    assert np.abs(f).max() < 1e-9 * scale
    assert np.abs(m).max() < 1e-9 * scale
    assert np.abs(m0).max() < 1e-9 * scale


@pytest.mark.parametrize("h_B", [0.0, -0.9])
def test_robot_statics_equal_the_printed_equations_and_a_generic_solve(preliminary, h_B):
    """The robot's trigonometry-free structure matrix against eqs (7)-(11) as printed, and
    its chunked square solve against np.linalg.solve pose by pose."""
    from dataclasses import replace

    ufm = replace(preliminary, design=replace(preliminary.design, h_B=h_B))
    st = statics(ufm_model(ufm), ufm_poses(ufm.design.z_p, THETA, PHI))
    _, directions = _printed_cables(ufm.design, U.orientation(THETA, PHI).s_R_m)
    np.testing.assert_allclose(np.swapaxes(st.A[..., :3, :], -1, -2), directions, atol=1e-13)
    fast = S.tensions(ufm, THETA, PHI)
    for i in range(0, len(THETA), 20):
        np.testing.assert_allclose(fast[i], np.linalg.solve(st.A[i], st.q[i]), rtol=1e-10, atol=1e-9 * ufm.weight_N)


def test_printed_mixed_frame_matrix_does_not_balance(preliminary):
    """eq (12) as printed crosses an arm in G with a direction in S and drops gRs from the
    later force columns; its tensions leave the platform far out of balance in G."""
    theta, phi = THETA[:20], PHI[:20]
    rot = U.orientation(theta, phi)
    _, u_s = _printed_cables(preliminary.design, rot.s_R_m)
    arm_g = np.einsum("...ij,cj->...ci", rot.g_R_m, U.pulley_offsets(preliminary.design))
    force_cols = u_s.copy()
    force_cols[..., 0, :] = np.einsum("...ij,...j->...i", rot.g_R_s, u_s[..., 0, :])
    n_printed = np.concatenate([force_cols, np.cross(arm_g, u_s)], axis=-1).swapaxes(-1, -2)
    w = np.zeros(theta.shape + (6,))
    w[..., 2] = -preliminary.weight_N
    t_printed = -np.linalg.solve(n_printed, w[..., None])[..., 0]
    f, m, _ = _balance_in_g(preliminary, theta, phi, t_printed)
    residual = np.hypot(np.linalg.norm(f, axis=-1), np.linalg.norm(m, axis=-1))
    assert residual.max() > 0.05 * preliminary.weight_N


def test_level_platform_shares_the_weight_equally(preliminary):
    t = S.tensions(preliminary, 0.0, 0.0)
    np.testing.assert_allclose(t, t[0], rtol=1e-12)
    _, u = _printed_cables(preliminary.design, np.eye(3))
    assert t.sum() * u[0, 2] == pytest.approx(preliminary.weight_N, rel=1e-12)


def test_three_fold_and_mirror_symmetry(preliminary):
    t = S.tensions(preliminary, THETA, PHI)
    np.testing.assert_allclose(S.tensions(preliminary, THETA + 2 * np.pi / 3, PHI), np.roll(t, 2, axis=-1), rtol=1e-10)
    # mirror about the 90-deg axis swaps the anchors 60<->120, 0<->180, 240<->300
    mirror = [1, 0, 5, 4, 3, 2]
    np.testing.assert_allclose(S.tensions(preliminary, np.pi - THETA, PHI), t[..., mirror], rtol=1e-10)


def test_tensions_positive_over_the_paper_workspace(preliminary):
    theta, phi = np.meshgrid(np.radians(np.arange(0, 360, 5.0)), np.radians(np.arange(0, 36, 2.0)))
    assert np.all(S.tensions(preliminary, theta, phi) > 0)


def test_batched_equals_pose_by_pose(preliminary):
    batched = S.tensions(preliminary, THETA[:, None], PHI[None, :12])
    for i in range(0, 200, 37):
        for j in range(12):
            np.testing.assert_allclose(batched[i, j], S.tensions(preliminary, THETA[i], PHI[j]), rtol=1e-12)
    chunked = S.tensions(preliminary, np.repeat(THETA, 30), np.repeat(PHI, 30))  # > one CHUNK
    assert chunked.shape[0] > S.CHUNK
    np.testing.assert_allclose(chunked[::30], S.tensions(preliminary, THETA, PHI), rtol=1e-12)


def _vertical_pairs(n: int):
    """Frame points B, D on vertical lines (the pulley model's restriction) and centres P."""
    b = rng.normal(size=(n, 3)) + [0, 0, 3]
    d = b + np.stack([np.zeros(n), np.zeros(n), rng.uniform(-2.0, 2.0, n)], -1)
    return b, d, rng.normal(size=(n, 3)) * 0.3


def test_pulley_wrap_is_the_deflection_plus_tangent_offsets():
    b, d, p = _vertical_pairs(40)
    cable = pulley_cable(b, d, p, 0.1)
    bp, dp = b - p, d - p
    angle_p = np.arccos(np.sum(bp * dp, -1) / np.linalg.norm(bp, axis=-1) / np.linalg.norm(dp, axis=-1))
    expected = np.pi - angle_p + np.arcsin(0.1 / np.linalg.norm(bp, axis=-1)) + np.arcsin(0.1 / np.linalg.norm(dp, axis=-1))
    np.testing.assert_allclose(cable.wrap_b + cable.wrap_d, expected, atol=1e-12)


def test_pulley_of_zero_radius_is_a_straight_cable():
    b, d, p = _vertical_pairs(40)
    cable = pulley_cable(b, d, p, 0.0)
    nb, nd = np.linalg.norm(b - p, axis=-1), np.linalg.norm(d - p, axis=-1)
    np.testing.assert_allclose(cable.length, nb + nd, rtol=1e-14)
    np.testing.assert_allclose(cable.direction, (b - p) / nb[:, None] + (d - p) / nd[:, None], atol=1e-14)


@pytest.mark.parametrize("solve", ["solve_batched", "_solve_public"])
def test_singular_structure_matrix_gives_nan_not_a_crash(solve):
    from fastcdpr.core import balance as statics

    m = np.stack([np.eye(6), np.zeros((6, 6)), 2 * np.eye(6)])
    x = getattr(statics, solve)(m, np.ones((3, 6)))
    assert np.isnan(x[1]).all() and np.allclose(x[0], 1) and np.allclose(x[2], 0.5)


def test_the_solve_gufunc_gives_np_linalg_solves_numbers_bit_for_bit():
    from fastcdpr.core import balance as statics

    assert statics._gesv is not None, "this numpy has no solve gufunc: solve_batched is its fallback"
    m, b = rng.standard_normal((4, 50, 6, 6)), rng.standard_normal((4, 50, 6))
    m[1, 3] = 0.0  # a singular matrix in the batch
    m[2, 7] = 1e-60 * np.eye(6)  # regular (its determinant underflows)
    m[3, 9, 2] = m[3, 9, 4]  # two equal rows
    x = statics.solve_batched(m, b)
    assert np.array_equal(x, statics._solve_public(m, b), equal_nan=True)
    assert np.isnan(x[1, 3]).all() and np.isfinite(x[2, 7]).all()
    single = statics.solve_batched(m.astype(np.float32), b.astype(np.float32))  # other types: np.linalg.solve
    assert single.dtype == np.float32


def test_tensions_of_many_designs_in_one_call_equal_one_design_at_a_time(preliminary):
    """Design fields given as arrays (one design per pose row) give the same numbers, bit for
    bit, as one call per design."""
    from dataclasses import replace

    h_b = np.array([0.0, 0.4, -0.3])[:, None]
    r = np.array([2.8, 3.1, 2.6])[:, None]
    many = replace(preliminary, design=replace(preliminary.design, h_B=h_b, r=r))
    t = S.tensions(many, THETA[None, :50], PHI[None, :50])
    for i in range(3):
        one = replace(preliminary, design=replace(preliminary.design, h_B=float(h_b[i, 0]), r=float(r[i, 0])))
        np.testing.assert_array_equal(t[i], S.tensions(one, THETA[:50], PHI[:50]))


def test_pulley_gradient_equals_central_differences():
    from fastcdpr.core.cables.pulley import pulley_gradient

    for shift in (-1.5, 1.5):  # D below and above B
        b, d, p = _vertical_pairs(40)
        d[:, 2] = b[:, 2] + shift + rng.uniform(-0.2, 0.2, 40)
        grad, step = pulley_gradient(b, d, p, 0.1), 1e-6
        for j in range(3):
            e = np.eye(3)[j] * step
            hi, lo = pulley_cable(b, d, p + e, 0.1), pulley_cable(b, d, p - e, 0.1)
            np.testing.assert_allclose(grad.length[:, j], (hi.length - lo.length) / (2 * step), atol=1e-7)
            np.testing.assert_allclose(grad.direction[:, :, j], (hi.direction - lo.direction) / (2 * step), atol=1e-7)
        if shift < 0:  # B above D, true tangents: the length falls at the rate of the force (virtual work)
            np.testing.assert_allclose(grad.length, -pulley_cable(b, d, p, 0.1).direction, atol=1e-12)


def test_component_first_statics_equal_the_straightforward_assembly(preliminary):
    """The all-pulley structure matrix (computed component-first in memory) and the square
    solve without chords, bit for bit against eqs (10)-(11) and arm x u assembled from
    C-ordered arrays, for a 2-d grid of poses and for a batched robot (one design per pose)."""
    from dataclasses import replace

    from fastcdpr.core.cables.pulley import pulley_direction
    from fastcdpr.core.robots.model import gravity_wrench, square_tensions
    from fastcdpr.core.balance import balances, _solve_public

    designs = {n: getattr(preliminary.design, n) * rng.uniform(0.95, 1.05, (20, 10)) for n in U.UFMDesign.names()}
    batched = replace(preliminary, design=U.UFMDesign(**designs))
    for ufm in (preliminary, batched):
        robot = ufm_model(ufm)
        poses = ufm_poses(ufm.design.z_p, THETA[:20, None], PHI[None, :10])
        arms = poses.rotation @ np.swapaxes(robot.platform_points, -1, -2)  # (..., 3, 6), C order
        (pulleys,) = robot.cables
        u = pulley_direction(robot.frame_points, pulleys.far_frame_points,
                             np.swapaxes(arms + poses.position[..., None], -1, -2), pulleys.radius)
        st = statics(robot, poses)
        assert np.array_equal(st.A[..., :3, :], np.stack(u, axis=-2))
        assert np.array_equal(st.A[..., 3:, :], np.cross(arms, np.stack(u, axis=-2), axis=-2))
        assert np.array_equal(st.arms, np.swapaxes(arms, -1, -2))
        A = np.concatenate([np.stack(u, axis=-2), np.cross(arms, np.stack(u, axis=-2), axis=-2)], axis=-2)
        q = -gravity_wrench(robot, poses)
        t = _solve_public(A, q)  # np.linalg.solve on the straightforward assembly
        expected = np.where(balances(A, t, q)[..., None], t, np.nan)
        assert np.array_equal(square_tensions(robot, poses), expected, equal_nan=True)
