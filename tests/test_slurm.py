"""The workflow on a real Slurm (the one-node cluster of .ci/slurm-up) through
workflow/profiles/slurm: outputs equal to a local run (tests/baseline/), jobs really submitted,
a job over its memory and a cancelled job fail the workflow clearly, and a rerun resumes."""

import os
import re
import subprocess
import time

import pandas as pd
import pytest

from fastcdpr.workflow.catalogue import OUTPUTS, results_path
from tests.regression import BASELINE, compare_frames, make_workdir, planned_jobs
from tests.slurm_runs import (SHARDED, SHARDED_TARGETS, SLURM_RULES, TARGETS, TIMEOUT_S, available, finished,
                              slurm_snakemake)

pytestmark = pytest.mark.slurm

if not available():
    # CI starts the cluster (.ci/run calls .ci/slurm-up): there a missing Slurm is a failure
    if os.environ.get("CI") == "true":
        raise RuntimeError("no running Slurm: .ci/run must call .ci/slurm-up before the tests")
    pytest.skip("no running Slurm (start one with `bash .ci/slurm-up`)", allow_module_level=True)


def submitted(output: str) -> list[tuple[str, str]]:
    """(rule, Slurm job id) of every submission, from the plugin's 'submitted with SLURM jobid' lines."""
    ids = re.findall(r"Job \d+ has been submitted with SLURM jobid (\d+) \(log: .*?/rule_(\w+?)/", output)
    return sorted((rule, job) for job, rule in ids)


def read_config(work):
    import yaml

    return yaml.safe_load((work / "config" / "config.yaml").read_text())


def slurm_state(job_id: str) -> str:
    out = subprocess.run(["squeue", "-h", "--states=all", "-j", job_id, "-o", "%T"], capture_output=True, text=True)
    return out.stdout.strip()


@pytest.fixture(scope="module")
def slurm_run(slurm_runs):
    work, code, output = finished(slurm_runs, "first")
    assert code == 0, output[-5000:]
    return work, output


@pytest.mark.slurm_runs("first")
def test_jobs_went_through_slurm(slurm_run):
    _, output = slurm_run
    ids = submitted(output)
    assert sorted(rule for rule, _ in ids) == sorted(SLURM_RULES), output[-3000:]
    for _, job in ids:
        assert slurm_state(job) == "COMPLETED"  # kept visible by MinJobAge


@pytest.mark.slurm_runs("first")
def test_outputs_equal_a_local_run(slurm_run):
    """Tables equal the baseline's to their tolerances; figures made, and compared through the
    tables they are drawn from (tests/regression.py)."""
    from fastcdpr.core.io import read_parquet
    from fastcdpr.workflow.figures import input_paths

    work, _ = slurm_run
    figures = ("cdfp_fig06_planar_decomposition", "cdfp_fig07_planar_hyperplanes", "cdfp_fig08_planar_aux")
    assert all((work / "results" / "figures" / f"{name}.png").is_file() for name in figures)
    drawn_from = {p.removeprefix("results/") for p in input_paths(figures) if p.endswith(".parquet")}
    for rel in sorted(drawn_from | {OUTPUTS["ufm_phimax"].path}):
        assert not compare_frames(read_parquet(work / "results" / rel)[0], read_parquet(BASELINE / rel)[0], rel), rel


@pytest.mark.slurm_runs("memory")
def test_job_over_its_memory_fails_with_its_log(slurm_runs):
    work, code, output = finished(slurm_runs, "memory")
    assert code != 0
    assert "Error in rule ufm_phimax" in output, output[-3000:]
    logs = list((work / ".snakemake" / "slurm_logs" / "rule_ufm_phimax").glob("*.log"))
    assert logs, "the failed job's Slurm log was not kept"
    assert re.search(r"memory|oom", logs[0].read_text(), re.I), logs[0].read_text()[-2000:]
    assert not (work / "results" / "ufm" / "phimax_preliminary.parquet").exists()


