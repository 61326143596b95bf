# Any cable robot (issue 13): the analyses of the robot files named in config `robots:`,
# one rule per analysis, results/robots/{robot}/*.parquet and one figure per robot.
from fastcdpr.robots import load_robot
from fastcdpr.studies.robots import grid_poses

ROBOTS = config.get("robots", {})
MAX_ROBOT_POSES = 200_000  # per grid: the stiffness rule holds about 12 structure matrices per pose


for _name in ROBOTS:  # refuse bad robot files, orientations and grid sizes before any job, naming the key
    _count = 1
    for _axis in ROBOTS[_name]["grid"].values():
        _count *= _axis[2]
    if _count > MAX_ROBOT_POSES:
        raise ValueError(f"config robots.{_name}.grid: {_count} poses, more than {MAX_ROBOT_POSES}")
    try:
        grid_poses(load_robot(robot_file(_name)), ROBOTS[_name]["grid"], ROBOTS[_name]["orientation_deg"])
    except (ValueError, OSError) as err:
        raise ValueError(f"config robots.{_name}: {err}") from None

ROBOT_ANALYSES = ("tensions", "margins", "interference", "stiffness")


wildcard_constraints:
    robot="|".join(ROBOTS) or "no-robot",
    analysis="|".join(ROBOT_ANALYSES),


rule robots_analysis:
    """Tensions, wrench-feasible workspace with FMI/MMI, interference, or stiffness and
    worst disturbance of one robot over its configured pose grid."""
    input:
        lambda wc: robot_file(wc.robot),
    output:
        "results/robots/{robot}/{analysis}.parquet",
    log:
        "results/logs/robots_{robot}_{analysis}.log",
    benchmark:
        "results/benchmarks/robots_analysis_{robot}_{analysis}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        settings=lambda wc: ROBOTS[wc.robot],
    script:
        "../scripts/robots_analysis.py"


rule robots_fig_workspace:
    """The robot's FMI over x-y at up to four heights, outside the workspace blank."""
    input:
        "results/robots/{robot}/margins.parquet",
    output:
        figure("robots_{robot}_workspace"),
    log:
        "results/logs/robots_fig_workspace_{robot}.log",
    benchmark:
        "results/benchmarks/robots_fig_workspace_{robot}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/robots_fig_workspace.py"


localrules:
    robots_fig_workspace,


for _name in ROBOTS:  # every robot's tables and figure are part of `rule all`
    for _analysis in ROBOT_ANALYSES:
        target(f"results/robots/{_name}/{_analysis}.parquet")
    target(f"results/figures/robots_{_name}_workspace.png")
