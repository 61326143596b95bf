"""Rule ufm_fig_disturbance: disturbance norms and minimum tensions at one configured tilt (Figs. 7/8)."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig_disturbance

log_to(snakemake.log[0])
save(fig_disturbance(read_parquet(snakemake.input[0])[0], snakemake.params.phi), snakemake.output[0])
