# fastcdpr: every parameter of every study, one section per mechanism.
# Validated at start-up against workflow/schemas/config.schema.yaml.
# Units are in the key names (SI inside the library; degrees only here and in figures).
# Values a paper states carry their source; inferred values say "INFERRED" and from what.

limits:  # Work-size limits. Before any job, the work of every rule (poses, grid cells, swarm
  # evaluations, time steps, seeds) is estimated from this config (fastcdpr.workflow.work_estimate, within
  # about a factor of 2); a config that passes a limit is refused, naming the keys that set the
  # size. The shipped config needs at most about 0.4 GiB and 1.5 CPU minutes per job. Raise a limit
  # on purpose, e.g. for a finer grid on a larger machine (`--configfile` overlay: limits: {memory_gib: 32}).
  memory_gib: 4.0    # estimated peak memory of any one job, GiB
  job_hours: 2.0     # estimated CPU time of any one job, hours
  run_hours: 8.0     # estimated CPU time of all jobs together, hours

ufm:  # upgraded feed mechanism, the ufm paper (Wang, Zhang et al.; full citations in README.md)
  model:
    # INFERRED: the paper never states the platform mass. 3000 kg makes the disturbance
    # parameters of sec. IV.B round numbers (||F_ext|| = 0.034 mg = 1000 N, d = 0.0017 mg = 50 N),
    # matches the 3-ton cabin of sec. I, and gives phi_Max = 38.29 deg for the preliminary
    # design (paper 38.35). phi_Max(m) is not monotonic: 38.35 deg is also hit near 3081 kg
    # and 3791 kg (results/ufm/mass_matches.parquet). Sec. III alone fits 3791 kg better (optimised phi_Max 50.92
    # vs 50.8, and Fig. 6's in-bounds claim holds there but not at 3000 kg): see the mass
    # scan rows of the scorecard. Sec. IV's round numbers decide for 3000 kg here.
    mass_kg: 3000.0
    gravity: 9.8          # m/s^2, sec. II.B (g below eq. (11))
    tension_min_N: 1000.0   # lower tension bound, sec. III.A (below eq. (14))
    tension_max_N: 10000.0  # upper tension bound, sec. III.A
  designs:  # structural dimensions, m (Table I names)
    preliminary: {r_u: 0.1, z_p: -2.0, h_B: 0.0, h_D: -0.72, r_p: 1.8, r: 2.8}  # sec. III.A
    optimised_paper: {r_u: 0.1, z_p: -2.3, h_B: 1.0, h_D: -0.7, r_p: 1.7, r: 2.5}  # sec. III.B result (r_u kept)
  bounds:  # Table I, [lower, upper] in m
    r_u: [0.08, 0.15]
    z_p: [-2.3, -1.4]
    h_B: [-0.5, 1.0]
    h_D: [-1.0, -0.7]
    r_p: [1.5, 2.25]
    r: [2.5, 3.5]
  phimax:  # Definition 1 / eq. (14): tilt limit at each azimuth
    azimuth_step_deg: 1.0      # sec. III.A: azimuth resolution 1 deg over [0, 360]
    tilt_upper_deg: 90.0       # eq. (14): phi < 90 deg (overturning)
    scan_step_deg: 0.25        # exact search: scan step before bisection (ours)
    tolerance_deg: 1.0e-5      # exact search: bisection tolerance (ours)
    pso:                       # the paper's method on eq. (14), run for comparison
      azimuth_every_deg: 10.0  # run PSO at every 10th azimuth only (ours; the exact search covers all)
      n_particles: 20
      iterations: 60
      seed: 2024
      w: 0.73                  # inertia; c1, c2 as CASPR's PSO (the paper gives no settings)
      c1: 1.5
      c2: 1.5
      bound_handling: nearest  # pyswarms bh_strategy: particles stay in [0, tilt_upper]
  design_search:  # phi_Max of a whole design (Definition 2): sensitivity, optimisation, mass scan
    # Exact search (ours) over the symmetry sector theta in [30, 90] deg, which fixes phi_max
    # on all of [0, 360) (D3 symmetry with mirror lines every 60 deg; tested), at the
    # paper's 1-deg azimuth resolution.
    azimuth_step_deg: 1.0
    tilt_upper_deg: 90.0
    scan_step_deg: 1.0
    tolerance_deg: 1.0e-4
  sensitivity:  # Fig. 5: one parameter at a time over its Table I bounds, others preliminary
    parameters: [r_u, z_p, h_B, h_D, r_p, r]
    n_values: 31
  optimize:  # eq. (16)
    parameters: [z_p, h_B, h_D, r_p, r]  # the five chosen in sec. III.B; r_u stays preliminary
    min_radius_gap_m: 0.8                # eq. (16): r - r_p >= 0.8 m
    pso:  # the paper gives no PSO settings; these are CASPR's c1, c2 and a fixed inertia
      n_particles: 30
      iterations: 100
      seed: 16
      w: 0.73
      c1: 1.5
      c2: 1.5
      bound_handling: nearest  # particles stay inside the Table I box
    restarts: 1  # ours: independent PSO runs, the best kept (restart 0 = pso.seed; the others' seeds derived from it)
    verify:  # checks of the PSO answer (ours), by the core's design search (as src/fastcdpr/data/designs/ufm_eq16.yaml)
      polish_max_evaluations: 300  # COBYLA from the PSO point, along the constraints
      check: {points_per_axis: 5, span: 0.02}  # the polished optimum against a grid of its neighbours (+-2 % of each range)
      edge_samples: 21             # the independent check: samples along each edge r - r_p = min gap
  tension_grid:  # Fig. 6: theta = 0..360 deg x phi = 0..50 deg
    theta_step_deg: 1.0
    phi_max_deg: 50.0
    phi_step_deg: 1.0
  mass_scan:  # beyond the paper: how the results depend on the unstated mass
    mass_kg: [2000.0, 6000.0]
    step_kg: 50.0
    workspace_phi_deg: 50.0     # the workspace of the in-bounds claim (sec. III.B): phi in [0, 50]
    workspace_step_deg: 0.5     # theta (symmetry sector) and phi grid for that check
    mass_tolerance_kg: 1.0      # ends of the in-bounds mass range bisected to this
    # Locate the masses at which the preliminary design reproduces the paper's phi_Max
    # (38.35 deg, sec. III.A), and what the other results are there.
    match_design: preliminary
    match_phi_Max_deg: 38.35
  sobol:  # ours, beyond the paper: global sensitivity of phi_Max over the whole Table I box (rule ufm_sobol)
    enabled: false          # sized for a cluster: 2^14 base samples x (6 + 2) = 131 072 designs, each an exact phi_Max
    parameters: [r_u, z_p, h_B, h_D, r_p, r]  # varied together over ufm.bounds; phi_Max by ufm.design_search
    base_samples_log2: 14   # N = 2^14 base samples (Saltelli sampling from one scrambled Sobol sequence)
    seed: 0                 # of the scrambling and of the bootstrap
    bootstrap: 200          # resamples for the 95 % intervals of the indices
  disturbance:  # sec. IV: the disturbance increment method, Figs. 7-9
    design: optimised_paper       # sec. IV uses the optimised design
    elastic_modulus_Pa: 1.6e+11   # E, sec. IV.B
    cable_area_m2: 5.94e-05       # A_i, sec. IV.B
    tilts_deg: [30.0, 50.0]       # Figs. 7 and 8
    azimuth_step_deg: 10.0        # sec. IV.B: "a resolution of 10 deg azimuth angle"
    wrenches: 150                 # k, sec. IV.B
    moment_ratio: 0.2522          # N_r of eq. (21), sec. IV.B (its unit, m, is not stated)
    initial_norm_mg: 0.034        # initial ||F_ext||, sec. IV.B
    norm_step_mg: 0.0017          # d of step 5, sec. IV.B
    # Not stated in the paper (ours):
    sub_increments: 20            # n of eq. (22); below about 45 the answer is the ladder rung itself
    max_levels: 400               # cap on the ladder (0.034 .. 0.71 mg)
    seed: 2024
    sampling: angles              # alpha, beta uniform as printed ('sphere': uniform directions)
    moment_point: platform        # moments about M, as eq. (11) ('star': about the origin of S)
    ladder_search: bracket        # 'linear' climbs rung by rung as the paper; 'bracket' finds the same rung faster
    worst_case_iterations: 4      # re-alignments of the exact worst-case direction
    seed_study:
      seeds: 20                   # the paper's method with seeds seed .. seed + 19
      window: 0.03                # at the azimuths whose exact worst case is within 3 % of the tilt's minimum
    readings_masses_kg: [3000.0, 3791.0]  # masses tried as readings (3791: see mass_matches)

