"""Rule cdfp_fig08: Fig. 8 from the planar tables (with and without the branch)."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig08_planar_aux
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig08_planar_aux(read_parquet(snakemake.input.aux)[0], read_parquet(snakemake.input.planar)[0]), snakemake.output[0])
