"""How sag changes the available wrench set of the six-tower FAST robot (aas paper's cabin,
the public FAST model's 120-1200 kN limits): FMI/MMI with catenary cables vs straight chords."""

import numpy as np

import fastcdpr as fc
from fastcdpr.core.robots import Poses

robot = fc.load_robot(fc.shipped_robot("fast_six_tower"))
heights = np.array([140.0, 145.0, 150.0, 155.0, 160.0])
positions = np.stack([np.zeros(5), np.zeros(5), heights], -1)
poses = Poses(positions, np.broadcast_to(np.eye(3), (5, 3, 3)))
m = fc.sag_margins(robot, poses, samples=33)
t = fc.tensions(robot, poses, method="iteration").tension
print(f"{'z [m]':>6s} {'FMI sag [kN]':>13s} {'chord':>8s} {'err':>6s} {'MMI sag [kNm]':>14s} {'chord':>8s} {'min T [kN]':>10s}")
for row in zip(heights, m.fmi / 1e3, m.fmi_chord / 1e3, m.fmi_error / 1e3, m.mmi / 1e3, m.mmi_chord / 1e3, t.min(-1) / 1e3):
    print("{:6.1f} {:13.2f} {:8.2f} {:6.2f} {:14.2f} {:8.2f} {:10.2f}".format(*row))
