"""The one tie rule (fastcdpr.core.ties): round-off never chooses between tied extremes."""

import numpy as np
import pandas as pd

from fastcdpr.core import ties
from fastcdpr.core.ties import first_maximum, first_minimum


def test_tied_values_go_to_the_lowest_index_not_to_round_off():
    values = np.array([[1.0 + 1e-12, 1.0, 2.0], [3.0, 1.0, 1.0 - 1e-13], [2.0, 1.0, 1.0 - 1e-6], [-1.0, -1.0 - 1e-12, 0.0]])
    np.testing.assert_array_equal(first_minimum(values), [0, 1, 2, 0])  # 1e-6 apart is no tie
    np.testing.assert_array_equal(first_maximum(-values), [0, 1, 2, 0])
    assert first_minimum(np.array([[1.0, np.nan, 0.5]]))[0] == np.argmin([1.0, np.nan, 0.5])


def test_values_near_zero_tie_on_the_scale_of_their_row():
    """Tensions of 20 kN carry round-off of ~1e-11 kN: two minima near zero 1e-12 apart tie,
    1e-6 apart do not; an infinite entry (nothing to compare) sets no scale."""
    np.testing.assert_array_equal(first_minimum(np.array([[20.0, 1e-3 + 1e-12, 1e-3], [20.0, 1e-3 + 1e-6, 1e-3]])), [1, 2])
    np.testing.assert_array_equal(first_minimum(np.array([[np.inf, 2.0, 2.0 - 1e-13, np.inf]])), [1])


def test_a_mirror_pair_moved_by_round_off_keeps_its_marker():
    """Two mirror-symmetric minima perturbed at the last bits either way pick the same label."""
    base = np.array([0.5, 0.365053702943817, 0.4, 0.365053702943817, 0.6])
    for eps in (-3e-16, 3e-16):
        s = pd.Series(base + np.array([0, 0, 0, eps, 0]), index=[10, 20, 30, 40, 50])
        assert ties.idxmin(s) == 20
        assert ties.idxmax(-s) == 20
    assert ties.idxmin(pd.Series([np.nan, 2.0, 1.0])) == 2  # NaN skipped, as Series.idxmin


def test_every_tied_minimum_is_marked_and_the_first_of_them_chosen():
    """tied_to_minimum marks the values a note lists as minima (the scorecard's weakest
    directions), on the values' scale; first_minimum is the first of them."""
    v = np.array([0.7, 0.3 + 1e-12, 0.5, 0.3, 0.3 + 1e-6])
    np.testing.assert_array_equal(ties.tied_to_minimum(v), [False, True, False, True, False])
    assert first_minimum(v) == 1
    assert not ties.tied_to_minimum(np.array([np.nan, 1.0])).any()
