"""eq. (16) through the core's design search (fastcdpr.papers.ufm.dimensional): the problem the
config builds is the shipped design file's, every ufm.optimize key changes it (and a key that
would change nothing is refused by the config schema), and the paper study's additions (the
active-edge enumeration, the optimum table, the history in degrees) agree with the search."""

from dataclasses import replace

import numpy as np
import pytest
import yaml

from fastcdpr.core.api import shipped_design
from fastcdpr.core.design.load import design_of_mapping, load_design
from fastcdpr.core.design.space import DesignFileError
from fastcdpr.papers.ufm import dimensional as D
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.settings import Optimization, TiltSearch, bounds_from_config
from fastcdpr.papers.ufm.study import phi_Max_many, with_design
from fastcdpr.workflow.config import schema_errors
from tests.conftest import SCHEMA, edited

COARSE = TiltSearch(azimuth_step_deg=15.0, tilt_upper_deg=90.0, scan_step_deg=2.0, tolerance_deg=1e-3)


def _mapping(ufm_config: dict, search: TiltSearch | None = None) -> dict:
    c = ufm_config
    return D.design_mapping(UFM.from_config(c["model"], c["designs"]["preliminary"]), bounds_from_config(c["bounds"]),
                            Optimization.from_config(c["optimize"]), search or TiltSearch.from_config(c["design_search"]))


@pytest.fixture(scope="module")
def schema() -> dict:
    with open(SCHEMA) as f:
        return yaml.safe_load(f)


def test_the_config_builds_the_shipped_design_file(config):
    """ufm_eq16.yaml is the config's eq. (16) problem, key for key, so the two cannot drift; both
    load to the same box, objective and search, and measure the same at the paper's design."""
    mapping = _mapping(config["ufm"])
    shipped_path = shipped_design("ufm_eq16")
    assert mapping == yaml.safe_load(shipped_path.read_text())
    built, shipped = design_of_mapping(mapping, "config"), load_design(shipped_path)
    assert built.names == shipped.names == tuple(config["ufm"]["optimize"]["parameters"])
    np.testing.assert_array_equal(built.lower, shipped.lower)
    np.testing.assert_array_equal(built.upper, shipped.upper)
    assert built.objective == shipped.objective and built.search == shipped.search
    paper = np.array([[config["ufm"]["designs"]["optimised_paper"][n] for n in built.names]])
    a, b = built.measure(paper), shipped.measure(paper)
    assert a.values.keys() == b.values.keys() and all(np.array_equal(a.values[k], b.values[k]) for k in a.values)
    assert a.values["phi_max_deg"][0] == pytest.approx(50.632446, abs=1e-6)  # today's verified optimum at 3000 kg


def _leaves(node: dict, path: tuple = ()):
    for key, value in node.items():
        yield from _leaves(value, path + (key,)) if isinstance(value, dict) else [(path + (key,), value)]


def _changed(value):
    if isinstance(value, list):
        return [v for v in value if v != "z_p"]  # parameters: one fewer
    if isinstance(value, str):
        return "reflective" if value != "reflective" else "nearest"
    return value + 1 if isinstance(value, int) else value * 1.1


def test_every_ufm_optimize_key_changes_the_problem_or_the_edge_check(config, schema):
    """Each key of ufm.optimize, changed to another valid value, changes the design mapping the
    search runs on or (edge_samples) the paper study's own check: none is read and ignored."""
    before = (_mapping(config["ufm"]), Optimization.from_config(config["ufm"]["optimize"]).edge_samples)
    leaves = list(_leaves(config["ufm"]["optimize"]))
    assert len(leaves) == 14
    for path, value in leaves:
        c = edited(config, ("ufm", "optimize", *path), _changed(value))
        assert schema_errors(c, schema) == [], path
        after = (_mapping(c["ufm"]), Optimization.from_config(c["ufm"]["optimize"]).edge_samples)
        assert after != before, f"ufm.optimize.{'.'.join(path)} changes nothing"


@pytest.mark.parametrize("where", [(), ("pso",), ("verify",), ("verify", "check")])
def test_a_key_the_optimisation_would_ignore_is_refused(config, schema, where):
    path = ("ufm", "optimize", *where, "unused")
    errors = schema_errors(edited(config, path, 1), schema)
    assert any(e.startswith(".".join(path) + ": unknown key") for e in errors), errors


