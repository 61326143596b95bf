# fastcdpr: every parameter of every study, one section per mechanism.
# Validated at start-up against workflow/schemas/config.schema.yaml.
# Units are in the key names (SI inside the library; degrees only here and in figures).
# Values a paper states carry their source; inferred values say "INFERRED" and from what.

ufm:  # upgraded feed mechanism, papers/000 (Wang, Zhang et al.)
  model:
    # INFERRED: the paper never states the platform mass. 3000 kg makes the disturbance
    # parameters of sec. IV.B round numbers (||F_ext|| = 0.034 mg = 1000 N, d = 0.0017 mg = 50 N),
    # matches the 3-ton cabin of sec. I, and gives phi_Max = 38.29 deg for the preliminary
    # design (paper 38.35). phi_Max(m) is not monotonic: 38.35 deg is also hit near 3081 kg
    # and 3791 kg (FINDINGS.md), so the phi_Max alone does not pin the mass down.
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
