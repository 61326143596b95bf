"""Rule cdfp_aux_timings: wall times of the issue-7 computations (not baseline-compared)."""

from fastcdpr.io import atomic_path, read_parquet, write_parquet
from fastcdpr.logs import log_to
from fastcdpr.studies.cdfp import pose_grid_deg
from fastcdpr.studies.cdfp_aux import adopted_cdfp, aux_timing_markdown, aux_timing_table, filter_from_table, wind_settings

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
cdfp, geometry = adopted_cdfp(p.model, p.pitch_schedule, p.geometry, read_parquet(fit)[0] if fit else None)
s = wind_settings(p.wind, p.servo)
filt = filter_from_table(read_parquet(snakemake.input.davenport)[0])
frame = aux_timing_table(cdfp, p.auxiliary, pose_grid_deg(p.maps), s, filt, int(p.wind["ensemble_seeds"]),
                         int(p.repeats), snakemake.threads)
log.info("timings:\n%s", frame.to_string())
write_parquet(frame, snakemake.output.parquet, dict(p.items()) | {"adopted_geometry": geometry})
with atomic_path(snakemake.output.markdown) as tmp:
    tmp.write_text(aux_timing_markdown(frame))
