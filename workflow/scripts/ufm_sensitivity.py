"""Rule ufm_sensitivity_shard: Fig. 5 data of the parameters of params.shard."""

from dataclasses import replace

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import Sensitivity, TiltSearch, bounds_from_config
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.workflow.shards import shard_units
from fastcdpr.papers.ufm.study import sensitivity_table

log_to(snakemake.log[0])
p = snakemake.params
sensitivity = Sensitivity.from_config(p.sensitivity)
sensitivity = replace(sensitivity, parameters=tuple(shard_units(sensitivity.parameters, p.shard)))
frame = sensitivity_table(UFM.from_config(p.model, p.design), bounds_from_config(p.bounds), sensitivity,
                          TiltSearch.from_config(p.search))
write_parquet(frame, snakemake.output[0], dict(p.items()))
