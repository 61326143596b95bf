"""Rule ufm_optimize_restarts: the PSO runs of eq. (16) of the restarts of params.shard."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.core.pso import PSOSettings
from fastcdpr.workflow.shards import shard_units
from fastcdpr.papers.ufm.study import DesignProblem
from fastcdpr.papers.ufm.restarts import run_restarts

log = log_to(snakemake.log[0])
p = snakemake.params
opt = p.optimize
problem = DesignProblem(UFM.from_config(p.model, p.design), opt["parameters"], p.bounds, opt["min_radius_gap_m"], p.search)
restarts = shard_units(range(opt["restarts"]), p.shard)
log.info("PSO on eq. (16): %s, restarts %s", opt["pso"], restarts)
runs, histories = run_restarts(problem, PSOSettings.from_config(opt["pso"]), restarts)
log.info("restarts:\n%s", runs.to_string())
write_parquet(runs, snakemake.output.runs, dict(p.items()), seed=opt["pso"]["seed"])
write_parquet(histories, snakemake.output.histories, dict(p.items()), seed=opt["pso"]["seed"])
