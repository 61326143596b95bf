"""Rules aas_telemetry_fig12-14: forces and relative errors along the trajectory."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.aas_telemetry import comparison_figure
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, _ = read_parquet(snakemake.input.samples)
save(comparison_figure(frame, snakemake.params.comparison), snakemake.output[0])
