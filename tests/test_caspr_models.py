"""CASPR's 11 spatial models (tests/data/caspr) loaded whole: bodies file, every cable set, the
rotating pulleys of CAROCA against CASPR's own construction and a hand-computed case, and every
refusal naming the XML file and line of its element."""

import xml.etree.ElementTree as plain_et  # the test's own reading of trusted test data
from pathlib import Path

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core.cables.outlet import outlet_cable
from fastcdpr.core.robots import RobotFileError
from fastcdpr.core.robots.model import UnknownCableSet, statics

MODELS = Path(__file__).parent / "data" / "caspr" / "models"
CABLE_FILES = sorted(MODELS.glob("*/*_cables.xml"))
REFUSED = {"MACARM": ":119: cables[7].name: cable name '1' is used twice (first on line 7, cables[0])"}


def _expected(cables: Path) -> tuple[dict, float, list, list]:
    """Cable count per set, mass, centre of mass and q_initial, read with the standard parser."""
    root = plain_et.parse(cables).getroot()
    counts = {s.get("id"): len(s.findall("cable_ideal")) for s in root.findall("cable_set")}
    link = plain_et.parse(cables.with_name(cables.name.replace("_cables", "_bodies"))).getroot().find("links/link_rigid")
    com = [float(v) for v in link.findtext("physical/com_location").split()]
    return counts, float(link.findtext("physical/mass")), com, [float(v) for v in link.find("joint").get("q_initial").split()]


