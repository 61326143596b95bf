"""Rule ufm_fig09: the critical disturbance wrenches at one configured tilt."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig09_critical_wrenches

log_to(snakemake.log[0])
save(fig09_critical_wrenches(read_parquet(snakemake.input[0])[0], snakemake.params.phi), snakemake.output[0])
