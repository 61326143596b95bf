"""Wrench-feasible workspace of CoGiRo on a horizontal grid at 2 m, level platform."""

import numpy as np

import fastcdpr as fc

robot = fc.load_robot(fc.shipped_robot("cogiro"))
xs, ys = np.linspace(-7.0, 7.0, 29), np.linspace(-5.0, 5.0, 21)
x = np.zeros((len(xs), len(ys), 6))
x[..., 0], x[..., 1] = np.meshgrid(xs, ys, indexing="ij")
x[..., 2] = 2.0
ws = fc.workspace(robot, x)
m = fc.margins(robot, x)
print(f"feasible: {ws.feasible.sum()} of {ws.feasible.size} grid points")
print(f"FMI over the feasible points: max {m.fmi[ws.feasible].max():.0f} N, min {m.fmi[ws.feasible].min():.0f} N")
print("\n".join("".join("#" if f else "." for f in row) for row in ws.feasible.T[::-1]))
