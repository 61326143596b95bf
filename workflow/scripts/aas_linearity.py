"""Rule aas_linearity: R^2 of F_z vs F_l over the workspace, for each s_0 range."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.aas.study import fitted_factor, linearity_minimum, linearity_table, mechanism_from_config

log = log_to(snakemake.log[0])
p = snakemake.params
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
frame = linearity_table(mechanism_from_config(p.mechanism), p.linearity, factor, p.solver)
for name in p.linearity["s0_factor_ranges"]:
    row = linearity_minimum(frame, name)
    log.info("%s range: min R^2 = %.12f at zenith %g deg, azimuth %g deg, cable %d", name, row["r_squared"],
             row["zenith_deg"], row["azimuth_deg"], row["cable"])
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"attitude_factor": factor})
