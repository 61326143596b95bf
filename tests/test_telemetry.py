"""The telemetry tool: model tensions at both cable ends and their mass-centre derivative,
the least-squares mass-centre fit, synthetic telemetry and the three Table 6 comparisons,
the config checks of aas_telemetry."""

import copy
import dataclasses

import numpy as np
import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from fastcdpr.core.cables.catenary import catenary_tensions
from fastcdpr.workflow.config import config_errors as whole_config_errors
from fastcdpr.papers.aas.mechanism import attitude_towards_point
from fastcdpr.core.robots.catenary_solvers import solve_aas, solve_iteration
from fastcdpr.core.robots.model import Poses
from fastcdpr.papers.aas.settings import mechanism_from_config
from fastcdpr.papers.aas.telemetry_compare import COMPARISONS, compare
from fastcdpr.core.telemetry.fit import identifiable_parameters
from fastcdpr.core.telemetry.model import end_tensions, model_forces, with_mass_centre
from fastcdpr.core.telemetry.reader import read_telemetry
from fastcdpr.papers.aas.config_checks import file_errors
from fastcdpr.papers.aas.config_checks import telemetry_errors as config_errors
from fastcdpr.papers.aas.settings import (MassCentreFitSettings, SyntheticTelemetry, solver_from_config,
                                          telemetry_limits_from_config)
from fastcdpr.papers.aas.telemetry_synthetic import circle_positions, smooth_noise, synthetic_telemetry
from tests.conftest import SCHEMA, edited

FACTOR = 0.4  # attitude rule of the tests (the workflow uses the fitted one, about this value)


@pytest.fixture(scope="module")
def mech(config):
    return mechanism_from_config(config["aas"]["mechanism"])


@pytest.fixture(scope="module")
def solver(config):
    return solver_from_config(config["aas"]["solver"], config["aas"]["aas"]["length_factors"])


@pytest.fixture(scope="module")
def section(config):
    """The config's aas_telemetry with a shorter synthetic run (90 samples, every 4 deg)."""
    s = copy.deepcopy(config["aas_telemetry"])
    s["synthetic"]["circle"]["samples"] = 90
    return s


@pytest.fixture(scope="module")
def poses(section, mech):
    pos = circle_positions(SyntheticTelemetry.from_config(section["synthetic"]).circle)[::9]
    return pos, attitude_towards_point(pos, mech.curvature_centre, FACTOR)


def run(mech, solver, section, tmp_path, fit=None, **synthetic):
    """Synthetic telemetry written to Parquet, read back and compared."""
    syn = dict(section["synthetic"], **synthetic)
    path = tmp_path / "telemetry.parquet"
    synthetic_telemetry(mech, FACTOR, SyntheticTelemetry.from_config(syn), solver).to_parquet(path)
    tel = read_telemetry(path, telemetry_limits_from_config(section["limits"]))
    return compare(tel, mech, FACTOR, solver, MassCentreFitSettings.from_config(dict(section["fit"], **(fit or {}))), truth=syn["true_mass_centre_m"])


# ---------------------------------------------------------------- model


def test_tower_end_tension_is_the_iteration_methods_own(mech, solver, poses):
    pos, rot = poses
    e = (0.22, 0.11, 0.5)
    robot = mech.robot
    tension, _ = end_tensions(robot, model_forces(robot, "iteration", pos, rot, e, solver), pos, rot)
    sol = solve_iteration(with_mass_centre(robot, e), Poses(pos, rot))
    both = catenary_tensions(sol.force, sol.unstrained_length, mech.linear_density, mech.gravity)
    assert np.allclose(tension, both, rtol=1e-10)
    assert (tension[..., 1] > tension[..., 0]).all()  # the upper end also carries the cable's weight


