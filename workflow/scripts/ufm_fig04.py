"""Rule ufm_fig04: Fig. 4 from the phi_max table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig04_phimax

log_to(snakemake.log[0])
frame, _ = read_parquet(snakemake.input[0])
save(fig04_phimax(frame), snakemake.output[0])
