"""Timing a computation: the library's one timer, used by the studies' timing tables and by
``benchmarks/`` (whose helpers take the minimum or interleave several of these)."""

import time

import numpy as np


def call_times(call, repeats: int = 1, inner: int = 1, seconds: float | None = None,
               clock=time.perf_counter) -> np.ndarray:
    """The time (s, by ``clock``: wall time unless told) per call of ``call()`` in each of
    ``repeats`` rounds (at least one) of ``inner`` calls; with ``seconds``, rounds stop after
    the first that starts more than ``seconds`` after the first round did (at most ``repeats``).
    The minimum is the uninterrupted cost on a shared machine, the median a typical one."""
    times, start = [], clock()
    for _ in range(max(1, int(repeats))):
        t0 = clock()
        for _ in range(inner):
            call()
        times.append((clock() - t0) / inner)
        if seconds is not None and t0 - start > seconds:
            break
    return np.array(times)


def best_time(call, repeats: int = 5, inner: int = 1, **kw) -> float:
    """The shortest of :func:`call_times` (s; ``kw``: its ``seconds``, ``clock``)."""
    return float(call_times(call, repeats, inner, **kw).min())


def median_time(call, repeats: int = 5, inner: int = 1, **kw) -> float:
    """The median of :func:`call_times` (s; ``kw``: its ``seconds``, ``clock``)."""
    return float(np.median(call_times(call, repeats, inner, **kw)))
