"""Rule ufm_disturbance_tilt: the disturbance map at one tilt."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import Disturbance
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.disturbance_study import disturbance_table

log = log_to(snakemake.log[0])
p = snakemake.params
frame = disturbance_table(UFM.from_config(p.model, p.design), Disturbance.from_config(p.settings), p.phi)
log.info("minimum norm_F (mg) by method:\n%s", frame.groupby("method")["norm_F_mg"].min().to_string())
write_parquet(frame, snakemake.output[0], dict(p.items()), seed=p.settings["seed"])
