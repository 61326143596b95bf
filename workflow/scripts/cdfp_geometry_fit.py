"""Rule cdfp_geometry_fit: reconstruct the missing Table A1 by fitting the geometry."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import GeometryFit, MapGrid
from fastcdpr.papers.cdfp.study import geometry_fit_tables

log = log_to(snakemake.log[0])
p = snakemake.params
candidates, residuals = geometry_fit_tables(p.model, p.pitch_schedule, p.constraints,
                                           GeometryFit.from_config(p.fit, p.constraints), MapGrid.from_config(p.maps))
log.info("candidates:\n%s", candidates.to_string())
log.info("residuals of the best geometry:\n%s", residuals.to_string())
write_parquet(candidates, snakemake.output.fit, dict(p.items()))
write_parquet(residuals, snakemake.output.residuals, dict(p.items()))
