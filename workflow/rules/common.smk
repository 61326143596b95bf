# Config validation (before any job) and helpers shared by the rules.
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError
from snakemake.logging import logger
from snakemake.sourcecache import LocalSourceFile

from fastcdpr.workflow.config import ConfigError, check_workflow_config
from fastcdpr.workflow.catalogue import RERUNS, SCORECARD, results_path as out
from fastcdpr.workflow.uncertainty import POINTS
from fastcdpr.workflow.config_files import read_config_file
from fastcdpr.workflow.designs import design_errors, design_size
from fastcdpr.core.design.steps import sequential
from fastcdpr.core.robots.caspr import bodies_beside
from fastcdpr.workflow.figures import SECTIONS, match, output_path, section
from fastcdpr.workflow import figures

# The workflow's own folder (the repository), also where it runs as a module of another folder's
# Snakefile; None for a module that Snakemake fetches (github(...)) into its source cache.
_RULES = workflow.current_basedir  # workflow/rules/ of that folder
REPOSITORY = Path(_RULES).parents[1] if isinstance(_RULES, LocalSourceFile) else None


def shipped(path):
    """The file ``path`` (relative to the repository: config/, robots/, workflow/) of the
    workflow's own folder; for a fetched module, Snakemake's local copy of it."""
    return str(REPOSITORY / path) if REPOSITORY else workflow.source_path(f"../../{path}")


def input_paths(names):
    """The files the figures ``names`` are made from (fastcdpr.workflow.figures.input_paths): the
    results, and the repository's files (config/paper_values.yaml) in the workflow's folder."""
    return [p if p.startswith("results/") else shipped(p) for p in figures.input_paths(names)]


def robot_file(name):
    """The robot file of config robots.<name>.file, relative to the working folder, else one
    shipped with the workflow (robots/)."""
    path = config["robots"][name]["file"]
    return str(Path(path).absolute()) if Path(path).exists() else str(shipped(path))


def _loaded_robots():
    """The robots of config `robots:` whose files load, by name (for the work estimate of their
    margins; a file that does not load is refused, naming its key, in robots.smk)."""
    from fastcdpr.core.robots import load_robot

    loaded = {}
    for name in config.get("robots") or {}:
        try:
            loaded[name] = load_robot(robot_file(name))
        except (ValueError, OSError, TypeError, KeyError):
            continue
    return loaded


LOADED_ROBOTS = _loaded_robots()


def design_path(path):
    """A design file of config `designs:` (fastcdpr.workflow.designs.design_source): a shipped
    one as it is, a relative one in the working folder, else the workflow folder's (as robot files)."""
    if Path(path).is_absolute() or Path(path).exists():
        return str(Path(path).absolute())
    return str(shipped(path))


# The designs of config `designs:` whose files load, and the refusals of the others (raised in
# designs.smk once the config passes its checks; the work estimate needs the loaded ones' sizes).
try:
    LOADED_DESIGNS, DESIGN_ERRORS = design_errors(config.get("designs") or {}, design_path)
except (TypeError, KeyError, AttributeError):  # a designs: section the schema refuses
    LOADED_DESIGNS, DESIGN_ERRORS = {}, []


def _check_config():
    """Every problem of the config at once, before any job (fastcdpr.workflow.config.check_workflow_config):
    the files Snakemake read (re-read strictly: syntax, keys written twice), NaN and infinity, the
    schema, the relations between keys, values without effect and the work-size limits."""
    with open(shipped("workflow/schemas/config.schema.yaml")) as f:
        schema = yaml.safe_load(f)
    reference = read_config_file(shipped("config/config.yaml")).data  # the reference for "what grew"
    try:
        warnings = check_workflow_config(
            config,
            schema,
            files=[str(p) for p in workflow.configfiles],
            overlay_files=[str(p) for p in workflow.config_settings.configfiles],
            cli_config=dict(workflow.config_settings.config),
            reference=reference if isinstance(reference, dict) else None,
            robot_cables={name: robot.m for name, robot in LOADED_ROBOTS.items()},
            design_sizes={
                name: design_size(problem, config["designs"][name]) for name, problem in LOADED_DESIGNS.items()
            },
        )
    except ConfigError as e:
        raise WorkflowError(str(e)) from None
    for w in warnings:
        logger.warning(f"CONFIG WARNING: {w}")


_check_config()

# Every final product that `rule all` builds (figures, reports); the rules files register theirs.
TARGETS = []


def target(path):
    """Register ``path`` for `rule all` and return it."""
    TARGETS.append(path)
    return path


with open(workflow.source_path("../report/figures.yaml")) as f:
    REPORT_FIGURES = yaml.safe_load(f)  # report category, subcategory, scorecard rows per figure


def caption_stem(name):
    """File stem of the caption and scorecard-rows table of figure ``name`` (wildcard braces dropped)."""
    return name.replace("{", "").replace("}", "")


def products(names):
    """The outputs of a figure rule of workflow/rules/figures.smk, name -> path of each figure
    or Markdown table of fastcdpr.workflow.figures (names may hold the rule's wildcards); a
    figure is marked for the report with its caption workflow/report/<key>.rst, its key in
    workflow/report/figures.yaml being its name or a pattern it fills. A figure not listed there
    is shown under "Not yet captioned" (tests/test_report.py fails until it is listed)."""
    out = {}
    for name in names:
        path = output_path(name)
        if path.endswith(".png"):
            key = (match(name, REPORT_FIGURES) or (None,))[0]
            entry = REPORT_FIGURES.get(key, {"category": name.split("_")[0], "subcategory": "Not yet captioned"})
            caption = f"../report/{caption_stem(key)}.rst" if key else "../report/uncaptioned.rst"
            path = report(path, caption=caption, category=entry["category"], subcategory=entry["subcategory"])
        out[name] = path
    return out


