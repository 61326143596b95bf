"""Method I's hull of cut points where Qhull's own check fails on round-off (QH6297)."""

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import ConvexHull, QhullError

from fastcdpr.core import wrench_sets as ws

# the 291 cut points (5-D, scaled) of method I's second cut at direction 330, zenith 25 deg of
# the CDFP with the uncertainty run's distance_m_high geometry, as the workflow computed them
# with numpy's AVX-512 kernels off: Qhull's post-processing check rejects them
POINTS = np.load(Path(__file__).parent / "data" / "method1_cut_points_qh6297.npy")


def test_qhull_rejects_these_cut_points_by_default():
    with pytest.raises(QhullError, match="QH6297"):
        ConvexHull(POINTS)


def test_their_hull_joggled_holds_every_point_on_facets_they_span():
    hull = ws._hull_of_cuts(POINTS)
    np.testing.assert_array_equal(hull.points, POINTS)  # the cuts are taken from the points themselves
    dist = POINTS @ hull.equations[:, :-1].T + hull.equations[:, -1]  # (points, facets), <= 0 inside
    assert dist.max() <= 1e-9  # every cut point inside (the scaled AWS has unit size)
    assert np.all((np.abs(dist) <= 1e-9).sum(axis=0) >= POINTS.shape[1])  # each facet on 5 of them

