"""Rule aas_fig06: Fig. 6 from the force-vs-length table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.aas import fig06_fz_vs_fl
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, _ = read_parquet(snakemake.input[0])
save(fig06_fz_vs_fl(frame), snakemake.output[0])
