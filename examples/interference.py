"""Cable-cable distances of the straight FAST model along a line across the workspace."""

import numpy as np

import fastcdpr as fc

robot = fc.load_robot(fc.shipped_robot("fast_straight"))
x = np.zeros((5, 6))
x[:, 0] = np.linspace(-100.0, 100.0, 5)
x[:, 2] = 140.0
res = fc.interference(robot, x)
for xi, d in zip(x[:, 0], res.min_cable_cable):
    print(f"x = {xi:6.1f} m: closest cables {d:6.2f} m apart")
