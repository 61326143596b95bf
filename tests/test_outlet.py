"""Straight cables over swivelling outlet pulleys (fastcdpr.core.cables.outlet) and robots with
them: the tangent geometry, the straight-cable limit, and the structure matrix as the
derivative of the cable lengths."""

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core.cables.outlet import outlet_cable
from fastcdpr.core.elastic import cable_lengths
from fastcdpr.core.robots import RobotFileError, robot_from_text
from fastcdpr.core.robots.model import statics
from fastcdpr.core.disturbance_search import displaced

RNG = np.random.default_rng(7)


def test_the_cable_leaves_the_pulley_tangentially_in_the_plane_of_the_axis():
    entry, axis, r = np.array([1.0, 2.0, 3.0]), np.array([0.0, 0.6, 0.8]), 0.25
    anchor = RNG.normal(size=(50, 3)) * 2.0
    o = outlet_cable(entry, axis, r, anchor)
    radial = anchor - entry - ((anchor - entry) @ axis)[:, None] * axis
    centre = entry + r * radial / np.linalg.norm(radial, axis=-1, keepdims=True)
    np.testing.assert_allclose(np.linalg.norm(o.tangent - centre, axis=-1), r, rtol=1e-13)  # T on the pulley
    assert np.abs(np.einsum("ni,ni->n", o.tangent - centre, o.direction)).max() < 1e-12  # tangent at T
    # T, A, B, C and the axis lie in one plane (the pulley swivels towards A)
    normal = np.cross(axis, radial)
    assert np.abs(np.einsum("ni,ni->n", o.tangent - entry, normal)).max() < 1e-12
    np.testing.assert_allclose(o.length, r * o.wrap + np.linalg.norm(anchor - o.tangent, axis=-1), rtol=1e-13)
    assert ((o.wrap >= 0) & (o.wrap < 2 * np.pi)).all()
    # fed from above, a cable leaving horizontally at the pulley's lowest point wraps a quarter turn
    level = outlet_cable(np.zeros(3), np.array([0.0, 0.0, 1.0]), r, np.array([5.0, 0.0, -r]))
    assert level.wrap == pytest.approx(np.pi / 2, abs=1e-12) and level.length == pytest.approx(5.0 - r + r * np.pi / 2, rel=1e-14)
    np.testing.assert_allclose(level.tangent, [r, 0.0, -r], atol=1e-15)


def test_zero_radius_is_the_straight_cable():
    entry, axis = np.array([0.5, -1.0, 4.0]), np.array([1.0, 0.0, 0.0])
    anchor = RNG.normal(size=(20, 3))
    chord = entry - anchor
    for r in (1e-7, 1e-9):
        o = outlet_cable(entry, axis, r, anchor)
        np.testing.assert_allclose(o.direction, chord / np.linalg.norm(chord, axis=-1, keepdims=True), atol=10 * r)
        np.testing.assert_allclose(o.length, np.linalg.norm(chord, axis=-1), atol=10 * r)


def test_length_gradient_is_minus_the_direction():
    entry, axis, r = np.zeros(3), np.array([0.0, 0.0, 1.0]), 0.4
    anchor = RNG.normal(size=(10, 3)) * 3.0 + [0.0, 0.0, -2.0]
    o = outlet_cable(entry, axis, r, anchor)
    h = 1e-6
    grad = np.stack([(outlet_cable(entry, axis, r, anchor + h * e).length - outlet_cable(entry, axis, r, anchor - h * e).length) / (2 * h)
                     for e in np.eye(3)], axis=-1)
    np.testing.assert_allclose(grad, -o.direction, atol=1e-8)


