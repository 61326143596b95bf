"""Rule cdfp_fig_davenport: the spectrum beside the fitted filter."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig_davenport_fit
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig_davenport_fit(read_parquet(snakemake.input[0])[0]), snakemake.output[0])
