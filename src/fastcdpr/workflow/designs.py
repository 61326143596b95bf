"""The designs of config ``designs:`` (workflow/rules/designs.smk): each entry names a design
file (``file:``, relative to the working folder) or a shipped one (``shipped:``), and may
override keys of the file's ``search:`` (``restarts``, ``pareto``, and the ``pso``,
``polish`` and ``check`` sections key by key). The file is read and checked before any job
(:func:`design_errors`, the loader's refusal naming file, line and key). A search runs in
steps (:mod:`fastcdpr.core.design.steps`: one for a weighted objective, one per lexicographic
stage, one per Pareto epsilon), each step's restarts in jobs of their own."""

import math
from pathlib import PurePosixPath
from typing import NamedTuple

from fastcdpr.core.api import shipped_design
from fastcdpr.core.design.load import FileProblem, load_design
from fastcdpr.core.design.measures import TASK_KINDS
from fastcdpr.core.design.settings import SearchSettings
from fastcdpr.core.design.steps import step_count
from fastcdpr.core.design.sweeps import SWEEP_POINTS
from fastcdpr.core.robots.schema import located_line

SECTIONS = ("pso", "polish", "check")  # search sections an entry overrides key by key


def design_source(entry: dict) -> str:
    """The design file of one ``designs:`` entry: a shipped design's path, else the relative
    path ``file`` (refused when absolute or climbing out of the working folder)."""
    if "shipped" in entry:
        return str(shipped_design(entry["shipped"]))
    path = PurePosixPath(entry["file"])
    if path.is_absolute() or ".." in path.parts:
        raise ValueError(f"file {entry['file']!r}: a design file must lie inside the working folder")
    return str(path)


def searched(problem: FileProblem, entry: dict) -> dict:
    """The ``search:`` mapping of ``problem``'s file with the entry's ``search`` overrides."""
    search = dict(problem.search)
    for key, value in (entry.get("search") or {}).items():
        search[key] = {**search.get(key, {}), **value} if key in SECTIONS else value
    return search


def design_settings(problem: FileProblem, entry: dict) -> SearchSettings:
    """The search settings of one ``designs:`` entry (a bad override is refused naming its key)."""
    return SearchSettings.from_mapping(searched(problem, entry), "search")


def design_errors(designs: dict, resolve=lambda p: p) -> tuple[dict[str, FileProblem], list[str]]:
    """The problems of the files of config ``designs:`` that load, by name, and one message per
    entry that does not (``designs.<name>: file:line: key: why``); ``resolve`` maps a relative
    file to where it is read from."""
    loaded, errors = {}, []
    for name, entry in (designs or {}).items():
        try:
            problem = load_design(resolve(design_source(entry)))
            try:
                settings = design_settings(problem, entry)
                step_count(problem, settings)
                if settings.pareto is not None and problem.pareto_refusal(settings.pareto.measure):
                    raise ValueError(f"search.pareto.measure: {problem.pareto_refusal(settings.pareto.measure)}")
            except ValueError as err:
                raise ValueError(located(problem, entry, err)) from None
            loaded[name] = problem
        except (ValueError, OSError) as err:
            errors.append(f"designs.{name}: {err}")
    return loaded, errors


def located(problem: FileProblem, entry: dict, err: ValueError) -> str:
    """A refusal ``search.a.b: why`` of the settings of one ``designs:`` entry, with the design
    file and the line of the deepest of those keys it has put first, unless the refused key is
    one of the entry's own ``search`` overrides (the config's, named by ``designs.<name>``)."""
    key = tuple(str(err).split(":", 1)[0].split("."))
    node = {"search": entry.get("search") or {}}
    for part in key:
        if not isinstance(node, dict) or part not in node:
            source, line = located_line(problem.space.source, problem.space.lines, key)
            return f"{source}:{line}: {err}"
        node = node[part]
    return str(err)


class DesignSize(NamedTuple):
    """The size of one design's search: ``steps`` searches (one; a lexicographic objective's
    stages; a Pareto sweep's epsilons), each of PSO ``particles`` x ``iterations`` per restart,
    ``restarts``, and the ``evaluations`` of its polish and check; ``poses`` per design; the
    ``sweeps`` designs of the objective map; ``entries`` per pose of the wrench set its task
    measures need (more than six cables; 0 otherwise)."""

    particles: int
    iterations: int
    restarts: int
    evaluations: int
    poses: int
    steps: int = 1
    sweeps: int = 0
    entries: int = 0


def design_size(problem: FileProblem, entry: dict):
    """The :class:`DesignSize` of one design's search."""
    s = design_settings(problem, entry)
    check = s.check.points_per_axis ** len(problem.names)
    sweeps = 2 * len(problem.names) * (SWEEP_POINTS + 1)  # the initial and the optimised design's
    return DesignSize(s.pso.n_particles, s.pso.iterations, s.restarts, s.polish_max_evaluations + check,
                      poses_per_design(problem), step_count(problem, s), sweeps, wrench_entries(problem))


def wrench_entries(problem: FileProblem) -> int:
    """The wrench set's entries per task pose, C(m, 5) x (m - 5), of a robot of m > 6 cables
    whose measures need it (a task measure); 0 otherwise (six cables solve in closed form)."""
    m = problem.space.base.m
    task = any(spec["kind"] in TASK_KINDS for spec in problem.space.data["measures"].values())
    return math.comb(m, 5) * (m - 5) if task and m > 6 else 0


def design_steps(problem: FileProblem, entry: dict) -> int:
    """The steps of one ``designs:`` entry's search (:func:`fastcdpr.core.design.steps.step_count`)."""
    return step_count(problem, design_settings(problem, entry))


def poses_per_design(problem: FileProblem) -> int:
    """The poses one evaluation of a design is measured at: the task's, and for each tilt
    capability its azimuths x (the scan's tilts + the bisection's steps)."""
    poses = problem.task.size if problem.task is not None else 0
    for spec in problem.space.data["measures"].values():
        if spec["kind"] == "tilt_capability":
            azimuths = int(spec["azimuth_deg"][2])
            scan = math.ceil(spec["upper_deg"] / spec["scan_step_deg"]) + 1
            steps = max(math.ceil(math.log2(spec["scan_step_deg"] / spec["tolerance_deg"])), 0)
            poses += azimuths * (scan + steps)
    return poses


def problem_of(path, search: dict) -> tuple[FileProblem, SearchSettings]:
    """A design job's problem (the file at ``path``) and its settings from the merged ``search``."""
    return load_design(path), SearchSettings.from_mapping(search, "search")


def earlier_stages(stages_path) -> list:
    """The lexicographic stages before a step: the previous step's ``stages`` table at
    ``stages_path`` as a one-item list (None: the first step, or a step of another search, has
    none: an empty list)."""
    from fastcdpr.core.io import read_parquet

    return [] if stages_path is None else [read_parquet(stages_path)[0]]


def earlier_optima(earlier: list) -> list[float]:
    """The optima of the stages of :func:`earlier_stages` (their ``optimum`` column)."""
    return [float(v) for stages in earlier for v in stages["optimum"]]
