"""Rule ufm_mass_scan_shard: phi_Max and the workspace tension range at the scan's masses of params.shard."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import MassScan, TiltSearch
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.workflow.shards import shard_units
from fastcdpr.papers.ufm.study import mass_scan_rows, scan_masses_kg

log = log_to(snakemake.log[0])
p = snakemake.params
designs = {name: UFM.from_config(p.model, d) for name, d in p.designs.items()}
scan = MassScan.from_config(p.scan)
masses = shard_units(scan_masses_kg(scan), p.shard)
log.info("masses %s .. %s kg (%d)", masses[0], masses[-1], len(masses))
write_parquet(mass_scan_rows(designs, masses, scan, TiltSearch.from_config(p.search)), snakemake.output[0], dict(p.items()))
