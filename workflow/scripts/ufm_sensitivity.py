"""Rule ufm_sensitivity_shard: Fig. 5 data of the parameters of params.shard."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.workflow.shards import shard_units
from fastcdpr.papers.ufm.study import sensitivity_table

log_to(snakemake.log[0])
p = snakemake.params
sensitivity = p.sensitivity | {"parameters": shard_units(p.sensitivity["parameters"], p.shard)}
frame = sensitivity_table(UFM.from_config(p.model, p.design), p.bounds, sensitivity, p.search)
write_parquet(frame, snakemake.output[0], dict(p.items()))
