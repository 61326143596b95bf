"""CASPR models (``<Model>_cables.xml`` and ``<Model>_bodies.xml``) -> robot-file data, so that
a CASPR user brings a spatial single-link model over as CASPR loads it (docs/input_files.md).

Cables file: every ``<cable_set id=...>`` (the ``default_cable_set`` of ``<cables>``, else the
first, is the robot; the others are its cable sets), each ``<cable_ideal name=...>`` with
``<properties><force_min>``, ``<force_max>`` (N) and ``<attachments>``: an ``<attachment>`` on
``<link>`` 0 (base) or a ``<base_rotating_pulley>`` (``<fixed_location>``, ``<pulley_radius>``,
``<cable_entry_vector>``: our outlet pulley, its swivel axis the reversed entry vector), and
an ``<attachment>`` on link 1 (platform), each ``<location>`` "x y z" (m), on the platform
relative to the link frame (``attachment_reference="joint"``) or to the centre of mass
(``"com"``). Bodies file: the one ``<link_rigid>``'s ``<mass>`` (kg), ``<com_location>`` (m,
link frame) and joint type (``SPATIAL_EULER_XYZ``: our ``xyz``); the inertia is not read (the
robot model holds none: statics only).

Parsed with ``defusedxml`` (no DTD, entity or external reference is expanded: a file that
declares entities is refused), size-limited, UTF-8 only; every number must be finite, and
every error, also those found after conversion, names the file and the line of its element.
"""

import math
from pathlib import Path
from typing import NamedTuple

import defusedxml.ElementTree as safe_et
from defusedxml import DefusedXmlException

from fastcdpr.core.robots.schema import RobotFileError, read_text

JOINTS = {"SPATIAL_EULER_XYZ": "xyz"}  # CASPR joint type -> our pose orientation
REFERENCES = ("joint", "com")  # attachment_reference: platform locations from the link frame or the centre of mass


class CasprModel(NamedTuple):
    """The cable sets of a CASPR model as robot-file data: set id -> (data, lines), where
    ``lines`` maps key paths of the data to the XML line (or (file, line) of the bodies file)."""

    sets: dict
    default: str
    source: str


def _line(element) -> str:
    line = getattr(element, "sourceline", None)
    return f":{line}" if line else ""


class _LineParser(safe_et.DefusedXMLParser):
    """defusedxml's parser that records the line of every element (``sourceline``)."""

    def _start(self, *args):
        element = super()._start(*args)
        element.sourceline = self.parser.CurrentLineNumber
        return element


def _parse(path: Path, root_tag: str):
    text = read_text(path, "CASPR model file")
    parser = _LineParser(forbid_dtd=False, forbid_entities=True, forbid_external=True)
    try:
        parser.feed(text)
        root = parser.close()
    except DefusedXmlException as err:
        raise RobotFileError(f"{path}: refused: {err} (entity declarations are not read)") from None
    except safe_et.ParseError as err:
        raise RobotFileError(f"{path}:{err.position[0]}: not well-formed XML: {err}") from None
    if root.tag != root_tag:
        raise RobotFileError(f"{path}{_line(root)}: the root element is <{root.tag}>, not <{root_tag}>")
    return root


def _numbers(path, element, tag: str, count: int) -> list[float]:
    """The ``count`` finite numbers of ``element``'s child ``tag``."""
    node = element.find(tag)
    words = (node.text or "").split() if node is not None else []
    if node is None or len(words) != count:
        raise RobotFileError(f"{path}{_line(element)}: <{element.tag}> needs <{tag}> with {count} number{'s' if count > 1 else ''}")
    try:
        values = [float(w) for w in words]
    except ValueError:
        raise RobotFileError(f"{path}{_line(node)}: <{tag}> {node.text.strip()!r} is not {count} number{'s' if count > 1 else ''}") from None
    if not all(math.isfinite(v) for v in values):
        raise RobotFileError(f"{path}{_line(node)}: <{tag}> {node.text.strip()!r}: every number must be finite")
    return values


def _line_of(element, tag: str) -> int:
    return getattr(element.find(tag), "sourceline", None) or element.sourceline


