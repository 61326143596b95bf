"""The design searches (core.design.search, costs, refinement, pareto, settings) on analytic
problems written here, whose optima and fronts are known in closed form."""

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings as hsettings, strategies as st

from fastcdpr.core.design.costs import BROKEN, Cost
from fastcdpr.core.design.pareto import non_dominated, pareto_front
from fastcdpr.core.design.problem import Bound, Goal, Measured, Objective
from fastcdpr.core.design.refinement import grid_check
from fastcdpr.core.design.search import Search, gather, optimise
from fastcdpr.core.design.settings import CheckSettings, SearchSettings
from fastcdpr.core.pso import restart_seed

SEARCH = {"pso": {"n_particles": 24, "iterations": 60, "seed": 7, "w": 0.7, "c1": 1.5, "c2": 1.5},
          "restarts": 2, "polish": {"max_evaluations": 1000}, "check": {"points_per_axis": 5, "span": 0.01}}


@dataclass
class Analytic:
    """A Problem from a function of the positions returning the measures (and broken reasons)."""

    names: tuple
    lower: np.ndarray
    upper: np.ndarray
    objective: Objective
    measures: callable
    calls: list = field(default_factory=list)

    def measure(self, x: np.ndarray) -> Measured:
        self.calls.append(len(x))
        values, broken = self.measures(np.asarray(x, float))
        return Measured(values, np.full(len(x), "", dtype=object) if broken is None else broken)


def bowl(centre=(0.3, -0.2, 0.45)):
    """f = |x - c|^2 over [-1, 1]^3, minimised: optimum c, f = 0."""
    c = np.array(centre)
    return Analytic(("a", "b", "c"), -np.ones(3), np.ones(3), Objective((Goal("f", "min"),)),
                    lambda x: ({"f": ((x - c) ** 2).sum(axis=1)}, None))


def on_constraint():
    """f = (x0 - 1)^2 + (x1 - 1)^2 minimised with x0 + x1 <= 1 over [-2, 2]^2: optimum (0.5, 0.5), f = 0.5."""
    return Analytic(("x0", "x1"), -2 * np.ones(2), 2 * np.ones(2),
                    Objective((Goal("f", "min"),), bounds=(Bound("sum", upper=1.0),)),
                    lambda x: ({"f": ((x - 1) ** 2).sum(axis=1), "sum": x.sum(axis=1)}, None))


def settings(**changes) -> SearchSettings:
    return SearchSettings.from_mapping(SEARCH | changes)


def polished(result) -> pd.Series:
    return result.optimum.set_index("point").loc["polished"]


def test_pso_and_polish_reach_the_bowl_minimum_and_the_check_passes():
    problem = bowl()
    result = optimise(problem, settings())
    np.testing.assert_allclose(result.position, [0.3, -0.2, 0.45], atol=1e-5)
    assert polished(result)["f"] < 1e-10 and polished(result)["feasible"]
    assert polished(result)["f"] <= result.optimum.set_index("point").loc["pso", "f"]  # the polish never worsens
    check = result.check.iloc[0]
    assert check["points"] == 5 ** 3 and not check["beaten"] and check["improvement"] <= 0
    assert set(result.runs.columns) == {"restart", "seed", "cost", "a", "b", "c"} and len(result.runs) == 2
    assert list(result.histories.columns) == ["restart", "iteration", "best_cost"] and len(result.histories) == 120
    assert (np.diff(result.history["best_cost"]) <= 0).all()  # the global best never worsens


def test_constrained_optimum_on_the_constraint_is_found():
    result = optimise(on_constraint(), settings())
    p = polished(result)
    assert p["feasible"] and p["sum"] <= 1.0
    np.testing.assert_allclose([p["x0"], p["x1"]], [0.5, 0.5], atol=2e-4)
    assert abs(p["f"] - 0.5) < 2e-4 and not result.check["beaten"].iloc[0]


def test_the_check_flags_a_poor_optimum_and_by_how_much():
    problem = bowl()
    search = Search.of(problem, settings())
    cost_of = lambda x: search.evaluate(x)[0].cost  # noqa: E731
    poor = np.array([0.3, -0.2, 0.45]) + 0.015  # inside the +-0.02 span of the grid
    flagged = grid_check(cost_of, problem.lower, problem.upper, poor, CheckSettings(5, 0.01))
    assert flagged["beaten"] and flagged["improvement"] > 0
    np.testing.assert_allclose(flagged["neighbour"], [0.295, -0.205, 0.445])  # the grid point nearest the centre
    assert flagged["improvement"] == pytest.approx(flagged["optimum_cost"] - cost_of(flagged["neighbour"][None])[0])
    true = grid_check(cost_of, problem.lower, problem.upper, np.array([0.3, -0.2, 0.45]), CheckSettings(5, 0.01))
    assert not true["beaten"] and true["improvement"] == 0.0  # the centre is a grid point: no neighbour below it


