"""Rule cdfp_fig10: Fig. 10 from the hulls table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp import fig10_hulls
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, meta = read_parquet(snakemake.input[0])
save(fig10_hulls(frame, meta["config"]["hulls"]), snakemake.output[0])
