"""Config validation: the schema and the cross-key checks name the offending key; the strict
reading of the config files; non-finite numbers; round-off in inclusive bounds; values without
effect; every problem reported at once."""

import copy

import pytest
import yaml

from fastcdpr.core.ties import exceeds
from fastcdpr.workflow.config import (
    ConfigError,
    check_config,
    check_workflow_config,
    config_errors,
    ignored_values,
    key_path,
    key_text,
    non_finite_errors,
    schema_errors,
)
from fastcdpr.workflow.config_files import check_syntax, key_origins, origin_of, read_config_file
from tests.conftest import ROOT, SCHEMA, edited


@pytest.fixture(scope="module")
def schema() -> dict:
    with open(SCHEMA) as f:
        return yaml.safe_load(f)


def test_default_config_is_valid(config, schema):
    c = copy.deepcopy(config)
    assert schema_errors(c, schema) == []
    check_config(c)
    warnings = check_workflow_config(c, schema, files=[str(ROOT / "config" / "config.yaml")], reference=config)
    line = next(k for k, text in enumerate((ROOT / "config" / "config.yaml").read_text().splitlines(), 1)
                if text.startswith("  geometry:"))
    assert warnings == ["cdfp.geometry has no effect: cdfp.geometry_source = 'fitted', so the maps, hulls, timings, "
                        "sweep and wind runs use the geometry fitted by rule cdfp_geometry_fit (set "
                        f"cdfp.geometry_source: config to use cdfp.geometry) [{ROOT / 'config' / 'config.yaml'}:{line}]"]


@pytest.mark.parametrize(
    "path, value, named",
    [
        (("ufm", "model", "mass_kg"), -3000.0, "ufm.model.mass_kg: -3000.0 is less than or equal to the minimum of 0"),
        (("ufm", "model", "mass_kg"), "heavy", "ufm.model.mass_kg: 'heavy' is not of type 'number'"),
        (("ufm", "model", "gravity"), KeyError, "ufm.model.gravity: missing (a required key)"),
        (("ufm", "model", "masss_kg"), 1.0, "ufm.model.masss_kg: unknown key (allowed here: mass_kg, gravity"),
        (("ufm", "phimax", "pso", "n_particles"), 2.5, "ufm.phimax.pso.n_particles: 2.5 is not of type 'integer'"),
        (("ufm", "designs", "preliminary", "z_p"), 1.0, "ufm.designs.preliminary.z_p: 1.0 is greater than or equal"),
        (("limits", "memory_gib"), 0, "limits.memory_gib: 0 is less than or equal to the minimum of 0"),
        (("limits",), KeyError, "limits: missing (a required key)"),
    ],
)
def test_schema_rejects_and_names_the_key(config, schema, path, value, named):
    errors = schema_errors(edited(config, path, value), schema)
    assert any(e.startswith(named) for e in errors), errors


def test_schema_reports_every_problem_at_once(config, schema):
    c = edited(edited(config, ("ufm", "model", "mass_kg"), -1.0), ("cdfp", "sweep", "dt_s"), "often")
    errors = schema_errors(c, schema)
    assert [e.split(":")[0] for e in errors] == ["cdfp.sweep.dt_s", "ufm.model.mass_kg"]


@pytest.mark.parametrize(
    "path, value, named",
    [
        (("ufm", "bounds", "r"), [3.5, 2.5], r"ufm\.bounds\.r: lower bound"),
        (("ufm", "model", "tension_min_N"), 20000.0, r"ufm\.model\.tension_min_N"),
        (("ufm", "phimax", "tolerance_deg"), 1.0, r"ufm\.phimax\.tolerance_deg"),
    ],
)
def test_cross_key_checks_name_the_key(config, path, value, named):
    with pytest.raises(ConfigError, match=named):
        check_config(edited(config, path, value))


# --- non-finite numbers --------------------------------------------------------------------