def test_pso_agrees_with_an_exhaustive_grid_on_a_multimodal_function():
    """Himmelblau's function tilted by 0.5 x0 over [-5, 5]^2 has four local minima; the global
    one (near (-3.8, -3.3)) found by PSO + polish matches a 401 x 401 grid's best. Its basin is
    narrow: one of 8 restarts of 24 particles x 60 iterations found it, 2 of 10 of 50 x 100, 8 of
    10 of 80 x 100; three restarts of 80 x 100 are searched here."""
    def himmelblau(x):
        return {"f": (x[:, 0] ** 2 + x[:, 1] - 11) ** 2 + (x[:, 0] + x[:, 1] ** 2 - 7) ** 2 + 0.5 * x[:, 0]}, None

    problem = Analytic(("x0", "x1"), -5 * np.ones(2), 5 * np.ones(2), Objective((Goal("f", "min"),)), himmelblau)
    axis = np.linspace(-5, 5, 401)
    grid = np.stack(np.meshgrid(axis, axis, indexing="ij"), -1).reshape(-1, 2)
    f = himmelblau(grid)[0]["f"]
    best = grid[np.argmin(f)]
    result = optimise(problem, settings(pso=SEARCH["pso"] | {"n_particles": 80, "iterations": 100}, restarts=3))
    assert polished(result)["f"] <= f.min()  # continuous optimum at least as good as the best grid point
    np.testing.assert_allclose(result.position, best, atol=2 * (axis[1] - axis[0]))
    assert best[0] < -3 and best[1] < -3  # the grid's global minimum is the tilted one


def test_same_seed_same_answer_and_any_split_of_restarts_gathers_identically():
    problem = on_constraint()
    s = settings(restarts=4)
    one = optimise(problem, s)
    again = optimise(on_constraint(), s)
    for a, b in zip(one[:6], again[:6]):
        pd.testing.assert_frame_equal(a, b, check_exact=True)
    search = Search.of(problem, s)
    whole = search.restarts([0, 1, 2, 3])
    split = gather([search.restarts([2, 3]), search.restarts([0, 1])])  # any order of the jobs
    for a, b in zip(whole, split):
        pd.testing.assert_frame_equal(a, b, check_exact=True)
    assert whole.runs["seed"].tolist() == [7, *(restart_seed(7, r) for r in (1, 2, 3))]
    pd.testing.assert_frame_equal(search.finish(split).optimum, one.optimum, check_exact=True)
    assert search.restarts([0]).runs["cost"].iloc[0] != search.restarts([1]).runs["cost"].iloc[0]  # seeds differ


def test_epsilon_constraint_front_lies_on_the_analytic_front():
    """f1 = x0, f2 = 1 - sqrt(x0) + x1^2 over [0, 1] x [-1, 1], both minimised: the front is
    f2 = 1 - sqrt(f1) (x1 = 0), and f1 <= ... at f2 <= eps is minimised at f1 = (1 - eps)^2."""
    def measures(x):
        return {"f1": x[:, 0], "f2": 1 - np.sqrt(x[:, 0]) + x[:, 1] ** 2}, None

    problem = Analytic(("x0", "x1"), np.array([0.0, -1.0]), np.ones(2), Objective((Goal("f1", "min"),)), measures)
    epsilons = [0.2, 0.4, 0.6, 0.8]
    front = pareto_front(problem, settings(pareto={"measure": "f2", "sense": "min", "epsilons": epsilons})).front
    assert front["feasible"].all() and front["non_dominated"].all() and not front["check_beaten"].any()
    np.testing.assert_allclose(front["f1"], (1 - np.array(epsilons)) ** 2, atol=5e-4)
    np.testing.assert_allclose(front["second"], 1 - np.sqrt(front["f1"]), atol=1e-6)  # on the front
    assert (front["second"] <= np.array(epsilons) + 1e-12).all()  # each epsilon bound met


def test_non_dominated_marks_only_the_front():
    a = np.array([0.0, 1.0, 1.0, 2.0, 0.5])
    b = np.array([2.0, 1.0, 1.5, 0.0, 0.5])
    assert non_dominated(a, b, np.ones(5, bool)).tolist() == [True, False, False, True, True]
    assert non_dominated(a, b, np.array([True, True, True, True, False])).tolist() == [True, True, False, True, False]


def broken_and_bounded():
    """f = x0 (min) with x1 <= 0.2; designs with x0 < -0.5 are broken (NaN measures)."""
    def measures(x):
        broken = np.where(x[:, 0] < -0.5, "coincident points", "").astype(object)
        nan = np.where(broken == "", 1.0, np.nan)
        return {"f": x[:, 0] * nan, "g": x[:, 1] * nan}, broken

    return Analytic(("x0", "x1"), -np.ones(2), np.ones(2),
                    Objective((Goal("f", "min"),), bounds=(Bound("g", upper=0.2),)), measures)


