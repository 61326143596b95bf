"""Rule cdfp_fig12: Fig. 12 from the auxiliary margins table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig12_one_branch
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig12_one_branch(read_parquet(snakemake.input[0])[0]), snakemake.output[0])
