"""The designs of config `designs:` in the workflow (workflow/rules/designs.smk): the DAG of a
design, its steps (lexicographic stages, Pareto epsilons) run in jobs giving the one-job
answers, a bad design file or entry refused before any job naming file, line and key, a user's
own design files in the working folder run through to their optima, and the work estimate."""

import numpy as np
import pandas as pd
import pytest
import yaml

import fastcdpr as fc
from fastcdpr.core.design.pareto import pareto_front
from fastcdpr.core.design.pose_maps import pose_map
from fastcdpr.core.design.search import Search, gather, optimise, stage_row
from fastcdpr.core.design.costs import reference_scales
from fastcdpr.core.design.steps import chosen_step, reference_of, reference_table, sequential, step_count, step_search
from fastcdpr.core.design.settings import SearchSettings
from fastcdpr.core.design.sweeps import parameter_sweeps
from fastcdpr.core.io import read_parquet
from fastcdpr.workflow.catalogue import results_path
from fastcdpr.workflow.designs import design_errors, design_size, design_source
from fastcdpr.workflow.work_estimate import DESIGN_ENTRY_S, DESIGN_POSE_S, designs_estimates
from tests.regression import make_workdir, planned_jobs, snakemake

USER_DESIGN = """\
name: frame_small
description: "a user's design, CoGiRo's frame height over a small task box"
robot: {shipped: cogiro}
parameters:
  - {name: frame_height, kind: scale, points: [B1, B2, B3, B4, B5, B6, B7, B8], axes: [z], bounds: [0.7, 1.3]}
task:
  grid: {x_m: [-4.0, 4.0, 3], y_m: [-3.0, 3.0, 3], z_m: [1.0, 3.0, 2], orientation: [0.0, 0.0, 0.0]}
measures:
  workspace: {kind: feasible_fraction}
  max_tension_N: {kind: max_tension}
objective:
  goals: [{measure: workspace, sense: max}]
search:
  pso: {n_particles: 4, iterations: 3, seed: 5, w: 0.73, c1: 1.5, c2: 1.5}
  restarts: 2
  polish: {max_evaluations: 5}
  check: {points_per_axis: 3, span: 0.05}
"""
TABLES = ("restarts", "history", "optimum", "check", "broken", "stages", "front", "sweeps", "pose_map")
# a user's lexicographic design (most workspace, then the least largest tension among those) and
# a Pareto one (the workspace against the largest tension), both of two parameters
USER_LEXICOGRAPHIC = USER_DESIGN.replace("name: frame_small", "name: frame_lex").replace(
    "  - {name: frame_height,", "  - {name: frame_spread, kind: scale, points: [B1, B2, B3, B4, B5, B6, B7, B8], axes: [x, y], "
    "bounds: [0.7, 1.3]}\n  - {name: frame_height,").replace(
    "  goals: [{measure: workspace, sense: max}]\n",
    "  goals: [{measure: workspace, sense: max}, {measure: max_tension_N, sense: min}]\n  combine: lexicographic\n")
PARETO = {"measure": "max_tension_N", "sense": "min", "epsilons": [800.0, 1500.0]}
USER_PARETO = USER_DESIGN.replace("name: frame_small", "name: frame_pareto") + (
    "  pareto: {measure: max_tension_N, sense: min, epsilons: [800.0, 1500.0]}\n")


