"""Rule cdfp_fig15abc: Fig. 15(a)-(c) from the sweep and force-jump tables."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig15abc_sweep
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig15abc_sweep(read_parquet(snakemake.input.sweep)[0], read_parquet(snakemake.input.jump)[0]), snakemake.output[0])