def read_bodies(path) -> tuple[dict, str, dict]:
    """Platform data (``mass_kg``, ``centre_of_mass_m``), pose orientation and the (file, line) of
    each key from a CASPR bodies file of one rigid link."""
    path = Path(path)
    root = _parse(path, "bodies_system")
    links = root.findall("links/link_rigid")
    if len(links) != 1:
        raise RobotFileError(f"{path}{_line(root)}: {len(links)} <link_rigid>s; only single-link models (one platform) are read")
    link = links[0]
    joint = link.find("joint")
    kind = joint.get("type") if joint is not None else None
    if kind not in JOINTS:
        raise RobotFileError(f"{path}{_line(joint if joint is not None else link)}: joint type {kind!r} is not read "
                             f"(only {', '.join(JOINTS)})")
    parent = link.find("parent")
    if parent is not None and _numbers(path, parent, "location", 3) != [0.0, 0.0, 0.0]:
        raise RobotFileError(f"{path}{_line(parent.find('location'))}: a joint away from the base origin is not read "
                             "(<parent><location> must be 0 0 0)")
    physical = link.find("physical")
    if physical is None:
        raise RobotFileError(f"{path}{_line(link)}: <link_rigid> has no <physical>")
    platform = {"mass_kg": _numbers(path, physical, "mass", 1)[0],
                "centre_of_mass_m": _numbers(path, physical, "com_location", 3)}
    lines = {("platform",): (str(path), physical.sourceline),
             ("platform", "mass_kg"): (str(path), _line_of(physical, "mass")),
             ("platform", "centre_of_mass_m"): (str(path), _line_of(physical, "com_location")),
             ("pose",): (str(path), joint.sourceline)}
    return platform, JOINTS[kind], lines


def bodies_beside(cables) -> Path:
    """CASPR's place of a model's bodies file: ``<Model>_bodies.xml`` beside ``<Model>_cables.xml``
    (``<name>_bodies.xml`` beside a cables file of another name, ``<name>.xml``)."""
    cables = Path(cables)
    stem = cables.name.removesuffix(".xml").removesuffix(".XML").removesuffix("_cables")
    return cables.with_name(stem + "_bodies.xml")


def _platform(path: Path, bodies, mass_kg) -> tuple[dict, str, dict, str]:
    """Platform data, orientation, lines and a note of where they come from (see read_caspr)."""
    if mass_kg is not None:
        if bodies is not None:
            raise TypeError("give the bodies file or mass_kg, not both")
        return {"mass_kg": float(mass_kg), "centre_of_mass_m": [0.0, 0.0, 0.0]}, "xyz", {}, f"mass {mass_kg} kg given"
    given = bodies is not None
    bodies = Path(bodies) if given else bodies_beside(path)
    if given and not bodies.is_file():
        raise RobotFileError(f"{bodies}: no such bodies file (bodies= of {path})")
    if not bodies.is_file():
        raise RobotFileError(f"{path}: no bodies file {bodies.name} (mass, centre of mass) beside it: "
                             "give bodies= (its path) or mass_kg= (the platform mass, centre of mass at the platform origin)")
    platform, orientation, lines = read_bodies(bodies)
    return platform, orientation, lines, f"bodies {bodies.name}"


