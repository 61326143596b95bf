"""Rule ufm_sobol_shard: phi_Max of the Saltelli designs in the rows of params.shard."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.workflow.shards import shard_units
from fastcdpr.papers.ufm.sobol import evaluate_designs, saltelli_designs

log = log_to(snakemake.log[0])
p = snakemake.params
s = p.sobol
designs = saltelli_designs(s["parameters"], p.bounds, s["base_samples_log2"], s["seed"])
designs = designs.iloc[shard_units(range(len(designs)), p.shard)]
log.info("%d designs, rows %d..%d", len(designs), p.shard["first"], p.shard["stop"])
frame = evaluate_designs(UFM.from_config(p.model, p.design), designs, s["parameters"], p.search)
write_parquet(frame, snakemake.output[0], dict(p.items()), seed=s["seed"])
