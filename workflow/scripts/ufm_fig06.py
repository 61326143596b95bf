"""Rule ufm_fig06: Fig. 6 from the tension grid."""

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.style import save
from fastcdpr.plotting.ufm import fig06_tensions

log_to(snakemake.log[0])
frame, meta = read_parquet(snakemake.input[0])
bounds_N = (meta["config"]["model"]["tension_min_N"], meta["config"]["model"]["tension_max_N"])
save(fig06_tensions(frame, bounds_N), snakemake.output[0])
