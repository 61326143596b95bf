"""A sharded study's gathered table, data AND provenance, is the same whatever `shards:` says:
the seed study and the sensitivity study run by the workflow in small shards and in one shard
per study (a coarse config), and the scorecard's input comparison finds no difference."""

import pandas as pd
import pytest
import yaml

from fastcdpr.core.io import read_parquet
from fastcdpr.workflow.catalogue import results_path
from fastcdpr.workflow.scorecard import input_differences
from tests.regression import ROOT, make_workdir, snakemake

pytestmark = pytest.mark.workflow

SEEDS = 3
STUDY = {"ufm": {"disturbance": {"seed_study": {"seeds": SEEDS}}}}
SHARDINGS = {"small": {"ufm_disturbance_seeds": 2, "ufm_sensitivity_parameters": 4},
             "whole": {"ufm_disturbance_seeds": SEEDS, "ufm_sensitivity_parameters": 6}}
TABLES = ["ufm_disturbance_seeds", "ufm_sensitivity"]  # by name (fastcdpr.workflow.catalogue)


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict:
    """{sharding: {table: (frame, provenance)}} of the two gathers under each sharding."""
    out = {}
    for name, shards in SHARDINGS.items():
        work = make_workdir(tmp_path_factory.mktemp(name))
        (work / "shards.yaml").write_text(yaml.safe_dump(STUDY | {"shards": shards}))
        snakemake(work, "-c2", "--configfile", str(ROOT / "tests" / "configs" / "coarse.yaml"), str(work / "shards.yaml"),
                  "--", *(results_path(t) for t in TABLES))
        out[name] = {t: read_parquet(work / results_path(t)) for t in TABLES}
    return out


@pytest.mark.parametrize("table", TABLES)
def test_gathered_table_and_provenance_do_not_depend_on_the_shards(runs, table):
    (small, small_meta), (whole, whole_meta) = runs["small"][table], runs["whole"][table]
    pd.testing.assert_frame_equal(small, whole, check_exact=True)
    assert small_meta == whole_meta
    assert input_differences(small_meta, whole_meta) == []


def test_gathered_provenance_describes_the_whole_study(runs, config):
    seeds, seeds_meta = runs["small"]["ufm_disturbance_seeds"]
    parts = seeds_meta["config"]["parts"]  # one per tilt, each with the study's seeds
    assert [p["phi"] for p in parts] == config["ufm"]["disturbance"]["tilts_deg"]
    assert all(p["settings"]["seed"] == config["ufm"]["disturbance"]["seed"] and "shard" not in p for p in parts)
    assert all(p["settings"]["seed_study"]["seeds"] == SEEDS for p in parts) and seeds["seed"].nunique() == SEEDS
    sensitivity, meta = runs["small"]["ufm_sensitivity"]
    parameters = config["ufm"]["sensitivity"]["parameters"]
    assert meta["config"]["sensitivity"]["parameters"] == parameters and "shard" not in meta["config"]
    assert sorted(sensitivity["parameter"].unique()) == sorted(parameters)
