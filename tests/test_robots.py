"""Robot files: the loader's refusals, the generated paper robots against the mechanism
classes (to round-off), the shipped files, pose conventions and the CASPR reader."""

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.papers.cdfp import mechanism as C
from fastcdpr.papers.aas import mechanism as T
from fastcdpr.papers.ufm import mechanism as U
from fastcdpr.core.robots import RobotFileError, robot_from_text
from fastcdpr.core.robots.catenary_solvers import solve_aas, solve_iteration
from fastcdpr.papers.cdfp.mechanism import cdfp_poses
from fastcdpr.papers.cdfp.robot import cdfp_robot
from fastcdpr.core.robots.write import robot_yaml
from fastcdpr.papers.aas.mechanism import six_tower_robot
from fastcdpr.papers.ufm.robot import ufm_poses, ufm_robot
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.settings import TiltSearch
from fastcdpr.workflow.paper_robots import write_paper_robots
from fastcdpr.core.robots.model import rotation_from_angles
from fastcdpr.core.rotations import euler_matrix, quaternion_matrix, tilt_matrix
from fastcdpr.papers.ufm import study as S
from fastcdpr.papers.aas.settings import mechanism_from_config
from fastcdpr.core.tilt_search import tilt_limits

from .conftest import ROOT

SMALL = """\
name: small
gravity_m_per_s2: 9.81
pose: {orientation: zyx}
frame_points_m:
  B1: [1.0, 0.0, 3.0]
  B2: [-1.0, 0.0, 3.0]
platform_points_m:
  A1: [0.1, 0.0, 0.0]
platform:
  mass_kg: 1.0
cables:
- {name: c1, model: straight, frame_point: B1, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}
- {name: c2, model: straight, frame_point: B2, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}
- {name: c3, model: straight, frame_point: B1, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}
- {name: c4, model: straight, frame_point: B1, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}
- {name: c5, model: straight, frame_point: B1, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}
- {name: c6, model: straight, frame_point: B1, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}
"""
LAST_CABLE = SMALL.splitlines(keepends=True)[-1]


def test_a_small_robot_file_loads():
    robot = robot_from_text(SMALL)
    assert robot.m == 6 and robot.models == ("straight",) * 6
    np.testing.assert_array_equal(robot.frame_points[1], [-1.0, 0.0, 3.0])
    assert not robot.frame_points.flags.writeable


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("  B2: [-1.0, 0.0, 3.0]", "  B2: [-1.0, 0.0, 3.0]\n  B1: [0.0, 0.0, 3.0]", ":7: 'B1' is written twice (first on line 5)"),
        ("mass_kg: 1.0", "mass_kg: .nan", ":10: platform.mass_kg: nan is not a finite number"),
        ("frame_point: B2,", "frame_point: B9,", ":13: cables[1].frame_point: frame point 'B9' is not defined"),
        ("orientation: zyx", "orientation: yzy", ":3: pose.orientation: 'yzy' is not one of"),
        ("tension_max_N: 10.0}\n- {name: c2", "tension_max_N: -1.0}\n- {name: c2", ":12: cables[0].tension_max_N: -1.0 is less than"),
        ("model: straight, frame_point: B2", "model: pulley, frame_point: B2", ":13: cables[1]: a pulley cable needs frame_points, radius_m"),
        ("{name: c2,", "{name: c1,", ":13: cables[1].name: cable name 'c1' is used twice"),
        ("model: straight, frame_point: B2", "model: pulley, radius_m: 0.1, frame_points: [B1, B2]",
         ":13: cables[1].frame_points: the pulley model needs B1 and B2 on one vertical line"),
        ("  A1: [0.1, 0.0, 0.0]", "  A1: [0.1, 0.0, 0.0", ":9: not valid YAML"),
        ("platform:\n  mass_kg: 1.0", "platform:\n  mass_kg: 1.0\n  colour: red", ":11: platform.colour: Additional properties are not allowed"),
        (LAST_CABLE, LAST_CABLE + "cable_sets:\n  pair: [c1, c2, c1]\n", ":19: cable_sets.pair[2]: cable 'c1' is listed twice"),
        # unordered bounds are named where they are written: the cable, else cable_defaults
        ("tension_min_N: 0.0, tension_max_N: 10.0}\n- {name: c2", "tension_min_N: 20.0, tension_max_N: 10.0}\n- {name: c2",
         ":12: cables[0].tension_min_N: tension_min_N 20.0 > tension_max_N 10.0"),
        ("cables:\n- {name: c1, model: straight, frame_point: B1, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}",
         "cable_defaults: {tension_max_N: 50.0}\ncables:\n- {name: c1, model: straight, frame_point: B1, platform_point: A1, "
         "tension_min_N: 60.0}", ":13: cables[0].tension_min_N: tension_min_N 60.0 > tension_max_N 50.0"),
        ("cables:\n- {name: c1, model: straight, frame_point: B1, platform_point: A1, tension_min_N: 0.0, tension_max_N: 10.0}",
         "cable_defaults: {tension_min_N: 60.0, tension_max_N: 50.0}\ncables:\n- {name: c1, model: straight, frame_point: B1, "
         "platform_point: A1}", ":11: cable_defaults.tension_min_N: tension_min_N 60.0 > tension_max_N 50.0 (for cables[0])"),
    ],
)
def test_bad_robot_files_are_refused_naming_line_and_key(old, new, message):
    assert old in SMALL
    with pytest.raises(RobotFileError) as err:
        robot_from_text(SMALL.replace(old, new), "my.yaml")
    assert str(err.value).startswith("my.yaml") and message in str(err.value), str(err.value)


