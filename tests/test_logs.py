"""What a step leaves for a user to read: its traceback and its usage in its log (fastcdpr.workflow.logs,
which every workflow script starts with), and files with the user's umask (fastcdpr.core.io)."""

import os
import stat
import subprocess
import sys
import textwrap

import pandas as pd
import pytest

from fastcdpr.core.io import atomic_path, write_parquet


def run_step(tmp_path, body: str) -> tuple[subprocess.CompletedProcess, str]:
    log = tmp_path / "step.log"
    code = textwrap.dedent(f"""
        from fastcdpr.workflow.logs import log_to
        log = log_to({str(log)!r})
        log.info("started")
    """) + textwrap.dedent(body)
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    return run, log.read_text()


def test_an_uncaught_exception_goes_to_the_log_and_to_stderr(tmp_path):
    run, log = run_step(tmp_path, """
        def deep():
            raise ValueError("the solver diverged at pose 17")
        deep()
    """)
    assert run.returncode == 1
    assert "started" in log and "CRITICAL the step failed:" in log
    assert "Traceback (most recent call last)" in log and "ValueError: the solver diverged at pose 17" in log
    assert "in deep" in log  # the whole traceback, not only the message
    assert "ValueError: the solver diverged at pose 17" in run.stderr  # Python's own report is kept


def test_a_refused_input_file_is_one_line_without_traceback_unless_asked(tmp_path):
    body = """
        from fastcdpr.core.telemetry.reader import TelemetryError
        raise TelemetryError("data/run.csv: bad values: column 'x_m': not a number at row 3 (line 5)")
    """
    run, log = run_step(tmp_path, body)
    assert run.returncode == 1
    assert "CRITICAL refused: data/run.csv: bad values: column 'x_m': not a number at row 3 (line 5)" in log
    assert "Traceback" not in log + run.stderr
    assert run.stderr.strip() == "refused: data/run.csv: bad values: column 'x_m': not a number at row 3 (line 5)"
    os.environ["FASTCDPR_TRACEBACK"] = "1"
    try:
        run, log = run_step(tmp_path, body)
    finally:
        del os.environ["FASTCDPR_TRACEBACK"]
    assert "Traceback (most recent call last)" in log and "TelemetryError" in run.stderr


def test_a_finished_step_logs_its_wall_time_cpu_and_peak_memory(tmp_path):
    run, log = run_step(tmp_path, "import numpy as np; np.ones(50_000_000).sum()\n")
    assert run.returncode == 0
    (line,) = [line for line in log.splitlines() if "peak memory" in line]
    assert "wall time" in line and "CPU time" in line
    assert int(line.split("(max RSS) ")[1].split(" MiB")[0]) > 350  # the 400 MB array


def test_logging_twice_installs_the_hooks_once(tmp_path):
    run, log = run_step(tmp_path, f"log_to({str(tmp_path / 'step.log')!r})\nraise RuntimeError('x')\n")
    assert log.count("the step failed") == 1 and log.count("Traceback") == 1


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_atomic_writes_follow_the_umask(tmp_path, umask, mode):
    old = os.umask(umask)
    try:
        write_parquet(pd.DataFrame({"x": [1.0]}), tmp_path / "a.parquet", {})
        with atomic_path(tmp_path / "b.md") as tmp:
            tmp.write_text("text")
    finally:
        os.umask(old)
    for name in ("a.parquet", "b.md"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == mode, name
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.parquet", "b.md"]  # no temporary left behind
