"""Sharded studies: the shards of a study, concatenated in order, are the one-job table."""

import copy
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from fastcdpr.workflow.shards import gathered_config, seed_study_shard, shard_key, shard_starts, shard_units
from fastcdpr.papers.cdfp.settings import Auxiliary, WindSettings
from fastcdpr.papers.ufm.settings import Disturbance, MassScan, TiltSearch


def test_shards_cover_every_unit_once():
    for count, size in [(20, 5), (7, 3), (6, 1), (3, 10)]:
        parts = [shard_units(range(count), shard_key(s, size, count)) for s in shard_starts(count, size)]
        assert sum(parts, []) == list(range(count)) and all(1 <= len(p) <= size for p in parts)
    with pytest.raises(ValueError, match="shard size"):
        shard_starts(5, 0)


def test_seed_study_shard_settings(config):
    settings = replace(Disturbance.from_config(config["ufm"]["disturbance"]), seed=7, seed_study_seeds=5,
                       seed_study_window=0.1)
    parts = [seed_study_shard(settings, shard_key(s, 2, 5)) for s in shard_starts(5, 2)]
    assert [(p.seed, p.seed_study_seeds) for p in parts] == [(7, 2), (9, 2), (11, 1)]
    assert all(p.seed_study_window == 0.1 for p in parts) and settings.seed == 7  # no side effect


def test_seed_study_in_shards_equals_one_job(optimised, config):
    from fastcdpr.papers.ufm.disturbance_study import seed_study_table

    settings = replace(Disturbance.from_config(config["ufm"]["disturbance"]), wrenches=5, azimuth_step_deg=120.0,
                       sub_increments=3, seed_study_seeds=3, seed_study_window=0.0)
    whole = seed_study_table(optimised, settings, 50.0)
    parts = [seed_study_table(optimised, seed_study_shard(settings, shard_key(s, 2, 3)), 50.0) for s in shard_starts(3, 2)]
    pd.testing.assert_frame_equal(pd.concat(parts, ignore_index=True), whole)


def test_wind_ensemble_in_shards_equals_one_job(cdfp_section, cdfp):
    from fastcdpr.papers.cdfp import aux_study as sa

    wind = copy.deepcopy(cdfp_section["wind"])
    wind.update(duration_s=60.0, dt_s=0.5, burn_in_s=20.0)
    wind["davenport"].update(fit_points=60)
    s = WindSettings.from_config(wind, cdfp_section["sweep"])
    filt = sa.fit_filter(s).filter

    def table(seeds):
        return sa.ensemble_table(sa.run_wind(cdfp, Auxiliary.from_config(cdfp_section["auxiliary"]), s, filt, seeds, keep=False), seeds)

    seeds = range(5)
    parts = [table(shard_units(seeds, shard_key(start, 2, len(seeds)))) for start in shard_starts(len(seeds), 2)]
    # the gather concatenates shard by shard; one job lists seed by seed within each scheme
    gathered = pd.concat(parts, ignore_index=True).sort_values(["branches", "seed"], kind="stable")
    pd.testing.assert_frame_equal(gathered.reset_index(drop=True), table(list(seeds)), check_exact=False, rtol=1e-12)


def test_shard_keys_cover_every_row_once():
    assert [(k["first"], k["stop"]) for k in (shard_key(s, 4, 10) for s in shard_starts(10, 4))] == [(0, 4), (4, 8), (8, 10)]
    assert shard_key("3", 5, 4) == {"first": 3, "stop": 4, "count": 4}
    with pytest.raises(ValueError, match="applied to"):  # a key of another study's size
        shard_units(range(5), shard_key(0, 2, 4))


COARSE_SEARCH = TiltSearch(azimuth_step_deg=2.0, tilt_upper_deg=90.0, scan_step_deg=2.0, tolerance_deg=1e-3)


def test_mass_scan_in_mass_blocks_equals_one_job(preliminary, optimised):
    from fastcdpr.papers.ufm import study as S

    scan = MassScan((2900.0, 4000.0), 100.0, 50.0, 2.0, 20.0, "preliminary", 38.35)
    designs = {"preliminary": preliminary, "optimised_paper": optimised}
    whole, ranges = S.mass_scan_tables(designs, scan, COARSE_SEARCH)
    masses = S.scan_masses_kg(scan)
    blocks = [S.mass_scan_rows(designs, shard_units(masses, shard_key(s, 4, len(masses))), scan, COARSE_SEARCH)
              for s in shard_starts(len(masses), 4)]
    gathered = S.gathered_mass_scan(blocks[::-1], designs)  # any order of the blocks
    pd.testing.assert_frame_equal(gathered, whole, check_exact=True)
    assert len(ranges) >= 1 and not ranges["open_below"].all()  # an inner end was bisected across blocks
    pd.testing.assert_frame_equal(S.in_bounds_ranges(designs, gathered, scan), ranges, check_exact=True)


