# CoGiRo's frame points (heights and spread, as cogiro_frame.yaml) for two objectives: the
# wrench-feasible fraction of a task box against the largest cable tension over its feasible
# poses. A frame that covers more of the box also reaches poses that need more tension (about
# 440 N over the feasible poses of a frame covering a fifth of the box, 680 N for the whole box):
# the front of an epsilon-constraint sweep shows how much workspace each bound on the largest
# tension leaves. The task box is coarser
# than cogiro_frame's (7 x 5 x 4 poses: an 8-cable wrench set costs about 0.15 ms a pose).
name: cogiro_pareto
description: CoGiRo frame-point heights and spread, the workspace fraction against the largest tension
robot: {shipped: cogiro}  # robots/cogiro.yaml
parameters:
  - {name: frame_height, kind: scale, points: [B1, B2, B3, B4, B5, B6, B7, B8], axes: [z], bounds: [0.7, 1.3]}
  - {name: frame_spread, kind: scale, points: [B1, B2, B3, B4, B5, B6, B7, B8], axes: [x, y], bounds: [0.7, 1.3]}
task:
  grid: {x_m: [-6.0, 6.0, 7], y_m: [-4.0, 4.0, 5], z_m: [0.5, 3.5, 4], orientation: [0.0, 0.0, 0.0]}
measures:
  workspace: {kind: feasible_fraction}
  max_tension_N: {kind: max_tension}
objective:
  goals: [{measure: workspace, sense: max}]
search:
  pso: {n_particles: 16, iterations: 20, seed: 3, w: 0.73, c1: 1.5, c2: 1.5, bound_handling: nearest}
  restarts: 2
  polish: {max_evaluations: 50}
  check: {points_per_axis: 5, span: 0.05}
  pareto: {measure: max_tension_N, sense: min, epsilons: [450.0, 500.0, 550.0, 600.0, 650.0, 700.0]}
