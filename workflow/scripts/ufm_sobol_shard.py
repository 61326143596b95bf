"""Rule ufm_sobol_shard: phi_Max of the Saltelli designs in rows params.rows = [first, stop)."""

from fastcdpr.io import write_parquet
from fastcdpr.logs import log_to
from fastcdpr.mechanisms.ufm import UFM
from fastcdpr.studies.ufm_sobol import evaluate_designs, saltelli_designs

log = log_to(snakemake.log[0])
p = snakemake.params
s = p.sobol
designs = saltelli_designs(s["parameters"], p.bounds, s["base_samples_log2"], s["seed"]).iloc[slice(*p.rows)]
log.info("%d designs, rows %d..%d", len(designs), *p.rows)
frame = evaluate_designs(UFM.from_config(p.model, p.design), designs, s["parameters"], p.search)
write_parquet(frame, snakemake.output[0], dict(p.items()), seed=s["seed"])
