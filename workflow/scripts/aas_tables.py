"""Rule aas_tables: Tables 2-5 (both methods at K1, K2 and along the two trajectories) and
the wall times of both methods (timings.parquet, kept apart: it varies run to run)."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.papers.aas.settings import PointCases, Trajectories, mechanism_from_config, solver_from_config
from fastcdpr.papers.aas.study import fitted_factor, point_cases_table, timings_table, trajectories_table
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
mech = mechanism_from_config(p.mechanism)
poses, trajectories = PointCases.from_config(p.poses), Trajectories.from_config(p.trajectories)
solver = solver_from_config(p.solver, p.length_factors)
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
log.info("attitude factor %.6f (from %s)", factor, snakemake.input.attitude_fit)
section = dict(p.items()) | {"attitude_factor": factor}
write_parquet(point_cases_table(mech, poses, factor, solver), snakemake.output.point_cases, section)
write_parquet(trajectories_table(mech, trajectories, factor, solver), snakemake.output.trajectories, section)
timings = timings_table(mech, poses, trajectories, factor, solver, p.timing["repeats"])
log.info("wall times:\n%s", timings.to_string(index=False))
write_parquet(timings, snakemake.output.timings, section)
