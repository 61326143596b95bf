"""The work estimates (fastcdpr.workflow.work_estimate and the papers' work modules): grid sizes as the code builds them, every rule
family covered, the shipped config within its limits, the key that grew named first, and the
estimates against real peak memory (a subprocess that runs the library as the rule does)."""

import json
from dataclasses import asdict
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from fastcdpr.core import work_limits
from fastcdpr.workflow import work_estimate as we
from fastcdpr.papers.cdfp.mechanism import grid_rad
from fastcdpr.papers.cdfp.work import cdfp_estimates, n_grid
from tests.conftest import ROOT, edited


@pytest.mark.parametrize("step", [1.0, 0.25, 0.1, 0.7, 3e-3, 7.0, 0.3])
def test_grid_sizes_are_the_codes(step):
    assert work_limits.n_arange(0.0, 360.0 + step / 2, step) == len(np.arange(0.0, 360.0 + step / 2, step))
    assert work_limits.n_arange(30.0, 90.0 + step / 2, step) == len(np.arange(30.0, 90.0 + step / 2, step))
    assert work_limits.n_arange(0.0, 360.0, step) == len(np.arange(0.0, 360.0, step))
    assert n_grid(step, 50.0, True) == len(grid_rad(step, 50.0, True))
    assert n_grid(step, 360.0, False) == len(grid_rad(step, 360.0, False))


def test_bisections_match_the_workspace_search():
    scan, tol = np.radians(0.25), np.radians(1e-5)
    assert work_limits.bisections(0.25, 1e-5) == int(np.ceil(np.log2(max(scan, tol) / tol)))


RULES = {  # every rule whose work the config sets, by family
    "ufm": {"ufm_phimax", "ufm_sensitivity", "ufm_optimize_restarts", "ufm_optimize", "ufm_tension_grid",
            "ufm_mass_scan_shard", "ufm_mass_scan", "ufm_disturbance_tilt", "ufm_disturbance_seeds_tilt", "ufm_disturbance_readings", "ufm_figures_design"},
    "aas": {"aas_tables", "aas_force_vs_length", "aas_linearity", "aas_figures"},
    "cdfp": {"cdfp_margins", "cdfp_timings", "cdfp_geometry_fit", "cdfp_geometry_profiles", "cdfp_aux_margins",
             "cdfp_aux_timings", "cdfp_planar_aux", "cdfp_rotation_sweep", "cdfp_sweep_ensemble", "cdfp_wind", "cdfp_wind_ensemble",
             "cdfp_wind_readings", "cdfp_figures_maps", "cdfp_figures_simulation"},
}


def test_every_rule_family_is_estimated(config):
    rules = {e.rule for e in we.estimates(config)}
    for family, expected in RULES.items():
        assert expected <= rules, (family, expected - rules)


def test_sharded_rules_count_their_jobs(config):
    c = edited(edited(config, ("ufm", "optimize", "restarts"), 7), ("shards", "ufm_optimize_restarts"), 3)
    c = edited(edited(c, ("ufm", "sobol", "enabled"), True), ("shards", "ufm_mass_scan_masses"), 10)
    est = {e.rule: e for e in we.estimates(c)}
    shipped = {e.rule: e for e in we.estimates(config)}
    assert est["ufm_optimize_restarts"].jobs == 3 and est["ufm_mass_scan_shard"].jobs == 9  # 81 masses
    assert est["ufm_optimize_restarts"].seconds > 2.5 * shipped["ufm_optimize_restarts"].seconds
    assert est["ufm_sobol_shard"].jobs == 2**14 * 8 // c["shards"]["ufm_sobol_designs"] and "ufm_sobol_shard" not in shipped
    assert est["uncertainty_cdfp_margins"].jobs == 2 * len(config["uncertainty"]["cdfp_geometry"]["parameters"])
    assert "uncertainty_ufm_phimax" not in {e.rule for e in we.estimates(edited(config, ("uncertainty", "enabled"), False))}


def test_the_shipped_config_is_well_within_its_limits(config):
    assert we.limit_errors(config, config) == []
    for e in we.estimates(config):
        assert e.memory_bytes < 1 * we.GIB, e.rule
        assert e.seconds < 10 * 60, e.rule


def test_estimates_never_allocate(config):
    c = edited(config, ("ufm", "phimax", "azimuth_step_deg"), 1e-12)
    c = edited(c, ("cdfp", "wind", "dt_s"), 1e-9)
    est = {e.rule: e for e in we.estimates(c)}  # returns at once: only counts, no arrays
    assert est["ufm_phimax"].memory_bytes > 1e18 and est["cdfp_wind"].memory_bytes > 1e14


