"""Concatenate result tables (one per tilt or shard) into one; rows sorted (stably) by the
columns of params.sort_by where the rule gives them. The provenance is the parts' configs
without their shard keys, each study once ({"parts": [...]}), or, with params.one_study (the
parts are shards of one study), that study's config: the one job's (fastcdpr.workflow.shards)."""

import pandas as pd

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.shards import gathered_config

log_to(snakemake.log[0])
parts = [read_parquet(path) for path in snakemake.input]
frame = pd.concat([f for f, _ in parts], ignore_index=True)
if sort_by := snakemake.params.get("sort_by"):
    frame = frame.sort_values(list(sort_by), kind="stable", ignore_index=True)
config = gathered_config([meta.get("config") for _, meta in parts], bool(snakemake.params.get("one_study")))
write_parquet(frame, snakemake.output[0], config, seed=parts[0][1].get("seed"))
