"""Tension distribution of the 8-cable CoGiRo robot at a few poses."""

import numpy as np

import fastcdpr as fc
from fastcdpr.core.robots import statics
from fastcdpr.core.tension_distribution import tension_range

robot = fc.load_robot(fc.shipped_robot("cogiro"))
x = np.zeros((3, 6))
x[:, :3] = [[0.0, 0.0, 2.0], [3.0, 2.0, 1.5], [-5.0, 0.0, 3.0]]
for method in ("closed_form", "minimum_norm"):
    t = fc.tensions(robot, x, method=method)
    print(f"{method:13s} feasible {t.feasible}, |t| = {np.linalg.norm(t.tension, axis=-1).round(1)} N")
    print(np.round(t.tension, 1))
st = statics(robot, x)
print("LP range of each cable at the first pose (N):")
print(np.round(tension_range(st.A[0], st.q[0], robot.tension_min, robot.tension_max), 1))