aas:  # six-tower FAST CDPR with catenary cables, the aas paper (Yin, Jiang & Yao, RAA 2021)
  mechanism:  # -> fastcdpr.papers.aas.mechanism.SixTowerCDPR (field names in brackets)
    anchor_radius_m: 7.5             # [anchor_radius] r_a, Table 1
    tower_radius_m: 300.0            # [tower_radius] r_b, Table 1
    tower_height_m: 270.0            # [tower_height] H, Table 1
    elastic_modulus_Pa: 1.6e+11      # [elastic_modulus] E, Table 1
    cross_section_m2: 1.541e-4       # [cross_section] A (unstressed), Table 1; EA = 2.4656e7 N
    linear_density_kg_per_m: 11.718  # [linear_density] rho (unstressed), Table 1
    gravity_m_per_s2: -9.8           # [gravity] g, Table 1: signed, z up
    mass_kg: 30000.0                 # [mass] m, Table 1
    mass_centre_m: [0.0, 0.0, 0.5]   # [mass_centre] r_e from O' in the cabin frame, Table 1
    reflector_radius_m: 300.0        # [reflector_radius] R, Table 1; centre of curvature (0, 0, R)
    # INFERRED from Table 2: its unequal forces at the centred cabin come from pi = 3.1415 in
    # eqs (1)-(2); with it the iteration matches Table 2 to 0.9e-6 relative, with exact pi all
    # six forces are equal (159.1675 kN, the mean of Table 2).
    pi_value: 3.1415                 # [pi_value]
    # INFERRED from Table 3 (K2): e_x = e_y = 0 in eqs (23)-(24), i.e. r_e NOT rotated with the
    # cabin. Rotating it (R r_e) fits Table 3 about twice as badly (rms 69 N vs 33 N).
    rotate_mass_centre: false        # [rotate_mass_centre]
  attitude:  # -> six_tower.fit_attitude_factor / attitude_towards_point (rule aas_attitude_fit)
    # INFERRED from Tables 3-5 (the paper states no attitude): the cabin is tilted, with zero
    # torsion, towards the centre of curvature (0, 0, R) by factor x its zenith angle seen
    # from there. The factor is fitted by least squares to the paper's Table 3 forces below;
    # the trajectories and K2 use the fitted value (results/aas/attitude_fit.parquet).
    # Level cabin: Table 3 off by 18-56 %; 3/8 = 0.375 does not fit.
    initial_factor: 0.4              # starting value of the fit (ours)
    fit_to: iteration                # which Table 3 row the factor is fitted to (the other is reported)
    # The paper's Table 3 (K2), lower-end cable forces in kN, cables 1..6, used here as FIT
    # DATA (the same numbers are reference values in config/paper_values.yaml).
    table3_kN:
      iteration: [181.5009, 190.7462, 200.7024, 119.5531, 119.8599, 191.0149]
      aas: [181.3146, 190.5478, 200.6720, 119.3861, 119.6912, 190.9943]
  aas:  # -> robots.catenary.solve_aas
    length_factors: [0.99, 1.01]     # s_0 = 0.99 k and 1.01 k, sec. 3 above eq. (19)
  solver:  # ours; the paper does not state its iteration settings
    catenary_tol_m: 1.0e-9           # inverse catenary end-point error (AAS)
    iteration_tol_length_m: 1.0e-9   # iteration method: end-point errors
    iteration_tol_force_N: 1.0e-6    # iteration method: force residuals (moments x r_a)
    max_iter: 50
  poses:
    K1_m: [0.0, 0.0, 140.0]          # lower vertex of the workspace, sec. 4 case (1), Table 2
    K2_m: [42.65, 33.73, 149.52]     # sec. 4 case (2), Table 3
  trajectories:  # quasi-static, sec. 4 cases (3)-(4)
    nodes: 101                       # "evenly divided into 101 nodes", sec. 4 case (3)
    line: {start_m: [50.0, 0.0, 150.0], end_m: [-50.0, 0.0, 150.0]}  # G1 -> G2, Table 4, Fig. 9
    # centre and radius: sec. 4 case (4), Table 5, Fig. 10. INFERRED: the half circle through
    # +y (start 0 deg -> end 180 deg); Table 5 matches it to 0.0006 percentage points.
    circle: {centre_m: [0.0, 0.0, 150.0], radius_m: 50.0, start_deg: 0.0, end_deg: 180.0}
  force_vs_length:  # Figs. 5-6: F_l and F_z of the six cables against s_0 at one pose
    pose: K2                         # ours (the paper: "a random position"); with the fitted attitude
    s0_factor_range: [0.95, 1.05]    # sec. 3: "s_0 generally does not exceed [0.95k, 1.05k]"
    samples: 201                     # ours
  linearity:  # R^2 of F_z vs F_l over the workspace (sec. 3 claim: min 0.99999999750919)
    # INFERRED: the focal surface is the sphere of radius 160 m about (0, 0, R): K1 and K2
    # both lie on it (|K - (0, 0, 300)| = 160.00 m).
    focal_radius_m: 160.0
    zenith_max_deg: 40.0             # FAST's zenith range (the paper does not give its grid)
    zenith_step_deg: 5.0             # ours
    azimuth_step_deg: 10.0           # ours
    s0_samples: 101                  # uniform s_0 samples per range (ours; not stated)
    s0_factor_ranges:
      paper: [0.95, 1.05]            # sec. 3, the range of Fig. 5
      taut: [0.95, 0.99]             # ours: the stretched side, up to the paper's lower AAS length
  timing:  # wall times of our two solvers (timings.parquet, not baseline-compared)
    repeats: 3                       # median of this many runs (ours)

