"""Rule cdfp_timings: wall time per pose of method I and method II (sec. 4.3)."""

from fastcdpr.core.io import atomic_path, read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import MapGrid
from fastcdpr.papers.cdfp.study import adopted_geometry, build_cdfp, timing_markdown, timing_table

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
geometry = adopted_geometry(p.geometry, read_parquet(fit)[0] if fit else None)
frame = timing_table(build_cdfp(p.model, p.pitch_schedule, geometry), p.timing["poses_deg"], MapGrid.from_config(p.maps),
                     int(p.timing["repeats"]))
log.info("timings:\n%s", frame.to_string())
write_parquet(frame, snakemake.output.parquet, dict(p.items()) | {"adopted_geometry": geometry})
with atomic_path(snakemake.output.markdown) as tmp:
    tmp.write_text(timing_markdown(frame))
