"""Rule design_reference: the reference designs of one design file measured
(fastcdpr.core.design.steps.reference_table), the scales of every step's cost."""

from fastcdpr.core.design.steps import reference_table
from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.designs import problem_of
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
problem, settings = problem_of(snakemake.input.file, p.design["search"])
table = reference_table(problem)
log.info("design %s: %d reference designs, %d broken", problem.name, len(table), (table["broken"] != "").sum())
write_parquet(table, snakemake.output[0], dict(p.items()), seed=settings.pso.seed)
