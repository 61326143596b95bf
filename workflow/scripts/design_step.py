"""Rule design_step: one step of a design search, its restarts gathered
(fastcdpr.core.design.search.gather), the best polished and checked (Search.finish); for a
lexicographic stage, its row (fastcdpr.core.design.search.stage_row) after the earlier stages'."""

import pandas as pd

from fastcdpr.core.design.costs import reference_scales
from fastcdpr.core.design.search import Restarts, gather, stage_row
from fastcdpr.core.design.steps import reference_of, sequential, step_search
from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.designs import earlier_optima, earlier_stages, problem_of
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
problem, settings = problem_of(snakemake.input.file, p.design["search"])
earlier = earlier_stages(snakemake.input.get("stages"))
reference = reference_of(read_parquet(snakemake.input.reference)[0], problem)
search = step_search(problem, settings, p.step, earlier_optima(earlier), reference)
parts = [Restarts(*(read_parquet(path)[0] for path in paths))
         for paths in zip(snakemake.input.runs, snakemake.input.histories, snakemake.input.broken)]
result = search.finish(gather(parts))
stages = result.stages
if sequential(problem, settings):
    row = stage_row(problem.objective, p.step, result.optimum, reference_scales(reference))
    stages = pd.concat([*earlier, pd.DataFrame([row])], ignore_index=True)
log.info("design %s, step %d\noptimum:\n%s\ncheck:\n%s\nbroken:\n%s\nstages:\n%s", problem.name, p.step,
         result.optimum.to_string(), result.check.to_string(), result.broken.to_string(), stages.to_string())
tables = {"restarts": result.runs, "history": result.histories, "optimum": result.optimum, "check": result.check,
          "broken": result.broken, "stages": stages}
for name, table in tables.items():
    write_parquet(table, snakemake.output[name], dict(p.items()), seed=settings.pso.seed)