def test_fewer_than_six_cables_are_refused_at_load_time():
    # a 6-DOF platform needs m >= 6 cables for every analysis (square solve, distribution,
    # wrench set): the file is refused before any analysis, naming the key
    five = SMALL[: SMALL.index("- {name: c6")]
    with pytest.raises(RobotFileError) as err:
        robot_from_text(five, "five.yaml")
    assert str(err.value).startswith("five.yaml:12: cables: 5 cables cannot hold a 6-DOF platform"), str(err.value)


def test_oversized_and_non_mapping_files_are_refused(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_text("# " + "x" * (1 << 20) + "\n" + SMALL)
    with pytest.raises(RobotFileError, match="larger than"):
        fc.load_robot(big)
    with pytest.raises(RobotFileError, match="a mapping of keys"):
        robot_from_text("- 1\n- 2\n")


@pytest.mark.parametrize("name, message", [("missing.yaml", "missing.yaml: cannot read the robot file"),
                                           ("missing_cables.xml", "missing_cables.xml: cannot read the CASPR"),
                                           (".", ": not a file")])
def test_a_path_that_names_no_file_is_refused_naming_it(tmp_path, name, message):
    with pytest.raises(RobotFileError, match=message):
        fc.load_robot(tmp_path / name)


@pytest.mark.parametrize("orientation, values, expected", [
    ("quaternion", [np.cos(0.2), 0.0, np.sin(0.2), 0.0], euler_matrix("ZYX", [0.0, 0.4, 0.0])),
    ("zyz", [0.3, 0.5, -0.3], euler_matrix("ZYZ", [0.3, 0.5, -0.3])),
    ("tilt_torsion", [0.7, 0.4, 0.0], tilt_matrix(0.7, 0.4)),
])
def test_pose_conventions(orientation, values, expected):
    np.testing.assert_allclose(rotation_from_angles(orientation, values), expected, atol=1e-15)


def test_torsion_turns_about_the_tilted_axis():
    r = rotation_from_angles("tilt_torsion", [0.7, 0.4, 0.9])
    np.testing.assert_allclose(r[:, 2], tilt_matrix(0.7, 0.4)[:, 2], atol=1e-15)  # z axis unchanged by torsion
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-15)
    q = rotation_from_angles("quaternion", [2.0, 0.0, 0.0, 0.0])  # normalised
    np.testing.assert_allclose(q, quaternion_matrix([1.0, 0.0, 0.0, 0.0]))


