"""Rule cdfp_fig_wind_ensemble: the ensemble spread with the paper's values."""

import yaml

from fastcdpr.io import read_parquet
from fastcdpr.logs import log_to
from fastcdpr.plotting.cdfp_aux import fig_wind_ensemble, paper_wind_values
from fastcdpr.plotting.style import save

log_to(snakemake.log[0])
with open(snakemake.input.paper_values) as f:
    paper = paper_wind_values(yaml.safe_load(f))
frame, provenance = read_parquet(snakemake.input.ensemble)
bound_kN = provenance["config"]["model"]["tension_min_N"] / 1e3  # cdfp.model, as the scorecard's rows
save(fig_wind_ensemble(frame, paper, bound_kN), snakemake.output[0])
