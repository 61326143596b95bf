"""Rule ufm_phimax: phi_max(theta) of the preliminary design."""

from fastcdpr.io import write_parquet
from fastcdpr.logs import log_to
from fastcdpr.mechanisms.ufm import UFM
from fastcdpr.studies.ufm import phimax_table

log = log_to(snakemake.log[0])
p = snakemake.params
frame = phimax_table(UFM.from_config(p.model, p.design), p.search)
log.info("phi_Max = %.4f deg (exact), %.4f deg (PSO grid)", frame.phi_max_deg.min(), frame.phi_max_pso_deg.min())
write_parquet(frame, snakemake.output[0], dict(p.items()), seed=p.search["pso"]["seed"])
