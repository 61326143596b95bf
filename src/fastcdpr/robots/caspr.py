"""CASPR cable model files (``*_cables.xml``) -> robot-file data, so that a CASPR user brings
a spatial single-link model over.

Read: the default cable set (``<cables default_cable_set=...>``, else the first
``<cable_set>``), each ``<cable_ideal name=...>`` with ``<properties><force_min>``,
``<force_max>`` and two ``<attachment>``s whose ``<link>`` is 0 (base) and 1 (platform), each
with its ``<location>`` "x y z" (m). The other cable sets become cable sets of the robot.
Platform mass, centre of mass and pose convention live in CASPR's bodies file, not read
here: give them as arguments (defaults: no load, CASPR's SPATIAL_EULER_XYZ as ``xyz``).

Parsed with ``defusedxml`` (no DTD, entity or external reference is expanded: a file that
declares entities is refused), size-limited, and every error names the file and line.
"""

from pathlib import Path

import defusedxml.ElementTree as safe_et
from defusedxml import DefusedXmlException

from fastcdpr.robots.schema import MAX_BYTES, RobotFileError


def _line(element) -> str:
    line = getattr(element, "sourceline", None)
    return f":{line}" if line else ""


class _LineParser(safe_et.DefusedXMLParser):
    """defusedxml's parser that records the line of every element (``sourceline``)."""

    def _start(self, *args):
        element = super()._start(*args)
        element.sourceline = self.parser.CurrentLineNumber
        return element


def _parse(path: Path, text: str):
    parser = _LineParser(forbid_dtd=False, forbid_entities=True, forbid_external=True)
    try:
        parser.feed(text)
        return parser.close()
    except DefusedXmlException as err:
        raise RobotFileError(f"{path}: refused: {err} (entity declarations are not read)") from None
    except safe_et.ParseError as err:
        raise RobotFileError(f"{path}:{err.position[0]}: not well-formed XML: {err}") from None


def _number(path, element, tag: str) -> float:
    node = element.find(tag)
    if node is None or not (node.text or "").strip():
        raise RobotFileError(f"{path}{_line(element)}: <{element.tag}> has no <{tag}>")
    try:
        return float(node.text)
    except ValueError:
        raise RobotFileError(f"{path}{_line(node)}: <{tag}> {node.text.strip()!r} is not a number") from None


def _location(path, attachment) -> list[float]:
    node = attachment.find("location")
    words = (node.text or "").split() if node is not None else []
    if len(words) != 3:
        raise RobotFileError(f"{path}{_line(attachment)}: <attachment> needs <location> with three numbers")
    try:
        return [float(v) for v in words]
    except ValueError:
        raise RobotFileError(f"{path}{_line(node)}: <location> {node.text.strip()!r} is not three numbers") from None


def read_caspr_cables(path, *, name: str | None = None, mass_kg: float = 0.0, centre_of_mass_m=(0.0, 0.0, 0.0),
                      orientation: str = "xyz", gravity_m_per_s2: float = 9.81) -> dict:
    """Robot-file data (a dict for :func:`fastcdpr.robots.load.robot_from_dict`, validate it
    first) from a CASPR cable XML file. Cables are ``straight``; frame and platform points
    are named ``<cable> frame`` / ``<cable> platform``."""
    path = Path(path)
    size = path.stat().st_size
    if size > MAX_BYTES:
        raise RobotFileError(f"{path}: {size} bytes, larger than {MAX_BYTES}; not a cable file")
    root = _parse(path, path.read_text(encoding="utf-8"))
    if root.tag != "cables":
        raise RobotFileError(f"{path}{_line(root)}: the root element is <{root.tag}>, not <cables>")
    sets = root.findall("cable_set")
    if not sets:
        raise RobotFileError(f"{path}{_line(root)}: no <cable_set>")
    default = root.get("default_cable_set")
    chosen = next((s for s in sets if s.get("id") == default), sets[0])
    frame, platform, cables = {}, {}, []
    for cable in chosen:
        if cable.tag != "cable_ideal":
            raise RobotFileError(f"{path}{_line(cable)}: <{cable.tag}> is not read (only <cable_ideal>)")
        cname = cable.get("name") or f"cable {len(cables) + 1}"
        props = cable.find("properties")
        if props is None:
            raise RobotFileError(f"{path}{_line(cable)}: <cable_ideal name={cname!r}> has no <properties>")
        force_min, force_max = _number(path, props, "force_min"), _number(path, props, "force_max")
        ends = {}
        for att in cable.iter("attachment"):
            link = att.find("link")
            key = (link.text or "").strip() if link is not None else ""
            if key not in ("0", "1") or key in ends:
                raise RobotFileError(f"{path}{_line(att)}: cable {cname!r}: each cable needs one attachment on link 0 and one on link 1")
            ends[key] = _location(path, att)
        if set(ends) != {"0", "1"}:
            raise RobotFileError(f"{path}{_line(cable)}: cable {cname!r} needs two <attachment>s (link 0 and link 1)")
        frame[f"{cname} frame"], platform[f"{cname} platform"] = ends["0"], ends["1"]
        cables.append({
            "name": cname, "model": "straight", "frame_point": f"{cname} frame", "platform_point": f"{cname} platform",
            "tension_min_N": force_min, "tension_max_N": force_max,
        })
    if not cables:
        raise RobotFileError(f"{path}{_line(chosen)}: cable set {chosen.get('id')!r} has no cables")
    return {
        "name": name or path.stem.removesuffix("_cables"),
        "description": f"read from the CASPR cable file {path.name} (cable set {chosen.get('id')!r})",
        "gravity_m_per_s2": float(gravity_m_per_s2),
        "pose": {"orientation": orientation},
        "frame_points_m": frame,
        "platform_points_m": platform,
        "platform": {"mass_kg": float(mass_kg), "centre_of_mass_m": [float(v) for v in centre_of_mass_m]},
        "cables": cables,
    }
