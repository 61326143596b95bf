"""Rule ufm_sensitivity: Fig. 5 data."""

from fastcdpr.io import write_parquet
from fastcdpr.logs import log_to
from fastcdpr.mechanisms.ufm import UFM
from fastcdpr.studies.ufm import sensitivity_table

log_to(snakemake.log[0])
p = snakemake.params
frame = sensitivity_table(UFM.from_config(p.model, p.design), p.bounds, p.sensitivity, p.search)
write_parquet(frame, snakemake.output[0], dict(p.items()))
