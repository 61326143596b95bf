"""Rule cdfp_wind_ensemble_shard: the sec. 5 statistics for the seeds of params.shard of the ensemble."""

import time

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.shards import shard_units
from fastcdpr.papers.cdfp.aux_study import ensemble_table, run_wind, spread, wind_rule_inputs
from fastcdpr.papers.cdfp.settings import Auxiliary

log = log_to(snakemake.log[0])
p = snakemake.params
# the fit's table is an input when geometry_source is "fitted"
cdfp, geometry, s, filt = wind_rule_inputs(p, getattr(snakemake.input, "fit", None), snakemake.input.davenport)
seeds = shard_units(p.seeds, p.shard)
t0 = time.perf_counter()
frame = ensemble_table(run_wind(cdfp, Auxiliary.from_config(p.auxiliary), s, filt, seeds, keep=False), seeds)
log.info("wall time of %d seeds: %.2f s (not stored: timings vary)", len(seeds), time.perf_counter() - t0)
log.info("spread:\n%s", spread(frame).to_string())
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"adopted_geometry": geometry})
