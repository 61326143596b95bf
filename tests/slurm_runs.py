"""The independent Slurm workflows of tests/test_slurm.py, started when the test session starts
(conftest's ``slurm_runs``): most of a Slurm run is waiting for the executor plugin's status
checks, and those waits then overlap the other tests instead of adding to them."""

import shutil
import subprocess
import sys

from tests.regression import ROOT, make_workdir

# A quick subset of the shipped config's rules: three Slurm jobs, and the local figure job of two of them.
TARGETS = ["results/ufm/phimax_preliminary.parquet", "results/figures/cdfp_fig06_planar_decomposition.png"]
SLURM_RULES = {"ufm_phimax", "cdfp_planar_example", "cdfp_planar_aux"}
TIMEOUT_S = 600  # a hang fails the test instead of the CI run

SOBOL = "ufm:\n  sobol: {enabled: true, base_samples_log2: 3}\nshards:\n  ufm_sobol_designs: 32\n"
SHARDED = """\
ufm:
  design_search: {azimuth_step_deg: 10.0, scan_step_deg: 4.0, tolerance_deg: 1.0e-2}
  optimize: {pso: {n_particles: 6, iterations: 4}, verify: {polish_max_evaluations: 10, edge_samples: 3}, restarts: 2}
  mass_scan: {mass_kg: [2500.0, 4500.0], step_kg: 500.0, workspace_step_deg: 5.0, mass_tolerance_kg: 50.0}
shards: {ufm_mass_scan_masses: %d, ufm_optimize_restarts: %d}
"""
SHARDED_TARGETS = ["results/ufm/mass_scan.parquet", "results/ufm/optimum.parquet"]


def available() -> bool:
    """Whether Slurm's commands are installed and a controller answers."""
    return shutil.which("sbatch") is not None and subprocess.run(["scontrol", "ping"], capture_output=True).returncode == 0


def slurm_snakemake(workdir, *args, wait: bool = True):
    """snakemake through the Slurm profile, with the CI cluster's status settings (no slurmdbd)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
           "--profile", str(ROOT / "workflow" / "profiles" / "slurm"), "--slurm-status-command", "squeue",
           "--slurm-init-seconds-before-status-checks", "2", "--latency-wait", "5", *args]
    if not wait:
        return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)


def start_all(tmp_path_factory) -> dict:
    """Start the test module's independent runs: {name: (workdir, process)} (the cancel test
    starts its own run: it must see its job appear)."""
    runs = {}

    def start(name, *args, overlay=None):
        work = make_workdir(tmp_path_factory.mktemp(f"slurm_{name}"))
        if overlay is not None:
            (work / "small.yaml").write_text(overlay)
            args = ("--configfile", str(work / "small.yaml"), "--", *args)
        runs[name] = (work, slurm_snakemake(work, *args, wait=False))

    start("first", *TARGETS)
    start("memory", "results/ufm/phimax_preliminary.parquet", "--set-resources", "ufm_phimax:mem_mb=40")
    start("sobol", "results/ufm/sobol.parquet", overlay=SOBOL)
    start("sharded", *SHARDED_TARGETS, overlay=SHARDED % (3, 1))
    return runs


def finished(runs: dict, name: str) -> tuple:
    """(workdir, return code, output) of the started run ``name``, once it has ended."""
    work, proc = runs[name]
    output, _ = proc.communicate(timeout=TIMEOUT_S)
    return work, proc.returncode, output


def stop_all(runs: dict) -> None:
    for _, proc in runs.values():
        if proc.poll() is None:
            proc.kill()
