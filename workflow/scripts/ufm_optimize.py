"""Rule ufm_optimize: eq. (16) by PSO, a polish from its answer, and an edge enumeration."""

from fastcdpr.io import write_parquet
from fastcdpr.logs import log_to
from fastcdpr.mechanisms.ufm import UFM
from fastcdpr.optimize import PSOSettings
from fastcdpr.studies.ufm import DesignProblem, enumerate_active_edges, optimise_pso, optimum_table, polish

log = log_to(snakemake.log[0])
p = snakemake.params
opt = p.optimize
problem = DesignProblem(UFM.from_config(p.model, p.design), opt["parameters"], p.bounds, opt["min_radius_gap_m"], p.search)
log.info("PSO on eq. (16): %s", opt["pso"])
pso, history = optimise_pso(problem, PSOSettings.from_config(opt["pso"]))
log.info("PSO: %s -> %s", pso, problem.evaluate(pso))
polished = polish(problem, pso, opt["verify"]["polish_max_evaluations"])
log.info("polish: %s -> %s", polished, problem.evaluate(polished))
edges = enumerate_active_edges(problem, opt["verify"]["edge_samples"])
log.info("edge enumeration: %s -> %s", edges, problem.evaluate(edges))
paper = [p.paper_design[n] for n in opt["parameters"]]
table = optimum_table(problem, {"pso": pso, "pso_polished": polished, "edge_enumeration": edges, "paper": paper})
write_parquet(history, snakemake.output.history, dict(p.items()), seed=opt["pso"]["seed"])
write_parquet(table, snakemake.output.optimum, dict(p.items()), seed=opt["pso"]["seed"])
