"""The ends of the inferred values' ranges that the uncertainty rules rerun the studies at."""

import pytest

from fastcdpr.core.io import read_parquet
from fastcdpr.papers.cdfp.study import adopted_geometry
from fastcdpr.workflow.uncertainty import fit_table, profile_end_geometry, range_end
from tests.conftest import ROOT

BASELINE = ROOT / "tests" / "baseline" / "cdfp"


def test_range_ends():
    assert (range_end([3082, 3791], "low"), range_end([3082, 3791], "high")) == (3082.0, 3791.0)
    with pytest.raises(ValueError):
        range_end([1, 2], "middle")


def test_profile_ends_are_the_extreme_points_within_the_cost_ratio():
    profiles = read_parquet(BASELINE / "geometry_profiles.parquet")[0]
    adopted = adopted_geometry("fitted", read_parquet(BASELINE / "geometry_fit.parquet")[0])
    for parameter in ("distance_m", "phi1_deg", "phi2_deg", "r1_m"):
        mine = profiles[profiles["parameter"] == parameter]
        within = mine[mine["cost_ratio"] <= 2.0]["value"]
        low = profile_end_geometry(adopted, profiles, parameter, "low", 2.0)
        high = profile_end_geometry(adopted, profiles, parameter, "high", 2.0)
        assert (low[parameter], high[parameter]) == (within.min(), within.max())
        assert low[parameter] <= adopted[parameter] + 1e-9 and high[parameter] >= adopted[parameter] - 1e-9
        assert low["pairing"] == adopted["pairing"] and low["anchor_offset_deg"] == adopted["anchor_offset_deg"]
        # the other parameters are the profile's refit there, not the adopted values
        at_low = mine[mine["value"] == within.min()].iloc[0]
        assert all(low[k] == at_low[k] for k in ("r1_m", "distance_m", "phi1_deg", "phi2_deg"))
    with pytest.raises(ValueError, match="no profile point"):
        profile_end_geometry(adopted, profiles, "distance_m", "low", 0.5)


def test_fit_table_is_read_back_as_the_adopted_geometry():
    adopted = adopted_geometry("fitted", read_parquet(BASELINE / "geometry_fit.parquet")[0])
    changed = adopted | {"distance_m": 1.95}
    assert adopted_geometry("fitted", fit_table(changed)) == changed


def test_every_variant_names_its_inferred_value_and_reruns_only_what_it_feeds():
    from fastcdpr.workflow.catalogue import RERUNS as RERUN
    from fastcdpr.workflow.uncertainty import FEEDS, inferred_value

    assert inferred_value("cdfp_geometry_phi1_deg") == "cdfp_geometry" and inferred_value("ufm_mass") == "ufm_mass"
    assert all(set(RERUN[v]) <= FEEDS[v] for v in FEEDS) and set(RERUN) == set(FEEDS)
