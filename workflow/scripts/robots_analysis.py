"""Rule robots_analysis: the four analysis tables of one robot over its pose grid."""

from fastcdpr.core.io import write_parquet
from fastcdpr.workflow.logs import log_to
from fastcdpr.core.robots import load_robot
from fastcdpr.core import grid_analysis as study

log = log_to(snakemake.log[0])
s = snakemake.params.settings
robot = load_robot(snakemake.input[0])
x = study.grid_poses(robot, s["grid"], s["orientation_deg"])
limits = snakemake.config["limits"]
tables = {
    "tensions": lambda: study.tension_table(robot, x, s["tension_method"], limits),
    "margins": lambda: study.margins_table(robot, x, limits),
    "interference": lambda: study.interference_table(robot, x),
    "stiffness": lambda: study.stiffness_table(robot, x, s["tension_method"], s["ea_N"], s["moment_ratio_m"], limits),
}
for analysis, path in snakemake.output.items():
    log.info("%s: %s over %d poses (%d cables)", robot.name, analysis, len(x), robot.m)
    frame = tables[analysis]()
    if "feasible" in frame:
        log.info("feasible poses: %d of %d", frame["feasible"].sum(), len(frame))
    write_parquet(frame, path, dict(s) | {"robot": robot.name, "analysis": analysis})
