"""Logging for workflow steps: a log file per step, progress lines, a bar when interactive.

Every workflow script starts with ``log_to(snakemake.log[0])``, so this is the one place
that decides what a step's log holds: its progress lines and warnings, the traceback of an
exception that ends the step (Snakemake's "check the log" then finds it there), and at exit
the step's wall time and peak memory (the numbers ``fastcdpr.workflow.work_estimate`` is checked
against).
"""

import atexit
import logging
import os
import resource
import sys
import time

from fastcdpr.core.refusals import FileRefused

_START = time.monotonic()
_installed = False


def peak_rss_mib() -> tuple[float, float]:
    """Peak resident memory (MiB) of this process and of its largest finished child process
    (worker pools); Linux reports ru_maxrss in KiB."""
    scale = 1 / 1024 if sys.platform != "darwin" else 1 / 1024**2
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * scale
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * scale
    return own, children


def _log_uncaught(exc_type, exc, tb, previous=sys.excepthook) -> None:
    """sys.excepthook: the traceback goes to the step's log, then to stderr as usual; a refused
    input file (:class:`fastcdpr.core.refusals.FileRefused`) is one line in both, without traceback
    unless ``FASTCDPR_TRACEBACK`` is set."""
    if issubclass(exc_type, FileRefused) and not os.environ.get("FASTCDPR_TRACEBACK"):
        logging.getLogger("fastcdpr").critical("refused: %s", exc)
        for handler in logging.getLogger().handlers:
            handler.flush()
        print(f"refused: {exc}", file=sys.stderr)
        return
    if not issubclass(exc_type, KeyboardInterrupt):
        logging.getLogger("fastcdpr").critical("the step failed:", exc_info=(exc_type, exc, tb))
        for handler in logging.getLogger().handlers:
            handler.flush()
    previous(exc_type, exc, tb)


def cpu_seconds() -> float:
    """CPU time (user + system) of this process and its finished children, s."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def _log_usage() -> None:
    own, children = peak_rss_mib()
    extra = f", largest child process {children:.0f} MiB" if children > 0 else ""
    logging.getLogger("fastcdpr").info(
        "wall time %.1f s, CPU time %.1f s, peak memory (max RSS) %.0f MiB%s",
        time.monotonic() - _START, cpu_seconds(), own, extra,
    )


def log_to(path) -> logging.Logger:
    """Send this process's log records (and warnings) to ``path``, and to the terminal when
    stderr is one; an uncaught exception's traceback is logged there too (before Python
    prints it to stderr), and the wall time and peak memory at exit. Returns the
    ``fastcdpr`` logger."""
    global _installed
    handlers: list[logging.Handler] = [logging.FileHandler(path, mode="w")]
    if sys.stderr.isatty():
        handlers.append(logging.StreamHandler())
    logging.basicConfig(
        level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s", handlers=handlers, force=True
    )
    logging.captureWarnings(True)
    if not _installed:  # once per process, however often log_to is called
        sys.excepthook = _log_uncaught
        atexit.register(_log_usage)  # runs before logging's own atexit shutdown (registered earlier)
        _installed = True
    return logging.getLogger("fastcdpr")