def test_aas_is_affine_in_the_mass_centre(mech, solver, poses):
    pos, rot = poses
    e = (0.3, -0.2, 0.7)
    forces = model_forces(mech.robot, "aas", pos, rot, e, solver)
    direct = solve_aas(with_mass_centre(mech.robot, e), Poses(pos, rot), **solver.aas_kwargs)
    assert np.allclose(forces.force, direct.force, rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize("method", ["iteration", "aas"])
@pytest.mark.parametrize("rotate", [False, True])
def test_mass_centre_derivative_matches_finite_differences(mech, solver, poses, method, rotate):
    pos, rot = poses
    m = dataclasses.replace(mech, rotate_mass_centre=rotate).robot
    e = np.array([0.22, 0.11, 0.5])
    tension, grad = end_tensions(m, model_forces(m, method, pos, rot, e, solver), pos, rot)
    h = 1e-4
    for j in range(3):
        step = np.eye(3)[j] * h
        up, _ = end_tensions(m, model_forces(m, method, pos, rot, e + step, solver), pos, rot)
        down, _ = end_tensions(m, model_forces(m, method, pos, rot, e - step, solver), pos, rot)
        fd = (up - down) / (2 * h)
        assert np.allclose(grad[..., j], fd, rtol=1e-5, atol=1e-2), (j, np.abs(grad[..., j] - fd).max())
    # gravity's moment about O' does not involve e_z unless r_e turns with the cabin
    assert (np.abs(grad[..., 2]).max() > 1e3) == rotate


def test_both_methods_agree_at_both_ends(mech, solver, poses):
    pos, rot = poses
    e = (0.22, 0.11, 0.5)
    robot = mech.robot
    it, _ = end_tensions(robot, model_forces(robot, "iteration", pos, rot, e, solver), pos, rot)
    aas, _ = end_tensions(robot, model_forces(robot, "aas", pos, rot, e, solver), pos, rot)
    assert np.abs(aas / it - 1.0).max() < 3e-3  # AAS's approximation, about 0.1-0.2 % here


# ---------------------------------------------------------------- fit


def test_identifiable_parameters_drops_dependent_columns():
    rng = np.random.default_rng(0)
    a = rng.standard_normal((50, 2))
    assert identifiable_parameters(np.c_[a, np.zeros(50)], 1e-6).tolist() == [True, True, False]
    assert identifiable_parameters(np.c_[a[:, :1], 2.0 * a[:, :1], a[:, 1:]], 1e-6).sum() == 2
    assert identifiable_parameters(np.c_[a, rng.standard_normal(50)], 1e-6).all()


@pytest.mark.parametrize("rotate", [False, True])
def test_noiseless_telemetry_gives_the_true_mass_centre_by_the_iteration_fit(mech, solver, section, tmp_path, rotate):
    m = dataclasses.replace(mech, rotate_mass_centre=rotate)
    c = run(m, solver, section, tmp_path, fit={"fit_method": "iteration"}, force_error_relative=0.0, attitude_noise_deg=0.0)
    assert c.fit.identifiable.tolist() == [True, True, rotate]
    assert np.allclose(c.fit.estimate, section["synthetic"]["true_mass_centre_m"], atol=1e-9)
    rms = c.table6[c.table6["method"] == "iteration"].groupby("comparison")["rms_kN"].max()
    assert rms["fitted_mass_centre"] < 1e-5 < rms["measured_attitude"]  # exact model, exact data


def test_aas_fit_bias_on_noiseless_telemetry_is_small(mech, solver, section, tmp_path):
    """AAS's approximation alone shifts the fitted mass centre by about 1 mm on this circle
    (the sensor error's interval is a few mm wide)."""
    c = run(mech, solver, section, tmp_path, force_error_relative=0.0, attitude_noise_deg=0.0)
    bias = np.abs(c.fit.estimate - section["synthetic"]["true_mass_centre_m"])[:2]
    assert 1e-5 < bias.max() < 2e-3


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5])
def test_synthetic_recovery_and_table6_ordering(config, mech, solver, tmp_path, seed):
    """The config's run (360 samples) on the first five seeds: the true mass centre lies in
    the stated 95 % interval (which by design misses 1 time in 20: with 90 samples, seed 1
    misses it by 3.1 standard errors; test_interval_is_calibrated_over_seeds checks the rate)."""
    section = config["aas_telemetry"]
    c = run(mech, solver, section, tmp_path, seed=seed)
    mc = c.mass_centre.set_index("axis")
    assert mc.loc[["x", "y"], "true_within_ci"].all(), mc
    assert not mc.loc["z", "identifiable"] and np.isnan(mc.loc["z", "std_m"]) and "not identifiable" in mc.loc["z", "statement"]
    assert (mc.loc[["x", "y"], "std_m"] < 0.005).all()
    for method, part in c.table6.groupby("method"):
        mean = part.groupby("comparison")["rms_kN"].mean()
        assert mean["model_attitude"] > mean["measured_attitude"] > mean["fitted_mass_centre"], (method, mean)
    # with the fitted mass centre only the sensor error is left: relative RMS near its 3 %
    used = c.samples[(c.samples["comparison"] == "fitted_mass_centre") & (c.samples["method"] == "iteration")]
    assert 2.5 < np.sqrt(np.mean(used["relative_error_pct"] ** 2)) < 3.5