aas_telemetry:  # measured cable forces vs the six-tower model (aas sec. 4, Figs. 11-14, Table 6)
  # A user's telemetry file (CSV or Parquet, relative to the working folder; schema in the
  # README and in fastcdpr.core.telemetry.reader), or null for the synthetic telemetry below.
  telemetry_file: null
  fit:  # least-squares fit of the mass centre r_e to the measured forces (fastcdpr.core.telemetry.fit)
    fit_method: aas                  # model of the fit: aas (the paper's) or iteration
    confidence: 0.95                 # level of the stated confidence interval (ours)
    rank_tol: 1.0e-6                 # a parameter is unidentifiable below this singular-value ratio (ours)
  limits:  # telemetry the reader refuses (ours; the paper states none)
    max_megabytes: 200.0
    max_samples: 1000000
    tension_bounds_kN: [1.0, 600.0]  # plausible FAST cable tensions; the model gives 98-257 kN on Fig. 11
    workspace:  # a box round the focal surface up to 40 deg zenith (r <= 102.8 m, z 140-177.4 m)
      max_radius_m: 110.0
      z_range_m: [135.0, 185.0]
  synthetic:  # telemetry generated by rule aas_telemetry_synthetic (the measured data are not public)
    circle:  # Fig. 11: full circle at constant height from G3 = (0, 71.11, 156.73 m)
      centre_m: [0.0, 0.0, 156.73]
      radius_m: 71.11
      start_deg: 90.0                # G3
      sweep_deg: 360.0               # signed; the paper does not give the direction (ours: counter-clockwise)
      samples: 360                   # ours (the paper does not say how often it sampled)
    sample_interval_s: 10.0          # ours ("the running process is slow", quasi-static)
    true_mass_centre_m: [0.22, 0.11, 0.5]  # the paper's corrected mass centre
    attitude_noise_deg: 0.5          # std of each Euler angle of the true (measured) attitude about the attitude rule (ours)
    attitude_noise_harmonics: 12     # the deviation is smooth: Fourier harmonics 1..12 over the run (ours)
    force_error_relative: 0.03       # sensor error, "about 3 %"
    force_end: cabin                 # sensors "as close as possible to the anchor points A[i]" of the cabin
    seed: 14

