"""Rule aas_fig09: Fig. 9 from the trajectories table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.aas import fig09_line
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, _ = read_parquet(snakemake.input[0])
save(fig09_line(frame), snakemake.output[0])