def test_pso_restarts_in_blocks_equal_one_job(config):
    """eq. (16)'s restarts (the core's Search.restarts on the config's problem, as rule
    ufm_optimize_restarts runs them): seeds derived from ufm.optimize.pso.seed, restart 0 the
    configured run itself, any split into shards gathered to the one job's runs and best."""
    from fastcdpr.core.design.search import gather
    from fastcdpr.core.pso import best_restart, particle_swarm, restart_seed
    from fastcdpr.papers.ufm.dimensional import eq16_search
    from fastcdpr.papers.ufm.mechanism import UFM
    from fastcdpr.papers.ufm.settings import Optimization, bounds_from_config

    c = config["ufm"]
    opt = Optimization.from_config(c["optimize"])
    opt = replace(opt, pso=replace(opt.pso, n_particles=4, iterations=3))
    search = eq16_search(UFM.from_config(c["model"], c["designs"]["preliminary"]), bounds_from_config(c["bounds"]),
                         opt, COARSE_SEARCH)
    whole = search.restarts([0, 1, 2])
    runs, histories = whole.runs, whole.histories
    assert runs["seed"].tolist() == [16, restart_seed(16, 1), restart_seed(16, 2)] and runs["seed"].nunique() == 3
    assert restart_seed(16, 1) != restart_seed(17, 1) and restart_seed(16, 1) == restart_seed(16, 1)
    # one restart is the configured PSO run itself, exactly
    alone = particle_swarm(lambda x: search.evaluate(x)[0].cost, search.problem.lower, search.problem.upper, opt.pso)
    first, first_history = best_restart(runs[:1], histories[histories["restart"] == 0])
    np.testing.assert_array_equal(first[list(search.problem.names)].to_numpy(float), alone.position)
    np.testing.assert_array_equal(first_history["best_cost"], alone.history)
    # blocks of restarts gather to the same runs, and the best is the lowest cost
    blocks = [search.restarts(shard_units(range(3), shard_key(s, 2, 3))) for s in shard_starts(3, 2)]
    gathered = gather(blocks)
    for table in ("runs", "histories", "broken"):
        pd.testing.assert_frame_equal(getattr(gathered, table), getattr(whole, table), check_exact=True)
    best, history = best_restart(runs, histories)
    assert best["cost"] == runs["cost"].min() and history["best_cost"].iloc[-1] == runs["cost"].min()


def test_best_restart_breaks_ties_by_the_lowest_restart():
    from fastcdpr.core.pso import best_restart

    runs = pd.DataFrame({"restart": [2, 0, 1], "seed": [5, 6, 7], "cost": [-1.0, -2.0, -2.0], "x": [0.2, 0.0, 0.1]})
    histories = pd.DataFrame({"restart": [0, 1, 2], "iteration": [1, 1, 1], "best_cost": [-2.0, -2.0, -1.0]})
    best, history = best_restart(runs, histories)
    assert best["x"] == 0.0 and list(history.columns) == ["iteration", "best_cost"]


def test_gathered_config_is_the_one_jobs_whatever_the_shards():
    study = {"model": {"mass_kg": 3000.0}, "seeds": [0, 1, 2, 3, 4]}

    def gathered(size, one_study=True, tilts=(None,)):
        return gathered_config([(study | ({"phi": phi} if phi else {})) | {"shard": shard_key(s, size, 5)}
                                for phi in tilts for s in shard_starts(5, size)], one_study)

    assert gathered(2) == gathered(5) == study and "shard" not in gathered(1)
    by_tilt = gathered(2, False, (30.0, 50.0))
    assert by_tilt == gathered(5, False, (30.0, 50.0)) == {"parts": [study | {"phi": 30.0}, study | {"phi": 50.0}]}
    assert gathered_config([{"phi": 30.0}, {"phi": 50.0}]) == {"parts": [{"phi": 30.0}, {"phi": 50.0}]}  # no shards


def test_gathered_config_refuses_shards_that_miss_or_repeat_units_or_differ():
    keys = [shard_key(s, 2, 5) for s in shard_starts(5, 2)]
    for broken in (keys[:2], keys[1:], [keys[0], keys[0], keys[1], keys[2]], keys[::-1]):
        with pytest.raises(ValueError, match="cover"):
            gathered_config([{"a": 1, "shard": k} for k in broken], one_study=True)
    with pytest.raises(ValueError, match="more than their shard key"):
        gathered_config([{"a": 1, "shard": keys[0]}, {"a": 2, "shard": keys[1]}], one_study=True)
