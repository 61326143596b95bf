"""Rule cdfp_fig07: Fig. 7 from the planar example table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp import fig07_planar_hyperplanes
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig07_planar_hyperplanes(read_parquet(snakemake.input[0])[0]), snakemake.output[0])
