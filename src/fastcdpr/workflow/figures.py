"""Every figure of the workflow, and the Markdown tables shown beside them, by name: the files
each is made from and how.

A figure rule (workflow/rules/figures.smk) makes several of them in one job, so the imports
(about a second: pandas, pyarrow, matplotlib) are paid once per paper section, not once per
figure; tests/test_plotting.py makes each from the baseline tables. A name may hold
``{wildcards}`` (``ufm_fig09_critical_wrenches_phi{phi}``): a made name fills them
(``..._phi50``), and the wildcards reach the inputs' paths and the maker as strings.

This module imports no plotting library: the Snakefile reads it to declare the rules' inputs.
"""

import importlib
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import yaml

from fastcdpr.workflow.catalogue import results_path as out


@dataclass(frozen=True)
class Product:
    """Made from ``inputs`` (argument -> path in the working folder; a Parquet file arrives as
    (frame, provenance), a YAML file as its data) by ``make``, which returns a matplotlib
    figure (saved as PNG by the one style's ``save``) or Markdown text, written to ``path``."""

    inputs: dict[str, str]
    make: Callable
    path: str = out("figure")


PRODUCTS: dict[str, Product] = {}

# The figure rules (workflow/rules/figures.smk), one job per paper section, and what each makes;
# a rule whose figures hold {phi} (each tilt of ufm.disturbance.tilts_deg) or {robot} (each robot
# of `robots:`) runs once per value: their captions name it.
SECTIONS = {
    "ufm_figures_design": ["ufm_fig04_phimax", "ufm_fig05_sensitivity", "ufm_fig06_tensions", "ufm_mass_scan"],
    "ufm_figures_disturbance": ["ufm_fig_disturbance_phi{phi}", "ufm_fig09_critical_wrenches_phi{phi}"],
    "aas_figures": ["aas_fig05_force_vs_length", "aas_fig06_fz_vs_fl", "aas_fig09_line", "aas_fig10_circle",
                    "aas_linearity_map", "aas_tables"],
    "aas_telemetry_figures": ["aas_telemetry_fig12_model_attitude", "aas_telemetry_fig13_measured_attitude",
                              "aas_telemetry_fig14_fitted_mass_centre", "aas_telemetry_table6"],
    "cdfp_figures_planar": ["cdfp_fig06_planar_decomposition", "cdfp_fig07_planar_hyperplanes", "cdfp_fig08_planar_aux"],
    "cdfp_figures_maps": ["cdfp_fig09_fmi_mmi", "cdfp_fig10_hulls", "cdfp_geometry_profiles", "cdfp_fig12_one_branch",
                          "cdfp_fig14_three_branches"],
    "cdfp_figures_simulation": ["cdfp_fig15abc_sweep", "cdfp_fig15def_wind_tensions", "cdfp_fig16_wind_force",
                                "cdfp_davenport_fit", "cdfp_wind_ensemble"],
    "robots_figures": ["robots_{robot}_workspace", "robots_{robot}_view"],
    "design_figures": ["design_{design}_convergence", "design_{design}_objective_map"],
    "design_front_figures": ["design_{front}_pareto_front"],  # each design of `designs:` with search.pareto
}


def section(rule: str, **values) -> list[str]:
    """The names that figure rule ``rule`` makes, each pattern of SECTIONS[rule] filled with every
    value of its wildcard (``phi=["30", "50"]``), patterns in order, values within."""
    names = []
    for name in SECTIONS[rule]:
        keys = re.findall(r"\{(\w+)\}", name)
        if not keys:
            names.append(name)
        else:
            (key,) = keys
            names += [name.format(**{key: v}) for v in values[key]]
    return names


def _product(name: str, path: str = Product.path, **inputs: str):
    def register(make: Callable) -> Callable:
        PRODUCTS[name] = Product(inputs, make, path)
        return make

    return register


