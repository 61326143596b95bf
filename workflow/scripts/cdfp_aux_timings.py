"""Rule cdfp_aux_timings: wall times of the issue-7 computations (not baseline-compared)."""

from fastcdpr.core.io import atomic_path, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import MapGrid
from fastcdpr.papers.cdfp.study import pose_grid_deg
from fastcdpr.papers.cdfp.aux_study import aux_timing_markdown, aux_timing_table, wind_rule_inputs
from fastcdpr.papers.cdfp.settings import Auxiliary

log = log_to(snakemake.log[0])
p = snakemake.params
# the fit's table is an input when geometry_source is "fitted"
cdfp, geometry, s, filt = wind_rule_inputs(p, getattr(snakemake.input, "fit", None), snakemake.input.davenport)
frame = aux_timing_table(cdfp, Auxiliary.from_config(p.auxiliary), pose_grid_deg(MapGrid.from_config(p.maps)), s, filt, int(p.wind["ensemble_seeds"]),
                         int(p.repeats), snakemake.threads)
log.info("timings:\n%s", frame.to_string())
write_parquet(frame, snakemake.output.parquet, dict(p.items()) | {"adopted_geometry": geometry})
with atomic_path(snakemake.output.markdown) as tmp:
    tmp.write_text(aux_timing_markdown(frame))
