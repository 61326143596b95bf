"""Rule ufm_sobol_shard: phi_Max of the Saltelli designs in the rows of params.shard."""

from fastcdpr.core.io import write_parquet
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.settings import Sobol, TiltSearch, bounds_from_config
from fastcdpr.papers.ufm.sobol import evaluate_designs, saltelli_designs
from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.shards import shard_units

log = log_to(snakemake.log[0])
p = snakemake.params
sobol = Sobol.from_config(p.sobol)
designs = saltelli_designs(sobol.parameters, bounds_from_config(p.bounds), sobol.base_samples_log2, sobol.seed)
designs = designs.iloc[shard_units(range(len(designs)), p.shard)]
log.info("%d designs, rows %d..%d", len(designs), p.shard["first"], p.shard["stop"])
frame = evaluate_designs(UFM.from_config(p.model, p.design), designs, sobol.parameters, TiltSearch.from_config(p.search))
write_parquet(frame, snakemake.output[0], dict(p.items()), seed=sobol.seed)