def test_azimuth_every_deg_belongs_to_the_tilt_pso_only(config, schema):
    errors = schema_errors(edited(config, ("ufm", "optimize", "pso", "azimuth_every_deg"), 5.0), schema)
    assert any(e.startswith("ufm.optimize.pso.azimuth_every_deg: unknown key") for e in errors), errors
    errors = schema_errors(edited(config, ("ufm", "phimax", "pso", "azimuth_every_deg"), KeyError), schema)
    assert any(e.startswith("ufm.phimax.pso.azimuth_every_deg: missing") for e in errors), errors
    assert schema_errors(config, schema) == []


def test_a_bad_mapping_is_refused_naming_the_source_and_key(config):
    mapping = _mapping(config["ufm"])
    mapping["search"]["pso"]["bound_handling"] = "sideways"
    with pytest.raises(DesignFileError, match=r"^my config:1: search\.pso\.bound_handling: 'sideways' is not one of"):
        design_of_mapping(mapping, "my config")
    mapping = _mapping(config["ufm"])
    mapping["measures"]["suspension_margin_m"]["frame_points"] = ["D9"]
    with pytest.raises(DesignFileError, match="D9"):
        design_of_mapping(mapping, "my config")


@pytest.fixture(scope="module")
def coarse(config):
    """A small eq. (16) search (coarse tilt search, 6 particles x 4 iterations, 2^5 check grid)."""
    c = config["ufm"]
    ufm = UFM.from_config(c["model"], c["designs"]["preliminary"])
    opt = replace(Optimization.from_config(c["optimize"]), pso=replace(Optimization.from_config(c["optimize"]).pso,
                  n_particles=6, iterations=4), polish_max_evaluations=20, check_points_per_axis=2)
    search = D.eq16_search(ufm, bounds_from_config(c["bounds"]), opt, COARSE)
    return ufm, search, search.run()


def test_the_history_in_degrees_is_the_measured_phi_Max_of_the_best(coarse):
    ufm, search, result = coarse
    history = D.with_phi_Max(search, result.history)
    assert list(history.columns) == ["iteration", "best_cost", "best_phi_Max_deg"] and len(history) == 4
    pso = result.optimum.set_index("point").loc["pso"]
    assert history["best_cost"].iloc[-1] == pso["cost"]
    assert history["best_phi_Max_deg"].iloc[-1] == pytest.approx(pso["phi_max_deg"], abs=1e-9)
    assert np.all(np.diff(history["best_phi_Max_deg"].dropna()) >= -1e-9)  # a best only improves


def test_edges_and_polish_do_not_lose_to_the_swarm_and_the_table_agrees_with_the_ufm_search(coarse, config):
    ufm, search, result = coarse
    points = result.optimum.set_index("point")[list(result.names)]
    edges = D.enumerate_active_edges(search, 0.8, 3)
    costs = search.evaluate(np.vstack([points.loc["pso"], points.loc["polished"], edges]))[0].cost
    assert costs[1] <= costs[0] and costs[2] <= costs[0]
    assert edges[result.names.index("r")] - edges[result.names.index("r_p")] == pytest.approx(0.8, abs=1e-12) or \
        np.all(np.isin(edges, np.concatenate([search.problem.lower, search.problem.upper])))
    paper = [config["ufm"]["designs"]["optimised_paper"][n] for n in result.names]
    table = D.optimum_table(search, ufm, COARSE, 0.8, {"pso": points.loc["pso"].to_numpy(), "edge_enumeration": edges,
                                                       "paper": paper})
    assert table["best"].sum() == 1 and table.loc[table["best"], "method"].item() != "paper"
    # the search's tilt capability and the ufm study's exact search are the same phi_Max
    largest, _, _ = phi_Max_many([with_design(ufm, **dict(zip(result.names, map(float, row))))
                                  for row in table[list(result.names)].to_numpy()], COARSE)
    np.testing.assert_allclose(table["phi_Max_deg"], largest, atol=1e-9)
    np.testing.assert_allclose(table["radius_gap_margin_m"], table["r"] - table["r_p"] - 0.8, atol=1e-12)
    assert (table["phi_Max_connected_deg"] <= table["phi_Max_deg"] + 1e-9).all()
