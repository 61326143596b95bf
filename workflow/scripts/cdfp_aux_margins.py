"""Rule cdfp_aux_margins: FMI / MMI and optimal branch forces on the map (Figs. 12, 14)."""

import time
from dataclasses import replace

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import MapGrid
from fastcdpr.papers.cdfp.study import pose_grid_deg
from fastcdpr.papers.cdfp.aux_study import adopted_cdfp, aux_margins_study
from fastcdpr.papers.cdfp.settings import Auxiliary

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
cdfp, geometry = adopted_cdfp(p.model, p.pitch_schedule, p.geometry, read_parquet(fit)[0] if fit else None)
auxiliary = Auxiliary.from_config(p.auxiliary)
auxiliary = replace(auxiliary, lp=replace(auxiliary.lp, workers=snakemake.threads))
t0 = time.perf_counter()
frame = aux_margins_study(cdfp, auxiliary, *pose_grid_deg(MapGrid.from_config(p.maps)))
log.info("wall time %.2f s (not stored: timings vary)", time.perf_counter() - t0)
for key, g in frame.groupby(["branches", "optimizer"]):
    log.info("%s: %d poses, optimum infeasible at %d, outside the AWS at %d", key, len(g), (~g["optimum_feasible"]).sum(),
             (~g["feasible"]).sum())
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"adopted_geometry": geometry})
