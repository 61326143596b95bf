"""Rule cdfp_fig09: Fig. 9 from the margins table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp import fig09_fmi_mmi
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig09_fmi_mmi(read_parquet(snakemake.input[0])[0]), snakemake.output[0])
