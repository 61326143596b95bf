"""The Robot and its statics where no other test looks (issue 22, part 4): a robot mixing pulley
and straight cables (its own branch of the structure matrix) against the all-pulley and
all-straight branches, the chords of an all-pulley robot, and that a Robot cannot be changed."""

import dataclasses

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core.cables.pulley import pulley_direction
from fastcdpr.core.cables.straight import StraightCables
from fastcdpr.core.robots import robot_from_text
from fastcdpr.core.robots.model import statics

from .test_caspr_models import MODELS


@pytest.fixture(scope="module")
def ufm():
    robot = fc.load_robot(fc.shipped_robot("ufm"))
    assert robot.is_("pulley").all() and robot.m >= 6
    return robot


def _poses(robot, n=5, seed=3):
    rng = np.random.default_rng(seed)
    x = np.zeros((n, 3 + (4 if robot.orientation == "quaternion" else 3)))
    x[:, :3] = rng.normal(0.0, 0.2, (n, 3)) + np.mean(robot.frame_points, axis=0) * [1, 1, 0.5]
    x[:, 3:6] = rng.normal(0.0, 0.05, (n, 3))
    return x


def test_a_robot_mixing_pulley_and_straight_cables_takes_each_column_from_its_model(ufm):
    odd, even = np.arange(1, ufm.m, 2), np.arange(0, ufm.m, 2)
    mixed = dataclasses.replace(ufm, cables=(ufm.cables[0].take(even, even), StraightCables.from_rows(odd, [{}] * len(odd))))
    assert mixed.models == tuple("straight" if i % 2 else "pulley" for i in range(ufm.m))
    straight = dataclasses.replace(ufm, cables=(StraightCables.from_rows(range(ufm.m), [{}] * ufm.m),))
    x = _poses(ufm)
    got, pulleys, chords = statics(mixed, x), statics(ufm, x), statics(straight, x)
    pick = mixed.is_("pulley")
    assert pick.any() and not pick.all()
    np.testing.assert_allclose(got.A[..., pick], pulleys.A[..., pick], rtol=0, atol=1e-13)
    np.testing.assert_allclose(got.A[..., ~pick], chords.A[..., ~pick], rtol=0, atol=1e-13)
    assert not np.allclose(pulleys.A[..., ~pick], chords.A[..., ~pick])  # the two models differ here
    np.testing.assert_array_equal(got.q, pulleys.q)
    np.testing.assert_allclose(got.chords, chords.chords, atol=1e-13)


def test_the_pulley_columns_are_the_resultant_direction_of_the_pulley_model(ufm):
    poses = fc.poses(ufm, _poses(ufm, n=3))
    s = statics(ufm, poses)
    arms = np.einsum("nij,mj->nmi", poses.rotation, ufm.platform_points)
    (pulleys,) = ufm.cables
    u = np.stack(pulley_direction(ufm.frame_points, pulleys.far_frame_points, arms + poses.position[:, None, :], pulleys.radius), axis=-1)
    np.testing.assert_allclose(np.swapaxes(s.A[:, :3, :], -1, -2), u, atol=1e-13)
    np.testing.assert_allclose(np.swapaxes(s.A[:, 3:, :], -1, -2), np.cross(arms, u), atol=1e-12)


def test_the_chords_of_an_all_pulley_robot_run_from_the_pulley_centre_to_the_first_frame_point(ufm):
    x = _poses(ufm, n=4)
    poses = fc.poses(ufm, x)
    s = statics(ufm, poses)
    centres = np.einsum("nij,mj->nmi", poses.rotation, ufm.platform_points) + poses.position[:, None, :]
    np.testing.assert_allclose(s.chords, ufm.frame_points - centres, atol=1e-12)
    np.testing.assert_allclose(s.arms, centres - poses.position[:, None, :], atol=1e-12)
    assert s.chords.shape == (4, ufm.m, 3)


def _robots():
    yaml_robot = fc.load_robot(fc.shipped_robot("cogiro"))
    caspr = fc.load_robot(MODELS / "IPAnema_1" / "IPAnema_1_cables.xml")
    return [yaml_robot, yaml_robot.subset("all"), caspr, caspr.subset("IROS_CASPR_2016")]


