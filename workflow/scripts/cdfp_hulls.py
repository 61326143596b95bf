"""Rule cdfp_hulls: force and moment hulls at one pose (Fig. 10) and the six-cable AWS counts."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.study import adopted_geometry, aws_summary_table, build_cdfp, hulls_table

log = log_to(snakemake.log[0])
p = snakemake.params
fit = getattr(snakemake.input, "fit", None)  # present when geometry_source is "fitted"
geometry = adopted_geometry(p.geometry, read_parquet(fit)[0] if fit else None)
cdfp = build_cdfp(p.model, p.pitch_schedule, geometry)
pose = (p.hulls["theta_deg"], p.hulls["zenith_deg"])
hulls = hulls_table(cdfp, *pose)
aws = aws_summary_table(cdfp, *pose)
log.info("AWS at %s deg:\n%s", pose, aws.to_string())
meta = dict(p.items()) | {"adopted_geometry": geometry}
write_parquet(hulls, snakemake.output.hulls, meta)
write_parquet(aws, snakemake.output.aws, meta)
