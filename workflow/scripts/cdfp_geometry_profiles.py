"""Rule cdfp_geometry_profiles: the fit cost profile of each fitted geometry parameter."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import GeometryFit, MapGrid
from fastcdpr.papers.cdfp.study import geometry_from_fit, geometry_profile_table

log = log_to(snakemake.log[0])
p = snakemake.params
best = geometry_from_fit(read_parquet(snakemake.input.fit)[0])
log.info("profiles around %s", best)
fit = GeometryFit.from_config(p.fit, p.constraints)
frame = geometry_profile_table(p.model, p.pitch_schedule, fit, MapGrid.from_config(p.maps), best)
log.info("profiles:\n%s", frame.to_string())
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"best": best})
