"""Rule cdfp_fig14: Fig. 14 from the auxiliary margins table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig14_three_branches
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, provenance = read_parquet(snakemake.input[0])
save(fig14_three_branches(frame, provenance["config"]["auxiliary"]["mmi_min_mgr"]), snakemake.output[0])