cdfp:  # cable-driven fine-tuning platform, the cdfp paper (Duan et al., MMT 197 (2024) 105645)
  model:
    mass_kg: 4300.0          # sec. 2 and Appendix: "the total mass of the new end effector and receivers is 4300 kg"
    gravity: 9.8             # m/s^2. INFERRED from sec. 4.1: 1 mg = 42.14 kN = 4300 kg x 9.8 m/s^2
    tension_min_N: 1000.0    # sec. 4.1: minimum cable tension 1 kN (keeps the cable on the pulleys)
    tension_max_N: 42140.0   # sec. 4.1: maximum cable tension 1 mg (42.14 kN)
    # MMI unit "mgr": m g times r2, the anchor-circle radius (sec. 4.1). Check: 45.81 kNm / 0.42 and
    # 14.25 kNm / 0.13 give m g r = 109.1-109.6 kNm = 42.14 kN x 2.6 m (docs/inferences.md).
  pitch_schedule:            # eq. (1): split of the zenith angle between the first-level platform and the CDFP
    phi_c_deg: 14.0          # eq. (1): phi_c = 14 deg (first-level platform pitch at 50 deg)
    ratio: 0.375             # eq. (1): phi_sta = 3/8 phi_z for phi_z <= 35 deg
    z_break_deg: 35.0        # eq. (1)
    z_max_deg: 50.0          # eq. (1) and sec. 2: maximum zenith angle 50 deg
    # INFERRED form above 35 deg (eq. (1) as printed, with 149/14 and 14/9, jumps to ~114 deg at 35 deg):
    # the quadratic continuous in value and slope at 35 deg with phi_sta(50) = phi_c, i.e.
    # (phi_c/225 - 1/12) z^2 + (-14 phi_c/45 + 149/24) z + (49 phi_c/9 - 1225/12). It gives the CDFP
    # pitch phi_end(50) = 36 deg (sec. 2: "0~36 deg") but peaks at 14.8 deg near 43.9 deg (text: "max 14 deg").
  constraints:               # Appendix, the main design constraints; checked at config validation
    r1_max_m: 3.3            # (1) outlet-point circle radius "smaller than 3.3 m" (read as <=: the fit ends on it)
    r2_max_m: 2.6            # (2) anchor-point circle radius "smaller than 2.6 m" (read as <=)
    distance_m: 2.0          # (3) base to end-effector distance "close to 2 m"
    distance_tolerance_m: 0.2  # INFERRED reading of "close": within +-0.2 m (10 %) of 2 m
    min_spacing_m: 0.3       # (5) adjacent outlet points and adjacent anchor points "larger than 0.3 m" apart
    # (4) "cables must not interfere with the end effector or receivers": not checked (receiver geometry not given)
  # Which geometry the maps, hulls and timings use: "fitted" = the best geometry of rule
  # cdfp_geometry_fit (results/cdfp/geometry_fit.parquet, a rule input), "config" = cdfp.geometry below.
  geometry_source: fitted
  geometry:                  # Table A1 is MISSING from the paper. ADOPTED GEOMETRY = the result of the fit below
    # (rule cdfp_geometry_fit, rounded): every value is INFERRED. Used when geometry_source: config.
    r1_m: 3.3                # INFERRED (fit): r1 free in [2.5, 3.3] ends on Appendix constraint (1)
    r2_m: 2.6                # INFERRED from the MMI unit (m g r = 109.5 kNm -> r = 2.6 m, sec. 4.1); = constraint (2)
    distance_m: 1.978        # INFERRED (fit, free in [1.8, 2.2]); constraint (3) "close to 2 m"
    phi1_deg: 7.06           # INFERRED (fit): angle between the two outlet points of a pair (0.41 m apart)
    phi2_deg: 11.67          # INFERRED (fit): angle between the two anchor points of a pair (0.53 m apart)
    anchor_offset_deg: 60.0  # INFERRED layout (Fig. A1): anchor pairs midway between the outlet pairs
    pairing: [5, 0, 1, 2, 3, 4]  # INFERRED layout: cable j joins outlet j to anchor pairing[j] (Gough-Stewart-like, D3)
  fit:                       # rule cdfp_geometry_fit: reconstruct Table A1 from the statistics of sec. 4.1 / 5
    targets:                 # from the SI values of sec. 4.1 (more digits than the printed mg / mgr)
      fmi_max_mg: 0.49312       # sec. 4.1: max FMI 20.78 kN / 42.14 kN (printed 0.49 mg)
      mmi_max_mgr: 0.41811      # sec. 4.1: max MMI 45.81 kNm / 109.564 kNm (printed 0.42 mgr)
      fmi_mean_50_mg: 0.19008   # sec. 4.1: mean FMI at 50 deg, 8.01 kN (printed 0.19 mg)
      fmi_min_50_mg: 0.14998    # sec. 4.1: min FMI at 50 deg, 6.32 kN (printed 0.15 mg)
      fmi_std_50_mg: 0.045088   # sec. 4.1: std FMI at 50 deg, 1.90 kN (printed 0.045 mg)
      mmi_mean_50_mgr: 0.13006  # sec. 4.1: mean MMI at 50 deg, 14.25 kNm (printed 0.13 mgr)
      mmi_min_50_mgr: 0.099942  # sec. 4.1: min MMI at 50 deg, 10.95 kNm (printed 0.10 mgr)
      mmi_std_50_mgr: 0.022179  # sec. 4.1: std MMI at 50 deg, 2.43 kNm (printed 0.022 mgr)
      min_tension_N: 4100.0     # sec. 5, Fig. 15(a): min tension 4.10 kN without branch (direction 30, zenith 50 deg)
      weak_theta_deg: 30.0      # sec. 5: "the direction angle is 30 deg, which is the weakest direction"
    bounds:                  # [lower, upper]; upper ends within cdfp.constraints (checked)
      r1_m: [2.5, 3.3]       # constraint (1); lower bound ours
      r2_m: [2.6, 2.6]       # held: the MMI unit fixes r2 = 2.6 m (the statistics are invariant under a uniform scaling)
      distance_m: [1.8, 2.2] # constraint (3) as read in cdfp.constraints
      phi1_deg: [2.0, 60.0]  # ours (within-pair angle below the 120 deg spacing of the pairs)
      phi2_deg: [2.0, 60.0]  # ours
    layouts:                 # candidate (anchor_offset_deg, pairing), ours; [1, 2, 3, 4, 5, 0] and the
      - [60.0, [5, 0, 1, 2, 3, 4]]   # paired-anchor layout at offset 0 are alternatives that fit far worse
      - [60.0, [1, 2, 3, 4, 5, 0]]
      - [0.0, [1, 0, 3, 2, 5, 4]]
    starts:                  # (r1_m, r2_m, distance_m, phi1_deg, phi2_deg), ours; each layout from each start
      - [3.3, 2.6, 2.0, 7.0, 12.0]   # an earlier fit of ours (docs/inferences.md)
      - [3.0, 2.6, 2.0, 20.0, 25.0]
    theta_step_deg: 2.0      # ours: fit grid (the residual table also reports the cdfp.maps grid)
    zenith_step_deg: 2.5     # ours
    max_nfev: 40             # ours: scipy least_squares budget per start
    profiles:                # rule cdfp_geometry_profiles: how well the statistics pin each parameter down
      points: 7              # ours: values per parameter (lengths over the bounds, angles around the best)
      angle_half_width_deg: 4.0  # ours
      max_nfev: 6            # ours: refit budget per profile point (warm starts from the neighbour)
  maps:                      # Fig. 9, rule cdfp_margins
    theta_step_deg: 1.0      # ours: direction angle 0..359 deg (sec. 4.1 range [0, 360))
    zenith_step_deg: 1.0     # ours: zenith angle 0..50 deg inclusive (sec. 4.1 range [0, 50])
    zenith_max_deg: 50.0     # sec. 4.1: statistics "at the maximum zenith angle (50 deg)"
    method1_theta_step_deg: 30.0   # ours: method I cross-check on this coarser sub-grid
    method1_zenith_step_deg: 25.0  # ours (0, 25, 50 deg: 36 poses, about 0.05 s each)
  hulls:                     # Fig. 10, rule cdfp_hulls
    theta_deg: 30.0          # sec. 4.1: "zenith angle of 50 deg and direction angle of 30 deg"
    zenith_deg: 50.0
  timing:                    # rule cdfp_timings (results/cdfp/timings.*, not baseline-compared)
    repeats: 3               # ours: median of this many runs
    poses_deg: [[30.0, 50.0], [0.0, 0.0]]  # ours: (direction, zenith) poses timed one by one
  planar_example:            # Figs. 5-7: the paper gives no dimensions; OURS, chosen for hand-checkable values
    outlets_m: [[-4.0, 4.0], [1.0, 4.0], [5.0, 3.0]]   # ours: B_i (x, z); cable directions (-3/5, 4/5), (0, 1), (4/5, 3/5)
    anchors_m: [[-1.0, 0.0], [1.0, 0.0], [1.0, 0.0]]   # ours: A_i on the end effector (x, z)
    weight_N: 32.0           # ours: tensions (20, 7, 15) N; FMI = MMI = 7.68
    tension_min_N: 1.0       # ours
    tension_max_N: 40.0      # ours
  # ---- issue 7: auxiliary branches (secs. 3.4, 4.2, 4.3), rotation sweep and wind (sec. 5) ----
  auxiliary:                 # rules cdfp_aux_margins, cdfp_planar_aux (and the branch sets of cdfp_rotation_sweep, cdfp_wind*)
    mmi_min_mgr: 0.1         # secs. 4.2/4.3: constraint MMI >= 0.1 mgr (the text's "0.1mg" must mean mgr: an MMI is a moment)
    one_branch:              # sec. 4.2, Fig. 11
      base_height_m: 1.15    # sec. 4.2: C0 1.15 m above the base centre (the frame is 1.45 m above the base)
      ee_height_m: 1.9       # sec. 4.2: C 1.9 m above the end-effector centre (receivers reach 1.6 m)
      force_min_mg: -0.3     # sec. 4.2: +-0.3 mg; positive = downward (pushes C away from C0)
      force_max_mg: 0.3      # sec. 4.2
    three_branches:          # sec. 4.3, Fig. 13
      base_radius_m: 3.0     # sec. 4.3: r_a = 3 m
      base_height_m: 1.15    # sec. 4.3: plane 1.15 m above the base
      ee_radius_m: 0.1       # sec. 4.3: r_c = 0.1 m
      ee_height_m: 1.9       # sec. 4.3: plane 1.9 m above the end effector
      base_azimuths_deg: [0.0, 120.0, 240.0]  # INFERRED: not given (Fig. 13 only shows "centrally symmetric");
      ee_azimuths_deg: [0.0, 120.0, 240.0]    #   offsets tried (0,0),(60,60),(30,30),(90,90),(0,60),(60,0),(0,180) deg move
                                              #   the zenith-50 FMI mean within 0.468-0.478 mg, min 0.440-0.459 mg
      force_min_mg: -0.3     # sec. 4.3: "also +-0.3 mg"
      force_max_mg: 0.3      # sec. 4.3
    lp:                      # ours: exact LP (HiGHS) with KKT-certified basis continuation along zenith
      warm_start: true       # ours
      workers: 2             # ours: processes (the rule's threads)
      tol: 1.0e-9            # ours: certification tolerance (scaled variables)
    slsqp:                   # ours: the paper's penalty formulation (FMI := 0 where MMI < target) solved locally,
      start_mg: [0.0, 0.0, 0.0]  # as fmincon would (sec. 4.3); ours: zero branch force as the start
      maxiter: 100           # ours
      ftol: 1.0e-6           # ours
      zeniths_deg: [50.0]    # ours: SLSQP is serial (~15 ms a pose), so only these zenith rings of the map
    tradeoff_fmi_min_mg: 0.425  # ours: rule cdfp_aux_tradeoff maximises the MMI subject to FMI >= this at every
                             #   direction of the largest map zenith (three branches): the paper's printed FMI
                             #   minimum 0.43 mg less half its last digit, so it bounds the paper's MMI there
    timing_repeats: 1        # ours: rule cdfp_aux_timings keeps the best of this many runs (results/cdfp/aux/timings.*)
    planar_branch:           # Fig. 8: one rigid RPR branch at A_1 of the planar robot of cdfp.planar_example
      anchor: 0              # sec. 3.4: "connected at A_1" (index into cdfp.planar_example.anchors_m)
      base_m: [-3.0, -3.0]   # ours: the branch's ground joint (x, z); the paper gives no dimensions
      force_min_N: -10.0     # ours: +-10 N (about 0.3 x the 32 N weight, as the +-0.3 mg of sec. 4.2)
      force_max_N: 10.0      # ours
      samples: 201           # ours: points along the AAS segment for Fig. 8(b)
  sweep:                     # sec. 5, Fig. 15(a)-(c), rule cdfp_rotation_sweep
    theta_deg: 30.0          # sec. 5: direction 30 deg, "the weakest direction"
    zenith_start_deg: 0.0    # sec. 5: "from 0 deg"
    zenith_end_deg: 50.0     # sec. 5: "to 50 deg"
    rates_deg_s: [0.05, 0.1] # sec. 5 prints "0.05%", read as 0.05 deg/s (first = the text's rate, a reported
                             #   alternative); INFERRED second, adopted by the scorecard's sweep rows: the one-branch
                             #   force jump at 224 s fits 0.1 deg/s (jump at zenith 22.34 deg -> 223.4 s; 446.7 s at 0.05)
    dt_s: 1.0                # ours: sample step of the quasi-static sweep
    servo_noise_N: 1200.0    # sec. 5: "Gaussian white noise with a range of [-1.20 kN, 1.20 kN]" (10 % of 0.3 mg)
    servo_noise_kind: clipped_gaussian  # INFERRED reading of "range": sigma = 400 N (range / 3), clipped to +-1.2 kN
    seed: 0                  # ours
    jump_grid_deg: 0.01      # ours: zenith grid that brackets the one-branch force jump (then bisection)
    ensemble_seeds: 200      # ours: rule cdfp_sweep_ensemble draws the servo noise from seeds 0..n-1 (seed 0 is the
                             #   run above): the sweep's minimum tension over seeds, the scorecard's 5-95 % band
  wind:                      # sec. 5, Figs. 15(d)-(f) and 16, rules cdfp_davenport_fit, cdfp_wind, cdfp_wind_ensemble, cdfp_wind_readings
    theta_deg: 30.0          # sec. 5: held at direction 30 deg
    zenith_deg: 50.0         # sec. 5: and zenith 50 deg
    mean_speed_ms: 20.7      # secs. 4.1/5: top of Beaufort 8
    area_m2: 30.0            # secs. 4.1/5: effective wind area
    reference_force_N: 7870.0  # sec. 4.1: 7.87 kN at 20.7 m/s on 30 m^2 -> rho*Cd = 1.2245 kg/m^3 (Cd 1.0 at rho 1.225)
    reference_speed_ms: 20.7   # sec. 4.1: the speed of that reference force (rho*Cd = 2 F / (A v^2))
    direction_start_deg: 0.0   # sec. 5: "from 0 deg to 360 deg"
    direction_rate_deg_s: 1.0  # sec. 5: 1 deg/s, five cycles
    duration_s: 1800.0       # sec. 5: 0-1800 s
    dt_s: 0.2                # sec. 4.3: the control period, 200 ms (the time step is not given)
    burn_in_s: 600.0         # ours: discarded filter start-up (the gust starts stationary)
    law: quadratic           # INFERRED: "wind force formula" F = 1/2 rho Cd A (U + u)^2; alternative linear
    scaling: spectrum        # INFERRED: unit white noise scaled so the gust PSD is the Davenport spectrum whatever dt;
                             #   alternative unit_std (the literal "unit standard deviation": gust variance x 2 dt)
    reoptimize_branch_forces: false  # sec. 5: "the auxiliary branches apply pre-calculated auxiliary forces"
    servo_noise: true        # INFERRED: the sec. 5 servo noise (cdfp.sweep.servo_noise_*) also acts under wind
    seed: 0                  # ours: the single run of Figs. 15(d)-(f), 16
    davenport:
      length_scale_m: 1200.0 # Davenport (1961): x = 1200 n / U
      drag_coefficient: 0.003  # INFERRED: not given (ref. [2]); 0.003 brings the ensemble's minimum tensions near
                             #   the paper's 1.42 / 3.37 kN; Davenport's open-country 0.005 gives far lower ones
                             #   (see results/cdfp/wind_readings.parquet)
      frequency_unit: hz     # INFERRED: n in Hz (alternative rad: the formula read with omega in rad/s)
      filter_poles: 4        # ours: 4 real poles, 3 zeros (one at 0); ~1 dB max error on the fit band
      fit_f_min_hz: 1.0e-4   # ours: fit band
      fit_f_max_hz: 5.0      # ours (above the 2.5 Hz Nyquist frequency of dt = 0.2 s)
      fit_points: 400        # ours: log-spaced fit frequencies
    ensemble_seeds: 200      # ours: seeds 0..199 for the spread of every sec. 5 statistic
    readings_seeds: 20       # ours: seeds per reading in rule cdfp_wind_readings
    readings:                # ours: each changes some keys of cdfp.wind (davenport keys by name) against the above
      - {name: as configured}
      - {name: Davenport k = 0.005 (open country), drag_coefficient: 0.005}
      - {name: Davenport k = 0.002, drag_coefficient: 0.002}
      - {name: literal unit-std noise, scaling: unit_std}
      - {name: spectrum in rad/s, frequency_unit: rad}
      - {name: linearised drag, law: linear}
      - {name: no servo noise, servo_noise: false}
      - {name: unclipped Gaussian servo noise (sigma 1.2 kN), servo_noise_kind: gaussian}
      - {name: time step 0.1 s, dt_s: 0.1}
      - {name: mean speed 18 m/s (20.7 read as a gust peak), mean_speed_ms: 18.0}
      - {name: branch forces re-optimised under wind, reoptimize_branch_forces: true, seeds: 4}

