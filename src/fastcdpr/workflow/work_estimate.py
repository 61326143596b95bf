"""The work of every rule, estimated from the config alone, and the ``limits:`` it must stay in.

Before any job starts, the workflow estimates for each rule the size of what it computes
(poses, grid cells, swarm evaluations, time steps, seeds) from the config keys that set it,
and from that its peak memory and CPU time; a config whose estimate passes ``limits:``
(``memory_gib`` per job, ``job_hours`` per job, ``run_hours`` for all jobs) is refused, the
message naming the keys that set the size, the counts and the estimate, e.g.::

    ufm.phimax.azimuth_step_deg = 0.0001: rule ufm_phimax holds the exact search's scan,
    3.6e+06 azimuths (ufm.phimax.azimuth_step_deg = 0.0001) x 361 scan tilts (...) =
    1.3e+09 poses at once: about 330 GiB > limits.memory_gib = 4

The estimates of each paper's rules are its slice's (``fastcdpr.papers.<paper>.work``); they
mirror the loops and arrays of the library with costs
per unit (bytes per pose held, CPU seconds per pose) measured on the shipped config and on
enlarged ones (peak RSS and CPU time that ``fastcdpr.workflow.logs`` writes at the end of every log;
see ``tests/test_work_estimate.py`` and ``benchmarks/``); they are meant to be right within a
factor of about two, which is what a limit needs. Nothing here allocates an array: the grid
sizes are computed with the same formulas as the code that builds them.
"""

from __future__ import annotations

import math


from fastcdpr.core.work_limits import (BASE_MIB, GIB, MIB, Estimate, Factor, Part, format_bytes, format_count,
                                       format_seconds, margins_estimate)
from fastcdpr.papers.aas.work import aas_estimates
from fastcdpr.papers.cdfp.work import cdfp_estimates
from fastcdpr.papers.ufm.work import ufm_estimates
from fastcdpr.workflow.config_files import key_path
from fastcdpr.workflow.designs import DesignSize, design_errors, design_size


# --------------------------------------------------------------------------- all rules, limits


def estimates(config: dict, robot_cables: dict[str, int] | None = None,
              design_sizes: dict[str, "DesignSize"] | None = None) -> list[Estimate]:
    """The estimate of every rule whose work the config sets (rules of fixed, small work are
    left out), for the ``ufm``, ``aas`` and ``cdfp`` sections present, for the robots of
    ``robots:`` whose cable counts ``robot_cables`` gives (their files, read by the caller)
    and for the designs of ``designs:`` whose sizes ``design_sizes`` gives (likewise)."""
    out = []
    if "ufm" in config:
        out += ufm_estimates(config["ufm"], config.get("shards"))
    if "aas" in config:
        out += aas_estimates(config["aas"])
    if "cdfp" in config:
        out += cdfp_estimates(config["cdfp"])
    if config.get("uncertainty", {}).get("enabled"):
        out += uncertainty_estimates(out, config["uncertainty"])
    out += robots_estimates(config.get("robots", {}), robot_cables or {})
    out += designs_estimates(design_sizes or {}, config.get("shards", {}))
    return _one_per_rule(out)


def _one_per_rule(estimates: list[Estimate]) -> list[Estimate]:
    """The estimates of one rule's parts (a figure rule's figures) joined into one, in order."""
    rules: dict[str, Estimate] = {}
    for e in estimates:
        if e.rule in rules:
            rules[e.rule].parts.extend(e.parts)
        else:
            rules[e.rule] = Estimate(e.rule, list(e.parts), e.jobs, e.jobs_keys, e.base_bytes)
    return list(rules.values())


