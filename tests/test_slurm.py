"""The workflow on a real Slurm (the one-node cluster of .ci/slurm-up) through
workflow/profiles/slurm: outputs equal to a local run (tests/baseline/), jobs really submitted,
a job over its memory and a cancelled job fail the workflow clearly, and a rerun resumes."""

import os
import re
import shutil
import subprocess
import sys
import time

import pandas as pd
import pytest

from tests.regression import BASELINE, ROOT, compare_frames, make_workdir, planned_jobs

pytestmark = pytest.mark.slurm

if shutil.which("sbatch") is None or subprocess.run(["scontrol", "ping"], capture_output=True).returncode != 0:
    # CI starts the cluster (.ci/run calls .ci/slurm-up): there a missing Slurm is a failure
    if os.environ.get("CI") == "true":
        raise RuntimeError("no running Slurm: .ci/run must call .ci/slurm-up before the tests")
    pytest.skip("no running Slurm (start one with `bash .ci/slurm-up`)", allow_module_level=True)

# A quick subset of the shipped config's rules: three Slurm jobs, and the local figure job of two of them.
TARGETS = ["results/ufm/phimax_preliminary.parquet", "results/figures/cdfp_fig06_planar_decomposition.png"]
SLURM_RULES = {"ufm_phimax", "cdfp_planar_example", "cdfp_planar_aux"}
TIMEOUT_S = 600  # a hang fails the test instead of the CI run


def slurm_snakemake(workdir, *args, wait: bool = True):
    """snakemake through the Slurm profile, with the CI cluster's status settings (no slurmdbd)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
           "--profile", str(ROOT / "workflow" / "profiles" / "slurm"), "--slurm-status-command", "squeue",
           "--slurm-init-seconds-before-status-checks", "2", "--latency-wait", "5", *args]
    if not wait:
        return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)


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


SOBOL = "ufm:\n  sobol: {enabled: true, base_samples_log2: 3}\nshards:\n  ufm_sobol_designs: 32\n"
SHARDED = """\
ufm:
  design_search: {azimuth_step_deg: 10.0, scan_step_deg: 4.0, tolerance_deg: 1.0e-2}
  optimize: {pso: {n_particles: 6, iterations: 4}, verify: {polish_max_evaluations: 10, edge_samples: 3}, restarts: 2}
  mass_scan: {mass_kg: [2500.0, 4500.0], step_kg: 500.0, workspace_step_deg: 5.0, mass_tolerance_kg: 50.0}
