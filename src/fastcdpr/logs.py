"""Logging for workflow steps: a log file per step, progress lines, a bar when interactive."""

import logging
import sys
from collections.abc import Iterable, Iterator


def log_to(path) -> logging.Logger:
    """Send this process's log records (and warnings) to ``path``, and to the terminal when
    stderr is one; returns the ``fastcdpr`` logger."""
    handlers: list[logging.Handler] = [logging.FileHandler(path, mode="w")]
    if sys.stderr.isatty():
        handlers.append(logging.StreamHandler())
    logging.basicConfig(
        level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s", handlers=handlers, force=True
    )
    logging.captureWarnings(True)
    return logging.getLogger("fastcdpr")


def progress(items: Iterable, label: str, total: int | None = None, every: int = 10) -> Iterator:
    """Yield ``items``, showing a progress bar on a terminal and logging every ``every``-th step."""
    items = list(items) if total is None else items
    total = len(items) if total is None else total
    log = logging.getLogger("fastcdpr")
    if sys.stderr.isatty():
        from tqdm import tqdm

        items = tqdm(items, desc=label, total=total, leave=False)
    for k, item in enumerate(items, start=1):
        yield item
        if k % every == 0 or k == total:
            log.info("%s: %d/%d", label, k, total)
