"""Rule cdfp_margins: FMI / MMI over direction x zenith (Fig. 9), method II and a method I sub-grid."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import MapGrid
from fastcdpr.papers.cdfp.study import adopted_geometry, build_cdfp, margins_study

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
geometry = adopted_geometry(p.geometry, read_parquet(fit)[0] if fit else None)
log.info("geometry: %s", geometry)
frame = margins_study(build_cdfp(p.model, p.pitch_schedule, geometry), MapGrid.from_config(p.maps))
log.info("infeasible poses: %d of %d", (~frame["feasible"]).sum(), len(frame))
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"adopted_geometry": geometry})
