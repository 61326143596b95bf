"""The C heap of processes that run batched numpy work (glibc; elsewhere nothing changes).

glibc hands freed memory at the top of its heap back to the system once more than its trim
threshold is free, and serves blocks above its mmap threshold from fresh mappings; both
start at 128 KiB and adapt to the largest block freed so far. A batched kernel that
allocates and frees a few MiB of temporaries per call (a 4096-pose chunk of the UFM tension
solve holds about 6 MiB) can then grow and trim the heap on every call: two ``brk`` system
calls, and a page fault for every page it touches again. That cost 20-30 % of the UFM
tension kernel and of the disturbance jobs on the 2-core machine we measure on (issue 12).
Fixed thresholds of 16 and 32 MiB keep such memory in the process, at the price of up to
32 MiB more resident memory.
"""

import ctypes
import os

# glibc's environment variables for the two thresholds (bytes), and mallopt's parameter numbers
THRESHOLDS = {"MALLOC_MMAP_THRESHOLD_": (16 * 2**20, -3), "MALLOC_TRIM_THRESHOLD_": (32 * 2**20, -1)}


def keep_freed_memory(environ=os.environ) -> bool:
    """Fix glibc's thresholds in the processes started from this one (e.g. the workflow's
    jobs), through ``MALLOC_MMAP_THRESHOLD_`` and ``MALLOC_TRIM_THRESHOLD_`` in ``environ``
    (a value set there already is kept), and in this process (``mallopt``), with the values
    ``environ`` then holds. Returns whether this process's allocator took them (False: not glibc)."""
    for name, (default, _) in THRESHOLDS.items():
        environ.setdefault(name, str(default))
    try:
        mallopt = ctypes.CDLL(None).mallopt  # the C library already loaded
    except (OSError, AttributeError, TypeError):
        return False
    return all([mallopt(number, int(environ[name])) == 1 for name, (_, number) in THRESHOLDS.items()])
