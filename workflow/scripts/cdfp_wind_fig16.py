"""Rule cdfp_fig16: Fig. 16 from the wind table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig16_wind_force
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig16_wind_force(read_parquet(snakemake.input[0])[0]), snakemake.output[0])