@pytest.mark.parametrize(
    "path, value, named",
    [
        (("ufm", "model", "mass_kg"), float("nan"), "ufm.model.mass_kg = nan: NaN"),
        (("ufm", "bounds", "h_B"), [float("nan"), 1.0], "ufm.bounds.h_B[0] = nan: NaN"),
        (("ufm", "model", "tension_max_N"), float("inf"), "ufm.model.tension_max_N = inf: infinite"),
        (("cdfp", "fit", "starts"), [[3.3, 2.6, 2.0, 7.0, -float("inf")]], "cdfp.fit.starts[0][4] = -inf: infinite"),
    ],
)
def test_non_finite_numbers_are_refused_everywhere(config, schema, path, value, named):
    c = edited(config, path, value)
    assert any(e.startswith(named) for e in non_finite_errors(c))
    with pytest.raises(ConfigError) as e:
        check_workflow_config(c, schema)
    assert [m for m in e.value.errors if m.startswith(key_text(path))] == [m for m in e.value.errors if named in m]


def test_key_paths_round_trip():
    path = ("cdfp", "fit", "starts", 0, 4)
    assert key_text(path) == "cdfp.fit.starts[0][4]"
    assert key_path("cdfp.fit.starts[0][4] = -inf: infinite") == path
    assert key_path("(the checks...)") == ()


# --- round-off in inclusive bounds ---------------------------------------------------------


def test_inclusive_bounds_allow_round_off_only():
    assert not exceeds(abs(2.2 - 2.0), 0.2, 2.2)  # 0.20000000000000018
    assert not exceeds(0.2, 0.2)
    assert exceeds(0.2000001, 0.2)
    assert exceeds(1.0, 0.0)
    assert not exceeds(0.0, 0.0)


@pytest.mark.parametrize("distance, ok", [(2.2, True), (1.8, True), (2.2000001, False), (1.79, False)])
def test_the_distance_constraint_is_inclusive(config, distance, ok):
    c = edited(config, ("cdfp", "geometry", "distance_m"), distance)
    if ok:
        check_config(c)
    else:
        with pytest.raises(ConfigError, match=r"cdfp\.geometry\.distance_m = .* violates Appendix constraint \(3\)"):
            check_config(c)


def test_fit_bounds_on_the_constraint_edges_pass(config):
    check_config(edited(config, ("cdfp", "fit", "bounds", "distance_m"), [1.8, 2.2]))
    check_config(edited(config, ("ufm", "bounds", "r"), [2.5, 2.5]))


# --- the strict loader ------------------------------------------------------------------------


def test_the_loader_reads_data_and_lines(tmp_path):
    p = tmp_path / "a.yaml"
    p.write_text("ufm:\n  model:\n    mass_kg: 3100.0\n  bounds: {r: [2.5, 3.5]}\n")
    f = read_config_file(p)
    assert f.problems == [] and f.data == {"ufm": {"model": {"mass_kg": 3100.0}, "bounds": {"r": [2.5, 3.5]}}}
    assert f.lines[("ufm", "model", "mass_kg")] == 3 and f.lines[("ufm", "bounds", "r", 1)] == 4


def test_the_loader_refuses_keys_written_twice_at_any_depth(tmp_path):
    p = tmp_path / "a.yaml"
    p.write_text("a: 1\nb:\n  c: {d: 1, d: 2}\na: 2\n")
    problems = read_config_file(p).problems
    assert problems[0].startswith(f"b.c.d: written twice in {p} (lines 3 and 3)")
    assert problems[1].startswith(f"a: written twice in {p} (lines 1 and 4)")


def test_the_loader_allows_merge_keys(tmp_path):
    p = tmp_path / "a.yaml"
    p.write_text("base: &b {x: 1, y: 2}\nother:\n  <<: *b\n  y: 3\n")
    f = read_config_file(p)
    assert f.problems == [] and f.data["other"] == {"x": 1, "y": 3}


