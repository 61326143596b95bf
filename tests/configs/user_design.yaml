# A "user design" overlay: values that appear in no paper (a UFM design and mass, a CDFP
# geometry, tilts, sweep rates, wind settings), all accepted by the schema. Used on top of the
# coarse overlay, which keeps the run short:
#   snakemake -c2 --configfile tests/configs/coarse.yaml tests/configs/user_design.yaml
# tests/test_user_configs.py runs the whole workflow on it and checks its invariants.
ufm:
  model: {mass_kg: 3400.0}
  designs:
    preliminary: {r_u: 0.12, z_p: -1.8, h_B: 0.3, h_D: -0.8, r_p: 1.9, r: 2.9}
    optimised_paper: {r_u: 0.12, z_p: -2.2, h_B: 0.8, h_D: -0.75, r_p: 1.75, r: 2.6}
  disturbance:
    tilts_deg: [25.0, 42.5]
    readings_masses_kg: [3400.0]
cdfp:
  geometry_source: config
  geometry: {r1_m: 3.2, r2_m: 2.5, distance_m: 2.1, phi1_deg: 9.0, phi2_deg: 14.0, anchor_offset_deg: 60.0,
             pairing: [5, 0, 1, 2, 3, 4]}
  hulls: {theta_deg: 20.0, zenith_deg: 40.0}
  sweep: {theta_deg: 20.0, zenith_end_deg: 40.0, rates_deg_s: [0.08, 0.25]}
  wind: {theta_deg: 20.0, zenith_deg: 40.0, mean_speed_ms: 16.0, area_m2: 24.0, direction_rate_deg_s: 2.0, seed: 7}