@pytest.mark.parametrize(
    "path, value, lead, rule, limit",
    [
        (("ufm", "phimax", "azimuth_step_deg"), 1e-4, "ufm.phimax.azimuth_step_deg = 0.0001", "ufm_phimax", "memory_gib"),
        (("ufm", "phimax", "scan_step_deg"), 1e-4, "ufm.phimax.scan_step_deg = 0.0001", "ufm_phimax", "memory_gib"),
        (("ufm", "tension_grid", "theta_step_deg"), 1e-4, "ufm.tension_grid.theta_step_deg = 0.0001", "ufm_tension_grid",
         "memory_gib"),
        (("ufm", "optimize", "pso", "iterations"), 20000, "ufm.optimize.pso.iterations = 20000", "ufm_optimize_restarts",
         "job_hours"),
        (("cdfp", "wind", "dt_s"), 0.001, "cdfp.wind.dt_s = 0.001", "cdfp_wind_ensemble", "memory_gib"),
        (("aas", "trajectories", "nodes"), 10**7, "aas.trajectories.nodes = 10000000", "aas_tables", "job_hours"),
    ],
)
def test_a_refusal_leads_with_the_key_that_grew(config, path, value, lead, rule, limit):
    errors = we.limit_errors(edited(config, path, value), config)
    ours = [e for e in errors if f"rule {rule} " in e and f"limits.{limit}" in e]
    assert ours and ours[0].startswith(lead + ": "), errors


def test_the_message_gives_the_counts_and_their_keys(config):
    (msg,) = [e for e in we.limit_errors(edited(config, ("ufm", "phimax", "azimuth_step_deg"), 1e-4), config)
              if "memory" in e and "rule ufm_phimax " in e]  # (rule uncertainty_ufm_phimax too)
    assert "3.6e+06 azimuths x 361 scan tilts = 1.3e+09 poses" in msg
    assert "[set by ufm.phimax.azimuth_step_deg = 0.0001, ufm.phimax.tilt_upper_deg = 90.0, ufm.phimax.scan_step_deg = 0.25]" in msg
    assert "> limits.memory_gib = 4" in msg


def test_the_run_limit_adds_up_the_jobs(config):
    c = edited(config, ("limits", "run_hours"), 0.01)
    (msg,) = we.limit_errors(c, config)
    assert msg.startswith("limits.run_hours: all jobs together need about")


def test_raising_a_limit_lets_the_config_through(config):
    c = edited(config, ("ufm", "tension_grid", "theta_step_deg"), 0.005)
    assert any("rule ufm_tension_grid" in e for e in we.limit_errors(c, config))
    assert we.limit_errors(edited(c, ("limits", "memory_gib"), 64.0), config) == []


# --- the estimates against real peak memory --------------------------------------------------------
# Each case runs the library as the rule's script does, in a fresh interpreter, and compares
# its peak RSS with the estimate: within a factor of 2 (the estimator's promise).

PEAK = textwrap.dedent("""
    import json, resource, sys
    config = json.load(open(sys.argv[1]))
    exec(sys.argv[2])
    print(json.dumps(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024))
""")

CASES = {
    "ufm_phimax": (
        (("ufm", "phimax", "azimuth_step_deg"), 0.1),
        "from fastcdpr.papers.ufm.mechanism import UFM\n"
        "from fastcdpr.papers.ufm.settings import TiltSearch\n"
        "from fastcdpr.papers.ufm.study import phimax_table\n"
        "u = config['ufm']; u['phimax']['pso']['iterations'] = 2\n"
        "phimax_table(UFM.from_config(u['model'], u['designs']['preliminary']), TiltSearch.from_config(u['phimax']))",
    ),
    "ufm_tension_grid": (
        (("ufm", "tension_grid", "theta_step_deg"), 0.1),
        "import pandas as pd\n"
        "from fastcdpr.core.io import write_parquet\n"
        "from fastcdpr.papers.ufm.mechanism import UFM\n"
        "from fastcdpr.papers.ufm.settings import TensionGrid\n"
        "from fastcdpr.papers.ufm.study import tension_grid_table\n"
        "u = config['ufm']; d = {n: UFM.from_config(u['model'], u['designs'][k]) for n, k in "
        "(('paper', 'optimised_paper'), ('ours', 'preliminary'))}\n"
        "write_parquet(tension_grid_table(d, TensionGrid.from_config(u['tension_grid'])), sys.argv[3], {})",
    ),
}