# The module of each study's figure functions (a paper's slice, or the core's any-robot figures).
FIGURE_MODULES = {
    "ufm": "fastcdpr.papers.ufm.figures", "aas": "fastcdpr.papers.aas.figures",
    "aas_telemetry": "fastcdpr.papers.aas.telemetry_figures", "cdfp": "fastcdpr.papers.cdfp.figures",
    "cdfp_aux": "fastcdpr.papers.cdfp.aux_figures", "robots": "fastcdpr.core.plotting.robots",
    "robot_view": "fastcdpr.core.plotting.robot_view", "designs": "fastcdpr.core.plotting.designs",
}


def _plots(study: str):
    """The figure functions of ``study`` (:data:`FIGURE_MODULES`), imported only when a figure is made."""
    return importlib.import_module(FIGURE_MODULES[study])


def _pattern(key: str) -> re.Pattern:
    return re.compile(re.sub(r"\\\{(\w+)\\\}", r"(?P<\1>.+)", re.escape(key)))


def match(name: str, keys) -> tuple[str, dict[str, str]] | None:
    """(key, wildcards): ``name`` if it is one of ``keys``, else the first pattern of them that it
    fills; None if neither."""
    if name in keys:
        return name, {}
    for key in keys:
        m = _pattern(key).fullmatch(name)
        if m:
            return key, m.groupdict()
    return None


def product(name: str) -> tuple[Product, dict[str, str]]:
    """The product made as ``name`` and its wildcards (a pattern's own: ``{phi}`` stays
    ``{phi}``, for a rule with wildcards); KeyError if none is registered."""
    found = match(name, PRODUCTS)
    if found is None:
        raise KeyError(f"no figure or table {name!r} in fastcdpr.workflow.figures")
    key, wildcards = found
    if key == name:
        wildcards = {w: f"{{{w}}}" for w in re.findall(r"\{(\w+)\}", key)}
    return PRODUCTS[key], wildcards


def output_path(name: str) -> str:
    """Where ``name`` is written (results/figures/<name>.png for a figure)."""
    p, wildcards = product(name)
    return p.path.format(name=name, **wildcards)


def input_paths(names) -> list[str]:
    """Every file that the products ``names`` are made from, once each, sorted (a rule's inputs)."""
    paths = set()
    for name in names:
        p, wildcards = product(name)
        paths |= {path.format(**wildcards) for path in p.inputs.values()}
    return sorted(paths)


def _read(path: Path):
    if path.suffix == ".yaml":
        with open(path) as f:
            return yaml.safe_load(f)
    from fastcdpr.core.io import read_parquet

    return read_parquet(path)


def make(name: str, out, locate: Callable[[str], Path] = Path) -> None:
    """Make ``name`` from its inputs (``locate`` turns an input's path into the file to read)
    and write it to ``out``."""
    p, wildcards = product(name)
    made = p.make(**{arg: _read(Path(locate(path.format(**wildcards)))) for arg, path in p.inputs.items()}, **wildcards)
    if isinstance(made, str):
        from fastcdpr.core.io import atomic_path

        with atomic_path(out) as tmp:
            tmp.write_text(made)
    else:
        from fastcdpr.core.plotting.style import save

        save(made, out)


# --- ufm (III: tilt limit, sensitivity and optimum; IV: anti-disturbance; beyond: the mass)

DISTURBANCE = out("ufm_disturbance")


@_product("ufm_fig04_phimax", phimax=out("ufm_phimax"))
def _(phimax):
    return _plots("ufm").fig04_phimax(phimax[0])


@_product("ufm_fig05_sensitivity", sensitivity=out("ufm_sensitivity"))
def _(sensitivity):
    return _plots("ufm").fig05_sensitivity(sensitivity[0])


@_product("ufm_fig06_tensions", grid=out("ufm_tension_grid"))
def _(grid):
    frame, meta = grid
    model = meta["config"]["model"]
    return _plots("ufm").fig06_tensions(frame, (model["tension_min_N"], model["tension_max_N"]))


