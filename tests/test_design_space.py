"""Design files and design spaces (fastcdpr.core.design.space): decoding positions into one
batched robot, reading them back, the base design reproducing the base robot, patterns, and
refusals that name file, line and key."""

import shutil

import numpy as np
import pytest
import yaml

import fastcdpr as fc
from fastcdpr.core.design.space import DesignFileError, load_design_space

B = [f"B{i}" for i in range(1, 9)]


def design_file(tmp_path, parameters, **extra):
    """A design over a copy of CoGiRo beside it; returns its path."""
    shutil.copy(fc.shipped_robot("cogiro"), tmp_path / "cogiro.yaml")
    data = {"name": "test", "robot": {"file": "cogiro.yaml"}, "parameters": parameters,
            "task": {"list": [[0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.5, 0.0, 0.0, 0.1], [-2.0, 1.0, 1.5, 0.05, 0.0, 0.0]]},
            "measures": {"fmi": {"kind": "min_fmi"}}, "objective": {"goals": [{"measure": "fmi", "sense": "max"}]}, **extra}
    path = tmp_path / "design.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


EVERY_KIND = [
    {"name": "b1_z", "kind": "coordinate", "points": ["B1"], "axis": "z", "bounds": [4.0, 6.0]},
    {"name": "spread", "kind": "scale", "points": ["B2", "B3", "B4"], "axes": ["x", "y"], "bounds": [0.8, 1.2]},
    {"name": "lower_radius", "kind": "radius", "points": ["A1", "A3"], "bounds": [0.4, 0.9]},
    {"name": "ring", "kind": "pattern", "points": ["B5", "B6", "B7", "B8"], "radius_m": {"bounds": [6.0, 9.0]},
     "height_m": 5.4, "phase_deg": {"bounds": [0.0, 90.0]}},
    {"name": "t_min", "kind": "tension", "bound": "min", "cables": ["cable 1", "cable 2"], "bounds": [50.0, 200.0]},
    {"name": "attach_2", "kind": "choice", "cable": "cable 2", "options": ["A2", "A4", "A6"]},
]


def test_decode_encode_round_trip(tmp_path):
    space = load_design_space(design_file(tmp_path, EVERY_KIND))
    assert space.names == ("b1_z", "spread", "lower_radius", "ring.radius_m", "ring.phase_deg", "t_min", "attach_2")
    rng = np.random.default_rng(3)
    x = space.lower + rng.random((7, len(space.names))) * (space.upper - space.lower)
    x[:, -1] = np.floor(x[:, -1]) + 0.5  # a choice reads back as the middle of its cell
    design = space.decode(x)
    assert design.robot.batch_shape == (7, 1)
    np.testing.assert_allclose(space.encode(design), x, rtol=1e-12, atol=1e-12)
    # and the robot holds what the parameters say
    np.testing.assert_array_equal(design.robot.frame_points[:, 0, 0, 2], x[:, 0])
    np.testing.assert_array_equal(design.robot.tension_min[:, 0, :2], np.repeat(x[:, 5:6], 2, axis=1))
    options = space.base_points[[space.point_names.index(p) for p in ("A2", "A4", "A6")]]
    np.testing.assert_array_equal(design.robot.platform_points[:, 0, 1], options[np.floor(x[:, -1]).astype(int)])


def test_base_design_reproduces_the_base_robot():
    problem = fc.load_design(fc.shipped_design("cogiro_frame"))
    x0 = problem.base_position()
    np.testing.assert_array_equal(x0, [[1.0, 1.0]])
    robot = problem.space.decode(x0).robot
    base = fc.load_robot(fc.shipped_robot("cogiro"))
    np.testing.assert_array_equal(robot.frame_points[0, 0], base.frame_points)
    np.testing.assert_array_equal(robot.platform_points[0, 0], base.platform_points)
    poses = problem.task.poses(None)
    ours, theirs = fc.margins(robot, poses), fc.margins(base, poses)
    np.testing.assert_array_equal(ours.fmi[0], theirs.fmi)
    np.testing.assert_array_equal(ours.mmi[0], theirs.mmi)
    np.testing.assert_array_equal(ours.feasible[0], theirs.feasible)
    assert problem.measure(x0).values["workspace"][0] == np.mean(theirs.feasible)


