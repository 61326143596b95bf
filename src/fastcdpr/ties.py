"""The one tie rule of every arg-min and arg-max that a table, note or figure reports (figure
markers, scorecard notes, worst cables, critical directions): among the values within TIE_RTOL
of the extreme (relative to the values' scale), the first in order wins, so that round-off cannot choose between
points that symmetry or a flat optimum makes equal (the UFM's mirror azimuths, the CDFP's
D3-symmetric directions)."""

import numpy as np
import pandas as pd

TIE_RTOL = 1e-9  # values this close (relative) are tied; far above round-off, far below any real gap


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