@_product("ufm_mass_scan", scan=out("ufm_mass_scan"), ranges=out("ufm_mass_in_bounds"))
def _(scan, ranges):
    config = scan[1]["config"]
    return _plots("ufm").fig_mass_scan(scan[0], ranges[0], config["model"]["mass_kg"], config["scan"]["workspace_phi_deg"])


@_product("ufm_fig_disturbance_phi{phi}", disturbance=DISTURBANCE)
def _(disturbance, phi):
    return _plots("ufm").fig_disturbance(disturbance[0], float(phi))


@_product("ufm_fig09_critical_wrenches_phi{phi}", disturbance=DISTURBANCE)
def _(disturbance, phi):
    return _plots("ufm").fig09_critical_wrenches(disturbance[0], float(phi))


# --- aas (3: the linear force relation; 4: trajectories, measured forces)

FORCE_VS_LENGTH = out("aas_force_vs_length")
TRAJECTORIES = out("aas_trajectories")
PAPER_VALUES = "config/paper_values.yaml"


@_product("aas_fig05_force_vs_length", table=FORCE_VS_LENGTH)
def _(table):
    return _plots("aas").fig05_force_vs_length(table[0])


@_product("aas_fig06_fz_vs_fl", table=FORCE_VS_LENGTH)
def _(table):
    return _plots("aas").fig06_fz_vs_fl(table[0])


@_product("aas_fig09_line", trajectories=TRAJECTORIES)
def _(trajectories):
    return _plots("aas").fig09_line(trajectories[0])


@_product("aas_fig10_circle", trajectories=TRAJECTORIES)
def _(trajectories):
    return _plots("aas").fig10_circle(trajectories[0])


@_product("aas_linearity_map", linearity=out("aas_linearity"))
def _(linearity):
    return _plots("aas").linearity_map(linearity[0])


@_product("aas_tables", path=out("aas_tables_md"), paper_values=PAPER_VALUES,
          attitude_fit=out("aas_attitude_fit"), point_cases=out("aas_point_cases"),
          trajectories=TRAJECTORIES, timings=out("aas_timings"))
def _(paper_values, attitude_fit, point_cases, trajectories, timings):
    """Tables 2-5 and the wall times beside the paper's."""
    from fastcdpr.papers.aas.study import tables_markdown

    return tables_markdown(attitude_fit[0], point_cases[0], trajectories[0], timings[0], paper_values)


@_product("aas_telemetry_{figure}", samples=out("aas_telemetry_samples"))
def _(samples, figure):
    """Figs. 12-14 analogues; ``figure`` is fig<k>_<comparison of Table 6>."""
    return _plots("aas_telemetry").comparison_figure(samples[0], figure.split("_", 1)[1])


@_product("aas_telemetry_table6", path=out("aas_telemetry_table6_md"), paper_values=PAPER_VALUES,
          table6=out("aas_telemetry_table6"), mass_centre=out("aas_telemetry_mass_centre"))
def _(paper_values, table6, mass_centre):
    """Table 6 beside the paper's, and the fitted mass centre."""
    from fastcdpr.papers.aas.telemetry_report import table6_markdown

    frame, provenance = table6
    return table6_markdown(frame, mass_centre[0], paper_values, provenance.get("config", {}).get("telemetry", "?"))


# --- cdfp (3: the available wrench set; 4: FMI and MMI, auxiliary branches; 5: simulation)

PLANAR = out("cdfp_planar")
AUX_MARGINS = out("cdfp_aux_margins")
WIND = out("cdfp_wind")


@_product("cdfp_fig06_planar_decomposition", planar=PLANAR)
def _(planar):
    return _plots("cdfp").fig06_planar_decomposition(planar[0])


@_product("cdfp_fig07_planar_hyperplanes", planar=PLANAR)
def _(planar):
    return _plots("cdfp").fig07_planar_hyperplanes(planar[0])


@_product("cdfp_fig08_planar_aux", aux=out("cdfp_planar_aux"), planar=PLANAR)
def _(aux, planar):
    return _plots("cdfp_aux").fig08_planar_aux(aux[0], planar[0])


