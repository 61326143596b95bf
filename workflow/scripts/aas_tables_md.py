"""Rule aas_tables_md: results/aas/tables.md, Tables 2-5 and wall times beside the paper's."""

import yaml

from fastcdpr.io import atomic_path, read_parquet
from fastcdpr.logs import log_to
from fastcdpr.studies.aas import tables_markdown

log_to(snakemake.log[0])
with open(snakemake.input.paper_values) as f:
    entries = yaml.safe_load(f)
i = snakemake.input
text = tables_markdown(*(read_parquet(path)[0] for path in (i.attitude_fit, i.point_cases, i.trajectories, i.timings)), entries)
with atomic_path(snakemake.output[0]) as tmp:
    tmp.write_text(text)