def test_rotating_mass_centre_makes_z_identifiable_but_weaker(mech, solver, section, tmp_path):
    c = run(dataclasses.replace(mech, rotate_mass_centre=True), solver, section, tmp_path)
    mc = c.mass_centre.set_index("axis")
    assert mc["identifiable"].all() and mc["true_within_ci"].all()
    assert mc.loc["z", "std_m"] > 3.0 * mc.loc[["x", "y"], "std_m"].max()  # seen through the ~10 deg tilt only


def test_interval_is_calibrated_over_seeds(mech, solver, section, tmp_path):
    """The standard errors are honest: over 12 seeds the errors divided by them have an RMS
    near 1 (chi-square with 24 degrees of freedom: 0.6-1.4 holds with probability 0.995;
    on 100 other seeds we measured 1.05 and 1.03 for x and y, 5.0 % beyond 1.96)."""
    z = []
    for seed in range(20, 32):
        c = run(mech, solver, section, tmp_path, fit={"fit_method": "iteration"}, seed=seed)
        z += list((c.fit.estimate - section["synthetic"]["true_mass_centre_m"])[:2] / c.fit.std[:2])
    assert 0.6 < np.sqrt(np.mean(np.square(z))) < 1.4, z


def test_scorecard_rows_are_reported_with_ours_beside_the_paper(mech, solver, section, tmp_path):
    from fastcdpr.workflow import scorecard
    from tests.conftest import ROOT

    c = run(mech, solver, section, tmp_path)
    entries = [e for e in yaml.safe_load((ROOT / "config" / "paper_values.yaml").read_text()) if e["id"].startswith("aas.table6_")]
    tables = {"aas_telemetry_table6": c.table6, "aas_telemetry_mass_centre": c.mass_centre}
    card = scorecard.build(entries, tables, {k: {"config": {}} for k in tables})  # no input compared
    assert len(card) == 20 and (card["status"] == "reported").all()
    rms = c.table6.set_index(["comparison", "method", "cable"])["rms_kN"]
    row = card.set_index("id").loc["aas.table6_measured_attitude_cable4"]
    assert row["paper_text"] == "14.210" and row["ours_text"].startswith(f"{rms[('measured_attitude', 'aas', 4)]:.3f}")
    assert "inside the interval" in card.set_index("id").loc["aas.table6_mass_centre", "ours_text"]
    assert ": falls" in card.set_index("id").loc["aas.table6_rms_ordering", "ours_text"]


# ---------------------------------------------------------------- samples, exclusions, synthetic