@_product("cdfp_fig09_fmi_mmi", margins=out("cdfp_margins"))
def _(margins):
    return _plots("cdfp").fig09_fmi_mmi(margins[0])


@_product("cdfp_fig10_hulls", hulls=out("cdfp_hulls"))
def _(hulls):
    frame, meta = hulls
    return _plots("cdfp").fig10_hulls(frame, meta["config"]["hulls"])


@_product("cdfp_geometry_profiles", profiles=out("cdfp_profiles"))
def _(profiles):
    return _plots("cdfp").fig_geometry_profiles(profiles[0])


@_product("cdfp_fig12_one_branch", margins=AUX_MARGINS)
def _(margins):
    return _plots("cdfp_aux").fig12_one_branch(margins[0])


@_product("cdfp_fig14_three_branches", margins=AUX_MARGINS)
def _(margins):
    frame, meta = margins
    return _plots("cdfp_aux").fig14_three_branches(frame, meta["config"]["auxiliary"]["mmi_min_mgr"])


@_product("cdfp_fig15abc_sweep", sweep=out("cdfp_sweep"), jump=out("cdfp_force_jump"))
def _(sweep, jump):
    return _plots("cdfp_aux").fig15abc_sweep(sweep[0], jump[0])


@_product("cdfp_fig15def_wind_tensions", wind=WIND)
def _(wind):
    frame, meta = wind
    return _plots("cdfp_aux").fig15def_wind_tensions(frame, meta["config"]["model"]["tension_min_N"] / 1e3)


@_product("cdfp_fig16_wind_force", wind=WIND)
def _(wind):
    return _plots("cdfp_aux").fig16_wind_force(wind[0])


@_product("cdfp_davenport_fit", fit=out("cdfp_davenport"))
def _(fit):
    return _plots("cdfp_aux").fig_davenport_fit(fit[0])


@_product("cdfp_wind_ensemble", ensemble=out("cdfp_wind_ensemble"), paper_values=PAPER_VALUES)
def _(ensemble, paper_values):
    plots = _plots("cdfp_aux")
    frame, provenance = ensemble
    bound_kN = provenance["config"]["model"]["tension_min_N"] / 1e3  # cdfp.model, as the scorecard's rows
    return plots.fig_wind_ensemble(frame, plots.paper_wind_values(paper_values), bound_kN)


# --- robots (each robot file of config `robots:`)


@_product("robots_{robot}_workspace", margins=out("robots_margins"))
def _(margins, robot):
    frame, meta = margins
    return _plots("robots").workspace_fmi(frame, meta["config"]["robot"])


@_product("robots_{robot}_view", view=out("robots_view"))
def _(view, robot):
    frame, meta = view
    return _plots("robot_view").draw_scene(frame, meta["config"]["robot"])


# --- designs (each design file of config `designs:`)


@_product("design_{design}_convergence", history=out("design_history"))
def _(history, design):
    return _plots("designs").convergence(history[0], design)


@_product("design_{design}_objective_map", poses=out("design_pose_map"), sweeps=out("design_sweeps"))
def _(poses, sweeps, design):
    if len(poses[0]):  # a design with a task: the FMI over its poses
        return _plots("designs").pose_map(poses[0], design)
    frame, meta = sweeps  # no task (a measure of its own poses, e.g. the tilt capability): the parameters' sweeps
    goal = meta["config"]["design"]["file"]["objective"]["goals"][0]["measure"]  # the first goal's measure
    return _plots("designs").objective_map(frame, goal, design)


@_product("design_{front}_pareto_front", table=out("design_front", design="{front}"))
def _(table, front):
    frame, meta = table
    search = meta["config"]["design"]["search"]
    goal = meta["config"]["design"]["file"]["objective"]["goals"][0]["measure"]
    return _plots("designs").pareto_front(frame, goal, search["pareto"]["measure"], front)
