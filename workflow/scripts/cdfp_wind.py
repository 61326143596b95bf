"""Rule cdfp_wind: one seeded wind run for the three schemes (Figs. 15(d)-(f), 16)."""

import time

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.aux_study import run_wind, wind_model, wind_rule_inputs, wind_table
from fastcdpr.papers.cdfp.settings import Auxiliary

log = log_to(snakemake.log[0])
p = snakemake.params
# the fit's table is an input when geometry_source is "fitted"
cdfp, geometry, s, filt = wind_rule_inputs(p, getattr(snakemake.input, "fit", None), snakemake.input.davenport)
t0 = time.perf_counter()
run = run_wind(cdfp, Auxiliary.from_config(p.auxiliary), s, filt, [s.seed], keep=True)
log.info("wall time of one run, three schemes: %.3f s (not stored: timings vary)", time.perf_counter() - t0)
frame = wind_table(run, wind_model(s))
log.info("per scheme (kN):\n%s", frame.groupby("branches")["min_tension_kN"].agg(["min", "max"]))
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"adopted_geometry": geometry}, seed=s.seed)