def test_flagged_samples_are_counted_not_used(mech, solver, section, tmp_path):
    syn = section["synthetic"]
    frame = synthetic_telemetry(mech, FACTOR, SyntheticTelemetry.from_config(syn), solver)
    frame["exclude"] = np.arange(len(frame)) % 10 == 3
    frame.loc[frame["exclude"], "force_2_kN"] *= 1.5  # bad data the operator flagged
    path = tmp_path / "telemetry.csv"
    frame.to_csv(path, index=False)
    c = compare(read_telemetry(path, telemetry_limits_from_config(section["limits"])), mech, FACTOR, solver, MassCentreFitSettings.from_config(section["fit"]), syn["true_mass_centre_m"])
    assert (c.table6["samples_flagged"] == 9).all() and (c.table6["samples_used"] == 81).all()
    assert (c.table6["samples_no_equilibrium"] == 0).all()
    assert len(c.samples) == len(COMPARISONS) * 2 * 90 * 6  # every sample is in the output
    assert c.mass_centre.set_index("axis").loc[["x", "y"], "true_within_ci"].all()


def test_samples_without_equilibrium_are_counted_not_used(mech, solver, section, tmp_path):
    """At (100, 0, 140 m) with a level cabin the iteration method finds no equilibrium (it
    does with the attitude rule): such a sample is counted, shown without model values for
    that method, and left out of the fit and the RMS."""
    syn = section["synthetic"]
    frame = synthetic_telemetry(mech, FACTOR, SyntheticTelemetry.from_config(syn), solver)
    frame.loc[10, ["x_m", "y_m", "z_m", "yaw_deg", "pitch_deg", "roll_deg"]] = [100.0, 0.0, 140.0, 0.0, 0.0, 0.0]
    path = tmp_path / "telemetry.parquet"
    frame.to_parquet(path)
    c = compare(read_telemetry(path, telemetry_limits_from_config(section["limits"])), mech, FACTOR, solver, MassCentreFitSettings.from_config(section["fit"]), syn["true_mass_centre_m"])
    assert (c.table6["samples_no_equilibrium"] == 1).all() and (c.table6["samples_used"] == 89).all()
    bad = c.samples[c.samples["sample"] == 10]
    assert (bad["exclusion"] == "no equilibrium").all()
    assert bad.loc[(bad["method"] == "iteration") & (bad["comparison"] == "measured_attitude"), "model_kN"].isna().all()
    assert c.mass_centre.set_index("axis").loc[["x", "y"], "true_within_ci"].all()


def test_tower_end_telemetry(mech, solver, section, tmp_path):
    c = run(mech, solver, section, tmp_path, force_end="tower")
    assert (c.samples["measured_end"] == "tower").all()
    used = c.samples[c.samples["comparison"] == "fitted_mass_centre"]
    assert np.allclose(used["model_kN"], used["tower_end_kN"])
    assert c.mass_centre.set_index("axis").loc[["x", "y"], "true_within_ci"].all()


def test_synthetic_telemetry_is_seeded_and_on_the_circle(mech, solver, section):
    syn = section["synthetic"]
    a = synthetic_telemetry(mech, FACTOR, SyntheticTelemetry.from_config(syn), solver)
    b = synthetic_telemetry(mech, FACTOR, SyntheticTelemetry.from_config(syn), solver)
    c = synthetic_telemetry(mech, FACTOR, SyntheticTelemetry.from_config(dict(syn, seed=syn["seed"] + 1)), solver)
    assert a.equals(b) and not a.equals(c)
    circle = syn["circle"]
    assert np.allclose(np.hypot(a["x_m"], a["y_m"]), circle["radius_m"]) and np.allclose(a["z_m"], circle["centre_m"][2])
    assert np.allclose(a.loc[0, ["x_m", "y_m"]].to_numpy(dtype=float), [0.0, circle["radius_m"]], atol=1e-9)  # from G3