def _cable(path, cable, i: int, frame: dict, platform: dict, com: list, lines: dict) -> dict:
    """One ``<cable_ideal>`` as a cable of robot-file data (its points added to ``frame`` and
    ``platform``, the lines of its keys to ``lines``)."""
    if cable.tag != "cable_ideal":
        raise RobotFileError(f"{path}{_line(cable)}: <{cable.tag}> is not read (only <cable_ideal>)")
    cname = cable.get("name") or f"cable {i + 1}"
    reference = cable.get("attachment_reference", "joint")
    if reference not in REFERENCES:
        raise RobotFileError(f"{path}{_line(cable)}: cable {cname!r}: attachment_reference {reference!r} is not "
                             f"{' or '.join(REFERENCES)}")
    props = cable.find("properties")
    if props is None:
        raise RobotFileError(f"{path}{_line(cable)}: <cable_ideal name={cname!r}> has no <properties>")
    out = {"name": cname, "model": "straight", "frame_point": f"{cname} frame", "platform_point": f"{cname} platform",
           "tension_min_N": _numbers(path, props, "force_min", 1)[0], "tension_max_N": _numbers(path, props, "force_max", 1)[0]}
    key = ("cables", i)
    lines |= {key: cable.sourceline, key + ("name",): cable.sourceline,
              key + ("tension_min_N",): _line_of(props, "force_min"), key + ("tension_max_N",): _line_of(props, "force_max")}
    base, top = None, None
    for att in cable.iterfind("attachments/*"):
        link = (att.findtext("link") or "").strip()
        if att.tag == "base_rotating_pulley" and base is None:
            base = _numbers(path, att, "fixed_location", 3)
            out["outlet"] = {"radius_m": _numbers(path, att, "pulley_radius", 1)[0],
                             "axis": [-v for v in _numbers(path, att, "cable_entry_vector", 3)]}  # towards the winch
            lines |= {key + ("outlet",): att.sourceline, key + ("outlet", "radius_m"): _line_of(att, "pulley_radius"),
                      key + ("outlet", "axis"): _line_of(att, "cable_entry_vector"),
                      ("frame_points_m", out["frame_point"]): _line_of(att, "fixed_location")}
        elif att.tag == "attachment" and link == "0" and base is None:
            base = _numbers(path, att, "location", 3)
            lines[("frame_points_m", out["frame_point"])] = _line_of(att, "location")
        elif att.tag == "attachment" and link == "1" and top is None:
            top = _numbers(path, att, "location", 3)
            if reference == "com":
                top = [a + c for a, c in zip(top, com)]
            lines[("platform_points_m", out["platform_point"])] = _line_of(att, "location")
        else:
            raise RobotFileError(f"{path}{_line(att)}: cable {cname!r}: each cable needs one attachment on link 0 "
                                 "(or one <base_rotating_pulley>) and one on link 1")
    if base is None or top is None:
        raise RobotFileError(f"{path}{_line(cable)}: cable {cname!r} needs two attachments (link 0 and link 1)")
    frame[out["frame_point"]], platform[out["platform_point"]] = base, top
    return out


def read_caspr(path, *, bodies=None, mass_kg=None, gravity_m_per_s2: float = 9.81) -> CasprModel:
    """Robot-file data of every cable set of a CASPR cables file (validate each, then
    :func:`fastcdpr.core.robots.load.robot_from_dict`). The platform comes from ``bodies`` (a bodies
    file; default: ``<Model>_bodies.xml`` beside ``<Model>_cables.xml``), or from ``mass_kg``
    instead (centre of mass at the platform origin, CASPR's SPATIAL_EULER_XYZ pose; a bodies
    file beside is then not read); without either the file is refused. Frame and platform points are
    named ``<cable> frame`` / ``<cable> platform``; the robot of set ``s`` is named
    ``<Model>[s]``."""
    path = Path(path)
    root = _parse(path, "cables")
    platform_data, orientation, platform_lines, origin = _platform(path, bodies, mass_kg)
    sets = root.findall("cable_set")
    if not sets:
        raise RobotFileError(f"{path}{_line(root)}: no <cable_set>")
    ids = [s.get("id") or f"set {k + 1}" for k, s in enumerate(sets)]
    for k, set_id in enumerate(ids):
        if set_id in ids[:k]:
            raise RobotFileError(f"{path}{_line(sets[k])}: cable set {set_id!r} is defined twice")
    default = root.get("default_cable_set", ids[0])
    if default not in ids:
        raise RobotFileError(f"{path}{_line(root)}: default_cable_set {default!r} is not a <cable_set> "
                             f"(known: {', '.join(ids)})")
    stem = path.name.removesuffix(".xml").removesuffix("_cables")
    out = {}
    for set_id, element in zip(ids, sets):
        frame, platform, lines = {}, {}, {("cables",): element.sourceline, **platform_lines}
        cables = [_cable(path, c, i, frame, platform, platform_data["centre_of_mass_m"], lines) for i, c in enumerate(element)]
        if not cables:
            raise RobotFileError(f"{path}{_line(element)}: cable set {set_id!r} has no cables")
        out[set_id] = ({
            "name": f"{stem}[{set_id}]",
            "description": f"read from the CASPR model {path.name} (cable set {set_id!r}, {origin})",
            "gravity_m_per_s2": float(gravity_m_per_s2),
            "pose": {"orientation": orientation},
            "frame_points_m": frame,
            "platform_points_m": platform,
            "platform": platform_data,
            "cables": cables,
        }, lines)
    return CasprModel(out, default, str(path))
