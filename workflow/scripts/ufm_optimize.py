"""Rule ufm_optimize: eq. (16), the best of the PSO restarts, a polish from its answer, and an
edge enumeration."""

import pandas as pd

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.papers.ufm.mechanism import UFM
from fastcdpr.papers.ufm.restarts import best_restart
from fastcdpr.papers.ufm.settings import Optimization, TiltSearch, bounds_from_config
from fastcdpr.papers.ufm.study import DesignProblem, enumerate_active_edges, optimum_table, polish
from fastcdpr.workflow.logs import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
opt = Optimization.from_config(p.optimize)
problem = DesignProblem(UFM.from_config(p.model, p.design), opt.parameters, bounds_from_config(p.bounds),
                        opt.min_radius_gap_m, TiltSearch.from_config(p.search))
runs = pd.concat([read_parquet(path)[0] for path in snakemake.input.runs], ignore_index=True)
histories = pd.concat([read_parquet(path)[0] for path in snakemake.input.histories], ignore_index=True)
pso, history = best_restart(runs, histories, opt.parameters)
log.info("PSO, best of %d restart(s): %s -> %s", len(runs), pso, problem.evaluate(pso))
polished = polish(problem, pso, opt.polish_max_evaluations)
log.info("polish: %s -> %s", polished, problem.evaluate(polished))
edges = enumerate_active_edges(problem, opt.edge_samples)
log.info("edge enumeration: %s -> %s", edges, problem.evaluate(edges))
paper = [p.paper_design[n] for n in opt.parameters]
table = optimum_table(problem, {"pso": pso, "pso_polished": polished, "edge_enumeration": edges, "paper": paper})
write_parquet(history, snakemake.output.history, dict(p.items()), seed=opt.pso.seed)
write_parquet(table, snakemake.output.optimum, dict(p.items()), seed=opt.pso.seed)
