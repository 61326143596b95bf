"""Rule cdfp_fig06: Fig. 6 from the planar example table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp import fig06_planar_decomposition
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig06_planar_decomposition(read_parquet(snakemake.input[0])[0]), snakemake.output[0])
