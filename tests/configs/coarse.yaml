# Coarse overlay: the whole workflow in well under a minute on two cores, for CI and for trying
# an edit quickly. Use on top of the shipped config:
#   snakemake -c2 --configfile tests/configs/coarse.yaml
# Only grids, sample counts, solver budgets and ensemble sizes change (no physical input), so
# the scorecard marks every row they reach "not comparable" (naming the keys); no row may FAIL.
ufm:
  phimax:
    azimuth_step_deg: 10.0
    scan_step_deg: 2.0
    tolerance_deg: 1.0e-3
    pso: {azimuth_every_deg: 60.0, n_particles: 6, iterations: 8}
  design_search: {azimuth_step_deg: 10.0, scan_step_deg: 4.0, tolerance_deg: 1.0e-2}
  sensitivity: {n_values: 4}
  optimize:
    pso: {n_particles: 6, iterations: 4}
    restarts: 2
    verify: {polish_max_evaluations: 10, check: {points_per_axis: 2}, edge_samples: 3}
  tension_grid: {theta_step_deg: 10.0, phi_step_deg: 5.0}
  mass_scan: {mass_kg: [2500.0, 4500.0], step_kg: 500.0, workspace_step_deg: 5.0, mass_tolerance_kg: 50.0}
  disturbance:
    azimuth_step_deg: 60.0
    wrenches: 12
    sub_increments: 4
    worst_case_iterations: 2
    seed_study: {seeds: 2}
    readings_masses_kg: [3000.0]
aas:
  trajectories: {nodes: 11}
  force_vs_length: {samples: 11}
  linearity: {zenith_step_deg: 20.0, azimuth_step_deg: 90.0, s0_samples: 11}
  timing: {repeats: 1}
cdfp:
  fit:
    layouts: [[60.0, [5, 0, 1, 2, 3, 4]]]
    starts: [[3.3, 2.6, 2.0, 7.0, 12.0]]
    theta_step_deg: 10.0
    zenith_step_deg: 10.0
    max_nfev: 2
    profiles: {points: 3, max_nfev: 1}
  maps: {theta_step_deg: 10.0, zenith_step_deg: 10.0, method1_theta_step_deg: 60.0, method1_zenith_step_deg: 50.0}
  timing: {repeats: 1, poses_deg: [[30.0, 50.0]]}
  auxiliary:
    lp: {workers: 1}
    slsqp: {maxiter: 20}
    planar_branch: {samples: 21}
  sweep: {dt_s: 20.0, jump_grid_deg: 0.5}
  wind:
    duration_s: 120.0
    burn_in_s: 20.0
    davenport: {fit_points: 60}
    ensemble_seeds: 3
    readings_seeds: 2
    readings:
      - {name: as configured}
      - {name: linearised drag, law: linear}
uncertainty: {ufm_design_search: true}  # the design search at both masses too (cheap at these budgets)
shards: {ufm_mass_scan_masses: 2, ufm_optimize_restarts: 1, design_restarts: 1}  # more, smaller jobs: the gathers across shards run
designs:  # the shipped eq. (16) design at a few designs' work: 2 restarts of 6 particles x 4 iterations
  ufm_eq16:
    search: {restarts: 2, pso: {n_particles: 6, iterations: 4}, polish: {max_evaluations: 10}, check: {points_per_axis: 2}}
