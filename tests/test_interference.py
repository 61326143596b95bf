"""Segment distances and the interference of cables with each other and with the platform."""

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core.clearance import segment_distance
from fastcdpr.core.robots import robot_from_text

from .test_robots import SMALL


def _brute(p0, p1, q0, q1, n=401):
    s = np.linspace(0.0, 1.0, n)
    a = p0 + s[:, None] * (p1 - p0)
    b = q0 + s[:, None] * (q1 - q0)
    return np.min(np.linalg.norm(a[:, None] - b[None], axis=-1))


def test_segment_distance_matches_dense_sampling():
    rng = np.random.default_rng(3)
    pts = rng.normal(size=(80, 4, 3))
    pts[:20, 3] = pts[:20, 2] + 2.0 * (pts[:20, 1] - pts[:20, 0])  # parallel pairs
    pts[20:30, 1] = pts[20:30, 0]  # a degenerate (point) segment
    d = segment_distance(pts[:, 0], pts[:, 1], pts[:, 2], pts[:, 3])
    ref = np.array([_brute(*p) for p in pts])
    assert np.all(d <= ref + 1e-12)  # never above any sampled pair
    np.testing.assert_allclose(d, ref, atol=1e-2)
    np.testing.assert_allclose(segment_distance([0, 0, 0], [1, 0, 0], [0.5, 1, -1], [0.5, 1, 1]), 1.0)
    np.testing.assert_allclose(segment_distance([0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0]), np.sqrt(2.0))


def test_cables_sharing_a_point_are_not_reported():
    fast = fc.load_robot(fc.shipped_robot("fast_straight"))
    x = np.zeros((3, 6))
    x[:, 2] = [140.0, 160.0, 200.0]
    x[1, 0] = 40.0
    res = fc.interference(fast, x)
    assert res.cable_cable.shape == (3, 6, 6)
    assert np.isnan(res.cable_cable[:, 0, 1]).all() and np.isnan(res.cable_cable[:, 2, 2]).all()
    np.testing.assert_allclose(res.cable_cable, np.swapaxes(res.cable_cable, -1, -2))
    assert np.all(res.min_cable_cable > 5.0)  # FAST cables are metres apart
    assert np.isinf(res.min_cable_platform).all()  # no body edges in the file


def test_a_cable_through_the_platform_body_is_found():
    text = SMALL.replace("  A1: [0.1, 0.0, 0.0]\n", "  A1: [0.1, 0.0, 0.0]\n  E1: [-0.5, -0.5, 0.2]\n  E2: [-0.5, 0.5, 0.2]\n") \
        .replace("  mass_kg: 1.0\n", "  mass_kg: 1.0\n  body_edges: [[E1, E2], [A1, E1]]\n")
    robot = robot_from_text(text)
    # cable 2 runs from A1 (0.1, 0, 0) to B2 (-1, 0, 3): at height 0.2 it is at x = 0.027, clear of the edge at x = -0.5
    far = fc.interference(robot, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    assert np.isnan(far.cable_platform[0, 1])  # the edge from the cable's own anchor
    assert far.cable_platform[1, 0] == pytest.approx(segment_distance([0.1, 0, 0], [-1, 0, 3], [-0.5, -0.5, 0.2], [-0.5, 0.5, 0.2]))
    # the same edge lowered to the anchor's height and moved onto cable 2's line touches it
    moved = robot_from_text(text.replace("E1: [-0.5, -0.5, 0.2]", "E1: [0.1, -0.5, 0.0]").replace("E2: [-0.5, 0.5, 0.2]", "E2: [0.1, 0.5, 0.0]"))
    assert fc.interference(moved, np.zeros(6)).min_cable_platform == pytest.approx(0.0, abs=1e-12)
