"""Rule design_restarts: the PSO restarts of params.shard of step params.step of one design
file's search (fastcdpr.core.design.steps.step_search)."""

from fastcdpr.core.design.steps import reference_of, step_search
from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.designs import earlier_optima, earlier_stages, problem_of
from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.shards import shard_units

log = log_to(snakemake.log[0])
p = snakemake.params
problem, settings = problem_of(snakemake.input.file, p.design["search"])
restarts = shard_units(range(settings.restarts), p.shard)
optima = earlier_optima(earlier_stages(snakemake.input.get("stages")))
log.info("design %s, step %d (earlier stages' optima %s): PSO %s, restarts %s", problem.name, p.step, optima,
         settings.pso, restarts)
reference = reference_of(read_parquet(snakemake.input.reference)[0], problem)
found = step_search(problem, settings, p.step, optima, reference).restarts(restarts)
log.info("restarts:\n%s\nbroken:\n%s", found.runs.to_string(), found.broken.to_string())
for table in ("runs", "histories", "broken"):
    write_parquet(getattr(found, table), snakemake.output[table], dict(p.items()), seed=settings.pso.seed)