@pytest.fixture(scope="module")
def ufm_design(config):
    return config["ufm"]["designs"]["preliminary"]


@pytest.fixture(scope="module")
def ufm_bot(config, ufm_design):
    return robot_from_text(robot_yaml(ufm_robot(UFM.from_config(config["ufm"]["model"], ufm_design)), "test"))


def test_generated_ufm_gives_todays_tensions(ufm_bot, ufm_design, preliminary):
    theta, phi = np.meshgrid(np.radians(np.arange(0.0, 360.0, 5.0)), np.radians(np.arange(0.0, 55.0, 2.5)), indexing="ij")
    t = fc.tensions(ufm_bot, ufm_poses(ufm_design["z_p"], theta, phi))
    ref = S.tensions(preliminary, theta, phi)
    np.testing.assert_allclose(t.tension, ref, rtol=1e-11, atol=1e-9)
    inside = np.all((ref >= 1000.0) & (ref <= 10000.0), axis=-1)
    np.testing.assert_array_equal(t.feasible, inside)


def test_generated_ufm_gives_todays_phi_max(ufm_bot, ufm_design, preliminary, config):
    search = config["ufm"]["phimax"]
    lo, hi = U.SYMMETRY_SECTOR_DEG  # phi_Max's own azimuths
    theta = np.radians(np.arange(lo, hi + search["azimuth_step_deg"] / 2, search["azimuth_step_deg"]))

    def margins(th, ph):
        t = fc.tensions(ufm_bot, ufm_poses(ufm_design["z_p"], th, ph)).tension
        m = np.concatenate([t - ufm_bot.tension_min, ufm_bot.tension_max - t], axis=-1)
        return np.where(np.isnan(m), -np.inf, m)

    args = (np.radians(search["tilt_upper_deg"]), np.radians(search["scan_step_deg"]), np.radians(search["tolerance_deg"]))
    ours = tilt_limits(margins, theta, *args)
    ref = tilt_limits(lambda th, ph: S.pose_margins(preliminary, th, ph), theta, *args)
    np.testing.assert_allclose(ours.largest, ref.largest, atol=np.radians(search["tolerance_deg"]))
    np.testing.assert_array_equal(ours.binding, ref.binding)
    phi_max_deg, _, _ = S.phi_Max(preliminary, TiltSearch.from_config(search))
    assert np.degrees(np.min(ours.largest)) == pytest.approx(phi_max_deg, abs=2 * search["tolerance_deg"])


