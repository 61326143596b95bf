"""The aas_telemetry rules in scratch folders started from the session's full run: planned by
`rule all`, switched to a user's telemetry file by one config key, bad telemetry stopping the
comparison with the column named and nothing half-written, and a seed edit rerunning exactly
the dependent rules."""

import shutil

import numpy as np
import pandas as pd
import pytest
import yaml

from fastcdpr.workflow.catalogue import results_path as out
from tests.regression import make_workdir, planned_jobs, snakemake

pytestmark = pytest.mark.workflow

FIGURES = [out("figure", name=f"aas_telemetry_{f}") for f in ("fig12_model_attitude", "fig13_measured_attitude", "fig14_fitted_mass_centre")]
RULES = {"aas_telemetry_synthetic", "aas_telemetry_compare", "aas_telemetry_figures"}


def set_key(work, keys, value):
    cfg = work / "config" / "config.yaml"
    config = yaml.safe_load(cfg.read_text())
    node = config
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    cfg.write_text(yaml.safe_dump(config, sort_keys=False))


@pytest.fixture(scope="module")
def telemetry_run(full_run):
    """A finished telemetry run: the session's full run (`rule all` runs the telemetry rules);
    the tests copy from it and never change it."""
    return full_run


def test_rule_all_plans_the_telemetry_rules(shipped_dry_run):
    assert RULES <= planned_jobs(shipped_dry_run).keys()


def test_seed_edit_reruns_exactly_the_dependent_rules(telemetry_run, tmp_path):
    work = make_workdir(tmp_path)
    shutil.copytree(telemetry_run / "results", work / "results")
    shutil.copytree(telemetry_run / ".snakemake", work / ".snakemake")
    set_key(work, ("aas_telemetry", "synthetic", "seed"), 15)
    jobs = planned_jobs(snakemake(work, "-n", *FIGURES).stdout)
    assert set(jobs) == RULES, jobs


def test_user_telemetry_file_replaces_the_synthetic_one(telemetry_run, tmp_path):
    work = make_workdir(tmp_path)
    shutil.copytree(telemetry_run / "results" / "aas", work / "results" / "aas")
    frame = pd.read_parquet(telemetry_run / "results" / "aas_telemetry" / "synthetic_telemetry.parquet")
    (work / "data").mkdir()
    frame.to_csv(work / "data" / "run.csv", index=False)
    set_key(work, ("aas_telemetry", "telemetry_file"), "data/run.csv")
    run = snakemake(work, "-c1", "-F", "aas_telemetry_compare", "--allowed-rules", "aas_telemetry_compare")
    jobs = planned_jobs(run.stdout + run.stderr)
    assert "aas_telemetry_synthetic" not in jobs
    ours = pd.read_parquet(work / "results" / "aas_telemetry" / "mass_centre.parquet")
    synthetic = pd.read_parquet(telemetry_run / "results" / "aas_telemetry" / "mass_centre.parquet")
    assert np.allclose(ours["estimate_m"], synthetic["estimate_m"], rtol=1e-9)  # same data, CSV round trip
    assert ours["true_m"].isna().all()  # a user's file has no known truth


def test_bad_user_telemetry_stops_with_the_column_named(telemetry_run, tmp_path):
    work = make_workdir(tmp_path)
    shutil.copytree(telemetry_run / "results" / "aas", work / "results" / "aas")
    frame = pd.read_parquet(telemetry_run / "results" / "aas_telemetry" / "synthetic_telemetry.parquet")
    frame.loc[17, "force_5_kN"] = np.nan
    (work / "data").mkdir()
    frame.to_parquet(work / "data" / "run.parquet")
    set_key(work, ("aas_telemetry", "telemetry_file"), "data/run.parquet")
    run = snakemake(work, "-c1", "aas_telemetry_compare", "--allowed-rules", "aas_telemetry_compare", check=False)
    assert run.returncode != 0
    log = (work / "results" / "logs" / "aas_telemetry_compare.log").read_text() + run.stderr + run.stdout
    assert "'force_5_kN': NaN or infinite sample at row 17" in log
    job_log = (work / "results" / "logs" / "aas_telemetry_compare.log").read_text()
    assert "refused: data/run.parquet: bad values:" in job_log and "Traceback" not in job_log  # one line
    assert not (work / "results" / "aas_telemetry").exists() or not any((work / "results" / "aas_telemetry").glob("*.parquet"))


def test_missing_user_telemetry_file_stops_before_any_job(tmp_path):
    work = make_workdir(tmp_path)
    set_key(work, ("aas_telemetry", "telemetry_file"), "data/none.csv")
    run = snakemake(work, "-c1", check=False)
    assert run.returncode != 0 and "aas_telemetry.telemetry_file" in run.stdout + run.stderr
    assert not (work / "results").exists()
