"""The independent Slurm workflows of tests/test_slurm.py, started when the test session starts
(conftest's ``slurm_runs``, the runs that the selected tests name in their ``slurm_runs``
marker): most of a Slurm run is waiting for the executor plugin's status checks, and those
waits then overlap the other tests instead of adding to them."""

import shutil
import signal
import subprocess
import sys

from fastcdpr.workflow.catalogue import results_path as out
from tests.regression import ROOT, make_workdir

# A quick subset of the shipped config's rules: three Slurm jobs, and the local figure job of two of them.
TARGETS = [out("ufm_phimax"), out("figure", name="cdfp_fig06_planar_decomposition")]
SLURM_RULES = {"ufm_phimax", "cdfp_planar_example", "cdfp_planar_aux"}
TIMEOUT_S = 600  # a hang fails the test instead of the CI run

SOBOL = "ufm:\n  sobol: {enabled: true, base_samples_log2: 3}\nshards:\n  ufm_sobol_designs: 32\n"
SHARDED = """\
ufm:
  design_search: {azimuth_step_deg: 10.0, scan_step_deg: 4.0, tolerance_deg: 1.0e-2}
  optimize: {pso: {n_particles: 6, iterations: 4}, verify: {polish_max_evaluations: 10, check: {points_per_axis: 2}, edge_samples: 3}, restarts: 2}
  mass_scan: {mass_kg: [2500.0, 4500.0], step_kg: 500.0, workspace_step_deg: 5.0, mass_tolerance_kg: 50.0}
shards: {ufm_mass_scan_masses: %d, ufm_optimize_restarts: %d}
"""
SHARDED_TARGETS = [out("ufm_mass_scan"), out("ufm_optimum")]


def available() -> bool:
    """Whether Slurm's commands are installed and a controller answers."""
    return shutil.which("sbatch") is not None and subprocess.run(["scontrol", "ping"], capture_output=True).returncode == 0


def slurm_snakemake(workdir, *args, wait: bool = True, log=None):
    """snakemake through the Slurm profile, with the CI cluster's status settings (no slurmdbd);
    ``wait=False``: the started process, its output to the file ``log`` (else a pipe)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
           "--profile", str(ROOT / "workflow" / "profiles" / "slurm"), "--slurm-status-command", "squeue",
           "--slurm-init-seconds-before-status-checks", "2", "--latency-wait", "5", *args]
    if not wait:
        return subprocess.Popen(cmd, stdout=log or subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)


RUNS = {
    "first": TARGETS,
    "memory": [out("ufm_phimax"), "--set-resources", "ufm_phimax:mem_mb=40"],
    "sobol": ["--configfile", "{work}/small.yaml", "--", out("ufm_sobol")],
    "sharded": ["--configfile", "{work}/small.yaml", "--", *SHARDED_TARGETS],
}
OVERLAYS = {"sobol": SOBOL, "sharded": SHARDED % (3, 1)}


def start(names, tmp_path_factory) -> dict:
    """Start the runs ``names`` of :data:`RUNS` in fresh folders: {name: (workdir, process)},
    each run's output in its folder's ``slurm_run.log`` (a pipe left unread for minutes could
    fill and stall it). The cancel test starts its own run: it must see its job appear."""
    runs = {}
    for name in names:
        work = make_workdir(tmp_path_factory.mktemp(f"slurm_{name}"))
        if name in OVERLAYS:
            (work / "small.yaml").write_text(OVERLAYS[name])
        with open(work / "slurm_run.log", "w") as log:
            runs[name] = (work, slurm_snakemake(work, *(a.format(work=work) for a in RUNS[name]), wait=False, log=log))
    return runs


def finished(runs: dict, name: str) -> tuple:
    """(workdir, return code, output) of the started run ``name``, once it has ended."""
    work, proc = runs[name]
    proc.wait(timeout=TIMEOUT_S)
    return work, proc.returncode, (work / "slurm_run.log").read_text()


def stop(runs: dict) -> None:
    """End the runs still going as Ctrl-C would: Snakemake then cancels its Slurm jobs."""
    for _, proc in runs.values():
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
    for _, proc in runs.values():
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
