"""Rule aas_telemetry_synthetic: synthetic telemetry of the Fig. 11 circle."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.papers.aas.settings import SyntheticTelemetry, mechanism_from_config, solver_from_config
from fastcdpr.papers.aas.study import fitted_factor
from fastcdpr.papers.aas.telemetry_synthetic import synthetic_telemetry
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
mech = mechanism_from_config(p.mechanism)
synthetic = SyntheticTelemetry.from_config(p.synthetic)
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
log.info("attitude factor %.6f; true mass centre %s m; seed %d", factor, p.synthetic["true_mass_centre_m"], synthetic.seed)
frame = synthetic_telemetry(mech, factor, synthetic, solver_from_config(p.solver["solver"], p.solver["aas"]["length_factors"]))
log.info("%d samples", len(frame))
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"attitude_factor": factor}, seed=synthetic.seed)
