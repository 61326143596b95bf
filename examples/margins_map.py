"""FMI/MMI of the CDFP over its direction x zenith map, from the robot file alone."""

import numpy as np
import yaml

import fastcdpr as fc
from fastcdpr.papers.cdfp.mechanism import CDFP, cdfp_poses

with open("config/config.yaml") as fh:
    section = yaml.safe_load(fh)["cdfp"]
robot = fc.load_robot(fc.shipped_robot("cdfp"))
theta, zenith = np.meshgrid(np.radians(np.arange(360.0)), np.radians(np.arange(51.0)), indexing="ij")
m = fc.margins(robot, cdfp_poses(CDFP.from_config(section), theta, zenith))
mg, mgr = robot.weight, robot.weight * np.linalg.norm(robot.platform_points[0])
print(f"max FMI {m.fmi.max() / mg:.3f} mg, max MMI {m.mmi.max() / mgr:.3f} mgr; "
      f"at zenith 50 deg: mean FMI {m.fmi[:, 50].mean() / mg:.3f} mg, min {m.fmi[:, 50].min() / mg:.3f} mg")