def test_a_pattern_puts_the_points_on_its_circle(tmp_path):
    space = load_design_space(design_file(tmp_path, [EVERY_KIND[3]]))
    x = np.array([[7.5, 30.0], [6.2, 81.0]])
    points = space.decode(x).robot.frame_points[:, 0, 4:8]  # B5..B8, cables 5..8
    np.testing.assert_allclose(np.hypot(points[..., 0], points[..., 1]), np.repeat(x[:, :1], 4, axis=1), rtol=1e-14)
    np.testing.assert_array_equal(points[..., 2], 5.4)
    azimuth = np.degrees(np.arctan2(points[..., 1], points[..., 0]))
    expected = x[:, 1:2] + 90.0 * np.arange(4)
    np.testing.assert_allclose(np.mod(azimuth - expected + 180.0, 360.0) - 180.0, 0.0, atol=1e-10)


def refusal(tmp_path, parameters, **extra) -> str:
    with pytest.raises(DesignFileError) as err:
        fc.load_design(design_file(tmp_path, parameters, **extra))
    return str(err.value)


@pytest.mark.parametrize("entry, needle, key, words", [
    ({"name": "p", "kind": "twist", "points": ["B1"], "bounds": [0, 1]}, "kind: twist", "parameters[0].kind", "twist"),
    ({"name": "p", "kind": "coordinate", "points": ["B1", "Q7"], "axis": "z", "bounds": [0, 1]}, "- Q7", "parameters[0].points[1]", "no point 'Q7'"),
    ({"name": "p", "kind": "coordinate", "points": ["B1"], "axis": "z", "bounds": [2.0, 1.0]}, "- 2.0", "parameters[0].bounds", "must be below the upper"),
    ({"name": "p", "kind": "coordinate", "points": ["B1"], "axis": "z", "bounds": [1.0, 1.0]}, "- 1.0", "parameters[0].bounds", "must be below the upper"),
    ({"name": "cost", "kind": "coordinate", "points": ["B1"], "axis": "z", "bounds": [0, 1]}, "name: cost", "parameters[0].name", "fixed column"),
    ({"name": "p", "kind": "tension", "bound": "max", "cables": ["cable 9"], "bounds": [1, 2]}, "- cable 9", "parameters[0].cables[0]", "no cable 'cable 9'"),
    ({"name": "p", "kind": "argument", "argument": "r", "bounds": [1, 2]}, "kind: argument", "parameters[0].kind", "generator"),
    ({"name": "p", "kind": "scale", "points": ["A1", "A3"], "axes": ["z"], "bounds": [0.5, 2]}, "- A1", "parameters[0].points", "other than 0"),
])
def test_refusals_name_file_line_and_key(tmp_path, entry, needle, key, words):
    message = refusal(tmp_path, [entry])
    text = (tmp_path / "design.yaml").read_text().splitlines()
    line = next(i for i, t in enumerate(text, 1) if needle in t)
    assert message.startswith(f"{tmp_path / 'design.yaml'}:{line}: {key}"), message
    assert words in message


def test_nan_bounds_are_refused_with_their_line(tmp_path):
    path = design_file(tmp_path, [{"name": "p", "kind": "coordinate", "points": ["B1"], "axis": "z", "bounds": [0.0, 1.0]}])
    path.write_text(path.read_text().replace("- 1.0\n", "- .nan\n", 1))
    with pytest.raises(DesignFileError, match=r"design.yaml:\d+: parameters\[0\]\.bounds\[1\]: nan is not a finite number"):
        fc.load_design(path)


