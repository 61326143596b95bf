"""Rule aas_telemetry_compare: Table 6 comparisons, per-sample forces, fitted mass centre."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.core.telemetry.reader import read_telemetry
from fastcdpr.papers.aas.settings import (MassCentreFitSettings, mechanism_from_config, solver_from_config,
                                          telemetry_limits_from_config)
from fastcdpr.papers.aas.study import fitted_factor
from fastcdpr.papers.aas.telemetry_compare import compare
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
mech = mechanism_from_config(p.mechanism)
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
tel = read_telemetry(snakemake.input.telemetry, telemetry_limits_from_config(p.limits))
log.info("%s: %d samples, %d flagged exclude", tel.source, tel.time.size, int(tel.excluded.sum()))
solver = solver_from_config(p.solver["solver"], p.solver["aas"]["length_factors"])
result = compare(tel, mech, factor, solver, MassCentreFitSettings.from_config(p.fit), truth=p.truth)
log.info("mass centre:\n%s", result.mass_centre.to_string(index=False))
section = dict(p.items()) | {"attitude_factor": factor, "telemetry": tel.source}
for name in ("samples", "table6", "mass_centre"):
    write_parquet(getattr(result, name), snakemake.output[name], section)
