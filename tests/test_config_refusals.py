"""Every refusal of a bad config, end to end: a dry run (``snakemake -n``) of the workflow with
a bad overlay (``--configfile bad.yaml`` on top of the shipped config) in a scratch copy must
fail, name the key (and the file and line where that matters) and write no results. Plus the
failures of a job a user can read: its traceback in its log, outputs with the user's umask."""

import os
import stat
import textwrap

import pytest

from fastcdpr.workflow.catalogue import results_path as out
from tests.regression import make_workdir, snakemake

pytestmark = pytest.mark.workflow


def dry_run(tmp_path, overlay: str | None, *args: str, check: bool = False):
    work = make_workdir(tmp_path)
    extra = []
    if overlay is not None:
        (work / "bad.yaml").write_text(textwrap.dedent(overlay))
        extra = ["--configfile", str(work / "bad.yaml"), "--"]  # "--": --configfile takes several files
    run = snakemake(work, "-n", *args, *extra, check=check)
    return work, run, run.stdout + run.stderr


def assert_refused(work, run, output: str, *named: str):
    assert run.returncode != 0, output[-3000:]
    for text in named:
        assert text in output, f"{text!r} not in:\n{output[-3000:]}"
    assert not (work / "results").exists()


# --- non-finite numbers, anywhere ---------------------------------------------------------


@pytest.mark.parametrize(
    "overlay, named",
    [
        ("ufm: {model: {mass_kg: .nan}}", "ufm.model.mass_kg = nan"),
        ("ufm: {bounds: {h_B: [.nan, 1.0]}}", "ufm.bounds.h_B[0] = nan"),
        ("ufm: {model: {tension_max_N: .inf}}", "ufm.model.tension_max_N = inf"),
        ("cdfp: {wind: {direction_start_deg: -.inf}}", "cdfp.wind.direction_start_deg = -inf"),
        ("aas: {poses: {K1_m: [0.0, 0.0, 1.0e+400]}}", "aas.poses.K1_m[2] = inf"),  # overflows to inf
    ],
)
def test_non_finite_numbers_are_refused(tmp_path, overlay, named):
    work, run, out = dry_run(tmp_path, overlay)
    assert_refused(work, run, out, named, "bad.yaml:1")  # where it was written


# --- work sizes ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "overlay, named",
    [
        ("ufm: {phimax: {azimuth_step_deg: 0.0001}}", ["ufm.phimax.azimuth_step_deg = 0.0001", "limits.memory_gib"]),
        ("ufm: {tension_grid: {theta_step_deg: 0.0001}}", ["ufm.tension_grid.theta_step_deg = 0.0001", "limits.memory_gib"]),
        ("ufm: {design_search: {scan_step_deg: 1.0e-6, tolerance_deg: 1.0e-7}}",
         ["ufm.design_search.scan_step_deg = 1e-06", "rule ufm_sensitivity"]),
        ("ufm: {optimize: {pso: {n_particles: 2000, iterations: 2000}}}", ["ufm.optimize.pso", "limits.job_hours"]),
        ("ufm: {disturbance: {wrenches: 100000}}", ["ufm.disturbance.wrenches = 100000", "limits.memory_gib"]),
        ("ufm: {mass_scan: {step_kg: 0.01, mass_tolerance_kg: 0.001}}", ["ufm.mass_scan.step_kg = 0.01", "rule ufm_mass_scan"]),
        ("aas: {trajectories: {nodes: 10000000}}", ["aas.trajectories.nodes = 10000000", "rule aas_tables"]),
        ("aas: {linearity: {azimuth_step_deg: 0.01, s0_samples: 1001}}", ["aas.linearity", "rule aas_linearity"]),
        ("cdfp: {maps: {theta_step_deg: 0.01, zenith_step_deg: 0.01}}", ["cdfp.maps", "rule cdfp_margins"]),
        ("cdfp: {fit: {max_nfev: 500, theta_step_deg: 0.1}}", ["cdfp.fit", "rule cdfp_geometry_fit"]),
        ("cdfp: {sweep: {dt_s: 0.0001}}", ["cdfp.sweep.dt_s = 0.0001", "rule cdfp_rotation_sweep"]),
        ("cdfp: {wind: {duration_s: 86400.0, dt_s: 0.01}}", ["cdfp.wind.dt_s = 0.01", "rule cdfp_wind"]),
        ("cdfp: {wind: {ensemble_seeds: 10000, duration_s: 86400.0, dt_s: 0.05}}", ["cdfp.wind", "rule cdfp_wind_ensemble"]),
    ],
)
def test_work_beyond_the_limits_is_refused(tmp_path, overlay, named):
    work, run, out = dry_run(tmp_path, overlay)
    assert_refused(work, run, out, *named)


def test_a_limit_raised_on_purpose_lets_the_run_go(tmp_path):
    fine = "ufm: {tension_grid: {theta_step_deg: 0.005}}\n"
    work, run, out = dry_run(tmp_path / "a", fine)
    assert_refused(work, run, out, "ufm.tension_grid.theta_step_deg = 0.005", "limits.memory_gib = 4")
    _, run, out = dry_run(tmp_path / "b", fine + "limits: {memory_gib: 64.0}\n")
    assert run.returncode == 0, out[-3000:]


# --- round-off in inclusive bounds ----------------------------------------------------------


