"""Rule design_gather: one design's steps gathered (fastcdpr.core.design.steps), each table with
its step; the stages (the last step's) and the Pareto front (fastcdpr.core.design.pareto.front_table);
the objective map of the initial and the optimised design (the chosen step's,
fastcdpr.core.design.steps.chosen_step): over the task's poses (fastcdpr.core.design.pose_maps)
and each parameter swept (fastcdpr.core.design.sweeps)."""

import pandas as pd

from fastcdpr.core.design.columns import FRONT_COLUMNS
from fastcdpr.core.design.pareto import front_table
from fastcdpr.core.design.pose_maps import pose_map
from fastcdpr.core.design.steps import chosen_step, reference_of, step_search, with_step
from fastcdpr.core.design.sweeps import parameter_sweeps
from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.designs import problem_of
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
problem, settings = problem_of(snakemake.input.file, p.design["search"])
steps = {t: [read_parquet(path)[0] for path in snakemake.input[t]]
         for t in ("restarts", "history", "optimum", "check", "broken", "stages")}
tables = {t: pd.concat([with_step(table, k) for k, table in enumerate(parts)], ignore_index=True)
          for t, parts in steps.items() if t != "stages"}
tables["stages"] = steps["stages"][-1]
reference = reference_of(read_parquet(snakemake.input.reference)[0], problem)
front = (front_table(problem, settings.pareto, steps["optimum"], steps["check"], reference)
         if settings.pareto is not None else pd.DataFrame(columns=list(FRONT_COLUMNS)))
tables["front"] = front
chosen = chosen_step(tables["optimum"], front)
optimised = steps["optimum"][chosen].set_index("point").loc[["polished"], list(problem.names)].to_numpy(float)
designs = {"initial": problem.base_position(), "optimised": optimised}
tables["sweeps"] = parameter_sweeps(step_search(problem, settings, chosen, tables["stages"]["optimum"][:chosen],
                                                reference), designs)
tables["pose_map"] = pose_map(problem, designs)
log.info("design %s: the optimised design is step %d's\nstages:\n%s\nfront:\n%s", problem.name, chosen,
         tables["stages"].to_string(), front.to_string())
for name, table in tables.items():
    write_parquet(table, snakemake.output[name], dict(p.items()) | {"chosen_step": chosen}, seed=settings.pso.seed)
