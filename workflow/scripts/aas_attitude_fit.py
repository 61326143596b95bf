"""Rule aas_attitude_fit: the attitude-rule factor fitted to the paper's Table 3."""

from fastcdpr.core.io import write_parquet
from fastcdpr.papers.aas.settings import AttitudeFit, mechanism_from_config
from fastcdpr.papers.aas.study import attitude_fit_table, fitted_factor
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
attitude = AttitudeFit.from_config(p.attitude, p.table3_kN)
frame = attitude_fit_table(mechanism_from_config(p.mechanism), p.position, attitude, p.length_factors)
for fit_data, part in frame.groupby("fit_data"):
    log.info("fit to the %s row: factor %.6f, max |residual| %.4f %%", fit_data, part["factor"].iloc[0],
             part["relative_residual_pct"].abs().max())
log.info("used factor: %.6f", fitted_factor(frame))
write_parquet(frame, snakemake.output[0], dict(p.items()))
