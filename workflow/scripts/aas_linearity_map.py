"""Rule aas_linearity_map: the R^2 map from the linearity table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.aas import linearity_map
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, _ = read_parquet(snakemake.input[0])
save(linearity_map(frame), snakemake.output[0])
