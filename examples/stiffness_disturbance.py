"""Stiffness and the first-order worst disturbance of the UFM's optimised design."""

import numpy as np
import yaml

import fastcdpr as fc
from fastcdpr.papers.ufm.robot import ufm_poses

with open("config/config.yaml") as fh:
    ufm = yaml.safe_load(fh)["ufm"]
dist = ufm["disturbance"]
robot = fc.load_robot(fc.shipped_robot("ufm_optimised_paper"))
poses = ufm_poses(ufm["designs"]["optimised_paper"], np.radians([0.0, 30.0, 60.0]), np.radians(50.0))
ea = dist["elastic_modulus_Pa"] * dist["cable_area_m2"]
k = fc.stiffness(robot, poses, ea_N=ea)
print("translational stiffness diagonal (N/m):", np.round(np.diagonal(k.stiffness[..., :3, :3], axis1=-2, axis2=-1), 0))
w = fc.disturbance_worst_case(robot, poses, dist["moment_ratio"], ea_N=ea)
print("worst disturbance force (N):", np.round(w.force_N, 1), "(", np.round(w.force_N / robot.weight, 4), "mg ), cable", w.cable + 1)
