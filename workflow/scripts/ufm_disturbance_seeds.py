"""Rule ufm_disturbance_seeds_tilt: the paper's method for the seeds of params.shard at one tilt."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import Disturbance
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.workflow.shards import seed_study_shard
from fastcdpr.papers.ufm.disturbance_study import seed_study_table

log_to(snakemake.log[0])
p = snakemake.params
settings = seed_study_shard(Disturbance.from_config(p.settings), p.shard)
frame = seed_study_table(UFM.from_config(p.model, p.design), settings, p.phi)
write_parquet(frame, snakemake.output[0], dict(p.items()), seed=p.settings["seed"])