def uncertainty_estimates(studies: list[Estimate], uncertainty: dict) -> list[Estimate]:
    """The uncertainty rules (workflow/rules/uncertainty.smk): each study an inferred value feeds,
    once per value x range end, with the study's work per job."""
    geometry = ("uncertainty.cdfp_geometry.parameters",)
    runs = {"ufm_phimax": (2, ()), "ufm_tension_grid": (2, ()), "cdfp_wind": (2, ()), "cdfp_wind_ensemble": (2, ()),
            **{r: (2 * len(uncertainty["cdfp_geometry"]["parameters"]), geometry)
               for r in ("cdfp_margins", "cdfp_aux_margins", "cdfp_rotation_sweep")}}  # the branch maps: whole-map bound
    if uncertainty["ufm_design_search"]:
        runs |= {r: (2, ("uncertainty.ufm_design_search",)) for r in ("ufm_optimize_restarts", "ufm_optimize")}
    return [Estimate(f"uncertainty_{e.rule}", e.parts, e.jobs * runs[e.rule][0], (*e.jobs_keys, *runs[e.rule][1]),
                     e.base_bytes) for e in studies if e.rule in runs]


def _value_text(config: dict, key: str) -> str:
    node = config
    try:
        for p in key_path(key):
            node = node[p]
    except (KeyError, IndexError, TypeError):
        return key
    if isinstance(node, (list, dict)) and len(str(node)) > 40:
        return f"{key} ({len(node)} entries)"
    return f"{key} = {node}"


def _lead_key(part: Part, reference: Part | None, config: dict, reference_config: dict | None) -> str | None:
    """The key of the factor that grew most against the reference config's part (else of the
    largest factor): among that factor's keys, the first whose value differs from the
    reference's."""
    def growth(k, f):
        if reference is None or k >= len(reference.factors) or reference.factors[k].count <= 0:
            return (0.0, f.count)
        return (f.count / reference.factors[k].count, f.count)

    keyed = [(growth(k, f), f) for k, f in enumerate(part.factors) if f.keys]
    if not keyed:
        return None
    factor = max(keyed, key=lambda gf: gf[0])[1]
    if reference_config is not None:
        for key in factor.keys:
            if _value_text(config, key) != _value_text(reference_config, key):
                return key
    return factor.keys[0]


def _describe(part: Part, config: dict, held: bool) -> str:
    if not part.factors:
        return part.what
    factors = " x ".join(f"{format_count(f.count)} {f.what}" for f in part.factors)
    total = part.held if held and part.held is not None else part.count
    at_once = f" ({part.held_what}: {format_count(total)} at once)" if held and part.held is not None else ""
    return f"{part.what}, {factors} = {format_count(part.count)} {part.unit}{at_once}"


def limit_errors(config: dict, reference: dict | None = None, robot_cables: dict[str, int] | None = None,
                 design_sizes: dict[str, "DesignSize"] | None = None) -> list[str]:
    """Messages for every rule whose estimate passes ``config['limits']``, each starting with
    the key whose value grew most against ``reference`` (the shipped config; without it, the
    largest factor), then the rule, the counts with the keys that set them and the estimate;
    ``robot_cables`` and ``design_sizes`` as for :func:`estimates`."""
    limits = config["limits"]
    mem_limit = limits["memory_gib"] * GIB
    job_limit = limits["job_hours"] * 3600
    run_limit = limits["run_hours"] * 3600
    mine = estimates(config, robot_cables, design_sizes)
    ref = {e.rule: e for e in estimates(reference)} if reference is not None else {}
    errors = []

    def keys_of(*parts):
        seen = []
        for part in parts:
            for f in part.factors:
                seen += [k for k in f.keys if k not in seen]
        return ", ".join(_value_text(config, k) for k in seen)

    def ref_part(e, part):
        r = ref.get(e.rule)
        if r is None:
            return None
        return next((p for p in r.parts if p.what == part.what), None)

    total = 0.0
    for e in mine:
        total += e.seconds * e.jobs
        over_memory, over_time = e.memory_bytes > mem_limit, e.seconds > job_limit
        if not (over_memory or over_time):
            continue
        part = e.largest("memory" if over_memory else "time")
        lead = _lead_key(part, ref_part(e, part), config, reference)
        verb = "holds" if over_memory else "computes"
        found = []
        if over_memory:
            found.append(f"about {format_bytes(e.memory_bytes)} of memory at its peak > limits.memory_gib = "
                         f"{limits['memory_gib']:g}")
        if over_time:
            extra = ""
            slow = e.largest("time")
            if slow is not part:
                extra = f" (mostly {_describe(slow, config, False)})"
            found.append(f"about {format_seconds(e.seconds)} of CPU{extra} > limits.job_hours = {limits['job_hours']:g}")
        keys = keys_of(part, e.largest("time")) if over_time else keys_of(part)
        errors.append(f"{_value_text(config, lead) if lead else e.rule}: rule {e.rule} {verb} "
                      f"{_describe(part, config, over_memory)}: {' and '.join(found)} (estimated) [set by {keys}]")
    if total > run_limit and not errors:
        worst = sorted(mine, key=lambda e: e.seconds * e.jobs, reverse=True)[:3]
        def named(e):  # the keys that set its number of jobs and its largest part
            keys = list(dict.fromkeys([*e.jobs_keys, *(k for f in e.largest("time").factors for k in f.keys)]))
            return ", ".join(_value_text(config, k) for k in keys)

        top = "; ".join(f"rule {e.rule}: {e.jobs} job(s) x {format_seconds(e.seconds)} ({named(e)})" for e in worst)
        errors.append(f"limits.run_hours: all jobs together need about {format_seconds(total)} of CPU (estimated) "
                      f"> limits.run_hours = {limits['run_hours']:g}; the largest: {top}")
    return errors