def outlet_robot(radius: float) -> str:
    """CoGiRo's points with a pulley of ``radius`` at every frame point, swivelling about the vertical."""
    base = fc.load_robot(fc.shipped_robot("cogiro"))
    pts = "\n".join(f"  B{i + 1}: {b.tolist()}" for i, b in enumerate(base.frame_points))
    anchors = "\n".join(f"  A{i + 1}: {a.tolist()}" for i, a in enumerate(base.platform_points))
    cables = "\n".join(f"- {{name: c{i + 1}, frame_point: B{i + 1}, platform_point: A{i + 1}}}" for i in range(base.m))
    return f"""\
name: outlets
gravity_m_per_s2: 9.81
pose: {{orientation: zyx}}
frame_points_m:
{pts}
platform_points_m:
{anchors}
platform: {{mass_kg: {base.mass}}}
cable_defaults: {{model: straight, tension_min_N: 100.0, tension_max_N: 5000.0, ea_N: 1000000.0, outlet: {{radius_m: {radius:.3e}, axis: [0.0, 0.0, 2.0]}}}}
cables:
{cables}
"""


POSES = np.array([[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.5, 0.1, -0.05, 0.2], [-2.0, 1.0, 1.5, -0.2, 0.1, 0.0]])


def test_structure_matrix_is_minus_the_derivative_of_the_lengths():
    robot = robot_from_text(outlet_robot(0.15))
    assert [g.name for g in robot.cables] == ["outlet"] and np.allclose(robot.cables[0].axis, [0.0, 0.0, 1.0])
    poses = fc.poses(robot, POSES)
    a = statics(robot, poses).A
    h = 1e-6
    grad = np.stack([(cable_lengths(robot, displaced(poses, np.broadcast_to(h * e, (3, 6))))
                      - cable_lengths(robot, displaced(poses, np.broadcast_to(-h * e, (3, 6))))) / (2 * h) for e in np.eye(6)], axis=-2)
    np.testing.assert_allclose(grad, -a, atol=1e-7)
    # the pulleys change the matrix (by about radius / cable length), and r -> 0 removes them
    straight = fc.load_robot(fc.shipped_robot("cogiro"))
    assert np.abs(a - statics(straight, poses).A).max() > 1e-3
    np.testing.assert_allclose(statics(robot_from_text(outlet_robot(1e-9)), poses).A, statics(straight, poses).A, atol=1e-8)
    # every analysis of the API goes through the outlet geometry
    assert fc.tensions(robot, POSES).tension.shape == (3, 8) and fc.margins(robot, POSES).fmi.shape == (3,)
    assert np.isfinite(fc.stiffness(robot, POSES[0]).stiffness).all()


@pytest.mark.parametrize("old, new, message", [
    ("axis: [0.0, 0.0, 2.0]", "axis: [0.0, 0.0, 0.0]", "cables[0].outlet.axis: the swivel axis must not be zero"),
    ("name: c1, frame_point: B1,", "name: c1, model: catenary, ea_N: 1.0, weight_per_length_N_per_m: 1.0, frame_point: B1, outlet: {radius_m: 0.1, axis: [0, 0, 1]},",
     "cables[0].outlet: outlet has no meaning for a catenary cable"),
    ("radius_m: 1.500e-01", "radius_m: -1.500e-01", "cable_defaults.outlet.radius_m: -0.15 is less than or equal to the minimum of 0"),
])
def test_bad_outlets_are_refused(old, new, message):
    text = outlet_robot(0.15)
    assert old in text
    with pytest.raises(RobotFileError) as err:
        robot_from_text(text.replace(old, new), "o.yaml")
    assert message in str(err.value), str(err.value)


def test_an_outlet_pulley_larger_than_the_cable_gives_no_wrench_set():
    """radius_m 1000, the schema's largest (issue 22's fuzz case, 1e6, is now refused at load):
    the cable cannot leave the pulley (NaN geometry); fc.margins raised LinAlgError 'SVD did not
    converge', now every such pose is infeasible with NaN margins, and no method finds tensions."""
    with pytest.raises(RobotFileError, match="radius_m: 1000000.0 is greater than the maximum"):
        robot_from_text(outlet_robot(1e6))
    robot = robot_from_text(outlet_robot(1000.0))
    with np.errstate(invalid="ignore"):
        m = fc.margins(robot, POSES)
        t = [fc.tensions(robot, POSES, method=k) for k in ("closed_form", "minimum_norm", "auto")]
    assert not m.feasible.any() and np.isnan(m.fmi).all() and m.singular.all()
    assert not any(x.feasible.any() for x in t)
