"""Rule aas_linearity: R^2 of F_z vs F_l over the workspace, for each s_0 range."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.papers.aas.settings import Linearity, mechanism_from_config, solver_from_config
from fastcdpr.papers.aas.study import fitted_factor, linearity_minimum, linearity_table
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
linearity = Linearity.from_config(p.linearity)
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
frame = linearity_table(mechanism_from_config(p.mechanism), linearity, factor, solver_from_config(p.solver))
for name in linearity.s0_factor_ranges:
    row = linearity_minimum(frame, name)
    log.info("%s range: min R^2 = %.12f at zenith %g deg, azimuth %g deg, cable %d", name, row["r_squared"],
             row["zenith_deg"], row["azimuth_deg"], row["cable"])
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"attitude_factor": factor})