uncertainty:  # ours: bands on the scorecard rows an INFERRED value feeds (workflow/rules/uncertainty.smk, docs/inferences.md)
  # Each value's studies are rerun at both ends of its plausible range (one job per value x end);
  # a fed row shows the smallest and largest of our value over those runs and the configured one.
  enabled: true              # 38 jobs of a few seconds each on the shipped config
  # ufm.model.mass_kg: the masses at which the preliminary design gives the paper's phi_Max
  # (results/ufm/mass_matches.parquet); the Fig. 6 in-bounds range starts inside them (3246 kg).
  # Reruns rules ufm_phimax and ufm_tension_grid (at the configured mass's optimum).
  ufm_mass_kg: [3082.0, 3791.0]
  ufm_design_search: false   # also rerun the design search of eq. (16) at both masses (rule ufm_optimize, about
                             #   a CPU minute each) for the optimised-design rows, and Fig. 6's grid at that optimum
  cdfp_geometry:             # the fitted cdfp geometry: reruns rules cdfp_margins, cdfp_aux_margins (on the
    # largest map zenith only) and cdfp_rotation_sweep with each parameter at the ends of its profile
    # range (results/cdfp/geometry_profiles.parquet: the profile points whose fit cost is within
    # cost_ratio x the best, the other parameters refitted there)
    parameters: [distance_m, phi1_deg, phi2_deg]  # r1_m ends on its bound (r2_m is held)
    cost_ratio: 2.0          # as the scorecard's profile row
  # cdfp.wind.davenport.drag_coefficient (the gust constant k): 0.002 to Davenport's open-country
  # 0.005 (the readings of cdfp.wind.readings). Reruns cdfp_davenport_fit, cdfp_wind, cdfp_wind_ensemble.
  gust_drag_coefficient: [0.002, 0.005]

