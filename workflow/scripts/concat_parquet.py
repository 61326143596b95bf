"""Concatenate result tables (one per tilt or shard) into one, keeping each part's provenance;
rows sorted (stably) by the columns of params.sort_by where the rule gives them."""

import pandas as pd

from fastcdpr.io import read_parquet, write_parquet
from fastcdpr.logs import log_to

log_to(snakemake.log[0])
parts = [read_parquet(path) for path in snakemake.input]
frame = pd.concat([f for f, _ in parts], ignore_index=True)
if sort_by := snakemake.params.get("sort_by"):
    frame = frame.sort_values(list(sort_by), kind="stable", ignore_index=True)
write_parquet(frame, snakemake.output[0], {"parts": [meta.get("config") for _, meta in parts]},
              seed=parts[0][1].get("seed"))
