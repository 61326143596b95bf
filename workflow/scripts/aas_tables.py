"""Rule aas_tables: Tables 2-5 (both methods at K1, K2 and along the two trajectories) and
the wall times of both methods (timings.parquet, kept apart: it varies run to run)."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.aas.study import (
    fitted_factor,
    mechanism_from_config,
    point_cases_table,
    timings_table,
    trajectories_table,
)

log = log_to(snakemake.log[0])
p = snakemake.params
mech = mechanism_from_config(p.mechanism)
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
log.info("attitude factor %.6f (from %s)", factor, snakemake.input.attitude_fit)
section = dict(p.items()) | {"attitude_factor": factor}
cases = point_cases_table(mech, p.poses, factor, p.length_factors, p.solver)
write_parquet(cases, snakemake.output.point_cases, section)
traj = trajectories_table(mech, p.trajectories, factor, p.length_factors, p.solver)
write_parquet(traj, snakemake.output.trajectories, section)
timings = timings_table(mech, p.poses, p.trajectories, factor, p.length_factors, p.solver, p.timing["repeats"])
log.info("wall times:\n%s", timings.to_string(index=False))
write_parquet(timings, snakemake.output.timings, section)
