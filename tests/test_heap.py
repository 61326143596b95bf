"""fastcdpr.workflow.heap: freed heap memory stays in the process (glibc), in-process and in children."""

import os
import platform
import subprocess
import sys

import pytest

from fastcdpr.workflow.heap import THRESHOLDS, keep_freed_memory

glibc = pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="glibc's allocator only")

# Allocates 40 blocks of 256 KiB (10 MiB), frees them and prints how much of that the
# process still holds (resident MiB before the free minus after).
CHILD = """
import os
{setup}
def resident_mib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
blocks = [bytearray(b"x" * 2**18) for _ in range(40)]
before = resident_mib()
del blocks
print(before - resident_mib())
"""


def _released_mib(setup: str, environ: dict) -> float:
    run = subprocess.run([sys.executable, "-c", CHILD.format(setup=setup)], env=environ,
                         capture_output=True, text=True, check=True)
    return float(run.stdout)


def _environ_without_tunables() -> dict:
    return {k: v for k, v in os.environ.items() if k not in THRESHOLDS}


def test_sets_the_thresholds_for_children_unless_set():
    environ = {}
    keep_freed_memory(environ)
    assert environ == {"MALLOC_MMAP_THRESHOLD_": str(16 * 2**20), "MALLOC_TRIM_THRESHOLD_": str(32 * 2**20)}
    mine = {"MALLOC_TRIM_THRESHOLD_": "1048576", "GLIBC_TUNABLES": "glibc.malloc.arena_max=2"}
    keep_freed_memory(mine)
    assert mine == {"MALLOC_TRIM_THRESHOLD_": "1048576", "GLIBC_TUNABLES": "glibc.malloc.arena_max=2",
                    "MALLOC_MMAP_THRESHOLD_": str(16 * 2**20)}


@glibc
def test_glibc_hands_freed_blocks_back_by_default():
    assert _released_mib("", _environ_without_tunables()) > 8.0


@glibc
def test_the_process_keeps_them_after_the_call():
    setup = "from fastcdpr.workflow.heap import keep_freed_memory\nassert keep_freed_memory({})"
    assert _released_mib(setup, _environ_without_tunables()) < 2.0


@glibc
def test_children_keep_them_through_the_environment():
    environ = _environ_without_tunables()
    keep_freed_memory(environ)
    assert _released_mib("", environ) < 2.0
    environ["GLIBC_TUNABLES"] = "glibc.malloc.arena_max=2"  # a user's own tunables leave them in force
    assert _released_mib("", environ) < 2.0


@glibc
def test_a_users_own_threshold_is_kept_in_the_process_too():
    setup = ("from fastcdpr.workflow.heap import keep_freed_memory\n"
             "assert keep_freed_memory({'MALLOC_TRIM_THRESHOLD_': '65536', 'MALLOC_MMAP_THRESHOLD_': '16777216'})")
    assert _released_mib(setup, _environ_without_tunables()) > 8.0  # trimmed above 64 KiB free
