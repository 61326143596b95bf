"""Rules ufm_fig07 / ufm_fig08: disturbance norms and minimum tensions at one tilt."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig_disturbance

log_to(snakemake.log[0])
number = {30.0: 7, 50.0: 8}[snakemake.params.phi]
save(fig_disturbance(read_parquet(snakemake.input[0])[0], snakemake.params.phi, number), snakemake.output[0])