def _cables_of(cable_set, com) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frame points, platform points (link frame) and [force_min, force_max] of a <cable_set>,
    read with the standard parser."""
    def vector(element, tag):
        return [float(v) for v in element.findtext(tag).split()]

    frame, platform, bounds = [], [], []
    for cable in cable_set.findall("cable_ideal"):
        for att in cable.find("attachments"):
            if att.tag == "base_rotating_pulley":
                frame.append(vector(att, "fixed_location"))
            elif att.findtext("link").strip() == "0":
                frame.append(vector(att, "location"))
            else:
                shift = com if cable.get("attachment_reference") == "com" else [0.0, 0.0, 0.0]
                platform.append(np.add(vector(att, "location"), shift))
        bounds.append([float(cable.findtext("properties/force_min")), float(cable.findtext("properties/force_max"))])
    return np.array(frame), np.array(platform), np.array(bounds)


def test_the_test_copies_are_all_eleven_models_with_the_licence():
    assert len(CABLE_FILES) == 11
    assert "BSD 3-Clause" in (MODELS.parent / "LICENSE-CASPR").read_text()
    assert sum(len(_expected(p)[0]) for p in CABLE_FILES) == 19


@pytest.mark.parametrize("cables", CABLE_FILES, ids=lambda p: p.parent.name)
def test_every_model_loads_with_its_bodies_and_every_cable_set(cables):
    counts, mass, com, q_initial = _expected(cables)
    if cables.parent.name in REFUSED:
        with pytest.raises(RobotFileError) as err:
            fc.load_robot(cables)
        assert str(err.value) == f"{cables}{REFUSED[cables.parent.name]}"
        return
    robot = fc.load_robot(cables)
    default = plain_et.parse(cables).getroot().get("default_cable_set")
    assert robot.m == counts[default] and robot.mass == mass and robot.weight == pytest.approx(9.81 * mass)
    np.testing.assert_array_equal(robot.centre_of_mass, com)
    assert set(robot.other_cable_sets) == set(counts)
    for name, count in counts.items():
        sub = robot.subset(name)
        assert sub.m == count and sub.mass == mass and sub.name == f"{robot.name}[{name}]"
        frame, platform, bounds = _cables_of(plain_et.parse(cables).getroot().find(f"cable_set[@id='{name}']"), com)
        np.testing.assert_array_equal(sub.frame_points, frame)
        np.testing.assert_allclose(sub.platform_points, platform, rtol=0, atol=1e-15)
        np.testing.assert_array_equal(np.stack([sub.tension_min, sub.tension_max], axis=-1), bounds)
        s = statics(sub, q_initial)  # the load at CASPR's initial pose: the weight, at the centre of mass
        np.testing.assert_allclose(s.q[:3], [0.0, 0.0, 9.81 * mass], rtol=1e-15)
        np.testing.assert_allclose(s.q[3:], np.cross(com, [0.0, 0.0, 9.81 * mass]), atol=1e-12)
    with pytest.raises(UnknownCableSet, match=r"has no cable set 'nope' \(known: " + ", ".join(sorted(counts))):
        robot.subset("nope")


def test_caspr_and_the_platform_mass_change_the_answer_cogiro():
    """The bodies file matters (issue 22: massless CoGiRo held every pose): CoGiRo's 91 kg
    platform at its initial pose needs tensions whose resultant is its weight."""
    robot = fc.load_robot(MODELS / "CoGiRo" / "CoGiRo_cables.xml")
    q0 = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0]
    t = fc.tensions(robot, q0)
    s = statics(robot, q0)
    assert t.feasible
    np.testing.assert_allclose(s.A @ t.tension, s.q, atol=1e-9 * robot.weight)
    assert np.sum(s.A[2] * t.tension) == pytest.approx(robot.weight)


def test_an_unknown_cable_set_of_a_robot_file_names_the_known_ones():
    robot = fc.load_robot(fc.shipped_robot("cogiro"))
    with pytest.raises(UnknownCableSet, match=r"cogiro has no cable set 'upper' \(known: all, lower_attachments\)"):
        robot.subset("upper")


# --------------------------------------------------------------------------- rotating pulleys


def _caspr_pulley_exit(r_f, v_f, r_b, radius):
    """CASPR's BaseRotatingPulleyAttachment.ComputePulleyLeavingLocation (cross products): the
    point where the cable leaves the pulley towards r_b."""
    n = np.cross(v_f, r_b - r_f)
    n_unit = n / np.linalg.norm(n)
    v_fc = np.cross(n, v_f)
    r_c = r_f + radius * v_fc / np.linalg.norm(v_fc)
    rho = radius / np.linalg.norm(r_b - r_c)
    return r_c + rho**2 * (r_b - r_c) - rho * np.sqrt(1 - rho**2) * np.cross(n_unit, r_b - r_c)


def test_carocas_rotating_pulleys_are_outlet_pulleys_as_caspr_computes_them():
    robot = fc.load_robot(MODELS / "CAROCA" / "CAROCA_cables.xml").subset("with_rotating_pulleys")
    (outlets,) = robot.cables
    np.testing.assert_array_equal(outlets.radius, 0.045)
    np.testing.assert_array_equal(outlets.axis, np.tile([0.0, 0.0, -1.0], (8, 1)))  # towards the winch
    np.testing.assert_array_equal(robot.frame_points[0], [1.659, -2.850, 3.221])  # <fixed_location>
    pose = np.array([0.3, -0.2, 1.2, 0.1, -0.05, 0.2])
    s = statics(robot, pose)
    anchors = s.arms + pose[:3]
    for i in range(robot.m):
        exit_point = _caspr_pulley_exit(robot.frame_points[i], np.array([0.0, 0.0, 1.0]), anchors[i], 0.045)
        u = (exit_point - anchors[i]) / np.linalg.norm(exit_point - anchors[i])
        np.testing.assert_allclose(s.A[:3, i], u, atol=1e-12)
    plain = fc.load_robot(MODELS / "CAROCA" / "CAROCA_cables.xml").subset("original")  # same points, no pulley
    assert not np.allclose(s.A, statics(plain, pose).A, atol=1e-4) and np.allclose(s.A, statics(plain, pose).A, atol=0.05)


PULLEY_MODEL = """<cables default_cable_set="s"><cable_set id="s">
<cable_ideal name="p"><properties><force_min>1</force_min><force_max>100</force_max></properties><attachments>
<base_rotating_pulley><fixed_location>0 0 0</fixed_location><pulley_radius>1</pulley_radius>
<cable_entry_vector>0 0 1</cable_entry_vector></base_rotating_pulley>
<attachment><link>1</link><location>0 0 0</location></attachment></attachments></cable_ideal>
{others}</cable_set></cables>
"""
OTHER = ("<cable_ideal name='c{i}'><properties><force_min>1</force_min><force_max>100</force_max></properties><attachments>"
         "<attachment><link>0</link><location>{b}</location></attachment>"
         "<attachment><link>1</link><location>0 0 0</location></attachment></attachments></cable_ideal>\n")


def test_a_rotating_pulley_against_a_hand_computed_case(tmp_path):
    """Entry point at the origin, radius 1 m, the cable entering upwards (from a winch below):
    the pulley swivels towards the attachment A = (2, 0, -1), its centre is C = (1, 0, 0); the
    tangents from A touch the circle at (2, 0, 0) and (1, 0, -1), and a cable coming up into the
    pulley at the origin wraps over the top, half a turn, to leave at (2, 0, 0) straight up from
    A: length pi + 1 m, force direction on A (0, 0, 1)."""
    others = "".join(OTHER.format(i=i, b=b) for i, b in enumerate(["5 0 0", "0 5 0", "-5 0 0", "0 -5 0", "3 3 -9"]))
    path = tmp_path / "one_pulley_cables.xml"
    path.write_text(PULLEY_MODEL.format(others=others))
    robot = fc.load_robot(path, mass_kg=1.0)
    pose = [2.0, 0.0, -1.0, 0.0, 0.0, 0.0]
    np.testing.assert_allclose(statics(robot, pose).A[:3, 0], [0.0, 0.0, 1.0], atol=1e-15)
    outlets = next(g for g in robot.cables if 0 in g.index)
    assert outlets.name == "outlet" and list(outlets.index) == [0]
    cable = outlet_cable(robot.frame_points[0], outlets.axis[0], outlets.radius[0], [2.0, 0.0, -1.0])
    np.testing.assert_allclose(cable.tangent, [2.0, 0.0, 0.0], atol=1e-15)
    assert cable.wrap == pytest.approx(np.pi) and cable.length == pytest.approx(np.pi + 1.0)


# --------------------------------------------------------------------------- attachment_reference="com"

COM_MODEL = """<cables default_cable_set="s"><cable_set id="s">
{cables}</cable_set></cables>
"""
COM_CABLE = ("<cable_ideal name='c{i}' attachment_reference='{ref}'><properties><force_min>1</force_min>"
             "<force_max>100</force_max></properties><attachments>"
             "<attachment><link>0</link><location>{b}</location></attachment>"
             "<attachment><link>1</link><location>{a}</location></attachment></attachments></cable_ideal>\n")
BODIES = """<bodies_system><links><link_rigid num="1" name="p">
<joint type="SPATIAL_EULER_XYZ" q_initial="0 0 1 0 0 0"/>
<physical><mass>3</mass><com_location>{com}</com_location></physical>
<parent><num>0</num><location>0 0 0</location></parent></link_rigid></links></bodies_system>
"""
FRAME = ["2 2 3", "-2 2 3", "-2 -2 3", "2 -2 3", "2 2 0", "-2 2 0", "-2 -2 0", "2 -2 0"]
PLATFORM = [np.array(p) for p in ([0.1, 0.1, 0.1], [-0.1, 0.1, 0.1], [-0.1, -0.1, 0.1], [0.1, -0.1, 0.1],
                                  [0.1, 0.1, -0.1], [-0.1, 0.1, -0.1], [-0.1, -0.1, -0.1], [0.1, -0.1, -0.1])]


def _com_model(tmp_path, name, ref, shift, com="0.05 -0.02 0.03"):
    cables = "".join(COM_CABLE.format(i=i, ref=ref, b=b, a=" ".join(map(repr, (a - shift).tolist())))
                     for i, (b, a) in enumerate(zip(FRAME, PLATFORM)))
    (tmp_path / f"{name}_cables.xml").write_text(COM_MODEL.format(cables=cables))
    (tmp_path / f"{name}_bodies.xml").write_text(BODIES.format(com=com))
    return fc.load_robot(tmp_path / f"{name}_cables.xml")


def test_attachments_given_from_the_centre_of_mass_are_moved_to_the_platform_frame(tmp_path):
    com = np.array([0.05, -0.02, 0.03])
    by_joint = _com_model(tmp_path, "joint", "joint", np.zeros(3))
    by_com = _com_model(tmp_path, "com", "com", com)  # the same points, written from the centre of mass
    np.testing.assert_allclose(by_com.platform_points, by_joint.platform_points, atol=1e-15)
    pose = [0.1, 0.2, 1.4, 0.1, 0.2, -0.1]
    np.testing.assert_allclose(statics(by_com, pose).A, statics(by_joint, pose).A, atol=1e-14)
    assert not np.allclose(_com_model(tmp_path, "wrong", "joint", com).platform_points, by_joint.platform_points)


# --------------------------------------------------------------------------- refusals with the XML line


def _edited(tmp_path, old: str, new: str, count: int = 1, model="CoGiRo") -> Path:
    """A copy of a model (cables and bodies) with one edit of its cables file."""
    text = (MODELS / model / f"{model}_cables.xml").read_text()
    assert old in text
    (tmp_path / f"{model}_bodies.xml").write_bytes((MODELS / model / f"{model}_bodies.xml").read_bytes())
    path = tmp_path / f"{model}_cables.xml"
    path.write_text(text.replace(old, new, count))
    return path


@pytest.mark.parametrize("old, new, message", [
    ("<force_min>100.0</force_min>", "<force_min>6000</force_min>", ":8: cables[0].tension_min_N: tension_min_N 6000.0 > tension_max_N"),
    ("<force_min>100.0</force_min>", "<force_min>-5</force_min>", ":8: cables[0].tension_min_N: -5.0 is less than the minimum of 0"),
    ("<force_max>5000</force_max>", "<force_max>nan</force_max>", ":9: <force_max> 'nan': every number must be finite"),
    ("<force_max>5000</force_max>", "<force_max>-inf</force_max>", ":9: <force_max> '-inf': every number must be finite"),
    ("<force_max>5000</force_max>", "<force_max>1e400</force_max>", ":9: <force_max> '1e400': every number must be finite"),
    ("<force_max>5000</force_max>", "<force_max>1e300</force_max>", ":9: cables[0].tension_max_N: 1e+300 is greater than the maximum"),
    ("<location>-7.1775 -5.4361 5.3911</location>", "<location>nan 0 0</location>", ":14: <location> 'nan 0 0': every number must be finite"),
    ("<location>-7.1775 -5.4361 5.3911</location>", "<location>1e300 0 0</location>",
     ":14: frame_points_m.cable 1 frame[0]: 1e+300 is greater than the maximum of 1000000.0"),
    ('default_cable_set="original"', 'default_cable_set="lower"', ":4: default_cable_set 'lower' is not a <cable_set> (known: original)"),
    ('attachment_reference="joint"', 'attachment_reference="base"', ":6: cable 'cable 1': attachment_reference 'base' is not joint or com"),
    ('<cable_ideal name="cable 2"', '<cable_ideal name="cable 1"',
     ":22: cables[1].name: cable name 'cable 1' is used twice (first on line 6, cables[0])"),
    ("<link>0</link>", "<link>2</link>", ":12: cable 'cable 1': each cable needs one attachment on link 0"),
])
def test_a_bad_number_or_name_is_refused_naming_the_line_of_its_element(tmp_path, old, new, message):
    path = _edited(tmp_path, old, new)
    with pytest.raises(RobotFileError) as err:
        fc.load_robot(path)
    assert str(err.value).startswith(f"{path}{message}"), str(err.value)


def test_a_set_of_fewer_than_six_cables_names_the_line_of_its_cable_set(tmp_path):
    text = (MODELS / "FAST" / "FAST_cables.xml").read_text()
    start = text.index('<cable_ideal name="6"') if '<cable_ideal name="6"' in text else text.rindex("<cable_ideal")
    end = text.index("</cable_ideal>", start) + len("</cable_ideal>")
    path = _edited(tmp_path, text[start:end], "", model="FAST")
    with pytest.raises(RobotFileError, match=r"FAST_cables.xml:5: cables: 5 cables cannot hold a 6-DOF platform"):
        fc.load_robot(path)


def test_bad_bodies_files_are_refused_naming_their_line(tmp_path):
    path = _edited(tmp_path, "<cables", "<cables")
    bodies = tmp_path / "CoGiRo_bodies.xml"
    original = bodies.read_text()
    bodies.write_text(original.replace("<mass>91.058</mass>", "<mass>-1</mass>"))
    with pytest.raises(RobotFileError, match=r"CoGiRo_bodies.xml:\d+: platform.mass_kg: -1.0 is less than the minimum"):
        fc.load_robot(path)
    bodies.write_text(original.replace("<mass>91.058</mass>", "<mass>nan</mass>"))
    with pytest.raises(RobotFileError, match=r"CoGiRo_bodies.xml:\d+: <mass> 'nan': every number must be finite"):
        fc.load_robot(path)
    bodies.write_text(original.replace("SPATIAL_EULER_XYZ", "PLANAR_XY"))
    with pytest.raises(RobotFileError, match=r"CoGiRo_bodies.xml:\d+: joint type 'PLANAR_XY' is not read"):
        fc.load_robot(path)


def test_without_a_bodies_file_the_mass_must_be_given(tmp_path):
    path = tmp_path / "CoGiRo_cables.xml"
    path.write_bytes((MODELS / "CoGiRo" / "CoGiRo_cables.xml").read_bytes())
    with pytest.raises(RobotFileError, match=r"CoGiRo_cables.xml: no bodies file CoGiRo_bodies.xml .* give bodies= .* or mass_kg="):
        fc.load_robot(path)
    robot = fc.load_robot(path, mass_kg=91.058)
    assert robot.mass == 91.058 and not robot.centre_of_mass.any()
    assert fc.load_robot(path, bodies=MODELS / "CoGiRo" / "CoGiRo_bodies.xml").centre_of_mass[2] == 0.264
    given = fc.load_robot(MODELS / "CoGiRo" / "CoGiRo_cables.xml", mass_kg=5.0)  # instead of the bodies file beside
    assert given.mass == 5.0 and not given.centre_of_mass.any()
    with pytest.raises(RobotFileError, match=r"^/nowhere/X_bodies.xml: no such bodies file \(bodies= of .*CoGiRo_cables.xml\)$"):
        fc.load_robot(path, bodies="/nowhere/X_bodies.xml")
    with pytest.raises(TypeError, match="not both"):
        fc.load_robot(path, bodies=MODELS / "CoGiRo" / "CoGiRo_bodies.xml", mass_kg=1.0)
    with pytest.raises(TypeError, match="for CASPR cables files"):
        fc.load_robot(fc.shipped_robot("cogiro"), mass_kg=1.0)


def test_a_cables_file_of_another_name_finds_its_bodies_file_by_its_stem(tmp_path):
    """``robot.xml`` reads ``robot_bodies.xml`` beside it (not ``robot.xml_bodies.xml``)."""
    path = tmp_path / "robot.xml"
    path.write_bytes((MODELS / "CoGiRo" / "CoGiRo_cables.xml").read_bytes())
    with pytest.raises(RobotFileError, match=r"robot.xml: no bodies file robot_bodies.xml "):
        fc.load_robot(path)
    (tmp_path / "robot_bodies.xml").write_bytes((MODELS / "CoGiRo" / "CoGiRo_bodies.xml").read_bytes())
    assert fc.load_robot(path).mass == fc.load_robot(MODELS / "CoGiRo" / "CoGiRo_cables.xml").mass


@pytest.mark.parametrize("encode, message", [
    (lambda t: t.encode("utf-16"), ":1: UTF-16 text; save the file as UTF-8"),
    (lambda t: t.replace("<cables ", "<!-- \xe9 -->\n<cables ").encode("latin-1"), ":4: not UTF-8 text (byte"),
    (lambda t: t.encode() + b"\x00", ": a NUL byte"),
])
def test_a_cables_file_that_is_not_utf8_is_refused_naming_the_line(tmp_path, encode, message):
    path = _edited(tmp_path, "<cables", "<cables")
    path.write_bytes(encode(path.read_text()))
    with pytest.raises(RobotFileError) as err:
        fc.load_robot(path)
    assert message in str(err.value) and str(err.value).startswith(str(path)), str(err.value)