@pytest.mark.slurm_runs("first", "memory")
def test_cancelled_job_fails_the_workflow_and_a_rerun_resumes(slurm_runs, tmp_path):
    for other in ("first", "memory"):  # the started runs that submit ufm_phimax jobs are over: the victim is ours
        finished(slurm_runs, other)
    work = make_workdir(tmp_path)
    proc = slurm_snakemake(work, "--keep-going", *TARGETS, wait=False)
    deadline = time.monotonic() + TIMEOUT_S
    victim = None
    while victim is None and time.monotonic() < deadline and proc.poll() is None:
        # cancel on first sight (pending or running): a quiet machine finishes the job in seconds
        out = subprocess.run(["squeue", "-h", "-o", "%i %k"], capture_output=True, text=True).stdout
        victim = next((line.split()[0] for line in out.splitlines() if line.endswith("rule_ufm_phimax")), None)
        time.sleep(0.2)
    assert victim, "the ufm_phimax job was never submitted"
    subprocess.run(["scancel", victim], check=True)
    output, _ = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode != 0
    assert "Error in rule ufm_phimax" in output, output[-3000:]
    assert not (work / "results" / "ufm" / "phimax_preliminary.parquet").exists()
    assert (work / "results" / "cdfp" / "planar_example.parquet").exists()  # --keep-going: the other job finished

    rerun = slurm_snakemake(work, *TARGETS)
    assert rerun.returncode == 0, rerun.stdout[-3000:] + rerun.stderr[-5000:]
    assert set(planned_jobs(rerun.stdout + rerun.stderr)) == {"ufm_phimax"}, rerun.stdout[-3000:]


@pytest.mark.slurm_runs("sobol")
def test_sobol_study_at_reduced_size(slurm_runs):
    """The cluster-sized study (off by default) at 2^3 base samples in two Slurm jobs."""
    import numpy as np

    from fastcdpr.core.io import read_parquet
    from fastcdpr.papers.ufm.sobol import saltelli_designs

    work, code, output = finished(slurm_runs, "sobol")
    assert code == 0, output[-5000:]
    assert [rule for rule, _ in submitted(output)] == ["ufm_sobol_shard"] * 2, output[-3000:]
    designs = read_parquet(work / "results" / "ufm" / "sobol_designs.parquet")[0]
    ufm = read_config(work)["ufm"]
    names = ufm["sobol"]["parameters"]
    expected = saltelli_designs(names, ufm["bounds"], 3, ufm["sobol"]["seed"])
    np.testing.assert_array_equal(designs[names].to_numpy(), expected[names].to_numpy())  # every row once, in order
    indices = read_parquet(work / "results" / "ufm" / "sobol.parquet")[0]
    assert len(indices) == 2 * len(names) and indices["total"].notna().all() and (indices["samples"] == 8).all()


SHARDED_TABLES = ["ufm_mass_scan", "ufm_mass_in_bounds", "ufm_mass_matches", "ufm_optimum", "ufm_optimization_history"]


@pytest.mark.slurm_runs("sharded")
def test_mass_scan_and_pso_restarts_in_slurm_shards_equal_one_job(slurm_runs, tmp_path):
    """The mass scan in two mass blocks and the design search in two PSO restarts, each shard a
    Slurm job, gather to the tables of one job per study (a local run with whole shards)."""
    from fastcdpr.core.io import read_parquet
    from tests.regression import snakemake

    whole = make_workdir(tmp_path / "whole")
    (whole / "small.yaml").write_text(SHARDED % (100, 2))
    snakemake(whole, "-c2", "--configfile", str(whole / "small.yaml"), "--", *SHARDED_TARGETS)
    sharded, code, output = finished(slurm_runs, "sharded")
    assert code == 0, output[-5000:]
    rules = [rule for rule, _ in submitted(output)]
    assert rules.count("ufm_mass_scan_shard") == 2 and rules.count("ufm_optimize_restarts") == 2, rules
    for rel in SHARDED_TABLES:
        ours, one = (read_parquet(w / results_path(rel))[0] for w in (sharded, whole))
        pd.testing.assert_frame_equal(ours, one, check_exact=True, obj=rel)
