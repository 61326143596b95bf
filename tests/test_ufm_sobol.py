"""Sobol indices by Saltelli sampling: the design's structure, the estimators against
functions with known indices, and phi_Max evaluated as the study's other rules do."""

import numpy as np
import pytest

from fastcdpr.papers.ufm import sobol as so
from fastcdpr.papers.ufm.settings import TiltSearch
from fastcdpr.papers.ufm.study import phi_Max, with_design

NAMES = ["x1", "x2", "x3"]


def ishigami(x, a=7.0, b=0.1):
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def indices(f, bounds, base_log2=12, bootstrap=100):
    designs = so.saltelli_designs(NAMES, bounds, base_log2, seed=3)
    evaluations = designs.assign(y=f(designs[NAMES].to_numpy()))
    return so.sobol_table(evaluations, NAMES, bootstrap, seed=4, outputs=("y",)).set_index("parameter")


def test_saltelli_design_structure():
    bounds = {"x1": [0.0, 1.0], "x2": [-2.0, 2.0], "x3": [5.0, 6.0]}
    d = so.saltelli_designs(NAMES, bounds, 4, seed=0)
    assert len(d) == 16 * (len(NAMES) + 2) and list(dict.fromkeys(d["block"])) == ["A", "B", "AB_x1", "AB_x2", "AB_x3"]
    blocks = {k: g.sort_values("sample")[NAMES].to_numpy() for k, g in d.groupby("block")}
    for i, n in enumerate(NAMES):
        ab = blocks[f"AB_{n}"]
        np.testing.assert_array_equal(ab[:, i], blocks["B"][:, i])
        np.testing.assert_array_equal(np.delete(ab, i, 1), np.delete(blocks["A"], i, 1))
    for n in NAMES:
        assert bounds[n][0] <= d[n].min() and d[n].max() <= bounds[n][1]
    assert d.equals(so.saltelli_designs(NAMES, bounds, 4, seed=0))  # seeded


def test_additive_function_first_order_equals_total():
    c, widths = np.array([1.0, 2.0, 0.5]), np.array([1.0, 1.0, 2.0])
    bounds = {n: [0.0, w] for n, w in zip(NAMES, widths)}
    t = indices(lambda x: x @ c, bounds)
    exact = (c * widths) ** 2 / np.sum((c * widths) ** 2)  # variance shares of uniform terms
    np.testing.assert_allclose(t.loc[NAMES, "first_order"], exact, atol=0.02)
    np.testing.assert_allclose(t.loc[NAMES, "total"], exact, atol=0.02)


def test_ishigami_indices():
    # analytic values for a = 7, b = 0.1 on [-pi, pi]^3 (Ishigami & Homma 1990)
    t = indices(ishigami, {n: [-np.pi, np.pi] for n in NAMES})
    first, total = [0.3139, 0.4424, 0.0], [0.5576, 0.4424, 0.2437]
    np.testing.assert_allclose(t.loc[NAMES, "first_order"], first, atol=0.03)
    np.testing.assert_allclose(t.loc[NAMES, "total"], total, atol=0.03)
    assert (np.abs(t.loc[NAMES, "first_order"] - first) <= 2 * t.loc[NAMES, "first_order_95"] + 1e-3).all()
    assert (t["first_order_95"] > 0).all() and (t["samples"] == 4096).all()


def test_phi_max_of_each_design(preliminary, config):
    names = ["r_p", "r"]
    search = dict(config["ufm"]["design_search"], azimuth_step_deg=30.0, scan_step_deg=5.0, tolerance_deg=0.01)
    designs = so.saltelli_designs(names, config["ufm"]["bounds"], 1, seed=0).iloc[[0, 3]]
    search = TiltSearch.from_config(search)
    out = so.evaluate_designs(preliminary, designs, names, search)
    for _, row in out.iterrows():
        largest, connected, _ = phi_Max(with_design(preliminary, r_p=row["r_p"], r=row["r"]), search)
        assert row["phi_Max_deg"] == pytest.approx(largest) and row["phi_Max_connected_deg"] == pytest.approx(connected)
