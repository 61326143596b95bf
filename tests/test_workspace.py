"""Tilt-limit search: synthetic limits with known answers, the UFM profile, PSO agreement."""

import numpy as np
import pytest

from fastcdpr.studies.ufm import pose_margins
from fastcdpr.optimize import PSOSettings
from fastcdpr.workspace import tilt_limit_pso, tilt_limits

DEG = np.pi / 180
TOL = 1e-5 * DEG
SETTINGS = PSOSettings(n_particles=20, iterations=60, seed=5, w=0.73, c1=1.5, c2=1.5)


def _island_margins(theta, phi):
    """Feasible on [0, a(theta)] and [b, c], with a = 20 + 5 sin(theta) deg, b = 40, c = 55 deg."""
    theta, phi = np.broadcast_arrays(theta, phi)
    a = (20 + 5 * np.sin(theta)) * DEG
    outside_gap = np.maximum(a - phi, phi - 40 * DEG)
    return np.stack([outside_gap, 55 * DEG - phi], axis=-1)


def test_synthetic_limits_with_a_feasibility_gap():
    theta = np.linspace(0, 2 * np.pi, 13)
    limits = tilt_limits(_island_margins, theta, 90 * DEG, 0.25 * DEG, TOL)
    np.testing.assert_allclose(limits.largest, 55 * DEG, atol=TOL)
    np.testing.assert_allclose(limits.connected, (20 + 5 * np.sin(theta)) * DEG, atol=TOL)
    assert np.all(limits.binding == 1)


def test_feasible_to_the_top_and_nowhere():
    always = lambda t, p: np.ones(np.broadcast(t, p).shape + (1,))  # noqa: E731
    never = lambda t, p: -np.ones(np.broadcast(t, p).shape + (1,))  # noqa: E731
    top = tilt_limits(always, [0.0, 1.0], 90 * DEG, DEG, TOL)
    assert np.all(top.largest == 90 * DEG) and np.all(top.connected == 90 * DEG) and np.all(top.binding == -1)
    none = tilt_limits(never, [0.0], 90 * DEG, DEG, TOL)
    assert np.isnan(none.largest).all() and np.isnan(none.connected).all()


def test_bad_search_settings_are_rejected():
    with pytest.raises(ValueError, match="tolerance"):
        tilt_limits(_island_margins, [0.0], 90 * DEG, 0.1 * DEG, 1.0 * DEG)


def test_ufm_limit_is_a_boundary_and_threefold(preliminary):
    theta = np.radians(np.arange(0, 360, 1.0))
    limits = tilt_limits(lambda t, p: pose_margins(preliminary, t, p), theta, 90 * DEG, 0.25 * DEG, TOL)
    inside = pose_margins(preliminary, theta, limits.largest)
    outside = pose_margins(preliminary, theta, limits.largest + 2 * TOL)
    assert np.all(inside >= 0)
    assert np.all(np.any(outside < 0, axis=-1) | (limits.largest >= 90 * DEG - TOL))
    np.testing.assert_allclose(np.roll(limits.largest, -120), limits.largest, atol=2 * TOL)
    # mirror symmetry about the 90-deg axis: phi_max(180 - theta) = phi_max(theta)
    np.testing.assert_allclose(limits.largest[(180 - np.arange(360)) % 360], limits.largest, atol=2 * TOL)


@pytest.mark.parametrize("azimuth_deg", [0.0, 50.0, 80.0, 150.0])
def test_pso_agrees_with_exact_search(preliminary, azimuth_deg):
    margins = lambda t, p: pose_margins(preliminary, t, p)  # noqa: E731
    exact = tilt_limits(margins, [azimuth_deg * DEG], 90 * DEG, 0.25 * DEG, TOL).largest[0]
    pso = tilt_limit_pso(margins, azimuth_deg * DEG, 90 * DEG, SETTINGS)
    assert pso <= exact + TOL  # PSO returns a feasible point: never above the exact limit
    assert pso == pytest.approx(exact, abs=0.01 * DEG)
