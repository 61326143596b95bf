"""Rule ufm_optimize_restarts: the PSO restarts of params.shard of eq. (16), by the core's design
search (Search.restarts) on the problem built from the ufm config."""

from fastcdpr.core.io import write_parquet
from fastcdpr.papers.ufm.dimensional import eq16_search
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.settings import Optimization, TiltSearch, bounds_from_config
from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.shards import shard_units

log = log_to(snakemake.log[0])
p = snakemake.params
opt = Optimization.from_config(p.optimize)
search = eq16_search(UFM.from_config(p.model, p.design), bounds_from_config(p.bounds), opt,
                     TiltSearch.from_config(p.search))
restarts = shard_units(range(opt.restarts), p.shard)
log.info("PSO on eq. (16): %s, restarts %s", p.optimize["pso"], restarts)
found = search.restarts(restarts)
log.info("restarts:\n%s\nbroken:\n%s", found.runs.to_string(), found.broken.to_string())
for table in ("runs", "histories", "broken"):
    write_parquet(getattr(found, table), snakemake.output[table], dict(p.items()), seed=opt.pso.seed)
