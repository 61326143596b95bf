"""Rule ufm_tension_grid: tensions of the paper's optimised design, and of ours if it differs."""

import numpy as np

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import TensionGrid
from fastcdpr.papers.ufm.mechanism import UFM, UFMDesign
from fastcdpr.papers.ufm.study import tension_grid_table

log = log_to(snakemake.log[0])
p = snakemake.params
optimum, _ = read_parquet(snakemake.input.optimum)
best = optimum[optimum["best"]].iloc[0]
designs = {"paper": UFM.from_config(p.model, p.paper_design)}
ours = {n: float(best[n]) for n in UFMDesign.names()}
# designs within 1 mm of each other are the same design
if not np.allclose([ours[n] for n in UFMDesign.names()], [p.paper_design[n] for n in UFMDesign.names()], atol=1e-3):
    designs["ours"] = UFM.from_config(p.model, ours)
log.info("designs on the grid: %s", list(designs))
write_parquet(tension_grid_table(designs, TensionGrid.from_config(p.grid)), snakemake.output[0], dict(p.items()) | {"ours": ours})