@pytest.mark.parametrize(
    "text, where, what",
    [
        ("a:\n  b: [1, 2\n  c: 3\n", ":3:4:", "started at line 2, column 6"),
        ("a:\n\tb: 1\n", ":2:1:", "found character '\\t'"),
        ("a:\n  b:\t1\n", ":2:5:", "found character '\\t'"),  # a tab after a key: libyaml would accept it
        ("a: 1\n b: 2\n", ":2:3:", "mapping values are not allowed here"),
    ],
)
def test_a_syntax_error_names_file_line_and_column(tmp_path, text, where, what):
    p = tmp_path / "a.yaml"
    p.write_text(text)
    f = read_config_file(p)
    assert f.data is None and len(f.problems) == 1
    assert f.problems[0].startswith(f"{p}{where} YAML syntax error") and what in f.problems[0], f.problems
    with pytest.raises(ValueError, match="YAML syntax error"):
        check_syntax([p, tmp_path / "missing.yaml"])


def test_a_file_that_is_not_a_mapping_is_refused(tmp_path):
    p = tmp_path / "a.yaml"
    p.write_text("- 1\n- 2\n")
    assert "the top level must be a mapping" in read_config_file(p).problems[0]


def test_origins_follow_snakemakes_merge_order(tmp_path):
    base, over = tmp_path / "base.yaml", tmp_path / "over.yaml"
    base.write_text("ufm:\n  model:\n    mass_kg: 3000.0\n    gravity: 9.8\n")
    over.write_text("ufm:\n  model:\n    mass_kg: 3100.0\n")
    origins = key_origins([read_config_file(base), read_config_file(over)], {"limits": {"memory_gib": "8"}})
    assert origins[("ufm", "model", "mass_kg")] == f"{over}:3"
    assert origins[("ufm", "model", "gravity")] == f"{base}:4"
    assert origin_of(origins, ("limits", "memory_gib")) == "--config"
    assert origin_of(origins, ("ufm", "model", "gravity", 0)) == f"{base}:4"


def test_problems_say_where_the_value_was_written(tmp_path, config, schema):
    base, over = tmp_path / "config.yaml", tmp_path / "over.yaml"
    base.write_text((ROOT / "config" / "config.yaml").read_text())
    over.write_text("ufm:\n  model:\n    mass_kg: .nan\n")
    c = edited(config, ("ufm", "model", "mass_kg"), float("nan"))
    with pytest.raises(ConfigError) as e:
        check_workflow_config(c, schema, files=[str(over), str(base)], overlay_files=[str(over)])
    assert e.value.errors[0] == (f"ufm.model.mass_kg = nan: NaN; numbers must be finite (no key gives NaN or "
                                 f"infinity a meaning: for no bound, write a finite value beyond any you expect) "
                                 f"[{over}:3]")


# --- values without effect ----------------------------------------------------------------------


def test_a_value_without_effect_is_refused_in_an_overlay_and_warned_about_otherwise(config):
    c = edited(config, ("cdfp", "geometry", "r1_m"), 3.2)
    errors, warnings = ignored_values(c, [("over.yaml", {"cdfp": {"geometry": {"r1_m": 3.2}}})])
    assert len(errors) == 1 and errors[0].startswith("cdfp.geometry has no effect: cdfp.geometry_source = 'fitted'")
    assert "set in over.yaml" in errors[0] and warnings == []
    # the overlay sets the switch too: the user saw it, a warning is enough
    errors, warnings = ignored_values(c, [("over.yaml", {"cdfp": {"geometry_source": "fitted", "geometry": {}}})])
    assert errors == [] and len(warnings) == 1
    # geometry_source: config uses the geometry
    assert ignored_values(edited(config, ("cdfp", "geometry_source"), "config")) == ([], [])


def test_servo_noise_amplitude_without_noise(config):
    c = edited(config, ("cdfp", "sweep", "servo_noise_kind"), "none")
    c = edited(c, ("cdfp", "wind", "readings"), [{"name": "as configured"}])
    _, warnings = ignored_values(c)
    assert any(w.startswith("cdfp.sweep.servo_noise_N has no effect: cdfp.sweep.servo_noise_kind = 'none'")
               for w in warnings)
    # a wind reading that switches the noise back on uses the amplitude
    readings = copy.deepcopy(c["cdfp"]["wind"]["readings"]) + [{"name": "noisy", "servo_noise_kind": "uniform"}]
    _, warnings = ignored_values(edited(c, ("cdfp", "wind", "readings"), readings))
    assert not any("servo_noise_N" in w for w in warnings)