def test_smooth_noise_has_the_stated_spread():
    x = smooth_noise(np.random.default_rng(3), 400, 8, 0.5, columns=400)
    assert abs(x.std() - 0.5) < 0.05 and np.allclose(x.mean(axis=0), 0.0, atol=1e-12)  # no constant term
    assert np.abs(np.diff(x, axis=0)).max() < 0.2 * np.abs(x).max()  # smooth from sample to sample


# ---------------------------------------------------------------- config


def test_config_section_validates_and_checks(config):
    validate(copy.deepcopy(config), SCHEMA)
    assert config_errors(config["aas_telemetry"]) == []


@pytest.mark.parametrize(
    "path, value, named",
    [
        (("aas_telemetry", "fit", "fit_method"), "grid", "fit_method"),
        (("aas_telemetry", "synthetic", "force_end"), "winch", "force_end"),
        (("aas_telemetry", "telemetry_file"), "data/run.xlsx", "telemetry_file"),
        (("aas_telemetry", "synthetic", "colour"), 1, "colour"),
        (("aas_telemetry",), KeyError, "aas_telemetry"),
    ],
)
def test_schema_refuses(config, path, value, named):
    with pytest.raises(WorkflowError, match=named):
        validate(edited(config, path, value), SCHEMA)


@pytest.mark.parametrize(
    "path, value, named",
    [
        (("aas_telemetry", "limits", "tension_bounds_kN"), [600.0, 1.0], "tension_bounds_kN"),
        (("aas_telemetry", "limits", "workspace", "z_range_m"), [185.0, 135.0], "z_range_m"),
        (("aas_telemetry", "synthetic", "circle", "radius_m"), 150.0, "aas_telemetry.synthetic.circle"),
    ],
)
def test_cross_key_checks(config, path, value, named):
    errors = config_errors(edited(config, path, value)["aas_telemetry"])
    assert any(named in e for e in errors), errors


def test_a_missing_telemetry_file_is_named_relative_to_the_working_folder(config, tmp_path):
    section = edited(config, ("aas_telemetry", "telemetry_file"), "data/run.csv")["aas_telemetry"]
    assert file_errors(section, tmp_path) == [
        "aas_telemetry.telemetry_file: no such file 'data/run.csv' (relative to the working folder)"]
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "run.csv").write_text("t\n")
    assert file_errors(section, tmp_path) == []
    assert not any("telemetry_file" in e for e in whole_config_errors(edited(config, ("aas_telemetry", "telemetry_file"),
                                                                             "data/run.csv")))  # any folder


def test_the_config_check_before_any_job_reports_them_with_the_other_sections(config):
    bad = edited(edited(config, ("aas_telemetry", "limits", "tension_bounds_kN"), [600.0, 1.0]),
                 ("ufm", "model", "tension_min_N"), 1e9)
    errors = whole_config_errors(bad)
    assert any("aas_telemetry.limits.tension_bounds_kN" in e for e in errors), errors
    assert any(e.startswith("ufm.model.tension_min_N") for e in errors), errors


def test_table6_markdown_shows_the_paper_beside_ours(mech, solver, section, tmp_path):
    from fastcdpr.papers.aas.telemetry_report import table6_markdown
    from tests.conftest import ROOT

    c = run(mech, solver, section, tmp_path)
    md = table6_markdown(c.table6, c.mass_centre, yaml.safe_load((ROOT / "config" / "paper_values.yaml").read_text()), "synthetic")
    rms = c.table6.set_index(["comparison", "method", "cable"])["rms_kN"]
    assert "| measured attitude: paper ('AAS with actual attitudes') | 23.942 | 14.226 |" in md
    assert f"| measured attitude, fitted mass centre: ours, AAS | {rms[('fitted_mass_centre', 'aas', 1)]:.3f} |" in md
    assert "Samples: 90 used, 0 flagged exclude, 0 without a cable equilibrium." in md
    assert "| z | 0.5 | 0.5000 |  |  | 0.5 | not identifiable" in md
