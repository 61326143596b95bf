"""The exact worst disturbance of any robot (fastcdpr.core.disturbance_search): Newton
equilibria against an independent net wrench, the exact onset against the first order and
against a dense sampling of directions, and the UFM's worst case against today's tables."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

import fastcdpr as fc
from fastcdpr.core import disturbance_search as search
from fastcdpr.core.elastic import cable_lengths, unstrained_lengths
from fastcdpr.core.robots.model import statics
from fastcdpr.papers.ufm import disturbance as D
from fastcdpr.papers.ufm.disturbance_study import elastic_model
from fastcdpr.papers.ufm.platform_stiffness import rest_state
from fastcdpr.papers.ufm.settings import Disturbance
from fastcdpr.workflow.tolerances import DISTURBANCE
from tests.conftest import ROOT

RATIO = 0.25
POSES = [[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.5, 0.05, 0.02, 0.1]]


def cogiro(ea_N: float):
    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    robot = replace(robot, ea=np.full(robot.m, ea_N), centre_of_mass=np.array([0.1, -0.05, 0.2]), com_in_base=False)
    poses = fc.poses(robot, POSES)
    poses = fc.Poses(np.broadcast_to(poses.position, poses.shape + (3,)), poses.rotation)
    return robot, poses, unstrained_lengths(robot, poses, fc.tensions(robot, poses).tension)


def independent_wrench(robot, poses, unstrained):
    """A T - q from the structure matrix of statics and eq (19) tensions of cable_lengths."""
    t = robot.ea * (cable_lengths(robot, poses) / unstrained - 1.0)
    st = statics(robot, poses)
    return (st.A @ t[..., None])[..., 0] - st.q, t


@pytest.mark.parametrize("moment_about", [None, np.array([0.5, -1.0, 0.0])])
def test_newton_equilibrium_balances_the_load(moment_about):
    robot, poses, unstrained = cogiro(1e5)
    load = np.array([[150.0, -80.0, 200.0, 20.0, 10.0, -15.0], [-60.0, 120.0, -90.0, -5.0, 25.0, 10.0]])
    at, el = search.equilibrium(robot, poses, unstrained, load, moment_about)
    w, t = independent_wrench(robot, at, unstrained)
    if moment_about is not None:  # the moment about o: M + (p - o) x F
        w[..., 3:] += np.cross(at.position - moment_about, w[..., :3])
    assert np.abs(w + load).max() < 1e-9 * robot.weight
    np.testing.assert_allclose(el.tension, t, rtol=1e-12)
    assert np.abs(at.position - poses.position).max() > 1e-3  # the load did move the platform


def test_exact_onset_tends_to_the_first_order_as_the_cables_stiffen():
    """Stiffer cables move the platform less before a cable slackens: the exact worst case
    approaches the first-order one, the gap shrinking about as 1/EA."""
    gaps = []
    for ea in (1e5, 1e6, 1e7):
        robot, poses, unstrained = cogiro(ea)
        wc = search.worst_case(robot, poses, unstrained, RATIO)
        gaps.append(np.abs(wc.exact_N / wc.first_order_N - 1))
    gaps = np.array(gaps)
    assert np.all(gaps[0] > 1e-4)  # the nonlinearity shows at EA = 1e5 N
    assert np.all(gaps[1:] < 0.3 * gaps[:-1])  # and fades with the stiffness


def test_exact_onset_is_a_root_and_no_sampled_direction_is_weaker():
    """At the exact worst case a cable is just slack; along 400 random directions per pose,
    no equilibrium just below its norm has a slack cable."""
    robot, poses, unstrained = cogiro(1e5)
    wc = search.worst_case(robot, poses, unstrained, RATIO)
    at, el = search.equilibrium(robot, poses, unstrained, wc.exact_N[:, None] * wc.direction)
    assert np.abs(el.tension.min(axis=-1)).max() < 1e-6 * robot.weight  # a cable just slack
    np.testing.assert_array_equal(np.argmin(el.tension, axis=-1), wc.cable)
    k = 400
    rng = np.random.default_rng(11)
    f, m = rng.normal(size=(2, 2, k, 3))
    directions = np.concatenate([f / np.linalg.norm(f, axis=-1, keepdims=True),
                                 RATIO * m / np.linalg.norm(m, axis=-1, keepdims=True)], axis=-1)  # (2 poses, k, 6)
    many = fc.Poses(np.repeat(poses.position, k, 0), np.repeat(poses.rotation, k, 0))

    def slack(factor):  # per pose, how many sampled directions slacken a cable at factor x the exact norm
        _, at = search.equilibrium(robot, many, np.repeat(unstrained, k, 0),
                                   (directions * (factor * wc.exact_N)[:, None, None]).reshape(-1, 6))
        return (at.tension.min(axis=-1) <= 0).reshape(2, k).sum(axis=1)

    assert np.all(slack(1 - 1e-6) == 0)  # none below the exact onset (bisected to rtol 1e-8)
    assert np.all(slack(1.1) > 0)  # and the sampling's best comes within 10 % of it (measured: 2 and 5 of 400)


def test_the_ufms_worst_case_is_todays(config, optimised):
    """The UFM's exact worst case, now the core's search, against the disturbance table of
    tests/baseline (the UFM's own Newton, bisection and re-alignment before issue 23), at the
    table's tilts and a few azimuths, to the table's tolerance (bisection rtol 1e-8)."""
    settings = config["ufm"]["disturbance"]
    table = pd.read_parquet(ROOT / "tests" / "baseline" / "ufm" / "disturbance.parquet")
    table = table[(table.method == "worst_case") & table.theta_deg.isin([0.0, 40.0, 130.0, 250.0])]
    model = elastic_model(optimised, Disturbance.from_config(settings))
    assert len(table) == 8
    for phi, rows in table.groupby("phi_deg"):
        wc = D.worst_case(model, rest_state(model, np.radians(rows.theta_deg.to_numpy()), np.radians(phi)),
                          settings["moment_ratio"], settings["worst_case_iterations"])
        np.testing.assert_allclose(wc.exact_N / optimised.weight_N, rows.norm_F_mg, rtol=DISTURBANCE.rtol, atol=0)
        np.testing.assert_array_equal(wc.cable + 1, rows.slack_cable)


def test_the_api_keeps_the_first_order_by_default_and_gives_the_exact_on_request():
    robot, poses, unstrained = cogiro(1e5)
    first = fc.disturbance_worst_case(robot, POSES, RATIO)
    exact = fc.disturbance_worst_case(robot, POSES, RATIO, search="exact")
    wc = search.worst_case(robot, poses, unstrained, RATIO)
    np.testing.assert_allclose(first.force_N, wc.first_order_N, rtol=1e-12)  # rest T given, or from L0 (eq (19))
    np.testing.assert_array_equal(exact.force_N, wc.exact_N)
    np.testing.assert_array_equal(exact.direction, wc.direction)
    with pytest.raises(ValueError, match="search must be"):
        fc.disturbance_worst_case(robot, POSES, RATIO, search="sampled")
