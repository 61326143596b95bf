"""Design files refused at load (fastcdpr.core.design.space / load) with file, line and key
where they would otherwise give wrong tables or fail late in a job: parameters or measures
sharing a name or named as a fixed column of the search's tables, a missing robot file, an
angle pose's position_m a generator ignores; the search settings' refusals of a config entry
naming the design file (fastcdpr.workflow.designs.design_errors); optimise refusing a Pareto
sweep; the generator refusal telling how a generator becomes known."""

import pytest
import yaml

import fastcdpr as fc
from fastcdpr.core.design.generators import generator
from fastcdpr.core.design.search import optimise
from fastcdpr.core.design.settings import SearchSettings
from fastcdpr.core.design.space import DesignFileError
from fastcdpr.workflow.designs import design_errors
from tests.test_design_space import EVERY_KIND, design_file

SEARCH = {"pso": {"n_particles": 4, "iterations": 2, "seed": 1, "w": 0.73, "c1": 1.5, "c2": 1.5}}


def refused(path) -> str:
    with pytest.raises(DesignFileError) as err:
        fc.load_design(path)
    return str(err.value)


def line_of(path, needle: str, after: int = 0) -> int:
    lines = path.read_text().splitlines()
    return next(i for i, t in enumerate(lines, 1) if i > after and needle in t)


def test_two_parameters_of_one_name_are_refused(tmp_path):
    again = {**EVERY_KIND[1], "name": "b1_z"}
    path = design_file(tmp_path, [EVERY_KIND[0], again])
    line = line_of(path, "name: b1_z", line_of(path, "name: b1_z"))
    assert refused(path) == f"{path}:{line}: parameters[1].name: 'b1_z' is used twice (first parameters[0])"


@pytest.mark.parametrize("name", ["cost", "step", "restart", "feasible", "point", "iteration", "value", "first"])
def test_a_measure_named_as_a_column_of_the_tables_is_refused(tmp_path, name):
    path = design_file(tmp_path, [EVERY_KIND[0]], measures={"fmi": {"kind": "min_fmi"}, name: {"kind": "min_mmi"}})
    message = refused(path)
    assert message.startswith(f"{path}:{line_of(path, 'min_mmi')}: measures.{name}: measure {name!r} is the name of "
                              "a fixed column of the search's tables"), message


def test_a_measure_named_as_a_parameter_is_refused(tmp_path):
    path = design_file(tmp_path, [EVERY_KIND[0]], measures={"fmi": {"kind": "min_fmi"}, "b1_z": {"kind": "min_mmi"}})
    assert refused(path) == (f"{path}:{line_of(path, 'min_mmi')}: measures.b1_z: 'b1_z' is the name of parameters[0]; "
                             "a measure and a parameter are columns of one table: rename one")


def test_the_reserved_names_are_the_fixed_columns_of_the_tables():
    """Every column of a search's tables that is no parameter or measure is reserved, so none is overwritten."""
    from fastcdpr.core.design.columns import RESERVED

    problem = fc.load_design(fc.shipped_design("cogiro_frame"))
    result = optimise(problem, SearchSettings.from_mapping({**problem.search, **SEARCH, "restarts": 1,
                                                            "polish": {"max_evaluations": 3}}))
    own = {*problem.names, *problem.space.data["measures"]}
    for table in (result.runs, result.histories, result.optimum, result.check, result.broken, result.stages):
        assert set(table.columns) - own <= RESERVED, set(table.columns) - own - RESERVED
    assert not own & RESERVED


def test_a_search_of_a_problem_built_in_code_refuses_a_reserved_name_before_its_swarm():
    problem = fc.load_design(fc.shipped_design("cogiro_frame"))

    class Renamed:
        names, lower, upper, objective = ("cost", "frame_spread"), problem.lower, problem.upper, problem.objective

        def measure(self, x):
            return problem.measure(x)

    with pytest.raises(ValueError, match="parameter 'cost' is the name of a fixed column"):
        optimise(Renamed(), SearchSettings.from_mapping(SEARCH))


def test_a_missing_robot_file_names_the_design_file_and_key(tmp_path):
    path = design_file(tmp_path, [EVERY_KIND[0]], robot={"file": "missing.yaml"})
    assert refused(path) == (f"{path}:{line_of(path, 'missing.yaml')}: robot.file: no robot file 'missing.yaml' beside "
                             f"the design file ({tmp_path / 'missing.yaml'} is no file)")


