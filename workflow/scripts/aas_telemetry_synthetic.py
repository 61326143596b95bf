"""Rule aas_telemetry_synthetic: synthetic telemetry of the Fig. 11 circle."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.aas.study import fitted_factor, mechanism_from_config
from fastcdpr.papers.aas.telemetry_settings import solver_settings
from fastcdpr.papers.aas.telemetry_synthetic import synthetic_telemetry

log = log_to(snakemake.log[0])
p = snakemake.params
mech = mechanism_from_config(p.mechanism)
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
log.info("attitude factor %.6f; true mass centre %s m; seed %d", factor, p.synthetic["true_mass_centre_m"], p.synthetic["seed"])
frame = synthetic_telemetry(mech, factor, p.synthetic, solver_settings(p.solver)["iteration"])
log.info("%d samples", len(frame))
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"attitude_factor": factor}, seed=p.synthetic["seed"])
