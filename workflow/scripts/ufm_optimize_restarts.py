"""Rule ufm_optimize_restarts: the PSO runs of eq. (16) of the restarts of params.shard."""

from fastcdpr.core.io import write_parquet
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.restarts import run_restarts
from fastcdpr.papers.ufm.settings import Optimization, TiltSearch, bounds_from_config
from fastcdpr.papers.ufm.study import DesignProblem
from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.shards import shard_units

log = log_to(snakemake.log[0])
p = snakemake.params
opt = Optimization.from_config(p.optimize)
problem = DesignProblem(UFM.from_config(p.model, p.design), opt.parameters, bounds_from_config(p.bounds),
                        opt.min_radius_gap_m, TiltSearch.from_config(p.search))
restarts = shard_units(range(opt.restarts), p.shard)
log.info("PSO on eq. (16): %s, restarts %s", p.optimize["pso"], restarts)
runs, histories = run_restarts(problem, opt.pso, restarts)
log.info("restarts:\n%s", runs.to_string())
write_parquet(runs, snakemake.output.runs, dict(p.items()), seed=opt.pso.seed)
write_parquet(histories, snakemake.output.histories, dict(p.items()), seed=opt.pso.seed)
