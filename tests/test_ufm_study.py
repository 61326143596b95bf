"""UFM study tables: symmetry sector, sensitivity, tension grid, mass scan (eq. (16): test_ufm_dimensional.py)."""

from dataclasses import replace

import numpy as np
import pytest

from fastcdpr.papers.ufm.mechanism import UFMDesign, orientation, suspension_margin
from fastcdpr.papers.ufm.study import pose_margins, tensions
from fastcdpr.papers.ufm import study as S
from fastcdpr.papers.ufm.settings import Disturbance, MassScan, Sensitivity, TensionGrid, TiltSearch
from fastcdpr.core.tilt_search import tilt_limits

SEARCH = TiltSearch(azimuth_step_deg=1.0, tilt_upper_deg=90.0, scan_step_deg=1.0, tolerance_deg=1e-4)
rng = np.random.default_rng(3)


def test_symmetry_sector_gives_the_full_circle_phi_Max(preliminary, config):
    bounds = config["ufm"]["bounds"]
    for _ in range(4):
        design = {n: rng.uniform(*bounds[n]) for n in UFMDesign.names()}
        ufm = replace(preliminary, design=UFMDesign(**design))
        full = tilt_limits(lambda t, p: pose_margins(ufm, t, p), np.radians(np.arange(360.0)), np.radians(90),
                           np.radians(1.0), np.radians(1e-4))
        largest, connected, _ = S.phi_Max(ufm, SEARCH)
        assert largest == pytest.approx(np.degrees(np.nanmin(np.nan_to_num(full.largest))), abs=1e-9)
        assert connected == pytest.approx(np.degrees(np.nanmin(np.nan_to_num(full.connected))), abs=1e-9)


def test_phi_Max_of_many_ufms_equals_one_scalar_ufm_at_a_time(preliminary, config):
    """The batched search (all designs and masses x azimuths as rows) against tilt_limits on
    each UFM with scalar fields, as a PSO swarm, a sweep or a mass scan would do it one by one."""
    bounds = config["ufm"]["bounds"]
    ufms = [replace(preliminary, design=UFMDesign(**{n: rng.uniform(*bounds[n]) for n in UFMDesign.names()}),
                    mass_kg=rng.uniform(2000.0, 6000.0)) for _ in range(5)]
    largest, connected, theta = S.phi_Max_many(ufms, SEARCH)
    sector = np.arange(30.0, 90.5, 1.0)
    for k, ufm in enumerate(ufms):
        one = tilt_limits(lambda t, p: pose_margins(ufm, t, p), np.radians(sector), np.radians(90), np.radians(1.0),
                          np.radians(1e-4))
        assert largest[k] == np.degrees(np.nan_to_num(one.largest).min())
        assert connected[k] == np.degrees(np.nan_to_num(one.connected).min())
        assert theta[k] == sector[np.nan_to_num(one.largest).argmin()]


def test_suspension_margin_matches_the_tilted_pulley_height(optimised):
    phi = np.radians(50.0)
    # the highest pulley rises by r_p sin(phi - phi_s) when it points along the tilt
    phi_s = np.arccos(orientation(0.0, phi).g_R_s[2, 2])
    theta = np.radians(np.arange(0.0, 360.0, 0.5))
    margin = suspension_margin(optimised.design, theta, phi).min()
    d = optimised.design
    assert margin == pytest.approx(d.h_D - d.z_p - d.r_p * np.sin(phi - phi_s), abs=1e-5)


def test_sensitivity_table_shape_and_trend(preliminary, config):
    table = S.sensitivity_table(preliminary, config["ufm"]["bounds"], Sensitivity(("r", "h_B"), 3), SEARCH)
    assert list(table.columns) == ["parameter", "value_m", "phi_Max_deg", "phi_Max_connected_deg"]
    r = table[table.parameter == "r"]["phi_Max_deg"].to_numpy()
    h = table[table.parameter == "h_B"]["phi_Max_deg"].to_numpy()
    assert np.all(np.diff(r) < 0) and np.all(np.diff(h) > 0)  # the paper's signs, Fig. 5(c), (f)