def loaded_sizes(config: dict) -> tuple[dict[str, int], dict[str, "DesignSize"]]:
    """The cable counts of the robots of config ``robots:`` and the sizes of the designs of
    ``designs:`` whose files load, their paths relative to the working folder (the workflow
    refuses the others, naming their keys, before any job)."""
    from fastcdpr.core.robots import load_robot

    cables = {}
    for name, entry in (config.get("robots") or {}).items():
        try:
            cables[name] = load_robot(entry["file"]).m
        except (ValueError, OSError, TypeError, KeyError):
            continue
    designs = config.get("designs") or {}
    loaded, _ = design_errors(designs)
    return cables, {name: design_size(problem, designs[name]) for name, problem in loaded.items()}


def summary(config: dict, robot_cables: dict[str, int] | None = None,
            design_sizes: dict[str, "DesignSize"] | None = None) -> str:
    """A table of every estimate (rule, jobs, CPU per job, peak memory), for the curious:
    ``python -m fastcdpr.workflow.work_estimate [config.yaml ...]`` (robots and designs as
    :func:`estimates`)."""
    lines = [f"{'rule':34s} {'jobs':>4s} {'CPU/job':>10s} {'memory':>10s}  largest part"]
    for e in estimates(config, robot_cables, design_sizes):
        part = e.largest("time")
        lines.append(f"{e.rule:34s} {e.jobs:4d} {format_seconds(e.seconds):>10s} {format_bytes(e.memory_bytes):>10s}  "
                     f"{part.what}: {format_count(part.count)} {part.unit}")
    return "\n".join(lines)


def main(argv=None) -> int:
    import sys

    import yaml

    from fastcdpr.workflow.config_files import read_config_file

    paths = (argv if argv is not None else sys.argv[1:]) or ["config/config.yaml"]
    config: dict = {}
    for p in paths:
        data = read_config_file(p).data or {}
        merge_config(config, data)
    cables, sizes = loaded_sizes(config)
    print(summary(config, cables, sizes))
    if "limits" in config:
        errs = limit_errors(config, robot_cables=cables, design_sizes=sizes)
        print("\n".join(errs) if errs else f"within limits: {yaml.safe_dump(config['limits'], default_flow_style=True).strip()}")
        return 1 if errs else 0
    return 0