shards:  # how the heavy studies split into jobs (execution only: no result depends on these).
  # Sized for two local cores (about two jobs per study: each job pays ~1 s of start-up);
  # on a cluster, smaller shards spread a study over more nodes.
  ufm_sensitivity_parameters: 3   # ufm.sensitivity parameters per job
  ufm_disturbance_seeds: 10       # seed-study seeds per job, per tilt
  cdfp_wind_ensemble_seeds: 200   # wind-ensemble seeds per job (the whole ensemble: ~1 s of work)
  ufm_sobol_designs: 4096         # Sobol-study designs (phi_Max evaluations) per job
  ufm_mass_scan_masses: 41        # mass-scan masses per job (both designs)
  ufm_optimize_restarts: 1        # PSO restarts of eq. (16) per job
  design_restarts: 1              # PSO restarts of a design of `designs:` per job

designs:  # design any cable robot (docs/design.md, docs/design_search.md): rules design_reference, design_restarts, design_step, design_gather, design_figures, design_front_figures, part of rule all
  ufm_eq16:
    shipped: ufm_eq16               # a design file shipped with fastcdpr (or file: <path in the working folder>)
    # search: {restarts: 3}        # overrides of the file's search: (restarts, pareto; pso, polish, check key by key)
  # The designs below run smaller searches than their files' (sized for a quick run, about 70 s
  # of CPU together); the files' full settings and what they give: docs/design.md.
  cogiro_frame:
    shipped: cogiro_frame           # lexicographic: the workspace fraction, then the smallest FMI (two steps)
    search: {restarts: 1, pso: {n_particles: 6, iterations: 5}, polish: {max_evaluations: 10}, check: {points_per_axis: 3}}
  cdfp_table_a1:
    shipped: cdfp_table_a1          # the cdfp paper's Table A1 constraints, the smallest FMI over the zenith range
    search: {restarts: 1, pso: {n_particles: 8, iterations: 5}, polish: {max_evaluations: 150}, check: {points_per_axis: 2}}
  cogiro_pareto:
    shipped: cogiro_pareto          # Pareto: the workspace fraction against the largest tension (a step per epsilon)
    search: {restarts: 1, pso: {n_particles: 8, iterations: 6}, polish: {max_evaluations: 20}, check: {points_per_axis: 3},
             pareto: {measure: max_tension_N, sense: min, epsilons: [500.0, 580.0, 660.0]}}

