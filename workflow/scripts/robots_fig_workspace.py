"""Rule robots_fig_workspace: FMI over x-y at up to four heights."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.robots import workspace_fmi
from fastcdpr.plotting.style import save

log = log_to(snakemake.log[0])
frame, meta = read_parquet(snakemake.input[0])
save(workspace_fmi(frame, meta["config"]["robot"]), snakemake.output[0])
log.info("wrote %s", snakemake.output[0])
