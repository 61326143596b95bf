"""Rule report_tables: the scorecard page and the tables that the report's captions include."""

from pathlib import Path

from fastcdpr.io import atomic_path, read_parquet
from fastcdpr.logs import log_to
from fastcdpr.report import figure_rows, rst_table, scorecard_html, status_counts

log = log_to(snakemake.log[0])
card, _ = read_parquet(snakemake.input.scorecard)


def write(path, text):
    with atomic_path(path) as tmp:
        tmp.write_text(text)


write(snakemake.output.html, scorecard_html(card))
write(snakemake.output.counts, rst_table(status_counts(card), "Scorecard rows by status"))
for path in snakemake.output.rows:  # params.rows: figure (caption stem) -> pattern of its scorecard rows
    name = Path(path).stem
    rows = figure_rows(card, snakemake.params.rows[name])
    write(path, rst_table(rows, "The scorecard rows of this figure"))
    log.info("%s: %d scorecard rows", name, len(rows))
