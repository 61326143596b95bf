"""Rule ufm_sobol: the shards' phi_Max in one table, and the Sobol indices from it."""

import pandas as pd

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.ufm.settings import Sobol
from fastcdpr.papers.ufm.sobol import sobol_table

log = log_to(snakemake.log[0])
s = snakemake.params.sobol
designs = pd.concat([read_parquet(path)[0] for path in snakemake.input], ignore_index=True)
sobol = Sobol.from_config(s)
indices = sobol_table(designs, sobol.parameters, sobol.bootstrap, sobol.seed)
log.info("Sobol indices of phi_Max (%d designs):\n%s", len(designs), indices.round(4).to_string())
write_parquet(designs, snakemake.output.designs, {"sobol": s}, seed=sobol.seed)
write_parquet(indices, snakemake.output.indices, {"sobol": s}, seed=sobol.seed)