@pytest.mark.parametrize("where", ["task", "measure"])
def test_a_position_a_generator_ignores_is_refused(tmp_path, where):
    name = "cdfp_table_a1" if where == "task" else "ufm_eq16"
    data = yaml.safe_load(fc.shipped_design(name).read_text())
    if where == "task":
        data["task"]["angles"]["position_m"], key = [5.0, 5.0, 5.0], "task.angles.position_m"
    else:
        data["measures"]["phi_max_deg"]["position_m"], key = [0.0, 0.0, 10.0], "measures.phi_max_deg.position_m"
    path = tmp_path / "d.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    gen = data["robot"]["generator"]
    assert refused(path) == (f"{path}:{line_of(path, 'position_m') + 1}: {key}: has no effect: generator {gen!r} poses the "
                             "platform itself at each azimuth and tilt; remove position_m")


def test_a_position_of_a_robot_file_base_takes_effect(tmp_path):
    """position_m of an angles task over a robot file's base moves the poses (so it is not refused)."""
    task = lambda p: {"angles": {"azimuth_deg": [0.0, 90.0, 2], "tilt_deg": [0.0, 10.0, 2], "position_m": p}}  # noqa: E731
    one = fc.load_design(design_file(tmp_path, [EVERY_KIND[0]], task=task([0.0, 0.0, 2.0])))
    other = fc.load_design(design_file(tmp_path, [EVERY_KIND[0]], task=task([1.0, 0.0, 2.5])))
    x = one.base_position()
    assert one.measure(x).values["fmi"][0] != other.measure(x).values["fmi"][0]


def test_search_settings_refused_in_a_config_entry_name_the_design_file(tmp_path):
    def errors(entry):
        return design_errors({"d": {**entry, "file": "design.yaml"}}, resolve=lambda p: tmp_path / p)[1]

    no_seed = {"pso": {k: v for k, v in SEARCH["pso"].items() if k != "seed"}}
    path = design_file(tmp_path, [EVERY_KIND[0]], search=no_seed)
    (error,) = errors({})
    assert error == f"designs.d: {path}:{line_of(path, 'n_particles')}: search.pso.seed: missing"
    # a key the config itself overrides is the config's: no file named
    (error,) = errors({"search": {"pso": {"seed": -1}}})
    assert error == "designs.d: search.pso.seed: expected an integer >= 0, got -1"
    nothing = design_file(tmp_path, [EVERY_KIND[0]])
    (error,) = errors({})
    assert error == f"designs.d: {nothing}:1: search.pso: missing"
    (error,) = errors({"search": {**SEARCH, "pareto": {"measure": "nope", "sense": "min", "epsilons": [1.0]}}})
    assert error == "designs.d: search.pareto.measure: no measure 'nope' (measures: fmi)"
    lexicographic = design_file(tmp_path, [EVERY_KIND[0]], search={**SEARCH, "pareto": {"measure": "fmi", "sense": "max", "epsilons": [1.0]}},
                                objective={"goals": [{"measure": "fmi", "sense": "max"}], "combine": "lexicographic"})
    (error,) = errors({})
    assert error == (f"designs.d: {lexicographic}:{line_of(lexicographic, 'pareto:') + 1}: search.pareto: a Pareto sweep "
                     "needs a weighted objective, not a lexicographic one")


def test_the_schema_refuses_one_check_point_per_axis_as_the_settings_do(tmp_path):
    path = design_file(tmp_path, [EVERY_KIND[0]], search={**SEARCH, "check": {"points_per_axis": 1}})
    assert "search.check.points_per_axis: 1 is less than the minimum of 2" in refused(path)
    with pytest.raises(ValueError, match="search.check.points_per_axis: expected an integer >= 2"):
        SearchSettings.from_mapping({**SEARCH, "check": {"points_per_axis": 1}})


def test_optimise_refuses_a_pareto_sweep():
    problem = fc.load_design(fc.shipped_design("cogiro_pareto"))
    settings = SearchSettings.from_mapping(problem.search)
    assert settings.pareto is not None
    with pytest.raises(ValueError, match=r"^search\.pareto: .*fastcdpr\.core\.design\.pareto\.pareto_front$"):
        optimise(problem, settings)


def test_the_generator_refusal_says_how_a_generator_becomes_known():
    with pytest.raises(KeyError) as err:
        generator("nope")
    message = str(err.value)
    assert "installed" in message and "'fastcdpr.generators'" in message
    assert "fastcdpr.core.design.generators.register" in message and "bootstrap" not in message

