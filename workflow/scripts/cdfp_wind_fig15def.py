"""Rule cdfp_fig15def: Fig. 15(d)-(f) from the wind table."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig15def_wind_tensions
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
frame, meta = read_parquet(snakemake.input[0])
save(fig15def_wind_tensions(frame, meta["config"]["model"]["tension_min_N"] / 1e3), snakemake.output[0])
