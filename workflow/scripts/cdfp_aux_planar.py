"""Rule cdfp_planar_aux: Fig. 8 data, the planar robot with one RPR branch."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import PlanarBranch, planar_robot
from fastcdpr.papers.cdfp.aux_study import planar_aux_table

log = log_to(snakemake.log[0])
p = snakemake.params
frame = planar_aux_table(planar_robot(p.example), PlanarBranch.from_config(p.branch))
opt = frame[frame["element"] == "optimum"].iloc[0]
log.info("optimal branch force %.4g N: FMI %.4g N (%.4g N without the branch)", opt["force_N"], opt["fmi_N"],
         opt["fmi_zero_force_N"])
write_parquet(frame, snakemake.output[0], dict(p.items()))
