"""A robot of your own, written as YAML text, through every analysis of the API."""

import numpy as np

import fastcdpr as fc
from fastcdpr.core.robots import robot_from_text

TEXT = """
name: my_crane
gravity_m_per_s2: 9.81
pose: {orientation: zyx}
frame_points_m: {U1: [4.0, 4.0, 3.0], U2: [-4.0, 4.0, 3.0], U3: [-4.0, -4.0, 3.0], U4: [4.0, -4.0, 3.0],
                 L1: [4.0, 4.0, 0.0], L2: [-4.0, 4.0, 0.0], L3: [-4.0, -4.0, 0.0], L4: [4.0, -4.0, 0.0]}
platform_points_m: {t1: [0.3, 0.3, 0.1], t2: [-0.3, 0.3, 0.1], t3: [-0.3, -0.3, 0.1], t4: [0.3, -0.3, 0.1],
                    b1: [0.3, 0.3, -0.1], b2: [-0.3, 0.3, -0.1], b3: [-0.3, -0.3, -0.1], b4: [0.3, -0.3, -0.1]}
platform: {mass_kg: 50.0, centre_of_mass_m: [0.0, 0.0, 0.05], body_edges: [[t1, t2], [t2, t3], [t3, t4], [t4, t1]]}
cable_defaults: {model: straight, tension_min_N: 20.0, tension_max_N: 3000.0, ea_N: 2.0e+5}
cables:  # crossed: each upper corner pulls the next top corner, each lower corner the previous bottom one
- {name: u1, frame_point: U1, platform_point: t2}
- {name: u2, frame_point: U2, platform_point: t3}
- {name: u3, frame_point: U3, platform_point: t4}
- {name: u4, frame_point: U4, platform_point: t1}
- {name: l1, frame_point: L1, platform_point: b4}
- {name: l2, frame_point: L2, platform_point: b1}
- {name: l3, frame_point: L3, platform_point: b2}
- {name: l4, frame_point: L4, platform_point: b3}
"""
robot = robot_from_text(TEXT, "my_crane.yaml")
# (the centred level pose of a symmetric crossed robot is singular: no tensions hold it)
x = np.array([[0.0, 0.0, 1.5, 0.0, 0.0, 0.0], [0.5, -0.3, 1.2, 0.2, 0.0, 0.05]])
print("tensions (N):", fc.tensions(robot, x).tension.round(1))
m = fc.margins(robot, x)
print("FMI (N):", m.fmi.round(1), "MMI (N m):", m.mmi.round(1), "feasible:", fc.workspace(robot, x).feasible,
      "singular:", m.singular)
print("K_zz (N/m):", fc.stiffness(robot, x).stiffness[:, 2, 2].round(0))
print("worst disturbance (N):", fc.disturbance_worst_case(robot, x, ratio_m=0.2).force_N.round(1))
i = fc.interference(robot, x)
print("closest cables (m):", i.min_cable_cable.round(3), "closest cable-body (m):", i.min_cable_platform.round(3))
