"""Rule cdfp_wind_readings: how each reading of the unstated wind parameters moves each statistic."""

import time

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.aux_study import adopted_cdfp, readings_table
from fastcdpr.papers.cdfp.settings import Auxiliary, wind_readings_from_config

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
cdfp, geometry = adopted_cdfp(p.model, p.pitch_schedule, p.geometry, read_parquet(fit)[0] if fit else None)
t0 = time.perf_counter()
readings = wind_readings_from_config(p.wind, p.servo)
frame = readings_table(cdfp, Auxiliary.from_config(p.auxiliary), readings, int(p.wind["readings_seeds"]))
log.info("wall time %.2f s (not stored: timings vary)", time.perf_counter() - t0)
log.info("medians:\n%s", frame.pivot_table(index="reading", columns=["branches", "statistic"], values="median").round(3)
         .to_string())
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"adopted_geometry": geometry})
