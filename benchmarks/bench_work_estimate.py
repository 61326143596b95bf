"""The work estimates (fastcdpr.workflow.work_estimate) against real runs: each case reruns one rule with
an overlay in a scratch copy of a finished run and compares the peak memory and CPU time that
its log ends with (fastcdpr.workflow.logs) with the estimate. Not a test (minutes); rerun after changing
the library or the estimator, and refit the constants of fastcdpr/workflow/work_estimate.py if a ratio
leaves [0.5, 2].

    .venv/bin/snakemake -c2 -d /tmp/full        # once: a finished run whose results are the inputs
    .venv/bin/python benchmarks/bench_work_estimate.py /tmp/full
"""

import copy
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from fastcdpr.workflow import work_estimate as we
from fastcdpr.workflow.config_files import read_config_file

ROOT = Path(__file__).resolve().parents[1]
CASES = [  # (rule, overlay): the shipped config and enlarged ones, every rule family
    ("ufm_phimax", {}),
    ("ufm_phimax", {"ufm": {"phimax": {"azimuth_step_deg": 0.05}}}),
    ("ufm_sensitivity", {"ufm": {"design_search": {"scan_step_deg": 0.02}, "sensitivity": {"n_values": 3, "parameters": ["r"]}}}),
    ("ufm_optimize", {}),
    ("ufm_tension_grid", {"ufm": {"tension_grid": {"theta_step_deg": 0.25, "phi_step_deg": 0.25}}}),
    ("ufm_mass_scan", {"ufm": {"mass_scan": {"workspace_step_deg": 0.1}}}),
    ("ufm_disturbance_tilt", {"ufm": {"disturbance": {"wrenches": 1500, "tilts_deg": [30.0]}}}),
    ("aas_tables", {"aas": {"trajectories": {"nodes": 1001}}}),
    ("aas_linearity", {"aas": {"linearity": {"azimuth_step_deg": 2.5, "s0_samples": 301}}}),
    ("cdfp_margins", {"cdfp": {"maps": {"theta_step_deg": 0.5, "zenith_step_deg": 0.5}}}),
    ("cdfp_geometry_fit", {}),
    ("cdfp_aux_margins", {"cdfp": {"maps": {"theta_step_deg": 0.5}}}),
    ("cdfp_rotation_sweep", {"cdfp": {"sweep": {"dt_s": 0.2}}}),
    ("cdfp_wind", {"cdfp": {"wind": {"duration_s": 36000.0}}}),
    ("cdfp_wind_ensemble", {"cdfp": {"wind": {"ensemble_seeds": 50, "duration_s": 7200.0}}}),
]
LOGS = {"ufm_disturbance_tilt": "ufm_disturbance_phi30.log"}
USAGE = re.compile(r"CPU time ([\d.]+) s, peak memory \(max RSS\) (\d+) MiB")


def measure(full: Path, rule: str, overlay: dict) -> tuple[float, float] | None:
    """(peak MiB, CPU s) of ``rule`` rerun with ``overlay`` on a copy of the finished run ``full``."""
    work = Path(tempfile.mkdtemp(prefix=f"bench_{rule}_"))
    try:
        shutil.copytree(ROOT / "config", work / "config")
        subprocess.run(["cp", "-al", str(full / "results"), str(work / "results")], check=True)  # inputs, linked
        shutil.rmtree(work / "results" / "logs")  # logs are rewritten in place: copy, never link
        shutil.copytree(full / "results" / "logs", work / "results" / "logs")
        shutil.copytree(full / ".snakemake", work / ".snakemake", symlinks=True)
        (work / "overlay.yaml").write_text(yaml.safe_dump(overlay))
        run = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(work), "-c1",
                              "--forcerun", rule, "--allowed-rules", rule, "--until", rule,
                              "--configfile", str(work / "overlay.yaml")], capture_output=True, text=True)
        if run.returncode:
            print(run.stderr[-2000:], file=sys.stderr)
            return None
        m = USAGE.findall((work / "results" / "logs" / LOGS.get(rule, f"{rule}.log")).read_text())
        return (float(m[-1][1]), float(m[-1][0])) if m else None
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main(full: str) -> None:
    base = read_config_file(ROOT / "config" / "config.yaml").data
    print(f"{'rule':24s} {'overlay':60s} {'MiB':>6s} {'est':>6s} {'ratio':>5s} {'CPU s':>7s} {'est':>7s} {'ratio':>5s}")
    for rule, overlay in CASES:
        got = measure(Path(full), rule, overlay)
        if got is None:
            print(f"{rule:24s} failed")
            continue
        config = copy.deepcopy(base)
        we.merge_config(config, overlay)
        (est,) = [e for e in we.estimates(config) if e.rule == rule]
        mem, cpu = est.memory_bytes / we.MIB, est.seconds
        print(f"{rule:24s} {str(overlay)[:60]:60s} {got[0]:6.0f} {mem:6.0f} {mem / got[0]:5.2f} {got[1]:7.1f} {cpu:7.1f} "
              f"{cpu / got[1]:5.2f}")


if __name__ == "__main__":
    main(sys.argv[1])
