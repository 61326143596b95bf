"""The objective map of designs over their task: at each task pose, the force and moment
margin indices of the platform's weight (cdfp paper eq (7), :func:`fastcdpr.core.api.margins`;
negative outside the wrench-feasible workspace) and whether the pose is feasible, for a few
named designs (e.g. the initial and the optimised one). The measures of a design file reduce
these poses to one value per design (the feasible fraction, the minimum FMI); this keeps each
pose, so a figure shows where over the task a design gains or loses."""

import numpy as np
import pandas as pd

from fastcdpr.core import api

COLUMNS = ("design", "pose", "fmi_N", "mmi_Nm", "feasible")


def pose_map(problem, designs: dict[str, np.ndarray]) -> pd.DataFrame:
    """A row per (design, task pose): ``design`` (a name of ``designs``: positions (1, d) or
    (d,)), ``pose`` (the task's index), the pose's coordinates (a grid, list or region task:
    ``x_m``, ``y_m``, ``z_m``; an angles task: ``azimuth_deg``, ``tilt_deg``), ``fmi_N``,
    ``mmi_Nm`` and ``feasible``. Empty (those columns only) for a problem without a task."""
    task = problem.task
    if task is None:
        return pd.DataFrame(columns=list(COLUMNS))
    x = np.vstack([np.asarray(p, float).reshape(1, -1) for p in designs.values()])
    design = problem.space.decode(x)
    poses = task.poses(design)
    with np.errstate(invalid="ignore", divide="ignore"):
        margins = api.margins(design.robot, poses)
    shape = (len(x), task.size)
    if task.kind == "angles":
        where = {"azimuth_deg": np.degrees(task.azimuth), "tilt_deg": np.degrees(task.tilt)}
    else:
        position = np.asarray(poses.position, float).reshape(-1, task.size, 3)[0]
        where = {"x_m": position[:, 0], "y_m": position[:, 1], "z_m": position[:, 2]}
    table = pd.DataFrame({"design": np.repeat(list(designs), task.size), "pose": np.tile(np.arange(task.size), len(x)),
                          **{k: np.tile(v, len(x)) for k, v in where.items()}})
    for column, values in (("fmi_N", margins.fmi), ("mmi_Nm", margins.mmi), ("feasible", margins.feasible)):
        table[column] = np.broadcast_to(values, shape).ravel()
    return table
