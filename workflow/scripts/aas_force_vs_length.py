"""Rule aas_force_vs_length: F_l and F_z of the six cables against s_0 at one pose (Figs. 5-6)."""

from fastcdpr.core.io import read_parquet, write_parquet
from fastcdpr.papers.aas.mechanism import attitude_towards_point
from fastcdpr.papers.aas.settings import ForceVsLength, mechanism_from_config, solver_from_config
from fastcdpr.papers.aas.study import fitted_factor, force_vs_length_table
from fastcdpr.workflow.logs import log_to

log_to(snakemake.log[0])
p = snakemake.params
mech = mechanism_from_config(p.mechanism)
factor = fitted_factor(read_parquet(snakemake.input.attitude_fit)[0])
rotation = attitude_towards_point(p.position, mech.curvature_centre, factor)
frame = force_vs_length_table(mech, p.position, rotation, ForceVsLength.from_config(p.force_vs_length),
                              solver_from_config(p.solver, p.length_factors))
write_parquet(frame, snakemake.output[0], dict(p.items()) | {"attitude_factor": factor})
