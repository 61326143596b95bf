"""Sharded studies: the shards of a study, concatenated in order, are the one-job table."""

import copy

import pandas as pd
import pytest

from fastcdpr.shards import seed_study_shard, shard, shard_starts


def test_shards_cover_every_unit_once():
    for count, size in [(20, 5), (7, 3), (6, 1), (3, 10)]:
        parts = [shard(range(count), s, size) for s in shard_starts(count, size)]
        assert sum(parts, []) == list(range(count)) and all(1 <= len(p) <= size for p in parts)
    with pytest.raises(ValueError, match="shard size"):
        shard_starts(5, 0)


def test_seed_study_shard_settings(config):
    settings = config["ufm"]["disturbance"] | {"seed": 7, "seed_study": {"seeds": 5, "window": 0.1}}
    parts = [seed_study_shard(settings, s, 2) for s in shard_starts(5, 2)]
    assert [(p["seed"], p["seed_study"]["seeds"]) for p in parts] == [(7, 2), (9, 2), (11, 1)]
    assert all(p["seed_study"]["window"] == 0.1 for p in parts) and settings["seed"] == 7  # no side effect


def test_seed_study_in_shards_equals_one_job(optimised, config):
    from fastcdpr.studies.ufm_disturbance import seed_study_table

    settings = dict(config["ufm"]["disturbance"], wrenches=5, azimuth_step_deg=120.0, sub_increments=3,
                    seed_study={"seeds": 3, "window": 0.0})
    whole = seed_study_table(optimised, settings, 50.0)
    parts = [seed_study_table(optimised, seed_study_shard(settings, s, 2), 50.0) for s in shard_starts(3, 2)]
    pd.testing.assert_frame_equal(pd.concat(parts, ignore_index=True), whole)


def test_wind_ensemble_in_shards_equals_one_job(cdfp_section, cdfp):
    from fastcdpr.studies import cdfp_aux as sa

    wind = copy.deepcopy(cdfp_section["wind"])
    wind.update(duration_s=60.0, dt_s=0.5, burn_in_s=20.0)
    wind["davenport"].update(fit_points=60)
    s = sa.wind_settings(wind, cdfp_section["sweep"])
    filt = sa.fit_filter(s).filter

    def table(seeds):
        return sa.ensemble_table(sa.run_wind(cdfp, cdfp_section["auxiliary"], s, filt, seeds, keep=False), seeds)

    seeds = range(5)
    parts = [table(shard(seeds, start, 2)) for start in shard_starts(len(seeds), 2)]
    # the gather concatenates shard by shard; one job lists seed by seed within each scheme
    gathered = pd.concat(parts, ignore_index=True).sort_values(["branches", "seed"], kind="stable")
    pd.testing.assert_frame_equal(gathered.reset_index(drop=True), table(list(seeds)), check_exact=False, rtol=1e-12)