robots:  # any cable robot (ours, no paper): rules robots_analysis / robots_figures, part of rule all
  cogiro:
    file: robots/cogiro.yaml        # in the working folder, else the workflow's robots/; CoGiRo, 8 cables (Gouttefarde et al. 2015)
    grid: {x_m: [-6.0, 6.0, 25], y_m: [-4.5, 4.5, 19], z_m: [0.5, 3.5, 4]}  # [first, last, count]
    orientation_deg: [0.0, 0.0, 0.0]  # in the robot's convention (xyz Euler angles)
    tension_method: closed_form     # fc.tensions method: closed_form, minimum_norm (m > 6), square (m = 6)
    ea_N: 2.0e+5                    # ours: illustrative E A (CoGiRo's cable stiffness is not in its source)
    moment_ratio_m: 0.1             # ours: N_r of the worst disturbance
  fast_straight:
    file: robots/fast_straight.yaml  # the public straight-cable FAST model
    grid: {x_m: [-150.0, 150.0, 31], y_m: [-150.0, 150.0, 31], z_m: [140.0, 200.0, 4]}
    orientation_deg: [0.0, 0.0, 0.0]
    tension_method: square
    ea_N: 2.4656e+7                 # E A of the aas paper's cables (Table 1)
    moment_ratio_m: 0.2522          # as the ufm study's N_r
