"""Rule cdfp_wind_ensemble: the sec. 5 statistics for every seed of the ensemble."""

import time

from fastcdpr.io import read_parquet, write_parquet
from fastcdpr.logs import log_to
from fastcdpr.studies.cdfp_aux import adopted_cdfp, ensemble_table, filter_from_table, run_wind, spread, wind_settings

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
cdfp, geometry = adopted_cdfp(p.model, p.pitch_schedule, p.geometry, read_parquet(fit)[0] if fit else None)
s = wind_settings(p.wind, p.servo)
filt = filter_from_table(read_parquet(snakemake.input.davenport)[0])
seeds = range(int(p.wind["ensemble_seeds"]))
t0 = time.perf_counter()
frame = ensemble_table(run_wind(cdfp, p.auxiliary, s, filt, seeds, keep=False), seeds)
log.info("wall time of %d seeds: %.2f s (not stored: timings vary)", len(seeds), time.perf_counter() - t0)
log.info("spread:\n%s", spread(frame).to_string())
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"adopted_geometry": geometry})
