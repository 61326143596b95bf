"""Rule ufm_disturbance_readings: the exact worst case under other readings."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import Disturbance
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.disturbance_study import readings_table

log = log_to(snakemake.log[0])
p = snakemake.params
settings = Disturbance.from_config(p.settings)
frame = readings_table(UFM.from_config(p.model, p.design), settings, settings.readings_masses_kg)
log.info("\n%s", frame.to_string())
write_parquet(frame, snakemake.output[0], dict(p.items()))
