"""Rule aas_fig05: Fig. 5 from the force-vs-length table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.aas import fig05_force_vs_length
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, _ = read_parquet(snakemake.input[0])
save(fig05_force_vs_length(frame), snakemake.output[0])