def test_generated_cdfp_gives_todays_margin_map(config):
    section = config["cdfp"]
    bot = robot_from_text(robot_yaml(cdfp_robot(section), "test"))
    cdfp = C.CDFP.from_config(section)
    theta, zenith = np.radians(np.arange(0.0, 360.0, 1.0)), np.radians(np.arange(0.0, 51.0, 1.0))
    th, ze = np.meshgrid(theta, zenith, indexing="ij")
    ours = fc.margins(bot, cdfp_poses(cdfp, th, ze))
    ref = C.cdfp_index_map(cdfp, theta, zenith)
    np.testing.assert_allclose(ours.fmi, ref.fmi_N, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(ours.mmi, ref.mmi_Nm, rtol=1e-12, atol=1e-9)
    np.testing.assert_array_equal(ours.feasible, ref.feasible)
    np.testing.assert_allclose(fc.tensions(bot, cdfp_poses(cdfp, th, ze)).tension, ref.tensions_N, rtol=1e-11)


def test_generated_cdfp_branch_matches_the_auxiliary_module(config):
    from fastcdpr.core.robots.model import branch_matrix

    section = config["cdfp"]
    bot = robot_from_text(robot_yaml(cdfp_robot(section), "test"))
    cdfp = C.CDFP.from_config(section)
    one = section["auxiliary"]["one_branch"]
    theta, zenith = np.radians([0.0, 40.0, 200.0]), np.radians([10.0, 30.0, 50.0])
    _, r_bp = C.pitch_rotations(cdfp.schedule, theta, zenith)
    lever = r_bp @ np.array([0.0, 0.0, one["ee_height_m"]])  # by hand: C0 -> C pushes C away from C0
    e = np.array([0.0, 0.0, -cdfp.geometry.distance]) + lever - np.array([0.0, 0.0, one["base_height_m"]])
    e /= np.linalg.norm(e, axis=-1, keepdims=True)
    np.testing.assert_allclose(branch_matrix(bot, cdfp_poses(cdfp, theta, zenith))[..., 0],
                               np.concatenate([e, np.cross(lever, e)], axis=-1), atol=1e-14)
    assert bot.branch_force_max[0] == pytest.approx(0.3 * cdfp.weight_N)


@pytest.mark.parametrize("method, solver", [("iteration", solve_iteration), ("aas", solve_aas)])
def test_generated_six_tower_file_gives_the_studys_cable_forces(config, method, solver):
    # the robot file written by the generator, read back, gives the forces of the robot the
    # aas study solves (mech.robot, built from the same generator without the file)
    mech = mechanism_from_config(config["aas"]["mechanism"])
    bot = robot_from_text(robot_yaml(six_tower_robot(mech), "test"))
    positions = np.array([config["aas"]["poses"]["K1_m"], config["aas"]["poses"]["K2_m"], [50.0, 0.0, 150.0]])
    poses = fc.Poses(positions, T.attitude_towards_point(positions, mech.curvature_centre, 0.5))
    ours = fc.tensions(bot, poses, method=method)
    np.testing.assert_array_equal(ours.tension, solver(mech.robot, poses).tension)
    assert ours.feasible.all()


def test_shipped_paper_robots_are_those_the_config_generates(config, tmp_path):
    for path in write_paper_robots(config, tmp_path):
        shipped = ROOT / "robots" / path.name
        assert shipped.read_text() == path.read_text(), f"{shipped} is stale: regenerate it"


@pytest.mark.parametrize("path", sorted((ROOT / "robots").glob("*.yaml")), ids=lambda p: p.stem)
def test_every_shipped_robot_loads_and_holds_its_platform_somewhere(path):
    robot = fc.load_robot(path)
    assert robot.m >= 6
    if robot.name in ("cogiro", "fast_straight"):
        assert robot.source
        home = np.zeros(6)
        home[2] = 2.0 if robot.name == "cogiro" else 140.0
        assert fc.tensions(robot, home).feasible and fc.workspace(robot, home).feasible


def test_cable_sets_select_cables():
    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    sub = robot.subset("lower_attachments")
    assert sub.cable_names == ("cable 1", "cable 3", "cable 5", "cable 7")
    np.testing.assert_array_equal(sub.platform_points, robot.platform_points[[0, 2, 4, 6]])


@pytest.mark.parametrize("analysis", [fc.tensions, fc.wrench_set, fc.margins, fc.sag_margins, fc.workspace,
                                      fc.stiffness, lambda robot, pose: fc.disturbance_worst_case(robot, pose, 1.0)])
def test_a_cable_set_of_fewer_than_six_cables_is_refused_by_every_analysis_naming_it(analysis):
    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    home = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0]
    with pytest.raises(ValueError, match=r"cogiro\[lower_attachments\] has 4 cables: .* at least 6"):
        analysis(robot.subset("lower_attachments"), home)
    assert fc.tensions(robot.subset("all"), home).feasible  # a set of eight is analysed


# --------------------------------------------------------------------------- CASPR

