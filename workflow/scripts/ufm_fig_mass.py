"""Rule ufm_fig_mass: phi_Max against mass, with the in-bounds range."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig_mass_scan

log_to(snakemake.log[0])
scan, meta = read_parquet(snakemake.input.scan)
ranges, _ = read_parquet(snakemake.input.ranges)
config = meta["config"]
save(fig_mass_scan(scan, ranges, config["model"]["mass_kg"], config["scan"]["workspace_phi_deg"]), snakemake.output[0])
