"""Rule robots_analysis: one analysis table of one robot over its pose grid."""

from fastcdpr.io import write_parquet
from fastcdpr.logs import log_to
from fastcdpr.robots import load_robot
from fastcdpr.studies import robots as study

log = log_to(snakemake.log[0])
s = snakemake.params.settings
analysis = snakemake.wildcards.analysis
robot = load_robot(snakemake.input[0])
x = study.grid_poses(robot, s["grid"], s["orientation_deg"])
log.info("%s: %s over %d poses (%d cables)", robot.name, analysis, len(x), robot.m)
if analysis == "tensions":
    frame = study.tension_table(robot, x, s["tension_method"])
elif analysis == "margins":
    frame = study.margins_table(robot, x)
elif analysis == "interference":
    frame = study.interference_table(robot, x)
else:
    frame = study.stiffness_table(robot, x, s["tension_method"], s["ea_N"], s["moment_ratio_m"])
if "feasible" in frame:
    log.info("feasible poses: %d of %d", frame["feasible"].sum(), len(frame))
write_parquet(frame, snakemake.output[0], dict(s) | {"robot": robot.name, "analysis": analysis})