def test_feasible_beats_infeasible_beats_broken_and_no_nan_reaches_the_swarm():
    problem = broken_and_bounded()
    search = Search.of(problem, settings())
    x = np.array([[0.9, 0.0], [-0.4, 0.3], [-0.4, 0.9], [-0.9, 0.0], [0.0, 0.21]])
    costed, _ = search.evaluate(x)
    c = costed.cost
    assert c[0] < c[4] < c[1] < c[2] < c[3] == BROKEN  # worse feasible < less violation < more < broken
    assert costed.broken.tolist() == ["", "", "", "coincident points", ""] and np.isnan(costed.violation[3])
    result = optimise(problem, settings())
    p = polished(result)
    assert p["feasible"] and p["x0"] == pytest.approx(-0.5, abs=1e-4) and p["x1"] <= 0.2
    assert np.isfinite(result.histories["best_cost"]).all()
    counted = result.broken.set_index(["phase", "restart", "reason"])["designs"]
    assert counted.loc[("pso", 0, "coincident points")] > 0 and counted.loc[("pso", 1, "coincident points")] > 0
    assert set(result.broken["phase"]) <= {"pso", "polish", "check"}


def test_a_nan_measure_of_a_sound_design_is_counted_broken_not_passed_on():
    def measures(x):
        return {"f": np.where(x[:, 0] > 0.5, np.nan, x[:, 0] ** 2)}, None

    problem = Analytic(("x0",), -np.ones(1), np.ones(1), Objective((Goal("f", "min"),)), measures)
    result = optimise(problem, settings(restarts=1))
    assert "f is not finite" in set(result.broken["reason"]) and np.isfinite(result.runs["cost"]).all()
    assert abs(result.position[0]) < 1e-4


@given(st.lists(st.tuples(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6)), min_size=2, max_size=12))
@hsettings(max_examples=60, deadline=None)
def test_cost_tiers_hold_for_any_measures(values):
    """Any feasible < any infeasible < broken, and among infeasible the order is the violation's."""
    f, g = np.array(values).T
    cost = Cost(Objective((Goal("f", "max"),), bounds=(Bound("g", -1.0, 1.0),)), {"f": (0.0, 3.0), "g": (0.0, 2.0)})
    broken = np.where(np.arange(len(f)) == 0, "no feasible pose", "").astype(object)
    costed = cost(Measured({"f": f, "g": g}, broken))
    feasible = (np.abs(g) <= 1.0) & (broken == "")
    infeasible = ~feasible & (broken == "")
    assert np.isfinite(costed.cost).all() and costed.cost[0] == BROKEN
    if feasible.any() and infeasible.any():
        assert costed.cost[feasible].max() < costed.cost[infeasible].min()
    assert (costed.cost[1:] < BROKEN).all()
    order = np.argsort(costed.violation[infeasible], kind="stable")
    assert (np.diff(costed.cost[infeasible][order]) >= 0).all()
    if feasible.sum() >= 2:  # feasible order is the goal's (maximised f)
        fo = np.argsort(-f[feasible], kind="stable")
        assert (np.diff(costed.cost[feasible][fo]) >= 0).all()


def test_weights_are_worth_a_spread_of_their_measure():
    """Weighted goals are normalised by their spread over the reference designs: scaling one
    measure by 1000 does not move the weighted optimum."""
    def problem(scale):
        def measures(x):
            return {"p": scale * (x[:, 0] - 0.6) ** 2, "q": (x[:, 0] + 0.2) ** 2}, None
        objective = Objective((Goal("p", "min"), Goal("q", "min", 3.0)))
        return Analytic(("x0",), -np.ones(1), np.ones(1), objective, measures)

    one, thousand = optimise(problem(1.0), settings()), optimise(problem(1000.0), settings())
    assert one.position[0] == pytest.approx(thousand.position[0], abs=1e-5)
    assert -0.2 < one.position[0] < 0.6  # a compromise between the two minima