def test_slsqp_settings_without_rings(config):
    errors, _ = ignored_values(edited(config, ("cdfp", "auxiliary", "slsqp", "zeniths_deg"), []),
                               [("--config", {"cdfp": {"auxiliary": {"slsqp": {"maxiter": 5}}}})])
    assert errors == ["cdfp.auxiliary.slsqp.maxiter has no effect: cdfp.auxiliary.slsqp.zeniths_deg = [], so no "
                      "SLSQP ring is computed; it is set in --config: remove it there, or set "
                      "cdfp.auxiliary.slsqp.zeniths_deg there too"]


def test_work_size_checks_wait_for_valid_values(config, schema):
    c = edited(edited(config, ("ufm", "model", "mass_kg"), "heavy"), ("ufm", "phimax", "azimuth_step_deg"), 1e-6)
    with pytest.raises(ConfigError) as e:
        check_workflow_config(c, schema)
    assert not any("limits" in m for m in e.value.errors)
    c = edited(config, ("ufm", "phimax", "azimuth_step_deg"), 1e-4)
    with pytest.raises(ConfigError, match=r"ufm\.phimax\.azimuth_step_deg = 0\.0001: rule ufm_phimax"):
        check_workflow_config(c, schema, reference=config)


def test_a_number_that_yaml_reads_as_text_gets_a_hint(config, schema):
    text = yaml.safe_load("tolerance_deg: 1e-5")["tolerance_deg"]
    assert text == "1e-5"  # YAML 1.1: an exponent needs a point and a sign to be a number
    (msg,) = schema_errors(edited(config, ("ufm", "phimax", "tolerance_deg"), text), schema)
    assert msg.startswith("ufm.phimax.tolerance_deg: '1e-5' is not of type 'number' (YAML reads 1e-5 as text")
    (msg,) = schema_errors(edited(config, ("ufm", "phimax", "tolerance_deg"), "64"), schema)
    assert "YAML reads" not in msg


def test_a_bad_relation_and_a_work_size_are_reported_together(config, schema):
    c = edited(config, ("ufm", "model", "tension_min_N"), 20000.0)
    c = edited(c, ("cdfp", "wind", "dt_s"), 1e-4)
    with pytest.raises(ConfigError) as e:
        check_workflow_config(c, schema, reference=config)
    assert e.value.errors[0].startswith("ufm.model.tension_min_N (20000.0) must be below")
    assert any(m.startswith("cdfp.wind.dt_s = 0.0001: rule cdfp_wind ") for m in e.value.errors), e.value.errors


def test_uncertainty_ranges_without_the_runs(config):
    off = edited(config, ("uncertainty", "enabled"), False)
    errors, _ = ignored_values(off, [("over.yaml", {"uncertainty": {"ufm_mass_kg": [3000.0, 3500.0]}})])
    assert errors == ["uncertainty.ufm_mass_kg has no effect: uncertainty.enabled = False, so no uncertainty run is "
                      "made and the scorecard shows no bands; it is set in over.yaml: remove it there, or set "
                      "uncertainty.enabled there too"]
    assert ignored_values(config)[0] == []


def test_uncertainty_ranges_are_ordered(config):
    assert config_errors(edited(config, ("uncertainty", "gust_drag_coefficient"), [0.005, 0.002])) == [
        "uncertainty.gust_drag_coefficient: lower bound 0.005 is above upper bound 0.002; expected [lower, upper]"]


def test_a_band_of_a_parameter_that_is_not_fitted_is_refused(config):
    c = edited(config, ("cdfp", "fit", "bounds", "distance_m"), [2.0, 2.0])
    assert config_errors(c) == ["uncertainty.cdfp_geometry.parameters: distance_m is not fitted (cdfp.fit.bounds."
                                "distance_m = [2.0, 2.0]), so it has no profile range; fit it (lower < upper) or leave "
                                "it out"]