def user_problem(tmp_path, text, name="mine.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return fc.load_design(path)


def run_steps(problem, settings, shards):
    """The search of ``problem`` as the workflow runs it: per step, the restarts in ``shards``
    (lists of restart indices, one per job) gathered and finished, a stage's row after the
    stages before; the reference measured once. Returns the steps' results and the stages."""
    reference = reference_of(reference_table(problem), problem)
    results, rows = [], []
    for step in range(step_count(problem, settings)):
        search = step_search(problem, settings, step, [r["optimum"] for r in rows], reference)
        result = search.finish(gather([search.restarts(shard) for shard in shards]))
        if sequential(problem, settings):
            rows.append(stage_row(problem.objective, step, result.optimum, reference_scales(reference)))
        results.append(result)
    return results, pd.DataFrame(rows)


def with_designs(work, designs: dict):
    """The work folder's config with ``designs:`` replaced by ``designs``."""
    cfg = work / "config" / "config.yaml"
    config = yaml.safe_load(cfg.read_text())
    config["designs"] = designs
    cfg.write_text(yaml.safe_dump(config, sort_keys=False))


def test_a_design_entry_resolves_and_refuses_paths_outside_the_working_folder(tmp_path):
    assert design_source({"shipped": "ufm_eq16"}) == str(fc.shipped_design("ufm_eq16"))
    assert design_source({"file": "designs/mine.yaml"}) == "designs/mine.yaml"
    for bad in ("/etc/mine.yaml", "../mine.yaml", "designs/../../mine.yaml"):
        with pytest.raises(ValueError, match="inside the working folder"):
            design_source({"file": bad})


def test_a_bad_design_file_is_named_with_its_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(USER_DESIGN.replace("points: [B1,", "points: [B99,"))
    loaded, errors = design_errors({"mine": {"file": str(path.name)}}, lambda p: str(tmp_path / p))
    assert loaded == {} and len(errors) == 1
    assert errors[0].startswith("designs.mine: ") and "bad.yaml:5" in errors[0] and "B99" in errors[0], errors


def test_search_overrides_reach_the_settings_and_the_estimate():
    entry = {"shipped": "ufm_eq16", "search": {"restarts": 4, "pso": {"iterations": 10}}}
    (name, problem), = design_errors({"ufm": entry})[0].items()
    size = design_size(problem, entry)
    assert (size.particles, size.iterations, size.restarts) == (30, 10, 4)  # n_particles kept from the file
    assert size.evaluations == 300 + 5**5 and size.poses == 61 * (91 + 14)  # polish + check; azimuths x (scan + bisection)
    restarts, step, sweeps = designs_estimates({name: size}, {"design_restarts": 3})
    assert restarts.jobs == 2 and restarts.parts[0].count == 3 * 30 * 10 * size.poses
    assert step.rule == "design_step (ufm)" and step.parts[0].count == size.evaluations * size.poses and step.jobs == 1
    assert sweeps.rule == "design_gather (ufm)" and sweeps.parts[0].count == 5 * 2 * 22 * size.poses


def test_lexicographic_stages_run_as_steps_in_shards_give_the_one_job_search(tmp_path):
    problem = user_problem(tmp_path, USER_LEXICOGRAPHIC)
    settings = SearchSettings.from_mapping(problem.search)
    assert step_count(problem, settings) == 2 and sequential(problem, settings)
    steps, stages = run_steps(problem, settings, shards=[[0], [1]])
    one = optimise(problem, settings)
    pd.testing.assert_frame_equal(stages, one.stages)
    pd.testing.assert_frame_equal(steps[-1].optimum, one.optimum)
    pd.testing.assert_frame_equal(steps[-1].runs, one.runs)
    assert stages.loc[0, "measure"] == "workspace" and stages.loc[1, "measure"] == "max_tension_N"
    second = steps[1].optimum.set_index("point").loc["polished"]
    assert second["workspace"] >= stages.loc[0, "held_lower"]  # stage 2 holds stage 1's workspace
    assert chosen_step(pd.concat([o.optimum.assign(step=k) for k, o in enumerate(steps)]), pd.DataFrame()) == 1


def test_pareto_epsilons_run_as_steps_in_shards_give_the_one_job_front(tmp_path):
    problem = user_problem(tmp_path, USER_PARETO)
    settings = SearchSettings.from_mapping(problem.search)
    assert step_count(problem, settings) == 2 and not sequential(problem, settings)
    steps, stages = run_steps(problem, settings, shards=[[1], [0]])
    one = pareto_front(problem, settings)
    assert stages.empty
    for step, search in zip(steps, one.searches):
        pd.testing.assert_frame_equal(step.optimum, search.optimum)
    from fastcdpr.core.design.pareto import front_table
    front = front_table(problem, settings.pareto, [s.optimum for s in steps], [s.check for s in steps],
                        reference_of(reference_table(problem), problem))
    pd.testing.assert_frame_equal(front, one.front)
    assert list(front["step"]) == [0, 1] and (front.loc[front["feasible"], "second"] <= front.loc[front["feasible"], "epsilon"] + 1e-9).all()


def test_the_pose_map_reduces_to_the_design_files_measures(tmp_path):
    problem = user_problem(tmp_path, USER_DESIGN)
    x = np.array([[0.8], [1.2]])
    table = pose_map(problem, {"initial": x[0], "optimised": x[1]})
    measured = problem.measure(x)
    assert len(table) == 2 * problem.task.size and {"x_m", "y_m", "z_m"} <= set(table.columns)
    by = table.groupby("design", sort=False)
    np.testing.assert_allclose(by["feasible"].mean(), measured.values["workspace"], rtol=0, atol=1e-12)
    assert pose_map(fc.load_design(fc.shipped_design("ufm_eq16")), {"initial": np.zeros(5)}).empty  # no task


def test_bad_design_entries_are_refused_naming_file_line_and_key(tmp_path):
    (tmp_path / "lex.yaml").write_text(USER_LEXICOGRAPHIC + "  pareto: {measure: max_tension_N, sense: min, epsilons: [900.0]}\n")
    (tmp_path / "lex_ok.yaml").write_text(USER_LEXICOGRAPHIC)
    (tmp_path / "mine.yaml").write_text(USER_DESIGN)
    entries = {"pareto_lex": {"file": "lex.yaml"},  # a Pareto sweep of a lexicographic objective, in the file
               "override_lex": {"file": "lex_ok.yaml", "search": {"pareto": PARETO}},  # ... through an override
               "no_measure": {"file": "mine.yaml", "search": {"pareto": PARETO | {"measure": "stiffness"}}},
               "bad_epsilons": {"file": "mine.yaml", "search": {"pareto": PARETO | {"epsilons": []}}},
               "bad_pso": {"file": "mine.yaml", "search": {"pso": {"n_particles": 0}}},
               "good": {"file": "mine.yaml", "search": {"pareto": PARETO, "restarts": 1}}}
    loaded, errors = design_errors(entries, lambda p: str(tmp_path / p))
    assert list(loaded) == ["good"] and len(errors) == 5, errors
    pareto_lex, override_lex, no_measure, bad_epsilons, bad_pso = errors
    assert pareto_lex.startswith("designs.pareto_lex: ") and "lex.yaml:" in pareto_lex and "search.pareto" in pareto_lex
    assert override_lex.startswith("designs.override_lex: search.pareto: ") and "weighted" in override_lex
    assert "search.pareto.measure" in no_measure and "'stiffness'" in no_measure
    assert "search.pareto.epsilons" in bad_epsilons and "search.pso.n_particles" in bad_pso


def test_steps_multiply_the_estimate_of_a_design():
    entry = {"shipped": "cogiro_frame", "search": {"restarts": 3}}
    (name, problem), = design_errors({"cogiro": entry})[0].items()
    size = design_size(problem, entry)
    assert size.steps == 2 and size.sweeps == 2 * 2 * 22 and size.poses == 13 * 9 * 7  # two stages; the task grid
    restarts, step, gather_ = designs_estimates({name: size}, {"design_restarts": 2})
    assert restarts.jobs == 2 * 2 and step.jobs == 2 and gather_.jobs == 1  # 2 stages x ceil(3 / 2) shards
    assert size.entries == 56 * 3 and restarts.parts[0].seconds_per_unit == DESIGN_POSE_S + 168 * DESIGN_ENTRY_S  # 8 cables
    assert design_size(*design_errors({"u": {"shipped": "ufm_eq16"}})[0].values(), {"shipped": "ufm_eq16"}).entries == 0
    pareto = {"shipped": "cogiro_pareto", "search": {"pareto": PARETO | {"epsilons": [700.0, 800.0, 900.0]}}}
    (_, problem), = design_errors({"p": pareto})[0].items()
    assert design_size(problem, pareto).steps == 3


@pytest.mark.workflow
def test_dry_run_plans_a_design_per_restart_shard(tmp_path):
    work = make_workdir(tmp_path)
    with_designs(work, {"ufm_eq16": {"shipped": "ufm_eq16", "search": {"restarts": 3}}})
    jobs = planned_jobs(snakemake(work, "-n", results_path("design_optimum", design="ufm_eq16")).stdout)
    assert jobs == {"design_reference": 1, "design_restarts": 3, "design_step": 1, "design_gather": 1}, jobs
    with_designs(work, {"cogiro": {"shipped": "cogiro_frame", "search": {"restarts": 3}},  # two stages
                        "front": {"shipped": "cogiro_pareto", "search": {"restarts": 2}}})  # six epsilons
    jobs = planned_jobs(snakemake(work, "-n", *(results_path("design_front", design=d) for d in ("cogiro", "front"))).stdout)
    assert jobs == {"design_reference": 2, "design_restarts": 2 * 3 + 6 * 2, "design_step": 2 + 6, "design_gather": 2}, jobs


@pytest.mark.workflow
def test_a_user_robot_file_of_a_design_is_an_input_of_its_jobs(tmp_path):
    """A design whose base is the user's robot file (`robot: {file: ...}`, beside the design
    file) lists that file among its jobs' inputs, so editing the robot reruns the design."""
    import shutil

    work = make_workdir(tmp_path)
    (work / "designs").mkdir()
    shutil.copy(fc.shipped_robot("cogiro"), work / "designs" / "my_robot.yaml")
    (work / "designs" / "mine.yaml").write_text(USER_DESIGN.replace("{shipped: cogiro}", "{file: my_robot.yaml}"))
    with_designs(work, {"mine": {"file": "designs/mine.yaml"}})
    dry = snakemake(work, "-n", results_path("design_optimum", design="mine")).stdout
    jobs = [block for block in dry.split("\nrule ")[1:] if block.startswith(("design_reference:", "design_restarts:",
                                                                           "design_step:", "design_gather:"))]
    assert len(jobs) == 5 and all("designs/my_robot.yaml" in block.split("output:")[0] for block in jobs), dry[-3000:]


@pytest.mark.workflow
def test_a_bad_design_file_stops_before_any_job(tmp_path):
    work = make_workdir(tmp_path)
    (work / "mine.yaml").write_text(USER_DESIGN.replace("bounds: [0.7, 1.3]", "bounds: [0.7, high]"))
    with_designs(work, {"mine": {"file": "mine.yaml"}})
    run = snakemake(work, "-c1", check=False)
    assert run.returncode != 0
    assert "designs.mine: " in run.stdout + run.stderr and "mine.yaml:5" in run.stdout + run.stderr, run.stderr[-2000:]
    assert not (work / "results").exists()


@pytest.mark.workflow
def test_a_user_design_file_in_the_working_folder_is_searched(tmp_path):
    work = make_workdir(tmp_path)
    (work / "designs").mkdir()
    (work / "designs" / "frame_small.yaml").write_text(USER_DESIGN)
    with_designs(work, {"frame": {"file": "designs/frame_small.yaml"}})
    snakemake(work, "-c2", *(results_path(f"design_{t}", design="frame") for t in TABLES))
    folder = (work / results_path("design_optimum", design="frame")).parent
    runs, meta = read_parquet(folder / "restarts.parquet")
    assert list(runs["restart"]) == [0, 1] and meta["config"]["design"]["file"]["name"] == "frame_small"
    history = read_parquet(folder / "history.parquet")[0]
    assert len(history) == 2 * 3 and history.groupby("restart")["best_cost"].apply(lambda c: c.is_monotonic_decreasing).all()
    optimum = read_parquet(folder / "optimum.parquet")[0].set_index("point")
    assert optimum.loc["polished", "cost"] <= optimum.loc["pso", "cost"] == runs["cost"].min()
    assert 0.0 <= optimum.loc["polished", "workspace"] <= 1.0 and 0.7 <= optimum.loc["polished", "frame_height"] <= 1.3
    check = read_parquet(folder / "check.parquet")[0]
    assert check.loc[0, "points"] == 3 and not check.loc[0, "beaten"]
    assert isinstance(read_parquet(folder / "broken.parquet")[0], pd.DataFrame)
    assert not list(folder.rglob("*_from*.parquet")) and not list(folder.glob("step*/*.parquet"))  # the steps' are temporary


@pytest.mark.workflow
def test_a_user_lexicographic_and_pareto_design_are_searched_in_steps(tmp_path):
    work = make_workdir(tmp_path)
    (work / "lex.yaml").write_text(USER_LEXICOGRAPHIC)
    (work / "mine.yaml").write_text(USER_DESIGN)
    with_designs(work, {"lex": {"file": "lex.yaml"},
                        "front": {"file": "mine.yaml", "search": {"restarts": 1, "pareto": PARETO}}})
    figures = ["design_lex_convergence", "design_lex_objective_map", "design_front_pareto_front"]
    snakemake(work, "-c2", *(results_path("figure", name=f) for f in figures))
    lex = work / "results" / "designs" / "lex"
    stages = read_parquet(lex / "stages.parquet")[0]
    assert list(stages["measure"]) == ["workspace", "max_tension_N"]
    optimum = read_parquet(lex / "optimum.parquet")[0]
    assert sorted(set(optimum["step"])) == [0, 1] and read_parquet(lex / "front.parquet")[0].empty
    front, meta = read_parquet(work / "results" / "designs" / "front" / "front.parquet")
    assert list(front["epsilon"]) == [800.0, 1500.0] and front["non_dominated"].any()
    assert meta["config"]["design"]["search"]["pareto"] == PARETO
    poses = read_parquet(work / "results" / "designs" / "front" / "pose_map.parquet")[0]
    assert set(poses["design"]) == {"initial", "optimised"} and len(poses) == 2 * 18
    for f in figures:
        assert (work / results_path("figure", name=f)).stat().st_size > 10_000


def test_the_objective_map_passes_through_each_design(tmp_path):
    path = tmp_path / "frame_small.yaml"
    path.write_text(USER_DESIGN)
    problem = fc.load_design(path)
    search = Search.of(problem, SearchSettings.from_mapping(problem.search))
    designs = {"initial": problem.base_position(), "optimised": np.array([[0.8137]])}
    sweeps = parameter_sweeps(search, designs, points=5)
    assert len(sweeps) == 6 + 6 and set(sweeps["design"]) == set(designs)  # the base, 1.0, has its own row too
    assert sweeps["value"].min() == 0.7 and sweeps["value"].max() == 1.3
    for design, x in designs.items():
        own = sweeps[(sweeps["design"] == design) & sweeps["at_design"]]
        assert len(own) == 1 and own["value"].iloc[0] == x.ravel()[0]
        costed, measured = search.evaluate(np.atleast_2d(x))
        assert own["cost"].iloc[0] == costed.cost[0] and own["workspace"].iloc[0] == measured.values["workspace"][0]
