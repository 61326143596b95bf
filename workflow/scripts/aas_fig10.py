"""Rule aas_fig10: Fig. 10 from the trajectories table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.aas import fig10_circle
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, _ = read_parquet(snakemake.input[0])
save(fig10_circle(frame), snakemake.output[0])
