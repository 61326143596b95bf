"""Progress of a long computation: a bar on a terminal, and a line in the log (the logger
``fastcdpr``, which a workflow step writes to its log file) every few steps."""

import logging
import sys
from collections.abc import Iterable, Iterator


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
