"""Rule aas_telemetry_table6_md: results/aas_telemetry/table6.md."""

import yaml

from fastcdpr.io import atomic_path, read_parquet
from fastcdpr.logs import log_to
from fastcdpr.telemetry.report import table6_markdown

log_to(snakemake.log[0])
table6, provenance = read_parquet(snakemake.input.table6)
mass_centre, _ = read_parquet(snakemake.input.mass_centre)
with open(snakemake.input.paper_values) as f:
    paper_values = yaml.safe_load(f)
source = provenance.get("config", {}).get("telemetry", "?")
with atomic_path(snakemake.output[0]) as tmp:
    tmp.write_text(table6_markdown(table6, mass_centre, paper_values, source))
