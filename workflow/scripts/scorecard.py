"""Rule scorecard: results/scorecard.{parquet,md}, and the scorecard page and the tables that the
report's captions include."""

from pathlib import Path

import yaml

from fastcdpr.workflow import scorecard
from fastcdpr.core.io import atomic_path, read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.workflow.report import figure_rows, rst_table, scorecard_html, status_counts
from fastcdpr.workflow.uncertainty import FEEDS, inferred_value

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


def write(path, text):
    with atomic_path(path) as tmp:
        tmp.write_text(text)


write(snakemake.output.markdown, scorecard.to_markdown(card))
card, _ = read_parquet(snakemake.output.parquet)  # the report shows the table as stored
write(snakemake.output.html, scorecard_html(card))
write(snakemake.output.counts, rst_table(status_counts(card), "Scorecard rows by status"))
for path in snakemake.output.rows:  # params.rows: figure (caption stem) -> pattern of its scorecard rows
    name = Path(path).stem
    rows = figure_rows(card, snakemake.params.rows[name])
    write(path, rst_table(rows, "The scorecard rows of this figure"))
    log.info("%s: %d scorecard rows", name, len(rows))