CASPR = """<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<cables default_cable_set="original">
  <cable_set id="other">
{other}
  </cable_set>
  <cable_set id="original">
{cables}
  </cable_set>
</cables>
"""
CABLE = """    <cable_ideal name="cable {i}" attachment_reference="joint">
      <properties>
        <force_min>120000</force_min>
        <force_max>1200000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>{b}</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>{a}</location>
        </attachment>
      </attachments>
    </cable_ideal>"""


def _fast_xml(tmp_path, name="FAST_cables.xml", count=6):
    fast = fc.load_robot(fc.shipped_robot("fast_straight"))
    cables = "\n".join(
        CABLE.format(i=i + 1, b=" ".join(map(repr, fast.frame_points[i].tolist())), a=" ".join(map(repr, fast.platform_points[i].tolist())))
        for i in range(count)
    )
    path = tmp_path / name
    path.write_text(CASPR.replace("{cables}", cables).replace("{other}", cables.replace("<force_max>1200000<", "<force_max>2e6<")))
    return path, fast


def test_caspr_cable_file_gives_the_same_robot(tmp_path):
    path, fast = _fast_xml(tmp_path)
    robot = fc.load_robot(path, mass_kg=fast.mass)
    assert robot.name == "FAST" and robot.m == 6  # the default set, not the first
    np.testing.assert_array_equal(robot.frame_points, fast.frame_points)
    np.testing.assert_array_equal(robot.platform_points, fast.platform_points)
    np.testing.assert_array_equal(robot.tension_max, fast.tension_max)
    x = np.zeros((2, 6))
    x[:, 2] = [140.0, 200.0]
    np.testing.assert_allclose(fc.margins(robot, x).fmi, fc.margins(fast, x).fmi, rtol=1e-12)
    other = robot.subset("other")  # the other <cable_set>: other cables (here other bounds)
    assert other.name == "FAST[other]" and other.subset("original").subset("other") is other
    np.testing.assert_array_equal(other.tension_max, 2e6)
    np.testing.assert_array_equal(robot.subset("original").tension_max, fast.tension_max)
    five, _ = _fast_xml(tmp_path, "five.xml", count=5)
    with pytest.raises(RobotFileError, match="five.xml:4: cables: 5 cables cannot hold a 6-DOF platform"):
        fc.load_robot(five, mass_kg=1.0)


@pytest.mark.parametrize("text, message", [
    ('<?xml version="1.0"?>\n<!DOCTYPE c [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;">]>\n<cables>&b;</cables>\n',
     "refused: EntitiesForbidden"),
    ('<?xml version="1.0"?>\n<!DOCTYPE c [<!ENTITY e SYSTEM "file:///etc/passwd">]>\n<cables>&e;</cables>\n', "refused"),
    ("<cables>\n  <cable_set id='a'>\n    <cable_ideal name='c'>\n      <properties><force_min>1</force_min></properties>\n"
     "    </cable_ideal>\n  </cable_set>\n</cables>\n", "x.xml:4: <properties> needs <force_max> with 1 number"),
    ("<cables>\n<cable_set id='a'>\n<cable_ideal name='c'><properties><force_min>1</force_min><force_max>2</force_max>"
     "</properties>\n<attachments><attachment><link>0</link><location>1 2</location></attachment></attachments>"
     "</cable_ideal></cable_set></cables>", "x.xml:4: <attachment> needs <location> with 3 numbers"),
    ("<cables><cable_set id='a'>\n<cable_ideal></cable_set></cables>", "x.xml:2: not well-formed XML"),
    ("<bodies_system/>", "x.xml:1: the root element is <bodies_system>"),
])
def test_caspr_reader_refuses_bad_and_malicious_files(tmp_path, text, message):
    path = tmp_path / "x.xml"
    path.write_text(text)
    with pytest.raises(RobotFileError) as err:
        fc.load_robot(path, mass_kg=1.0)
    assert message in str(err.value), str(err.value)
