"""Concatenate result tables (one per tilt or shard) into one; rows sorted (stably) by the
columns of params.sort_by where the rule gives them. The provenance keeps each part's config,
or, with params.merge_provenance (shards of one job), the one job's config: the keys the parts
share, and the units (lists) that differ between them joined in order."""

import pandas as pd

from fastcdpr.io import read_parquet, write_parquet
from fastcdpr.logs import log_to


def merged(configs: list[dict]) -> dict:
    """One config from the shards' configs: equal values kept, lists that differ concatenated."""
    out = dict(configs[0])
    for key in out:
        values = [c.get(key) for c in configs]
        if any(v != values[0] for v in values):
            if not all(isinstance(v, list) for v in values):
                raise ValueError(f"shards differ in {key!r} by more than their units: {values}")
            out[key] = [u for v in values for u in v]
    return out


log_to(snakemake.log[0])
parts = [read_parquet(path) for path in snakemake.input]
frame = pd.concat([f for f, _ in parts], ignore_index=True)
if sort_by := snakemake.params.get("sort_by"):
    frame = frame.sort_values(list(sort_by), kind="stable", ignore_index=True)
configs = [meta.get("config") for _, meta in parts]
config = merged(configs) if snakemake.params.get("merge_provenance") else {"parts": configs}
write_parquet(frame, snakemake.output[0], config, seed=parts[0][1].get("seed"))