def test_tension_grid_matches_pointwise_solves(optimised):
    grid = S.tension_grid_table({"paper": optimised}, TensionGrid(30.0, 50.0, 10.0))
    assert len(grid) == 13 * 6 * 6
    for row in grid.sample(20, random_state=1).itertuples():
        t = tensions(optimised, np.radians(row.theta_deg), np.radians(row.phi_deg))[row.cable - 1]
        assert row.tension_N == pytest.approx(t, rel=1e-12)
        assert row.tension_mg == pytest.approx(t / optimised.weight_N)
        assert row.within_bounds == (optimised.tension_min_N <= t <= optimised.tension_max_N)


def test_mass_scan_brackets_the_in_bounds_range(optimised, preliminary):
    settings = MassScan((3000.0, 3500.0), 250.0, 50.0, 1.0, 5.0, "preliminary", 38.35)
    scan, ranges = S.mass_scan_tables({"optimised_paper": optimised}, settings, SEARCH)
    assert scan["workspace_in_bounds"].tolist() == [False, True, True]
    lower = ranges["in_bounds_from_kg"].item()
    assert 3000 < lower < 3250 and ranges["open_above"].item()
    assert S.in_bounds_on_workspace(replace(optimised, mass_kg=lower), 50.0, 1.0)
    assert not S.in_bounds_on_workspace(replace(optimised, mass_kg=lower - 5.0), 50.0, 1.0)
    matches = S.mass_matches({"preliminary": preliminary},
                             S.mass_scan_tables({"preliminary": preliminary}, settings, SEARCH)[0], settings, SEARCH)
    assert len(matches) == 1
    assert matches["phi_Max_deg"].item() == pytest.approx(38.35, abs=0.01)


def test_runs():
    assert S._runs(np.array([0, 1, 1, 0, 1], bool)) == [(1, 2), (4, 4)]
    assert S._runs(np.array([0, 0], bool)) == []


def test_disturbance_tables_on_a_small_case(optimised, config):
    from fastcdpr.papers.ufm import disturbance_study as SD

    settings = replace(Disturbance.from_config(config["ufm"]["disturbance"]), wrenches=5, azimuth_step_deg=120.0,
                       sub_increments=3, seed_study_seeds=2, seed_study_window=0.0)
    table = SD.disturbance_table(optimised, settings, 50.0)
    assert list(table.columns) == SD.COLUMNS and len(table) == 9
    by = {m: f.sort_values("theta_deg") for m, f in table.groupby("method")}
    paper, exact, first = by["paper"], by["worst_case"], by["first_order"]
    assert np.all(paper["norm_F_mg"].to_numpy() >= exact["norm_F_mg"].to_numpy() * (1 - 1e-9))
    np.testing.assert_allclose(first["norm_F_mg"], exact["norm_F_mg"], rtol=0.05)
    np.testing.assert_allclose(table["norm_wrench_mg"], table["norm_F_mg"] * np.hypot(1, settings.moment_ratio))
    np.testing.assert_allclose(np.hypot(paper["force_x_mg"], np.hypot(paper["force_y_mg"], paper["force_z_mg"])),
                               paper["norm_F_mg"])
    assert (paper["seed"] == settings.seed).all() and exact["seed"].isna().all()
    seeds = SD.seed_study_table(optimised, settings, 50.0)
    assert sorted(seeds["seed"].unique()) == [settings.seed, settings.seed + 1]
    assert np.all(seeds["norm_F_mg"] >= seeds["worst_case_norm_F_mg"] * (1 - 1e-9))
    readings = SD.readings_table(optimised, replace(settings, tilts_deg=(50.0,)), [3000.0])
    assert set(readings["moment_point"]) == {"platform", "star"} and len(readings) == 2
