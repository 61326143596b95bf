"""The C heap of processes that run batched numpy work (glibc; elsewhere nothing changes).

glibc hands freed memory at the top of its heap back to the system once more than its trim
threshold is free, and serves blocks above its mmap threshold from fresh mappings; both
start at 128 KiB and adapt to the largest block freed so far. A batched kernel that
allocates and frees a few MiB of temporaries per call (a 1024-pose chunk of the UFM tension
solve holds about 2 MiB) can then grow and trim the heap on every call: two ``brk`` system
calls, and a page fault for every page it touches again. That cost 20-30 % of the UFM
tension kernel and of the disturbance jobs on the 2-core machine we measure on (issue 12).
Fixed thresholds of 16 and 32 MiB keep such memory in the process, at the price of up to
32 MiB more resident memory.
"""

import ctypes
import ctypes.util
import os

MMAP_THRESHOLD_BYTES = 16 * 2**20
TRIM_THRESHOLD_BYTES = 32 * 2**20
TUNABLES = f"glibc.malloc.mmap_threshold={MMAP_THRESHOLD_BYTES}:glibc.malloc.trim_threshold={TRIM_THRESHOLD_BYTES}"
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # mallopt's parameter numbers (malloc.h)


def keep_freed_memory(environ=os.environ) -> bool:
    """Fix glibc's thresholds in this process (``mallopt``) and, through ``GLIBC_TUNABLES`` in
    ``environ`` (unless it is set already), in the processes started from it, e.g. the
    workflow's jobs. Returns whether this process's allocator took them (False: not glibc)."""
    environ.setdefault("GLIBC_TUNABLES", TUNABLES)
    name = ctypes.util.find_library("c")
    try:
        mallopt = ctypes.CDLL(name).mallopt
    except (OSError, AttributeError, TypeError):
        return False
    return bool(mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)) and bool(mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES))
