"""Rule ufm_mass_scan: phi_Max and the workspace in-bounds claim against the platform mass."""

from fastcdpr.io import write_parquet
from fastcdpr.logs import log_to
from fastcdpr.mechanisms.ufm import UFM
from fastcdpr.studies.ufm import mass_matches, mass_scan_tables

log = log_to(snakemake.log[0])
p = snakemake.params
designs = {name: UFM.from_config(p.model, d) for name, d in p.designs.items()}
scan, ranges = mass_scan_tables(designs, p.scan, p.search)
log.info("in-bounds mass ranges:\n%s", ranges.to_string())
matches = mass_matches(designs, p.scan["match_design"], p.scan["match_phi_Max_deg"], scan, p.scan, p.search)
log.info("masses matching phi_Max = %s deg:\n%s", p.scan["match_phi_Max_deg"], matches.to_string())
write_parquet(scan, snakemake.output.scan, dict(p.items()))
write_parquet(matches, snakemake.output.matches, dict(p.items()))
write_parquet(ranges, snakemake.output.ranges, dict(p.items()))
