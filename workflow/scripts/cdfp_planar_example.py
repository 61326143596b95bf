"""Rule cdfp_planar_example: Figs. 5-7 data for the planar 3-cable suspended robot."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.papers.cdfp.settings import planar_robot
from fastcdpr.papers.cdfp.study import planar_example_table

log = log_to(snakemake.log[0])
p = snakemake.params
frame = planar_example_table(planar_robot(p.example))
state = frame[frame["element"] == "state"].iloc[0]
log.info("FMI method I %.6g N, method II %.6g N; redundant force-plane constraints: %s", state["fmi_method1_N"],
         state["fmi_method2_N"], frame.loc[frame["redundant"].fillna(False).astype(bool), "index"].tolist())
write_parquet(frame, snakemake.output[0], dict(p.items()))
