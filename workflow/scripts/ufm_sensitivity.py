"""Rule ufm_sensitivity_shard: Fig. 5 data of the parameters of params.shard."""

from fastcdpr.io import write_parquet
from fastcdpr.logs import log_to
from fastcdpr.mechanisms.ufm import UFM
from fastcdpr.shards import shard_units
from fastcdpr.studies.ufm import sensitivity_table

log_to(snakemake.log[0])
p = snakemake.params
sensitivity = p.sensitivity | {"parameters": shard_units(p.sensitivity["parameters"], p.shard)}
frame = sensitivity_table(UFM.from_config(p.model, p.design), p.bounds, sensitivity, p.search)
write_parquet(frame, snakemake.output[0], dict(p.items()))
