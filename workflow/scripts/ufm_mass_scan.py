"""Rule ufm_mass_scan: the mass blocks gathered into the scan, the in-bounds mass ranges and
the masses that give the paper's phi_Max."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import MassScan, TiltSearch
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.study import gathered_mass_scan, in_bounds_ranges, mass_matches

log = log_to(snakemake.log[0])
p = snakemake.params
designs = {name: UFM.from_config(p.model, d) for name, d in p.designs.items()}
scan = gathered_mass_scan([read_parquet(path)[0] for path in snakemake.input], designs)
settings = MassScan.from_config(p.scan)
ranges = in_bounds_ranges(designs, scan, settings)
log.info("in-bounds mass ranges:\n%s", ranges.to_string())
matches = mass_matches(designs, scan, settings, TiltSearch.from_config(p.search))
log.info("masses matching phi_Max = %s deg:\n%s", settings.match_phi_Max_deg, matches.to_string())
write_parquet(scan, snakemake.output.scan, dict(p.items()))
write_parquet(matches, snakemake.output.matches, dict(p.items()))
write_parquet(ranges, snakemake.output.ranges, dict(p.items()))
