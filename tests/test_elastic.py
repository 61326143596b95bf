"""Stiffness and the first-order worst disturbance of any robot (the API's route, tensions by
fc.tensions) against the UFM study's (the UFM's rigid tensions, X = [t_p; ZYX angles]), central
differences of the full nonlinear model and the rigid-cable limit."""

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core.disturbance_search import displaced
from fastcdpr.core.elastic import elastic_stiffness
from fastcdpr.core.robots.model import statics
from fastcdpr.papers.ufm.disturbance import worst_case
from fastcdpr.papers.ufm.robot import ufm_poses
from fastcdpr.papers.ufm.platform_stiffness import ElasticUFM, rest_state, stiffness


@pytest.fixture(scope="module")
def setting(config, optimised):
    dist = config["ufm"]["disturbance"]
    ea = dist["elastic_modulus_Pa"] * dist["cable_area_m2"]
    robot = fc.load_robot(fc.shipped_robot("ufm_optimised_paper"))
    theta, phi = np.radians([10.0, 75.0, 130.0]), np.radians([30.0, 50.0, 40.0])
    design = config["ufm"]["designs"]["optimised_paper"]
    return robot, ufm_poses(design["z_p"], theta, phi), ElasticUFM(optimised, ea), theta, phi, ea, dist["moment_ratio"]


def test_translational_stiffness_equals_the_ufm_module(setting):
    robot, poses, model, theta, phi, ea, _ = setting
    ours = fc.stiffness(robot, poses, ea_N=ea)
    rest = rest_state(model, theta, phi)
    k_ref, dt_ref, t_ref = stiffness(model, rest, rest.pose)  # X = [t_p; ZYX angles]: same translations
    np.testing.assert_allclose(ours.tension, t_ref, rtol=1e-11)
    scale = np.max(np.abs(k_ref[..., :3]))
    np.testing.assert_allclose(ours.stiffness[..., :3], k_ref[..., :3], atol=1e-6 * scale)
    np.testing.assert_allclose(ours.tension_gradient[..., :3], dt_ref[..., :3], atol=1e-6 * np.max(np.abs(dt_ref)))


def test_first_order_worst_case_equals_the_ufm_module(setting):
    """dT/dX K^-1 does not depend on how rotations are parameterised, so the first-order
    worst case must agree although our X uses small rotations and the UFM's ZYX angles."""
    robot, poses, model, theta, phi, ea, ratio = setting
    ours = fc.disturbance_worst_case(robot, poses, ratio, ea_N=ea)
    ref = worst_case(model, rest_state(model, theta, phi), ratio, iterations=0)
    np.testing.assert_allclose(ours.force_N, ref.first_order_N, rtol=1e-6)
    np.testing.assert_allclose(ours.direction, ref.first_order_direction, atol=1e-5)


def test_stiff_cables_tend_to_the_rigid_limit(setting):
    """EA -> inf: a disturbance only changes the tensions, T = A^-1 (q - Delta F), so the
    critical norm is T_i / (|G_iF| + N_r |G_iM|) with G = -A^-1."""
    robot, poses, _, _, _, ea, ratio = setting
    ours = fc.disturbance_worst_case(robot, poses, ratio, ea_N=ea * 1e4)
    st = statics(robot, poses)
    g = np.linalg.inv(st.A)
    t = np.linalg.solve(st.A, st.q[..., None])[..., 0]
    s_rigid = np.min(t / (np.linalg.norm(g[..., :3], axis=-1) + ratio * np.linalg.norm(g[..., 3:], axis=-1)), axis=-1)
    np.testing.assert_allclose(ours.force_N, s_rigid, rtol=1e-3)


def _net_wrench(robot, poses, rest_length, dx):
    """W = A T - q at the poses displaced by dx = [dp; small rotation about the base axes]."""
    from fastcdpr.core.elastic import cable_lengths

    moved = displaced(poses, dx)
    t = robot.ea * (cable_lengths(robot, moved) / rest_length - 1.0)
    st = statics(robot, moved)
    return (st.A @ t[..., None])[..., 0] - st.q, t


@pytest.mark.parametrize("name", ["cogiro", "ufm_optimised_paper", "cogiro_outlets"])  # straight, pulley, outlet
def test_analytic_stiffness_equals_central_differences(setting, name):
    """K = -dW/dX and dT/dX against central differences of the full nonlinear model, with
    a centre of mass off the platform origin (its moment turns with the platform)."""
    from dataclasses import replace

    from fastcdpr.core.elastic import cable_lengths

    robot = fc.load_robot(fc.shipped_robot(name.removesuffix("_outlets")))
    if name.endswith("_outlets"):  # every cable over a 0.15 m outlet pulley swivelling about a tilted axis
        axis = np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0])
        from fastcdpr.core.cables.outlet import OutletCables

        outlets = OutletCables.from_rows(range(robot.m), [{"radius": 0.15, "axis": axis}] * robot.m)
        robot = replace(robot, cables=(outlets,))
    name = name.removesuffix("_outlets")
    robot = replace(robot, ea=np.full(robot.m, 1e5 if name == "cogiro" else setting[5]),
                    centre_of_mass=np.array([0.1, -0.05, 0.2]), com_in_base=False)
    poses = setting[1] if name != "cogiro" else fc.poses(robot, [[0, 0, 2, 0, 0, 0], [1, 0.5, 2.5, 0.05, 0.02, 0.1]])
    poses = fc.Poses(np.broadcast_to(poses.position, poses.shape + (3,)), poses.rotation, poses.base_rotation)
    tension = fc.tensions(robot, poses, "square" if robot.m == 6 else "closed_form").tension
    ours = elastic_stiffness(robot, poses, tension)
    rest_length = cable_lengths(robot, poses) * robot.ea / (tension + robot.ea)
    step = 1e-6
    k_fd, dt_fd = np.empty_like(ours.stiffness), np.empty_like(ours.tension_gradient)
    for j in range(6):
        dx = np.zeros(poses.shape + (6,))
        dx[..., j] = step
        (w1, t1), (w0, t0) = _net_wrench(robot, poses, rest_length, dx), _net_wrench(robot, poses, rest_length, -dx)
        k_fd[..., j], dt_fd[..., j] = -(w1 - w0) / (2 * step), (t1 - t0) / (2 * step)
    np.testing.assert_allclose(ours.stiffness, k_fd, atol=1e-7 * np.abs(k_fd).max())
    np.testing.assert_allclose(ours.tension_gradient, dt_fd, atol=1e-7 * np.abs(dt_fd).max())


def test_stiffness_needs_ea():
    with pytest.raises(ValueError, match="needs ea_N"):
        fc.stiffness(fc.load_robot(fc.shipped_robot("cogiro")), [0.0, 0.0, 2.0, 0.0, 0.0, 0.0])
