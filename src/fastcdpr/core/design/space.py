"""Design spaces from design files: the base robot (a robot file or a generator with its
arguments) and the parameters a search varies, decoded from positions ``x`` (n, d) into ONE
batched :class:`~fastcdpr.core.robots.model.Robot` of batch shape (n, 1) (to broadcast with
task poses (P,)), without a loop over designs.

Parameter kinds (``design.schema.yaml``, docs/design.md), applied in file order to the named
points of the base robot (a robot file's ``frame_points_m`` and ``platform_points_m``; a name
is looked up in both, and must be used by a cable):

* ``coordinate``: one coordinate (m) of named points set to the value;
* ``scale``: a factor on the coordinates (along ``axes``, default all) of named points;
* ``radius``: the mean distance (m) of named points from the z axis (a scale of x and y);
* ``pattern``: n named points on a circle, k-th at (r cos a_k, r sin a_k, h), a_k = phase +
  360 k / n deg; each of ``radius_m``, ``height_m``, ``phase_deg`` fixed or a parameter;
* ``tension``: the lower or upper tension bound (N) of named cables (all without ``cables``);
* ``choice``: which of ``options`` (platform points) a cable attaches to: the box is [0, k]
  and the value's floor (clipped to k - 1) picks the option;
* ``argument``: an argument of the base's generator (the only kind a generator base takes:
  its robot changes through its arguments).

Two parameters may not write the same coordinate, bound or attachment (so that a design's
parameters are read back from its robot, :meth:`DesignSpace.encode`). A parameter that names
no point, cable or argument of the base is refused with file, line and key."""

from dataclasses import dataclass, replace
from functools import cache
from importlib.resources import files
from pathlib import Path
from typing import NamedTuple

import numpy as np
import yaml

from fastcdpr.core.design.columns import RESERVED, reserved_refusal
from fastcdpr.core.design.generators import Generator, generator
from fastcdpr.core.refusals import FileRefused
from fastcdpr.core.robots.load import robot_from_dict, shipped_file
from fastcdpr.core.robots.model import Robot, read_only
from fastcdpr.core.robots.schema import load_text, read_robot_file, read_text, validate, where_text

AXES = {"x": 0, "y": 1, "z": 2}


def _axes(entry: dict) -> list[int]:
    """The coordinates (0, 1, 2) a coordinate, scale or radius parameter writes."""
    if entry["kind"] == "coordinate":
        return [AXES[entry["axis"]]]
    return [0, 1] if entry["kind"] == "radius" else [AXES[a] for a in entry.get("axes", "xyz")]


class DesignFileError(FileRefused):
    """A design file that cannot be used; the message starts with ``file:line: key:``."""


@cache
def design_schema() -> dict:
    """The JSON Schema of design files (``design.schema.yaml`` beside this module)."""
    return yaml.safe_load(files("fastcdpr.core.design").joinpath("design.schema.yaml").read_text())


def read_design_file(path) -> tuple[dict, dict, str]:
    """Read, parse (bounded, as robot files are) and validate a design file; (data, lines, source)."""
    path = Path(path)
    source = str(path)
    try:
        data, lines = load_text(read_text(path, "design file"), source)
        validate(data, lines, source, design_schema())
    except FileRefused as err:
        raise DesignFileError(str(err)) from None
    return data, lines, source


class Design(NamedTuple):
    """n decoded designs: the batched ``robot`` (batch shape (n, 1)); the generator
    ``arguments`` (name -> (n, 1), empty for a robot-file base); ``points`` (n, N, 3) the named
    points (None for a generator base) and ``attach`` (n, m) each cable's platform point (an
    index into the named points; None for a generator base)."""

    robot: Robot
    arguments: dict
    points: np.ndarray | None
    attach: np.ndarray | None


@dataclass(frozen=True)
class _Parameter:
    """One parameter entry: its box columns ``names``/``lower``/``upper``, what it writes
    (``writes``: ("point", index, axis) / ("tension", bound, cable) / ("attach", cable) /
    ("argument", name)), and its entry."""

    entry: dict
    path: tuple
    names: tuple
    lower: tuple
    upper: tuple
    points: tuple = ()  # named-point indices
    cables: tuple = ()  # cable indices
    writes: frozenset = frozenset()


