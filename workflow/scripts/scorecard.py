"""Rule scorecard: results/scorecard.{parquet,md}."""

import yaml

from fastcdpr import scorecard
from fastcdpr.io import atomic_path, write_parquet
from fastcdpr.logs import log_to
from fastcdpr.uncertainty import FEEDS, inferred_value

log = log_to(snakemake.log[0])
with open(snakemake.input.paper_values) as f:
    entries = yaml.safe_load(f)
with open(snakemake.input.paper_inputs) as f:
    paper_inputs = yaml.safe_load(f)
tables, variants = scorecard.read_inputs({k: v for k, v in snakemake.input.items() if k not in ("paper_values", "paper_inputs")})
feeds = {name: FEEDS[inferred_value(name)] for name in variants}
card = scorecard.with_bands(scorecard.build(entries, tables, paper_inputs), entries, tables, variants, feeds)
log.info("bands on %d rows", (card["band_from"] != "").sum())
log.info("scorecard: %s", card["status"].value_counts().to_dict())
write_parquet(card, snakemake.output.parquet, {"paper_values": snakemake.input.paper_values, "paper_inputs": snakemake.input.paper_inputs})
with atomic_path(snakemake.output.markdown) as tmp:
    tmp.write_text(scorecard.to_markdown(card))
