"""The one tie rule of every arg-min and arg-max that a table, note or figure reports (figure
markers, scorecard notes, worst cables, critical directions): among the values within TIE_RTOL
of the extreme (relative to the values' scale), the first in order wins, so that round-off cannot choose between
points that symmetry or a flat optimum makes equal (the UFM's mirror azimuths, the CDFP's
D3-symmetric directions); and the one test of an inclusive bound, :func:`exceeds`, with the
same round-off slack."""

import numpy as np
import pandas as pd

TIE_RTOL = 1e-9  # values this close (relative) are tied; far above round-off, far below any real gap
ROUND_OFF = 1e-9  # relative slack of inclusive bound checks: 2.2 - 2.0 = 0.20000000000000018 is within 0.2


def tied_to_minimum(values: np.ndarray) -> np.ndarray:
    """Mask of the values within TIE_RTOL of the smallest along the last axis, relative to the
    largest finite magnitude along that axis (the scale of their round-off, so that values
    near zero tie too). All False where the minimum is NaN."""
    values = np.asarray(values)
    low = np.min(values, axis=-1, keepdims=True)
    scale = np.max(np.abs(np.where(np.isfinite(values), values, 0.0)), axis=-1, keepdims=True)
    return values <= low + TIE_RTOL * scale


def first_minimum(values: np.ndarray) -> np.ndarray:
    """Index of the smallest value along the last axis; among the values tied to it
    (:func:`tied_to_minimum`), the lowest index. Rows with a NaN minimum give np.argmin's index."""
    tied = tied_to_minimum(values)
    return np.where(tied.any(axis=-1), np.argmax(tied, axis=-1), np.argmin(values, axis=-1))


def first_maximum(values: np.ndarray) -> np.ndarray:
    """:func:`first_minimum` of the largest value."""
    return first_minimum(-np.asarray(values))


def idxmin(series: pd.Series):
    """The label of :func:`first_minimum` of ``series`` in its order, NaN skipped (as
    ``Series.idxmin``)."""
    s = series.dropna()
    return s.index[int(first_minimum(s.to_numpy(float)))]


def idxmax(series: pd.Series):
    """The label of :func:`first_maximum` of ``series`` in its order, NaN skipped."""
    s = series.dropna()
    return s.index[int(first_maximum(s.to_numpy(float)))]


def exceeds(value: float, limit: float, *scale: float) -> bool:
    """``value > limit`` by more than round-off: the one test of every inclusive upper bound
    (``value <= limit`` passes, also when ``value`` is ``limit`` computed with round-off, as
    ``abs(2.2 - 2.0)`` against 0.2). The slack is :data:`ROUND_OFF` relative to the largest
    magnitude among ``value``, ``limit`` and ``scale`` (the operands ``value`` came from).
    For an inclusive lower bound ``value >= limit`` use ``exceeds(limit, value)``."""
    size = max(abs(value), abs(limit), *(abs(s) for s in scale))
    return value - limit > ROUND_OFF * size


def bounds_order_errors(bounds: dict, path: str) -> list[str]:
    """A message for each ``name: [lower, upper]`` of ``bounds`` (under the key path ``path``)
    whose lower bound exceeds its upper one."""
    return [
        f"{path}.{name}: lower bound {lo} is above upper bound {hi}; expected [lower, upper]"
        for name, (lo, hi) in bounds.items()
        if exceeds(lo, hi)
    ]