def test_lexicographic_keeps_the_first_goal_where_weighted_trades_it():
    """m1 = min(x0, 0.5) maximised first (any x0 >= 0.5 is optimal), then m2 = x0^2 + (x1 - 0.3)^2
    minimised: lexicographic gives x0 = 0.5 (within the held tolerance), x1 = 0.3 whatever the
    weights; a weighted mix with weight 5 on m2 trades m1 for m2: its optimum is where
    1 / spread(m1) = 5 * 2 x0 / spread(m2), x0 about 0.18."""
    def measures(x):
        return {"m1": np.minimum(x[:, 0], 0.5), "m2": x[:, 0] ** 2 + (x[:, 1] - 0.3) ** 2}, None

    goals = (Goal("m1", "max"), Goal("m2", "min", 5.0))
    lex = optimise(Analytic(("x0", "x1"), -np.ones(2), np.ones(2), Objective(goals, "lexicographic"), measures),
                   settings())
    weighted = optimise(Analytic(("x0", "x1"), -np.ones(2), np.ones(2), Objective(goals), measures), settings())
    stages = lex.stages.set_index("stage")
    assert len(stages) == 2 and stages["feasible"].all() and stages.loc[0, "held_lower"] == pytest.approx(0.5 - 1.5e-3)
    assert stages.loc[0, "optimum"] == pytest.approx(0.5, abs=1e-9)
    spread = 1.5  # of m1 = min(x0, 0.5) over the box: 0.5 - (-1)
    p = polished(lex)
    assert p["m1"] >= 0.5 - 1e-3 * spread - 1e-12 and p["x1"] == pytest.approx(0.3, abs=1e-4)
    assert p["x0"] == pytest.approx(0.5 - 1e-3 * spread, abs=1e-4)  # the held bound is active
    assert polished(weighted)["m1"] < 0.45 and polished(weighted)["m2"] < p["m2"]  # traded
    problem = Analytic(("x0", "x1"), -np.ones(2), np.ones(2), Objective(goals), measures)
    scales = Search.of(problem, settings()).cost.scales
    np.testing.assert_allclose(weighted.position, [scales["m2"][1] / (10 * scales["m1"][1]), 0.3], atol=1e-4)


@pytest.mark.parametrize("change, key", [
    ({"pso": {**SEARCH["pso"], "n_particles": 0}}, "search.pso.n_particles"),
    ({"pso": {**SEARCH["pso"], "w": "fast"}}, "search.pso.w"),
    ({"pso": {**SEARCH["pso"], "bound_handling": "wrap"}}, "search.pso.bound_handling"),
    ({"pso": {k: v for k, v in SEARCH["pso"].items() if k != "seed"}}, "search.pso.seed"),
    ({"restarts": 0}, "search.restarts"),
    ({"restarts": True}, "search.restarts"),
    ({"polish": {"max_evaluations": -1}}, "search.polish.max_evaluations"),
    ({"check": {"points_per_axis": 1}}, "search.check.points_per_axis"),
    ({"check": {"span": 0.0}}, "search.check.span"),
    ({"check": {"span": float("nan")}}, "search.check.span"),
    ({"pareto": {"measure": "f2", "sense": "least", "epsilons": [1.0]}}, "search.pareto.sense"),
    ({"pareto": {"measure": "f2", "sense": "min", "epsilons": []}}, "search.pareto.epsilons"),
    ({"pareto": {"measure": "f2", "sense": "min", "epsilons": [1.0, float("inf")]}}, "search.pareto.epsilons.1"),
    ({"speed": 3}, "search.speed"),
])
def test_settings_refuse_a_bad_value_naming_its_key(change, key):
    with pytest.raises(ValueError, match=f"^{key.replace('.', '[.]')}:"):
        SearchSettings.from_mapping(SEARCH | change)


def test_settings_read_every_key():
    s = SearchSettings.from_mapping(SEARCH | {"pareto": {"measure": "f2", "sense": "max", "epsilons": [1, 2.5]}})
    assert (s.pso.n_particles, s.pso.iterations, s.pso.seed, s.pso.bound_handling) == (24, 60, 7, "nearest")
    assert (s.restarts, s.polish_max_evaluations, s.check) == (2, 1000, CheckSettings(5, 0.01))
    assert s.pareto.epsilons == (1.0, 2.5) and s.pareto.sense == "max"
    defaults = SearchSettings.from_mapping({"pso": SEARCH["pso"]})
    assert (defaults.restarts, defaults.polish_max_evaluations, defaults.pareto) == (1, 0, None)


def test_an_infeasible_lexicographic_stage_is_marked_the_later_ones_least_violate_and_a_missing_measure_is_named():
    def measures(x):
        return {"m1": x[:, 0], "m2": x[:, 1] ** 2}, None

    goals = (Goal("m1", "max"), Goal("m2", "min"))
    impossible = Objective(goals, "lexicographic", bounds=(Bound("m2", lower=2.0),))  # m2 <= 1 in the box
    result = optimise(Analytic(("x0", "x1"), -np.ones(2), np.ones(2), impossible, measures), settings(restarts=1))
    assert len(result.stages) == 2 and not result.stages["feasible"].any()  # every stage runs, as in the workflow
    assert not polished(result)["feasible"] and polished(result)["m2"] == pytest.approx(1.0)  # least violation
    unmeasured = Objective((Goal("m3", "min"),))
    with pytest.raises(ValueError, match="'m3'"):
        Search.of(Analytic(("x0", "x1"), -np.ones(2), np.ones(2), unmeasured, measures), settings())