# --- cdfp: the adopted geometry and the parameter groups of the auxiliary-branch rules


def cdfp_geometry_input(wildcards):
    """The fit's table as a rule input when the adopted geometry is the fitted one."""
    if config["cdfp"]["geometry_source"] == "fitted":
        return {"fit": out("cdfp_fit")}
    return {}


def cdfp_geometry_param():
    """The config geometry (geometry_source: config), else "fitted" (read from the fit's table)."""
    return config["cdfp"]["geometry"] if config["cdfp"]["geometry_source"] == "config" else "fitted"


def map_grid():
    """The direction x zenith grid of cdfp.maps (without the method-I sub-grid keys)."""
    return {k: config["cdfp"]["maps"][k] for k in ("theta_step_deg", "zenith_step_deg", "zenith_max_deg")}


def aux_branches(*extra):
    """The parts of cdfp.auxiliary that define the branch schemes (plus ``extra`` keys)."""
    return {k: config["cdfp"]["auxiliary"][k] for k in ("mmi_min_mgr", "one_branch", "three_branches", *extra)}


def wind_params(*extra):
    """cdfp.wind without the gust-spectrum, ensemble and readings keys (plus ``extra`` keys);
    the rules that take the fitted filter from rule cdfp_davenport_fit need no davenport keys."""
    skip = {"davenport", "ensemble_seeds", "readings_seeds", "readings"} - set(extra)
    return {k: v for k, v in config["cdfp"]["wind"].items() if k not in skip}


def servo_params():
    """The sec. 5 servo noise of cdfp.sweep (it also acts under wind)."""
    return {k: config["cdfp"]["sweep"][k] for k in ("servo_noise_N", "servo_noise_kind")}


# --- robots: the robot files named in config `robots:`


def robot_inputs(name):
    """The robot file and, for a CASPR cables file, the bodies file beside it that holds the
    platform (fastcdpr.core.robots.caspr.bodies_beside), so that a change of either reruns the robot."""
    path = robot_file(name)
    bodies = bodies_beside(path)
    return [path, str(bodies)] if path.lower().endswith(".xml") and bodies.is_file() else [path]


# --- uncertainty: the runs of workflow/rules/uncertainty.smk that the scorecard reads

# rule scorecard's tables, by the names its measures read them by (fastcdpr.workflow.catalogue.SCORECARD)
SCORECARD_INPUTS = {name: out(name) for name in SCORECARD}
UNCERTAINTY = config["uncertainty"]
BAND_GEOMETRY = UNCERTAINTY["cdfp_geometry"]["parameters"]
BAND_SEARCH = UNCERTAINTY["ufm_design_search"]  # rerun the design search at each mass too
# The scorecard tables each varied value's runs rewrite, by name (fastcdpr.workflow.catalogue.RERUNS).
BAND_TABLES = {
    "ufm_mass": [k for k in RERUNS["ufm_mass"] if BAND_SEARCH or k != "ufm_optimum"],
    **{f"cdfp_geometry_{p}": list(RERUNS["cdfp_geometry"]) for p in BAND_GEOMETRY},
    "cdfp_gust_k": list(RERUNS["cdfp_gust_k"]),
}


def band_inputs(wildcards):
    """The scorecard's inputs band__<value>__<point>__<table> (none when uncertainty.enabled is false)."""
    if not UNCERTAINTY["enabled"]:
        return {}
    return {
        f"band__{value}__{point}__{table}": out(table, rerun=f"{value}_{point}")
        for value, tables in BAND_TABLES.items()
        for point in POINTS
        for table in tables
    }


# Design jobs (workflow/rules/designs.smk): how many restarts and steps, what a job computes from, its inputs.
def design_restarts_count(name):
    return design_settings(LOADED_DESIGNS[name], DESIGNS[name]).restarts


def design_params(name):
    """What a design job computes from: the design file's content and the search it runs."""
    problem = LOADED_DESIGNS[name]
    return {"file": problem.space.data, "search": searched(problem, DESIGNS[name])}


def design_inputs(name):
    """A design's file and, when its base is a robot file of the user's (`robot: {file: ...}`,
    relative to the design file), that file (and a CASPR model's bodies file beside it), so that
    a change of either reruns the design."""
    path = design_path(design_source(DESIGNS[name]))
    robot = LOADED_DESIGNS[name].space.data["robot"].get("file")
    if robot is None:
        return {"file": path}
    robot = Path(path).parent / robot
    bodies = bodies_beside(robot)
    extra = [str(bodies)] if robot.suffix.lower() == ".xml" and bodies.is_file() else []
    return {"file": path, "robot": [str(robot), *extra]}


def design_step_inputs(name, step):
    """A step's design inputs (design_inputs), the measured reference designs and, for a
    lexicographic stage after the first, the stages before it."""
    inputs = design_inputs(name) | {"reference": out("design_reference", design=name)}
    problem = LOADED_DESIGNS[name]
    if int(step) > 0 and sequential(problem, design_settings(problem, DESIGNS[name])):
        inputs["stages"] = out("design_stages_step", design=name, step=int(step) - 1)
    return inputs


def design_shards(name, step, table):
    return expand(
        out(f"design_{table}_shard", design=name, step=step),
        start=shard_starts(design_restarts_count(name), DESIGN_SHARD),
    )


def design_step_tables(name, table):
    return [
        out(f"design_{table}_step", design=name, step=k)
        for k in range(design_steps(LOADED_DESIGNS[name], DESIGNS[name]))
    ]