@pytest.mark.parametrize("rule", sorted(CASES))
def test_estimated_memory_is_within_a_factor_of_two_of_the_peak(config, tmp_path, rule):
    (path, value), code = CASES[rule]
    c = edited(config, path, value)
    cfg = tmp_path / "config.yaml"
    cfg.write_text(json.dumps(c))
    run = subprocess.run([sys.executable, "-c", PEAK, str(cfg), code, str(tmp_path / "out.parquet")],
                         capture_output=True, text=True, check=True)
    peak_mib = float(run.stdout.strip().splitlines()[-1])
    (est,) = [e for e in we.estimates(c) if e.rule == rule]
    est_mib = est.memory_bytes / we.MIB
    print(f"{rule}: estimated {est_mib:.0f} MiB, peak {peak_mib:.0f} MiB")
    assert est_mib / 2 <= peak_mib <= est_mib * 2, (rule, est_mib, peak_mib)
    assert peak_mib > 300  # the case is large enough for the held arrays, not the imports, to dominate


def test_a_figure_rule_is_one_estimate_of_all_its_figures(config):
    """The figures of one figure rule are made one after another in one job: one estimate whose
    time is one job's imports plus every figure, and whose memory is that of its largest figure."""
    est = [e for e in we.estimates(config) if e.rule == "cdfp_figures_simulation"]
    assert len(est) == 1
    (e,) = est
    drawings = [p for p in e.parts if p.unit == "figure"]
    assert len(drawings) == 3  # Figs. 15(a-c), 15(d-f), 16: those whose size the config sets
    separate = [x for x in cdfp_estimates(config["cdfp"]) if x.rule == "cdfp_figures_simulation"]
    assert len(separate) > 1 and e.parts == [p for x in separate for p in x.parts]  # every figure, in order
    # one job's start-up, not one per figure; memory that of the largest figure
    assert e.seconds == pytest.approx(sum(x.seconds for x in separate) - (len(separate) - 1) * work_limits.BASE_S)
    assert e.memory_bytes == pytest.approx(max(x.memory_bytes for x in separate))


def test_library_limits_are_the_shipped_config_s():
    import yaml

    from fastcdpr.core.work_limits import LIBRARY_LIMITS

    limits = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["limits"]
    assert asdict(LIBRARY_LIMITS) == {k: limits[k] for k in asdict(LIBRARY_LIMITS)}


def test_the_margins_estimate_grows_with_the_facets():
    from fastcdpr.core.work_limits import check_margins_work, margins_estimate

    small, large = margins_estimate(8, 6, 10_000), margins_estimate(12, 6, 10_000)
    assert large.seconds > 10 * (small.seconds - 1.0)  # 5544 against 168 entries per pose
    check_margins_work(12, 6, 10**6)  # a million poses of 12 cables are within the shipped limits
    check_margins_work(40, 6, 3, {"memory_gib": 64.0})  # raised on purpose


def forty_cable_robot(folder) -> str:
    """A generated robot file of 40 cables (frame corners on two rings, platform points on a
    small cylinder) in ``folder``; its path."""
    angles = np.linspace(0.0, 2 * np.pi, 20, endpoint=False)
    frame = {f"B{i + 1}": [8.0 * np.cos(a), 8.0 * np.sin(a), 6.0 if i < 20 else 0.0] for i, a in enumerate(np.tile(angles, 2))}
    platform = {f"A{i + 1}": [0.5 * np.cos(a), 0.5 * np.sin(a), 0.5 if i < 20 else -0.5] for i, a in enumerate(np.tile(angles, 2))}
    points = lambda d: "\n".join(f"  {k}: [{', '.join(f'{v:.6f}' for v in p)}]" for k, p in d.items())  # noqa: E731
    cables = "\n".join(f"- {{name: c{i}, frame_point: B{i}, platform_point: A{i}}}" for i in range(1, 41))
    path = folder / "forty.yaml"
    path.write_text(f"name: forty\ngravity_m_per_s2: 9.81\npose: {{orientation: xyz}}\nframe_points_m:\n{points(frame)}\n"
                    f"platform_points_m:\n{points(platform)}\nplatform: {{mass_kg: 100.0}}\n"
                    "cable_defaults: {model: straight, tension_min_N: 10.0, tension_max_N: 5000.0}\n"
                    f"cables:\n{cables}\n")
    return str(path)


