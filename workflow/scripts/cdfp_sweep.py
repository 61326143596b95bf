"""Rule cdfp_rotation_sweep: tensions along the zenith sweep (Fig. 15(a)-(c)) and the force jump."""

import time

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.aux_study import adopted_cdfp, branch_sets, force_jump_table, sweep_table
from fastcdpr.papers.cdfp.settings import Auxiliary, Sweep

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
cdfp, geometry = adopted_cdfp(p.model, p.pitch_schedule, p.geometry, read_parquet(fit)[0] if fit else None)
t0 = time.perf_counter()
auxiliary, settings = Auxiliary.from_config(p.auxiliary), Sweep.from_config(p.sweep)
sweep = sweep_table(cdfp, auxiliary, settings)
mmi_min = auxiliary.mmi_min_mgr * cdfp.moment_unit_Nm
jump = force_jump_table(cdfp, branch_sets(auxiliary, cdfp.weight_N)["one"], settings, mmi_min)
log.info("wall time %.2f s (not stored: timings vary)", time.perf_counter() - t0)
log.info("minimum tensions (kN):\n%s", sweep.groupby(["rate_deg_s", "branches"])[["min_tension_kN", "min_tension_noiseless_kN"]].min())
log.info("force jump:\n%s", jump.to_string())
meta = dict(p.items()) | {"adopted_geometry": geometry}
write_parquet(sweep, snakemake.output.sweep, meta, seed=settings.seed)
write_parquet(jump, snakemake.output.jump, meta)
