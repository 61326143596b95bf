"""Rule ufm_phimax: phi_max(theta) of the preliminary design."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.settings import TiltSearch
from fastcdpr.papers.ufm.study import phimax_table

log = log_to(snakemake.log[0])
p = snakemake.params
frame = phimax_table(UFM.from_config(p.model, p.design), TiltSearch.from_config(p.search))
log.info("phi_Max = %.4f deg (exact), %.4f deg (PSO grid)", frame.phi_max_deg.min(), frame.phi_max_pso_deg.min())
write_parquet(frame, snakemake.output[0], dict(p.items()), seed=p.search["pso"]["seed"])