def test_overlapping_parameters_and_outside_paths_are_refused(tmp_path):
    both = [EVERY_KIND[0], {"name": "again", "kind": "coordinate", "points": ["B1"], "axis": "z", "bounds": [4.0, 6.0]}]
    assert "writes what parameter 'b1_z' writes" in refusal(tmp_path, both)
    assert "leaves the folder" in refusal(tmp_path, [EVERY_KIND[0]], robot={"file": "../cogiro.yaml"})
    assert "no robot generator 'nope'" in refusal(tmp_path, [EVERY_KIND[0]], robot={"generator": "nope", "arguments": {}})
    message = refusal(tmp_path, [{"name": "r", "kind": "argument", "argument": "r_x", "bounds": [1, 2]}],
                      robot={"generator": "ufm", "arguments": {"rr": 1.0}})
    assert "robot.arguments.rr: unknown argument 'rr'" in message


def test_the_example_design_files_load():
    for name in ("ufm_eq16", "cogiro_frame", "cdfp_table_a1", "cogiro_pareto"):
        problem = fc.load_design(fc.shipped_design(name))
        assert np.all(problem.lower <= problem.base_position()) and np.all(problem.base_position() <= problem.upper)
        assert set(problem.search) >= {"pso", "restarts", "polish", "check"}


def test_the_load_design_example_runs():
    import doctest

    import fastcdpr.core.design.load as module

    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.attempted >= 4 and result.failed == 0


def test_the_example_of_docs_design_md_runs():
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "design.md").read_text()
    (block,) = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    scope = {}
    exec(compile(block, "docs/design.md", "exec"), scope)
    assert scope["m"].values["phi_max_deg"][0] == pytest.approx(38.2924, abs=5e-5)


def test_the_design_file_of_docs_design_md_loads(tmp_path):
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "design.md").read_text()
    (block,) = re.findall(r"```yaml\n(.*?)```", text, flags=re.S)
    (tmp_path / "doc.yaml").write_text(block)
    problem = fc.load_design(tmp_path / "doc.yaml")
    assert problem.names == ("frame_height", "frame_spread")
    assert problem.search["pareto"]["measure"] == "max_tension_N"


def test_measures_naming_nothing_are_refused(tmp_path):
    entry = [EVERY_KIND[0]]
    assert "objective.goals[0].measure: no measure 'nope'" in refusal(
        tmp_path, entry, objective={"goals": [{"measure": "nope", "sense": "max"}]})
    assert "measures.s.tilt: 'fmi' is no tilt_capability measure" in refusal(
        tmp_path, entry, measures={"fmi": {"kind": "min_fmi"}, "s": {"kind": "suspension_margin", "frame_points": ["B1"], "tilt": "fmi"}})
    assert "measures.g.terms.r: no parameter 'r'" in refusal(
        tmp_path, entry, measures={"fmi": {"kind": "min_fmi"}, "g": {"kind": "linear", "terms": {"r": 1.0}}})


def test_generator_arguments_outside_the_robot_files_ranges_are_refused(tmp_path):
    data = yaml.safe_load(fc.shipped_design("ufm_eq16").read_text())
    data["robot"]["arguments"]["r_u"] = -0.1
    path = tmp_path / "ufm.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(DesignFileError, match=r"ufm.yaml:\d+: robot.arguments: generator 'ufm' refuses these arguments: .*radius_m"):
        fc.load_design(path)


def test_round_trip_property(tmp_path_factory):
    """encode(decode(x)) = x for any x in the box (choices at the middle of their cells)."""
    from hypothesis import given, settings, strategies as st

    space = load_design_space(design_file(tmp_path_factory.mktemp("box"), EVERY_KIND))
    unit = st.lists(st.floats(0.0, 1.0), min_size=len(space.names), max_size=len(space.names))

    @settings(max_examples=40, deadline=None)
    @given(st.lists(unit, min_size=1, max_size=5))
    def round_trip(rows):
        x = space.lower + np.array(rows) * (space.upper - space.lower)
        x[:, -1] = np.minimum(np.floor(x[:, -1]), 2.0) + 0.5
        np.testing.assert_allclose(space.encode(space.decode(x)), x, rtol=1e-12, atol=1e-12)

    round_trip()