def robots_estimates(robots: dict, cables: dict[str, int]) -> list[Estimate]:
    """The margins of rule robots_analysis (workflow/rules/robots.smk), one job per robot of
    config ``robots:`` whose cable count ``cables[name]`` is known (its file loads): the
    grid's poses by method II (:func:`margins_estimate`, six DOF); and rule robots_view's one
    pose, whose tensions by ``minimum_norm`` test feasibility in the pose's wrench set (by
    the other methods its work is fixed and small)."""
    out = []
    for name, m in cables.items():
        grid = robots[name]["grid"]
        poses = math.prod(int(grid[k][2]) for k in ("x_m", "y_m", "z_m"))
        e = margins_estimate(m, 6, poses, (f"robots.{name}.grid",), (f"robots.{name}.file",))
        out.append(Estimate(f"robots_analysis ({name})", e.parts, base_bytes=BASE_MIB * MIB + e.base_bytes))
        if robots[name]["tension_method"] == "minimum_norm":
            e = margins_estimate(m, 6, 1, (), (f"robots.{name}.file", f"robots.{name}.tension_method"))
            out.append(Estimate(f"robots_view ({name})", e.parts, base_bytes=BASE_MIB * MIB + e.base_bytes))
    return out


# measured on ufm_eq16 (6 405 poses per design): 3 000 PSO designs in 12.2 s, the polish and the
# 3 125-design check grid (one batched call) in 7.9 s and 166 MiB above the PSO job's peak
DESIGN_POSE_S = 6.5e-7  # CPU seconds per pose of a design's measures
# measured on cogiro_pareto (8 cables, the wrench set's C(8, 5) x 3 = 168 entries per pose; the
# feasible fraction and the largest tension): 64 designs x 140 poses in 1.39 s
DESIGN_ENTRY_S = 9.0e-7  # CPU seconds per wrench-set entry of a pose of a task measure of more than six cables
DESIGN_POSE_B = 10.0  # bytes per pose of the designs of one batched call


def _pose_seconds(size: DesignSize) -> float:
    """CPU seconds per pose of a design of ``size``."""
    return DESIGN_POSE_S + size.entries * DESIGN_ENTRY_S


def designs_estimates(sizes: dict[str, DesignSize], shards: dict) -> list[Estimate]:
    """Rules design_restarts (per step, one job per shard of shards.design_restarts restarts),
    design_step (per step, the polish and the check) and design_gather (the objective map) of
    each design of config ``designs:``: designs evaluated x poses per design."""
    out = []
    for name, s in sizes.items():
        per_job = min(shards.get("design_restarts", s.restarts), s.restarts)
        keys = (f"designs.{name}.search", "shards.design_restarts")
        poses = Factor("poses per design", s.poses, (f"designs.{name}.file",))
        steps = (f"designs.{name}.file", f"designs.{name}.search")  # the stages or the epsilons
        swarm = Factor("designs (restarts per job x particles x iterations)", per_job * s.particles * s.iterations, keys)
        out.append(Estimate(f"design_restarts ({name})", [Part("the PSO swarms", (swarm, poses), "poses",
                                                               _pose_seconds(s), DESIGN_POSE_B, held=s.particles * s.poses, held_what="one swarm")],
                            jobs=s.steps * math.ceil(s.restarts / per_job), jobs_keys=keys + steps[:1]))
        polish = Factor("designs (polish, check)", s.evaluations, (f"designs.{name}.search",))
        out.append(Estimate(f"design_step ({name})", [Part("the polish and the check", (polish, poses), "poses",
                                                           _pose_seconds(s), DESIGN_POSE_B, held=s.evaluations * s.poses, held_what="the check grid")],
                            jobs=s.steps, jobs_keys=steps))
        sweeps = Factor("designs (the objective map's sweeps)", s.sweeps, (f"designs.{name}.file",))
        out.append(Estimate(f"design_gather ({name})", [Part("the objective map", (sweeps, poses), "poses",
                                                             _pose_seconds(s), DESIGN_POSE_B, held=s.sweeps * s.poses, held_what="the sweeps")]))
    return out


def merge_config(base: dict, new: dict) -> None:
    """Merge the overlay ``new`` into ``base`` in place, as Snakemake merges --configfile overlays."""
    for k, v in new.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            merge_config(base[k], v)
        else:
            base[k] = v


if __name__ == "__main__":
    raise SystemExit(main())