class DesignSpace:
    """The design space of a design file (see the module docstring): ``names``, ``lower``,
    ``upper`` of the box, :meth:`decode` and :meth:`encode`, :meth:`base_position` (the base
    design's own values) and the named points of decoded robots (:meth:`named_points`)."""

    def __init__(self, data: dict, lines: dict, source: str):
        self.data, self.lines, self.source = data, lines, source
        self.folder = Path(source).resolve().parent
        spec = data["robot"]
        self.generator: Generator | None = None
        if "file" in spec or "shipped" in spec:
            try:
                path = self._inside(spec["file"], ("robot", "file")) if "file" in spec else shipped_file("robots", spec["shipped"], "robot")
            except FileNotFoundError as err:
                self._fail(("robot", "shipped"), str(err.args[0]))
            if not path.is_file():
                self._fail(("robot", "file"), f"no robot file {spec['file']!r} beside the design file ({path} is no file)")
            robot_data, robot_lines, robot_source = read_robot_file(path)
            self.arguments = {}
            self.base = robot_from_dict(robot_data, robot_lines, robot_source)
        else:
            try:
                self.generator = generator(spec["generator"])
            except KeyError as err:
                self._fail(("robot", "generator"), str(err.args[0]))
            given, needed = spec["arguments"], self.generator.arguments
            for key in [k for k in given if k not in needed] + [k for k in needed if k not in given][:1]:
                self._fail(("robot", "arguments", key) if key in given else ("robot", "arguments"),
                           f"{'unknown argument' if key in given else 'missing argument'} {key!r} of generator "
                           f"{spec['generator']!r} (its arguments: {', '.join(needed)})")
            self.arguments = {k: float(given[k]) for k in needed}
            try:
                robot_data = self.generator.data(self.arguments)
                validate(robot_data, {}, f"the robot of generator {spec['generator']!r}")  # the robot-file schema's ranges
                self.base = self.generator.robot({k: np.array([[v]]) for k, v in self.arguments.items()})
            except (ValueError, FileRefused) as err:  # e.g. a pulley's anchors off their vertical line
                self._fail(("robot", "arguments"), f"generator {spec['generator']!r} refuses these arguments: {err}")
        self._index_points(robot_data)
        self.parameters = [self._parameter(p, ("parameters", i)) for i, p in enumerate(data["parameters"])]
        self._check_names()
        self.names = tuple(n for p in self.parameters for n in p.names)
        self.lower = np.array([v for p in self.parameters for v in p.lower], dtype=float)
        self.upper = np.array([v for p in self.parameters for v in p.upper], dtype=float)

    # --- reading the file ---------------------------------------------------------------

    def _fail(self, path: tuple, message: str):
        raise DesignFileError(f"{where_text(self.source, self.lines, path)}: {message}")

    def _inside(self, relative: str, path: tuple) -> Path:
        """The file at ``relative`` to the design file's folder, refused when it leaves that folder."""
        target = (self.folder / relative).resolve()
        if not target.is_relative_to(self.folder):
            self._fail(path, f"{relative!r} leaves the folder of the design file ({self.folder}); "
                             "put the robot file beside it or in a folder below")
        return target

    def _index_points(self, robot_data: dict) -> None:
        """The named points (frame then platform) and where each cable uses them."""
        frame, platform = robot_data["frame_points_m"], robot_data["platform_points_m"]
        self.point_names = [*frame, *platform]
        self.point_kinds = ["frame"] * len(frame) + ["platform"] * len(platform)
        self.base_points = np.array([*frame.values(), *platform.values()], dtype=float).reshape(-1, 3)
        defaults = robot_data.get("cable_defaults", {})
        index = {("frame", n): i for i, n in enumerate(frame)} | {("platform", n): len(frame) + i for i, n in enumerate(platform)}
        first, far, attach = [], {}, []
        for i, given in enumerate(robot_data["cables"]):
            cable = {**defaults, **given}
            names = cable.get("frame_points") or [cable["frame_point"]]
            first.append(index[("frame", names[0])])
            if len(names) > 1:
                far[i] = index[("frame", names[1])]
            attach.append(index[("platform", cable["platform_point"])])
        self.frame_index, self.far_index, self.attach = np.array(first), far, np.array(attach)
        self.cable_names = [c["name"] for c in robot_data["cables"]]

    def _point(self, name: str, path: tuple) -> int:
        hits = [i for i, n in enumerate(self.point_names) if n == name]
        if not hits:
            self._fail(path, f"the robot has no point {name!r} (its points: {', '.join(self.point_names)})")
        if len(hits) > 1:
            self._fail(path, f"{name!r} names a frame point and a platform point of the robot; rename one")
        used = {*self.frame_index.tolist(), *self.far_index.values(), *self.attach.tolist()}
        if hits[0] not in used:
            self._fail(path, f"point {name!r} is used by no cable")
        return hits[0]

    def _cable(self, name: str, path: tuple) -> int:
        if name not in self.cable_names:
            self._fail(path, f"the robot has no cable {name!r} (its cables: {', '.join(self.cable_names)})")
        return self.cable_names.index(name)

    def _bounds(self, entry: dict, path: tuple, key: str = "bounds") -> tuple[float, float]:
        lo, hi = entry[key]
        if not lo < hi:
            self._fail(path + (key,), f"bounds [{lo}, {hi}]: the lower bound must be below the upper")
        return float(lo), float(hi)

    def _parameter(self, entry: dict, path: tuple) -> _Parameter:
        kind, name = entry["kind"], entry["name"]
        if (kind == "argument") != (self.generator is not None):
            self._fail(path + ("kind",), "a generator's robot changes through its arguments (kind: argument) only"
                       if self.generator else "kind argument needs a generator base (robot: {generator: ...})")
        points = tuple(self._point(p, path + ("points", j)) for j, p in enumerate(entry.get("points", [])))
        if kind == "argument":
            if entry["argument"] not in self.arguments:
                self._fail(path + ("argument",), f"generator {self.data['robot']['generator']!r} has no argument "
                           f"{entry['argument']!r} (its arguments: {', '.join(self.arguments)})")
            return _Parameter(entry, path, (name,), *zip(self._bounds(entry, path)), writes=frozenset({("argument", entry["argument"])}))
        if kind == "pattern":
            fields = [k for k in ("radius_m", "height_m", "phase_deg") if isinstance(entry[k], dict)]
            box = [self._bounds(entry[k], path + (k,)) for k in fields]
            writes = {("point", i, a) for i in points for a in range(3)}
            return _Parameter(entry, path, tuple(f"{name}.{k}" for k in fields), tuple(b[0] for b in box),
                              tuple(b[1] for b in box), points, writes=frozenset(writes))
        if kind == "tension":
            cables = tuple(self._cable(c, path + ("cables", j)) for j, c in enumerate(entry.get("cables", self.cable_names)))
            writes = {("tension", entry["bound"], c) for c in cables}
            return _Parameter(entry, path, (name,), *zip(self._bounds(entry, path)), cables=cables, writes=frozenset(writes))
        if kind == "choice":
            cable = self._cable(entry["cable"], path + ("cable",))
            options = tuple(self._point(p, path + ("options", j)) for j, p in enumerate(entry["options"]))
            if any(self.point_kinds[o] != "platform" for o in options):
                self._fail(path + ("options",), "the options of a choice are platform points")
            return _Parameter(entry, path, (name,), (0.0,), (float(len(options)),), options, (cable,),
                              frozenset({("attach", cable)}))
        if kind == "radius" and np.any(np.hypot(*self.base_points[list(points), :2].T) == 0):
            self._fail(path + ("points",), "a radius needs points off the z axis (at the base)")
        axes = _axes(entry)
        if kind == "scale" and not np.any(self.base_points[np.ix_(list(points), axes)]):
            self._fail(path + ("points",), "a scale needs points with a coordinate other than 0 along its axes (at the base)")
        return _Parameter(entry, path, (name,), *zip(self._bounds(entry, path)), points,
                          writes=frozenset(("point", i, a) for i in points for a in axes))

    def _check_names(self) -> None:
        """Refuse a parameter named as another's column or as a fixed column of the search's tables."""
        first: dict = {}
        for p in self.parameters:
            for column in p.names:
                if column in RESERVED:
                    self._fail(p.path + ("name",), reserved_refusal(column))
                if column in first:
                    self._fail(p.path + ("name",), f"{column!r} is used twice (first parameters[{first[column][1]}])")
                first[column] = p.path

    def parameter_path(self, column: str) -> tuple | None:
        """The key path (parameters, k) of the parameter of box column ``column``, None if none."""
        return next((p.path for p in self.parameters if column in p.names), None)

    def check_overlaps(self) -> None:
        """Refuse two parameters that write the same coordinate, bound, attachment or argument."""
        seen: dict = {}
        for p in self.parameters:
            for w in p.writes:
                if w in seen:
                    self._fail(p.path, f"writes what parameter {seen[w]!r} writes ({w[0]} {w[1:]}); "
                                       "each coordinate, bound, attachment and argument has one parameter")
                seen[w] = p.entry["name"]

    # --- decoding and encoding ----------------------------------------------------------

    def base_position(self) -> np.ndarray:
        """The base design's own parameter values (1, d) (:meth:`encode` of the base robot)."""
        return self.encode(self._base_design())

    def _base_design(self) -> Design:
        if self.generator:
            return Design(self.base, {k: np.array([[v]]) for k, v in self.arguments.items()}, None, None)
        return Design(self.base, {}, self.base_points[None].copy(), self.attach[None].copy())

    def decode(self, x) -> Design:
        """The n designs of positions ``x`` (n, d) (see :class:`Design`)."""
        x = np.atleast_2d(np.asarray(x, dtype=float))
        if x.shape[1:] != (len(self.names),):
            raise ValueError(f"positions are (n, {len(self.names)}) ({', '.join(self.names)}), got {x.shape}")
        n, columns = len(x), np.cumsum([0] + [len(p.names) for p in self.parameters])
        if self.generator:
            args = {k: np.full((n, 1), v) for k, v in self.arguments.items()}
            for p, c in zip(self.parameters, columns):
                args[p.entry["argument"]] = x[:, c : c + 1].copy()
            return Design(self.generator.robot(args), args, None, None)
        points = np.repeat(self.base_points[None], n, axis=0)
        attach = np.repeat(self.attach[None], n, axis=0)
        t_min = np.repeat(np.asarray(self.base.tension_min)[None], n, axis=0)
        t_max = np.repeat(np.asarray(self.base.tension_max)[None], n, axis=0)
        for p, c in zip(self.parameters, columns):
            value = x[:, c : c + len(p.names)]
            self._apply(p, value, points, attach, t_min, t_max)
        return Design(self._robot(points, attach, t_min, t_max), {}, points, attach)

    def _apply(self, p: _Parameter, value, points, attach, t_min, t_max) -> None:
        kind, e, idx = p.entry["kind"], p.entry, list(p.points)
        if kind == "coordinate":
            points[:, idx, AXES[e["axis"]]] = value
        elif kind in ("scale", "radius"):
            axes = _axes(e)
            factor = value / self._mean_radius(idx) if kind == "radius" else value
            for a in axes:
                points[:, idx, a] = self.base_points[idx, a] * factor
        elif kind == "pattern":
            given = dict(zip((n.split(".")[-1] for n in p.names), value.T))
            r, h, phase = (given.get(k, np.full(len(value), e[k]) if not isinstance(e[k], dict) else None)
                           for k in ("radius_m", "height_m", "phase_deg"))
            a = np.radians(phase)[:, None] + 2 * np.pi * np.arange(len(idx)) / len(idx)
            points[:, idx, 0], points[:, idx, 1] = r[:, None] * np.cos(a), r[:, None] * np.sin(a)
            points[:, idx, 2] = h[:, None]
        elif kind == "tension":
            (t_min if e["bound"] == "min" else t_max)[:, list(p.cables)] = value
        elif kind == "choice":
            pick = np.clip(np.floor(value[:, 0]), 0, len(idx) - 1).astype(int)
            attach[:, p.cables[0]] = np.asarray(idx)[pick]

    def _mean_radius(self, idx) -> float:
        return float(np.mean(np.hypot(self.base_points[idx, 0], self.base_points[idx, 1])))

    def _robot(self, points, attach, t_min, t_max) -> Robot:
        """The batched robot (n, 1) of named points, attachments and tension bounds (n, ...)."""
        batch = lambda a: read_only(a[:, None])  # noqa: E731
        groups = []
        for g in self.base.cables:
            if hasattr(g, "far_frame_points"):
                far = points[:, [self.far_index[i] for i in g.index]]
                g = replace(g, far_frame_points=batch(far))
            groups.append(g)
        platform = np.take_along_axis(points, attach[..., None], axis=1)
        if len(platform) and (platform == platform[:1]).all():  # no parameter moved them: one copy, broadcast
            platform = platform[:1]  # (the statics then rotate them once per pose, not once per design-pose)
        return replace(self.base, frame_points=batch(points[:, self.frame_index]), platform_points=batch(platform),
                       tension_min=batch(t_min), tension_max=batch(t_max), cables=tuple(groups))

    def encode(self, design: Design) -> np.ndarray:
        """The positions (n, d) of decoded designs, read back from their robot, points and
        arguments (a choice reads as the middle of its option's cell)."""
        out = []
        robot = design.robot
        for p in self.parameters:
            kind, e, idx = p.entry["kind"], p.entry, list(p.points)
            if kind == "argument":
                out.append(np.asarray(design.arguments[e["argument"]]).reshape(-1, 1))
            elif kind == "coordinate":
                out.append(design.points[:, idx[:1], AXES[e["axis"]]])
            elif kind in ("scale", "radius"):
                axes = _axes(e)
                base = self.base_points[idx][:, axes]
                s = np.einsum("nij,ij->n", design.points[:, idx][:, :, axes], base) / np.sum(base * base)
                out.append((s * (self._mean_radius(idx) if kind == "radius" else 1.0))[:, None])
            elif kind == "pattern":
                first = design.points[:, idx[0]]
                got = {"radius_m": np.hypot(first[:, 0], first[:, 1]), "height_m": first[:, 2],
                       "phase_deg": np.degrees(np.arctan2(first[:, 1], first[:, 0]))}
                out.append(np.stack([got[n.split(".")[-1]] for n in p.names], axis=-1))
            elif kind == "tension":
                bound = robot.tension_min if e["bound"] == "min" else robot.tension_max
                out.append(np.broadcast_to(bound, (len(design.points), 1, robot.m))[:, 0, p.cables[0]][:, None])
            elif kind == "choice":
                at = design.attach[:, p.cables[0]]
                out.append((np.argmax(at[:, None] == np.asarray(idx)[None], axis=1) + 0.5)[:, None])
        return np.concatenate(out, axis=1) if out else np.zeros((1, 0))

    def named_points(self, robot: Robot, names) -> np.ndarray:
        """Where ``names`` are on a decoded (batched) robot, (..., k, 3): a frame point as its
        first cable holds it (base frame), a platform point as its first cable's attachment
        (platform frame); KeyError for a name no cable uses."""
        out = []
        for name in names:
            i = self.point_names.index(name) if name in self.point_names else -1
            if i in self.frame_index:
                out.append(robot.frame_points[..., int(np.argmax(self.frame_index == i)), :])
            elif i in self.far_index.values():
                cable = next(c for c, j in self.far_index.items() if j == i)
                group = next(g for g in robot.cables if cable in g.index)
                out.append(group.far_frame_points[..., int(np.argmax(group.index == cable)), :])
            elif i in self.attach:
                out.append(robot.platform_points[..., int(np.argmax(self.attach == i)), :])
            else:
                raise KeyError(f"no cable uses a point {name!r}")
        return np.stack(out, axis=-2)


def load_design_space(path) -> DesignSpace:
    """The :class:`DesignSpace` of a design file."""
    return _checked(DesignSpace(*read_design_file(path)))


def mapping_design_space(data: dict, source: str) -> DesignSpace:
    """The :class:`DesignSpace` of a design built in code (e.g. from a config section): ``data``
    as a design file would hold it, checked against the same schema and refused, naming
    ``source`` and the key, as a file is (at line 1: a mapping has no lines)."""
    try:
        validate(data, {}, source, design_schema())
    except FileRefused as err:
        raise DesignFileError(str(err)) from None
    return _checked(DesignSpace(data, {}, source))


def _checked(space: DesignSpace) -> DesignSpace:
    space.check_overlaps()
    return space
