"""Rule ufm_fig05: Fig. 5 from the sensitivity table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig05_sensitivity

log_to(snakemake.log[0])
save(fig05_sensitivity(read_parquet(snakemake.input[0])[0]), snakemake.output[0])