def test_a_robot_of_forty_cables_is_refused_before_any_job_naming_its_keys(config, tmp_path):
    """Rule robots_analysis's margins grow as 2 C(m, 5) facets per pose: the pre-job check
    (fastcdpr.workflow.config.check_workflow_config, with the cable counts of the loaded robot files)
    refuses a 40-cable robot on a 2-pose grid, naming robots.<name>.file and the facets; the
    shipped robots and an eight-cable one on the same grid pass."""
    import yaml

    from fastcdpr.workflow.config import ConfigError, check_workflow_config
    from fastcdpr.core.robots import load_robot

    robot = load_robot(forty_cable_robot(tmp_path))
    assert robot.m == 40
    c = edited(config, ("robots", "forty"), {**config["robots"]["cogiro"], "file": forty_cable_robot(tmp_path),
                                                "grid": {"x_m": [0.0, 1.0, 2], "y_m": [0.0, 0.0, 1], "z_m": [3.0, 3.0, 1]}})
    schema = yaml.safe_load((ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text())
    cables = {"cogiro": 8, "fast_straight": 6}
    assert not we.limit_errors(c, config, cables)  # without the robot's file read, nothing to estimate
    with pytest.raises(ConfigError) as refused:
        check_workflow_config(c, schema, reference=config, robot_cables=cables | {"forty": robot.m})
    (msg,) = [e for e in refused.value.errors if "robots_analysis" in e]
    assert msg.startswith(f"robots.forty.file = {c['robots']['forty']['file']}: rule robots_analysis (forty) holds ")
    assert "2 poses x 658,008 cable subsets C(40, 5) x 35 cables outside each" in msg
    assert "> limits.memory_gib = 4" in msg and "robots.forty.grid" in msg
    e = we.estimates(c, {"forty": 40})[-1]  # the same sizes as the library's own check in fc.margins
    assert e.memory_bytes - we.BASE_MIB * we.MIB == pytest.approx(work_limits.margins_estimate(40, 6, 2).memory_bytes)
    with pytest.raises(work_limits.WorkLimitError, match="1,316,016 facets"):
        work_limits.check_margins_work(40, 6, 2, c["limits"])
    assert not we.limit_errors(c, config, cables | {"forty": 8})


def test_the_view_of_a_robot_by_minimum_norm_is_refused_before_any_job_as_its_tensions_would_be(config, tmp_path):
    """Rule robots_view's one pose: its minimum-norm tensions test feasibility in the pose's
    wrench set, 2 C(m, 5) facets; for 40 cables that passes the limits, in the pre-job estimate
    as in the library's own check. By closed form the view has no wrench set to estimate."""
    file = forty_cable_robot(tmp_path)
    c = edited(config, ("robots", "forty"), {**config["robots"]["cogiro"], "file": file, "tension_method": "minimum_norm",
                                                "grid": {"x_m": [0.0, 0.0, 1], "y_m": [0.0, 0.0, 1], "z_m": [3.0, 3.0, 1]}})
    view = [e for e in we.estimates(c, {"forty": 40}) if e.rule == "robots_view (forty)"]
    assert len(view) == 1 and view[0].memory_bytes - we.BASE_MIB * we.MIB == pytest.approx(
        work_limits.margins_estimate(40, 6, 1).memory_bytes)
    msg = [e for e in we.limit_errors(c, config, {"forty": 40}) if "rule robots_view (forty)" in e]
    assert len(msg) == 1 and "1 poses x 658,008 cable subsets C(40, 5)" in msg[0] and "robots.forty.tension_method" in msg[0]
    with pytest.raises(work_limits.WorkLimitError, match="1,316,016 facets"):
        work_limits.check_margins_work(40, 6, 1, c["limits"])
    closed = edited(c, ("robots", "forty", "tension_method"), "closed_form")
    assert not [e for e in we.estimates(closed, {"forty": 40}) if e.rule.startswith("robots_view")]



def test_the_command_line_summary_lists_the_robots_and_designs_of_the_config(tmp_path, monkeypatch, capsys):
    """`python -m fastcdpr.workflow.work_estimate` estimates what the workflow's pre-run check
    estimates: the robots and designs whose files load (a user's design file in the working
    folder included), and leaves out an entry whose file does not load."""
    import shutil
    from pathlib import Path

    import yaml

    from fastcdpr.core.api import shipped_design

    root = Path(__file__).resolve().parents[1]
    shutil.copy(shipped_design("cogiro_pareto"), tmp_path / "mine.yaml")
    (tmp_path / "robots").mkdir()
    shutil.copy(root / "robots" / "cogiro.yaml", tmp_path / "robots" / "cogiro.yaml")
    grid = {"x_m": [-1.0, 1.0, 3], "y_m": [-1.0, 1.0, 3], "z_m": [1.0, 2.0, 2]}
    robot = {"file": "robots/cogiro.yaml", "grid": grid, "orientation_deg": [0.0, 0.0, 0.0],
             "tension_method": "closed_form", "ea_N": 2.0e5, "moment_ratio_m": 0.1}
    config = {"robots": {"mine": robot, "missing": {**robot, "file": "robots/none.yaml"}},
              "designs": {"own": {"file": "mine.yaml"}, "gone": {"file": "none.yaml"}}}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(config))
    monkeypatch.chdir(tmp_path)
    assert we.main(["c.yaml"]) == 0
    rules = [line.split()[0:2] for line in capsys.readouterr().out.splitlines()[1:]]
    assert ["robots_analysis", "(mine)"] in rules and ["design_restarts", "(own)"] in rules
    assert ["design_step", "(own)"] in rules and ["design_gather", "(own)"] in rules
    assert not any(name in ("(missing)", "(gone)") for _, name in rules)
