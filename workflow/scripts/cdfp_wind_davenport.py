"""Rule cdfp_davenport_fit: the Davenport spectrum and its fitted rational filter."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.aux_study import davenport_fit_table
from fastcdpr.papers.cdfp.settings import WindSettings

log = log_to(snakemake.log[0])
p = snakemake.params
frame = davenport_fit_table(WindSettings.from_config(p.wind))
log.info("filter:\n%s", frame[frame["element"] != "curve"].dropna(axis=1, how="all").to_string())
write_parquet(frame, snakemake.output[0], dict(p.items()))