@pytest.mark.parametrize("robot", _robots(), ids=lambda r: r.name)
def test_a_robot_cannot_be_changed(robot):
    arrays = [(robot, f.name) for f in dataclasses.fields(robot) if isinstance(getattr(robot, f.name), np.ndarray)]
    assert {"frame_points", "platform_points", "tension_min", "tension_max", "centre_of_mass"} <= {n for _, n in arrays}
    arrays += [(group, f.name) for group in robot.cables for f in dataclasses.fields(group)]  # its models' data
    for owner, name in arrays:
        a = getattr(owner, name)
        assert not a.flags.writeable, name
        if a.size:
            with pytest.raises(ValueError, match="read-only"):
                a.flat[0] = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        robot.mass = 2.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        robot.cables[0].index = np.arange(robot.m)
    with pytest.raises(TypeError):
        robot.cable_sets["mine"] = (0, 1, 2, 3, 4, 5)
    with pytest.raises(TypeError):
        robot.other_cable_sets["mine"] = robot
    assert isinstance(robot.cable_names, tuple) and isinstance(robot.models, tuple)


@pytest.mark.parametrize("robot_file", ["cogiro", "outlets", "ufm"])
@pytest.mark.parametrize("field", ["frame_points", "platform_points"])
def test_a_robot_batched_in_one_field_solves_each_geometry_as_its_own_robot(robot_file, field):
    """A design batch (one geometry per pose, :attr:`Robot.batch_shape`) whose frame points
    alone (with the far pulley points, shifted alike, for pulley cables), or platform points
    alone, carry the batch axis: each geometry's structure matrix, state point and chords equal
    those of the unbatched robot of that geometry (straight cables, cables over outlet pulleys,
    pulley cables)."""
    from .test_outlet import outlet_robot

    base = robot_from_text(outlet_robot(0.15)) if robot_file == "outlets" else \
        fc.load_robot(fc.shipped_robot(robot_file))
    shift = np.random.default_rng(5).normal(0.0, 0.05, (3,) + base.frame_points.shape)
    fields = {field: getattr(base, field) + shift}
    far = {}
    if field == "frame_points" and base.is_("pulley").any():
        (pulleys,) = base.cables
        far = {k: pulleys.far_frame_points + shift[k] * [1.0, 1.0, 0.0] for k in range(3)}
        fields["cables"] = (dataclasses.replace(pulleys, far_frame_points=np.stack(list(far.values()))),)
    batched = dataclasses.replace(base, **fields)
    assert batched.batch_shape == (3,)
    pose = fc.poses(base, np.r_[np.mean(base.frame_points, axis=0) * [1, 1, 0] + [0.1, -0.2, 2.0 if
                                robot_file != "ufm" else -1.0], 0.05, 0.0, 0.1])
    st = statics(batched, pose)
    for k in range(3):
        one = {name: v[k] for name, v in fields.items() if name != "cables"}
        if far:
            one["cables"] = (dataclasses.replace(base.cables[0], far_frame_points=far[k]),)
        one = statics(dataclasses.replace(base, **one), pose)
        for got, expected in zip((st.A, st.q, st.chords), (one.A, one.q, one.chords)):  # q: the batch's or one
            got = np.broadcast_to(got, (3,) + np.shape(expected))
            np.testing.assert_allclose(got[k], expected, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("numbers", [5, 7])
def test_a_pose_vector_of_the_wrong_length_is_refused_naming_the_convention(numbers):
    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    with pytest.raises(ValueError, match=rf"cogiro: a pose vector is \[x, y, z\] \+ 3 xyz numbers, got {numbers}"):
        fc.poses(robot, np.zeros(numbers))


def test_a_robot_without_bodies_or_branches_holds_empty_arrays_of_their_shapes():
    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    assert robot.body_edges.shape == (0, 2, 3) and robot.branch_frame_points.shape == (0, 3)
    assert robot.branch_platform_points.shape == (0, 3)