shards: {ufm_mass_scan_masses: %d, ufm_optimize_restarts: %d}
"""
SHARDED_TARGETS = ["results/ufm/mass_scan.parquet", "results/ufm/optimum.parquet"]


@pytest.fixture(scope="module")
def started(tmp_path_factory):
    """The module's independent Slurm workflows, started together: most of a Slurm test is
    waiting for the plugin's status checks, and the waits overlap. {name: (workdir, process)};
    the cancel test starts its own run (it must see its job appear)."""
    runs = {}

    def start(name, *args, overlay=None):
        work = make_workdir(tmp_path_factory.mktemp(name))
        if overlay is not None:
            (work / "small.yaml").write_text(overlay)
            args = ("--configfile", str(work / "small.yaml"), "--", *args)
        runs[name] = (work, slurm_snakemake(work, *args, wait=False))

    start("first", *TARGETS)
    start("memory", "results/ufm/phimax_preliminary.parquet", "--set-resources", "ufm_phimax:mem_mb=40")
    start("sobol", "results/ufm/sobol.parquet", overlay=SOBOL)
    start("sharded", *SHARDED_TARGETS, overlay=SHARDED % (3, 1))
    yield runs
    for _, proc in runs.values():
        if proc.poll() is None:
            proc.kill()


def finished(started, name) -> tuple:
    """(workdir, return code, output) of the started run ``name``, once it has ended."""
    work, proc = started[name]
    output, _ = proc.communicate(timeout=TIMEOUT_S)
    return work, proc.returncode, output


@pytest.fixture(scope="module")
def slurm_run(started):
    work, code, output = finished(started, "first")
    assert code == 0, output[-5000:]
    return work, output


def test_jobs_went_through_slurm(slurm_run):
    _, output = slurm_run
    ids = submitted(output)
    assert sorted(rule for rule, _ in ids) == sorted(SLURM_RULES), output[-3000:]
    for _, job in ids:
        assert slurm_state(job) == "COMPLETED"  # kept visible by MinJobAge


def test_outputs_equal_a_local_run(slurm_run):
    from matplotlib.testing.compare import compare_images

    from fastcdpr.io import read_parquet
    from tests.regression import FIGURE_RMS

    work, _ = slurm_run
    for rel in ("ufm/phimax_preliminary.parquet", "cdfp/planar_example.parquet", "cdfp/planar_aux.parquet"):
        assert not compare_frames(read_parquet(work / "results" / rel)[0], read_parquet(BASELINE / rel)[0]), rel
    for name in ("cdfp_fig06_planar_decomposition.png", "cdfp_fig07_planar_hyperplanes.png", "cdfp_fig08_planar_aux.png"):
        assert compare_images(str(BASELINE / "figures" / name), str(work / "results" / "figures" / name), tol=FIGURE_RMS) is None


def test_job_over_its_memory_fails_with_its_log(started):
    work, code, output = finished(started, "memory")
    assert code != 0
    assert "Error in rule ufm_phimax" in output, output[-3000:]
    logs = list((work / ".snakemake" / "slurm_logs" / "rule_ufm_phimax").glob("*.log"))
    assert logs, "the failed job's Slurm log was not kept"
    assert re.search(r"memory|oom", logs[0].read_text(), re.I), logs[0].read_text()[-2000:]
    assert not (work / "results" / "ufm" / "phimax_preliminary.parquet").exists()


def test_cancelled_job_fails_the_workflow_and_a_rerun_resumes(started, tmp_path):
    for other in ("first", "memory"):  # the started runs that submit ufm_phimax jobs are over: the victim is ours
        finished(started, other)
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


def test_sobol_study_at_reduced_size(started):
    """The cluster-sized study (off by default) at 2^3 base samples in two Slurm jobs."""
    import numpy as np

    from fastcdpr.io import read_parquet
    from fastcdpr.studies.ufm_sobol import saltelli_designs

    work, code, output = finished(started, "sobol")
    assert code == 0, output[-5000:]
    assert [rule for rule, _ in submitted(output)] == ["ufm_sobol_shard"] * 2, output[-3000:]
    designs = read_parquet(work / "results" / "ufm" / "sobol_designs.parquet")[0]
    ufm = read_config(work)["ufm"]
    names = ufm["sobol"]["parameters"]
    expected = saltelli_designs(names, ufm["bounds"], 3, ufm["sobol"]["seed"])
    np.testing.assert_array_equal(designs[names].to_numpy(), expected[names].to_numpy())  # every row once, in order
    indices = read_parquet(work / "results" / "ufm" / "sobol.parquet")[0]
    assert len(indices) == 2 * len(names) and indices["total"].notna().all() and (indices["samples"] == 8).all()


SHARDED_TABLES = ["ufm/mass_scan", "ufm/mass_in_bounds", "ufm/mass_matches", "ufm/optimum", "ufm/optimization_history"]


def test_mass_scan_and_pso_restarts_in_slurm_shards_equal_one_job(started, tmp_path):
    """The mass scan in two mass blocks and the design search in two PSO restarts, each shard a
    Slurm job, gather to the tables of one job per study (a local run with whole shards)."""
    from fastcdpr.io import read_parquet
    from tests.regression import snakemake

    whole = make_workdir(tmp_path / "whole")
    (whole / "small.yaml").write_text(SHARDED % (100, 2))
    snakemake(whole, "-c2", "--configfile", str(whole / "small.yaml"), "--", *SHARDED_TARGETS)
    sharded, code, output = finished(started, "sharded")
    assert code == 0, output[-5000:]
    rules = [rule for rule, _ in submitted(output)]
    assert rules.count("ufm_mass_scan_shard") == 2 and rules.count("ufm_optimize_restarts") == 2, rules
    for rel in SHARDED_TABLES:
        ours, one = (read_parquet(w / "results" / f"{rel}.parquet")[0] for w in (sharded, whole))
        pd.testing.assert_frame_equal(ours, one, check_exact=True, obj=rel)