def test_an_inclusive_bound_holds_up_to_round_off(tmp_path):
    # |2.2 - 2.0| = 0.20000000000000018 must pass "within 0.2 m of 2 m"
    ok = "cdfp: {geometry_source: config, geometry: {distance_m: 2.2}}"
    _, run, out = dry_run(tmp_path / "a", ok)
    assert run.returncode == 0, out[-3000:]
    work, run, out = dry_run(tmp_path / "b", "cdfp: {geometry_source: config, geometry: {distance_m: 2.21}}")
    assert_refused(work, run, out, "cdfp.geometry.distance_m = 2.21", "constraint (3)")


# --- YAML ---------------------------------------------------------------------------------


def test_a_key_written_twice_is_refused_with_file_and_line(tmp_path):
    overlay = """\
    ufm:
      model:
        mass_kg: 3100.0
        mass_kg: 3200.0
    """
    work, run, out = dry_run(tmp_path, overlay)
    assert_refused(work, run, out, "ufm.model.mass_kg: written twice", "bad.yaml (lines 3 and 4)")


def test_a_key_written_twice_in_the_shipped_config_is_refused(tmp_path):
    work = make_workdir(tmp_path)
    cfg = work / "config" / "config.yaml"
    cfg.write_text(cfg.read_text().replace("    gravity: 9.8 ", "    gravity: 9.8\n    gravity: 9.81 ", 1))
    run = snakemake(work, "-n", check=False)
    assert_refused(work, run, run.stdout + run.stderr, "ufm.model.gravity: written twice in config/config.yaml")


def test_a_syntax_error_names_file_line_and_column(tmp_path):
    work = make_workdir(tmp_path)
    cfg = work / "config" / "config.yaml"
    lines = cfg.read_text().splitlines(keepends=True)
    k = next(i for i, line in enumerate(lines) if line.startswith("    mass_kg: 3000.0"))
    lines[k] = "    mass_kg: [3000.0\n"
    cfg.write_text("".join(lines))
    run = snakemake(work, "-n", check=False)
    assert_refused(work, run, run.stdout + run.stderr, f"config/config.yaml:{k + 2}:", "YAML syntax error",
                   f"started at line {k + 1}")


def test_config_on_the_command_line_is_checked_too(tmp_path):
    # --config parses nested values as strings: the schema says so, naming the key and --config
    work, run, out = dry_run(tmp_path, None, "--config", "limits={'memory_gib': 64}")
    assert_refused(work, run, out, "limits.memory_gib: '64' is not of type 'number' [--config: --config sets top-level")


def test_every_schema_problem_is_reported_at_once(tmp_path):
    overlay = "ufm: {model: {mass_kg: -1.0, colour: red}, phimax: {pso: {n_particles: 2.5}}}"
    work, run, out = dry_run(tmp_path, overlay)
    assert_refused(work, run, out, "ufm.model.mass_kg: -1.0 is less than or equal to the minimum of 0",
                   "ufm.model.colour: unknown key", "ufm.phimax.pso.n_particles: 2.5 is not of type 'integer'")


# --- values with no effect ------------------------------------------------------------------


def test_an_overlay_value_without_effect_is_refused_naming_both_keys(tmp_path):
    work, run, out = dry_run(tmp_path, "cdfp: {geometry: {r1_m: 3.2}}")
    assert_refused(work, run, out, "cdfp.geometry has no effect: cdfp.geometry_source = 'fitted'", "bad.yaml")


def test_the_shipped_config_warns_about_its_value_without_effect(shipped_dry_run, tmp_path):
    assert "Job stats:" in shipped_dry_run, shipped_dry_run[-3000:]  # it ran
    assert "CONFIG WARNING: cdfp.geometry has no effect: cdfp.geometry_source = 'fitted'" in shipped_dry_run
    _, run, out = dry_run(tmp_path / "b", "cdfp: {geometry_source: config}")
    assert run.returncode == 0 and "CONFIG WARNING" not in out, out[-3000:]


# --- failures a user can read -----------------------------------------------------------------


def test_a_crashing_job_leaves_its_traceback_in_its_log(tmp_path):
    work = make_workdir(tmp_path)
    (work / "results" / "cdfp").mkdir(parents=True)
    for name in ("planar_example", "planar_aux"):  # the inputs of Figs. 6-8: Fig. 6 reads the first and dies
        (work / "results" / "cdfp" / f"{name}.parquet").write_text("not a parquet file")
    run = snakemake(work, "-c1", "--allowed-rules", "cdfp_figures_planar", "--",
                    out("figure", name="cdfp_fig06_planar_decomposition"), check=False)
    assert run.returncode != 0
    log = (work / "results" / "logs" / "cdfp_figures_planar.log").read_text()
    assert "the step failed" in log and "Traceback (most recent call last)" in log, log
    assert "ArrowInvalid" in log or "Parquet" in log, log


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o027, 0o640)])
def test_outputs_are_written_with_the_users_umask(tmp_path, umask, mode):
    work = make_workdir(tmp_path)
    old = os.umask(umask)  # the child processes inherit it
    try:
        snakemake(work, "-c1", out("figure", name="cdfp_fig06_planar_decomposition"))
    finally:
        os.umask(old)
    for rel in (out("cdfp_planar"), out("figure", name="cdfp_fig06_planar_decomposition"), "results/logs/cdfp_figures_planar.log"):
        assert stat.S_IMODE((work / rel).stat().st_mode) == mode, rel
