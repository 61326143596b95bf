"""A design problem from a design file: :class:`FileProblem` (the
:class:`~fastcdpr.core.design.problem.Problem` a search optimises), :func:`load_design` and,
for a design built in code (e.g. from a config section), :func:`design_of_mapping`."""

import numpy as np

from fastcdpr.core.design.columns import RESERVED, reserved_refusal
from fastcdpr.core.design.measures import TASK_KINDS, measure
from fastcdpr.core.design.problem import Bound, Goal, Measured, Objective
from fastcdpr.core.design.space import DesignSpace, load_design_space, mapping_design_space
from fastcdpr.core.design.task import Task


class FileProblem:
    """The problem of a design file: the box of its parameters (``names``, ``lower``,
    ``upper``), its ``objective`` (goals, combination, constraints as bounds on measures),
    ``search`` (the file's search settings, untouched), the design ``space`` and ``task``;
    :meth:`measure` of positions (n, d)."""

    def __init__(self, space: DesignSpace):
        self.space, data = space, space.data
        self.name = data["name"]
        self.names, self.lower, self.upper = space.names, space.lower, space.upper
        measures = data["measures"]
        for key, spec in measures.items():
            if key in RESERVED:
                space._fail(("measures", key), f"measure {reserved_refusal(key)}")
            if space.parameter_path(key):
                space._fail(("measures", key), f"{key!r} is the name of parameters[{space.parameter_path(key)[1]}]; "
                                               "a measure and a parameter are columns of one table: rename one")
            if "position_m" in spec:
                _no_position(space, ("measures", key, "position_m"))
            if spec["kind"] in TASK_KINDS and "task" not in data:
                space._fail(("measures", key, "kind"), f"a {spec['kind']} measure needs a task (the poses it is taken over)")
            if spec["kind"] == "linear":
                for term in spec["terms"]:
                    if term not in self.names:
                        space._fail(("measures", key, "terms", term), f"no parameter {term!r} (parameters: {', '.join(self.names)})")
            if spec["kind"] == "suspension_margin":
                tilt = spec["tilt"]
                if tilt not in measures or measures[tilt]["kind"] != "tilt_capability" or list(measures).index(tilt) > list(measures).index(key):
                    space._fail(("measures", key, "tilt"), f"{tilt!r} is no tilt_capability measure written before {key!r}")
                for j, p in enumerate(spec["frame_points"]):
                    space._point(p, ("measures", key, "frame_points", j))
            if spec["kind"] == "min_spacing":
                for j, p in enumerate(spec["points"]):
                    space._point(p, ("measures", key, "points", j))
        if "position_m" in data.get("task", {}).get("angles", {}):
            _no_position(space, ("task", "angles", "position_m"))
        objective = data["objective"]
        for where, entries in ((("objective", "goals"), objective["goals"]), (("constraints",), data.get("constraints", []))):
            for j, entry in enumerate(entries):
                if entry["measure"] not in measures:
                    space._fail(where + (j, "measure"), f"no measure {entry['measure']!r} (measures: {', '.join(measures)})")
        pareto = data.get("search", {}).get("pareto")
        if pareto and self.pareto_refusal(pareto["measure"]):
            space._fail(("search", "pareto", "measure"), self.pareto_refusal(pareto["measure"]))
        for j, c in enumerate(data.get("constraints", [])):
            if c.get("lower", -np.inf) > c.get("upper", np.inf):
                space._fail(("constraints", j), f"lower {c['lower']} > upper {c['upper']}")
        self.objective = Objective(
            tuple(Goal(g["measure"], g["sense"], float(g.get("weight", 1.0))) for g in objective["goals"]),
            objective.get("combine", "weighted"),
            tuple(Bound(c["measure"], float(c.get("lower", -np.inf)), float(c.get("upper", np.inf))) for c in data.get("constraints", [])),
        )
        self.search = data.get("search", {})
        try:
            self.task = Task(data["task"], space) if "task" in data else None
        except ValueError as err:
            space._fail(("task",), str(err))

    def pareto_refusal(self, measure: str) -> str:
        """Why a Pareto sweep (``search.pareto``, of the file or overridden) over ``measure`` is
        refused ("": it is not; the file defines the measure)."""
        measures = self.space.data["measures"]
        return "" if measure in measures else f"no measure {measure!r} (measures: {', '.join(measures)})"

    def base_position(self) -> np.ndarray:
        """The base design's parameter values (1, d)."""
        return self.space.base_position()

    def measure(self, x) -> Measured:
        """The measures of positions ``x`` (n, d) (:func:`fastcdpr.core.design.measures.measure`)."""
        return measure(self.space, self.task, x)


def _no_position(space: DesignSpace, path: tuple) -> None:
    """Refuse ``position_m`` (of angle poses) where the base's generator poses the platform itself."""
    if space.generator is not None and space.generator.poses is not None:
        space._fail(path, f"has no effect: generator {space.data['robot']['generator']!r} poses the platform itself "
                          "at each azimuth and tilt; remove position_m")


def load_design(path) -> FileProblem:
    """The design problem of a design file (YAML, docs/design.md), refused with file, line and
    key (:class:`~fastcdpr.core.design.space.DesignFileError`) when it cannot be used.

    Parameters
    ----------
    path : str or pathlib.Path

    Returns
    -------
    FileProblem
        ``names``, ``lower``, ``upper``, ``objective``, ``measure(x)`` (the
        :class:`~fastcdpr.core.design.problem.Problem` of a search) and ``search`` (the file's
        search settings).

    Examples
    --------
    >>> import fastcdpr as fc
    >>> problem = fc.load_design(fc.shipped_design("cogiro_frame"))
    >>> problem.names
    ('frame_height', 'frame_spread')
    >>> m = problem.measure(problem.base_position())
    >>> float(m.values["workspace"][0]) > 0.5, m.broken[0] == ""
    (True, True)
    """
    return FileProblem(load_design_space(path))



def design_of_mapping(data: dict, source: str) -> FileProblem:
    """The design problem of ``data``, a mapping of the design-file schema (docs/design.md) built
    in code, e.g. from a config section: checked as a file is (schema, points, measures), and
    refused (:class:`~fastcdpr.core.design.space.DesignFileError`) naming ``source`` and the key.
    A robot ``file:`` in it is read relative to the working folder."""
    return FileProblem(mapping_design_space(data, source))
