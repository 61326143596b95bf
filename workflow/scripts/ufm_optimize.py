"""Rule ufm_optimize: eq. (16) by the core's design search, its restarts gathered, the best
polished and checked by a grid of its neighbours (Search.finish), then what the paper study
adds: the active-edge enumeration (an independent check) and the paper's design beside them."""

from fastcdpr.core.design.search import Restarts, gather
from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.papers.ufm.dimensional import enumerate_active_edges, eq16_search, optimum_table, with_phi_Max
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.settings import Optimization, TiltSearch, bounds_from_config
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
opt = Optimization.from_config(p.optimize)
ufm, tilt = UFM.from_config(p.model, p.design), TiltSearch.from_config(p.search)
search = eq16_search(ufm, bounds_from_config(p.bounds), opt, tilt)
parts = [Restarts(*(read_parquet(path)[0] for path in paths))
         for paths in zip(snakemake.input.runs, snakemake.input.histories, snakemake.input.broken)]
result = search.finish(gather(parts))
log.info("optimum:\n%s\ncheck:\n%s\nbroken:\n%s", result.optimum.to_string(), result.check.to_string(),
         result.broken.to_string())
points = result.optimum.set_index("point")[list(result.names)]
edges = enumerate_active_edges(search, opt.min_radius_gap_m, opt.edge_samples)
log.info("edge enumeration: %s", edges)
paper = [p.paper_design[n] for n in result.names]
table = optimum_table(search, ufm, tilt, opt.min_radius_gap_m, {"pso": points.loc["pso"].to_numpy(float),
                      "pso_polished": points.loc["polished"].to_numpy(float), "edge_enumeration": edges, "paper": paper})
log.info("optimum table:\n%s", table.to_string())
check = {k: (bool(v) if k == "beaten" else float(v)) for k, v in result.check.iloc[0].items()}
write_parquet(with_phi_Max(search, result.history), snakemake.output.history, dict(p.items()), seed=opt.pso.seed)
write_parquet(table, snakemake.output.optimum, dict(p.items()) | {"grid_check": check}, seed=opt.pso.seed)
