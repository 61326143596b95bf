"""Rule cdfp_fig_profiles: fit-cost profiles of the geometry parameters."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp import fig_geometry_profiles
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
save(fig_geometry_profiles(read_parquet(snakemake.input.profiles)[0]), snakemake.output[0])
