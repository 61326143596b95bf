$schema: "https://json-schema.org/draft/2020-12/schema"
description: fastcdpr configuration (config/config.yaml)
type: object
additionalProperties: false
required: [limits, ufm, aas, aas_telemetry, cdfp, uncertainty, shards]

$defs:
  length_m: {type: number}
  robot_axis:  # [first, last, count] of one axis of a robot pose grid
    type: array
    prefixItems: [{type: number}, {type: number}, {type: integer, minimum: 1, maximum: 1000}]
    minItems: 3
    maxItems: 3
  bound_pair:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  ufm_parameter: {enum: [r_u, z_p, h_B, h_D, r_p, r]}
  ufm_design:
    type: object
    additionalProperties: false
    required: [r_u, z_p, h_B, h_D, r_p, r]
    properties:
      r_u: {type: number, exclusiveMinimum: 0}
      z_p: {type: number, exclusiveMaximum: 0}
      h_B: {type: number}
      h_D: {type: number}
      r_p: {type: number, exclusiveMinimum: 0}
      r: {type: number, exclusiveMinimum: 0}
  pso:  # a swarm's settings; who uses it adds its own keys and unevaluatedProperties: false
    type: object
    required: [n_particles, iterations, seed, w, c1, c2, bound_handling]
    properties:
      n_particles: {type: integer, minimum: 2}
      iterations: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      w: {type: number, minimum: 0}
      c1: {type: number, minimum: 0}
      c2: {type: number, minimum: 0}
      bound_handling: {enum: [nearest, reflective, random, shrink, intermediate, periodic]}
  point_m:
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
  six_forces_kN:
    type: array
    items: {type: number, exclusiveMinimum: 0}
    minItems: 6
    maxItems: 6
  length_factor_range:
    type: array
    items: {type: number, minimum: 0.5, maximum: 1.5}
    minItems: 2
    maxItems: 2

properties:
  limits:  # work-size limits, checked before any job (fastcdpr.workflow.work_estimate)
    type: object
    additionalProperties: false
    required: [memory_gib, job_hours, run_hours]
    properties:
      memory_gib: {type: number, exclusiveMinimum: 0}
      job_hours: {type: number, exclusiveMinimum: 0}
      run_hours: {type: number, exclusiveMinimum: 0}
  robots:
    description: any-robot analyses (workflow/rules/robots.smk), one entry per robot
    type: object
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [file, grid, orientation_deg, tension_method, ea_N, moment_ratio_m]
      properties:
        file: {type: string, pattern: "\\.(yaml|yml|xml)$"}
        grid:
          type: object
          additionalProperties: false
          required: [x_m, y_m, z_m]
          properties:
            x_m: {$ref: "#/$defs/robot_axis"}
            y_m: {$ref: "#/$defs/robot_axis"}
            z_m: {$ref: "#/$defs/robot_axis"}
        orientation_deg: {type: array, items: {type: number}, minItems: 3, maxItems: 4}
        tension_method: {enum: [square, closed_form, minimum_norm, iteration, aas]}
        ea_N: {type: number, exclusiveMinimum: 0}
        moment_ratio_m: {type: number, minimum: 0}
  designs:
    description: design searches (workflow/rules/designs.smk), one entry per design file
    type: object
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      oneOf: [{required: [file]}, {required: [shipped]}]
      properties:
        file: {type: string, pattern: "^[^/].*\\.(yaml|yml)$"}
        shipped: {enum: [ufm_eq16, cogiro_frame, cdfp_table_a1, cogiro_pareto]}
        search:  # overrides of the file's search: (their values checked by SearchSettings.from_mapping, naming the key)
          type: object
          additionalProperties: false
          properties:
            restarts: {type: integer, minimum: 1}
            pso: {type: object}
            polish: {type: object}
            check: {type: object}
            pareto: {type: object}
  ufm:
    type: object
    additionalProperties: false
    required: [model, designs, bounds, phimax, design_search, sensitivity, optimize, tension_grid, mass_scan, sobol,
               disturbance]
    properties:
      model:
        type: object
        additionalProperties: false
        required: [mass_kg, gravity, tension_min_N, tension_max_N]
        properties:
          mass_kg: {type: number, exclusiveMinimum: 0}
          gravity: {type: number, exclusiveMinimum: 0}
          tension_min_N: {type: number, minimum: 0}
          tension_max_N: {type: number, exclusiveMinimum: 0}
      designs:
        type: object
        additionalProperties: false
        required: [preliminary, optimised_paper]
        properties:
          preliminary: {$ref: "#/$defs/ufm_design"}
          optimised_paper: {$ref: "#/$defs/ufm_design"}
      bounds:
        type: object
        additionalProperties: false
        required: [r_u, z_p, h_B, h_D, r_p, r]
        properties:
          r_u: {$ref: "#/$defs/bound_pair"}
          z_p: {$ref: "#/$defs/bound_pair"}
          h_B: {$ref: "#/$defs/bound_pair"}
          h_D: {$ref: "#/$defs/bound_pair"}
          r_p: {$ref: "#/$defs/bound_pair"}
          r: {$ref: "#/$defs/bound_pair"}
      phimax:
        type: object
        additionalProperties: false
        required: [azimuth_step_deg, tilt_upper_deg, scan_step_deg, tolerance_deg, pso]
        properties:
          azimuth_step_deg: {type: number, exclusiveMinimum: 0, maximum: 360}
          tilt_upper_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
          scan_step_deg: {type: number, exclusiveMinimum: 0}
          tolerance_deg: {type: number, exclusiveMinimum: 0}
          pso:
            $ref: "#/$defs/pso"
            unevaluatedProperties: false
            required: [azimuth_every_deg]
            properties:
              azimuth_every_deg: {type: number, exclusiveMinimum: 0, maximum: 360}
      design_search:
        type: object
        additionalProperties: false
        required: [azimuth_step_deg, tilt_upper_deg, scan_step_deg, tolerance_deg]
        properties:
          azimuth_step_deg: {type: number, exclusiveMinimum: 0, maximum: 60}
          tilt_upper_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
          scan_step_deg: {type: number, exclusiveMinimum: 0}
          tolerance_deg: {type: number, exclusiveMinimum: 0}
      sensitivity:
        type: object
        additionalProperties: false
        required: [parameters, n_values]
        properties:
          parameters: {type: array, minItems: 1, uniqueItems: true, items: {$ref: "#/$defs/ufm_parameter"}}
          n_values: {type: integer, minimum: 2}
      optimize:
        type: object
        additionalProperties: false
        required: [parameters, min_radius_gap_m, pso, restarts, verify]
        properties:
          restarts: {type: integer, minimum: 1}
          parameters:
            type: array
            uniqueItems: true
            items: {$ref: "#/$defs/ufm_parameter"}
            allOf: [{contains: {const: r}}, {contains: {const: r_p}}]
          min_radius_gap_m: {type: number, minimum: 0}
          pso: {$ref: "#/$defs/pso", unevaluatedProperties: false}
          verify:
            type: object
            additionalProperties: false
            required: [polish_max_evaluations, check, edge_samples]
            properties:
              polish_max_evaluations: {type: integer, minimum: 0}
              check:
                type: object
                additionalProperties: false
                required: [points_per_axis, span]
                properties:
                  points_per_axis: {type: integer, minimum: 2, maximum: 1000}
                  span: {type: number, exclusiveMinimum: 0, maximum: 1}
              edge_samples: {type: integer, minimum: 2}
      tension_grid:
        type: object
        additionalProperties: false
        required: [theta_step_deg, phi_max_deg, phi_step_deg]
        properties:
          theta_step_deg: {type: number, exclusiveMinimum: 0, maximum: 360}
          phi_max_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
          phi_step_deg: {type: number, exclusiveMinimum: 0}
      mass_scan:
        type: object
        additionalProperties: false
        required: [mass_kg, step_kg, workspace_phi_deg, workspace_step_deg, mass_tolerance_kg, match_design, match_phi_Max_deg]
        properties:
          mass_kg:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, exclusiveMinimum: 0}
          step_kg: {type: number, exclusiveMinimum: 0}
          workspace_phi_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
          workspace_step_deg: {type: number, exclusiveMinimum: 0}
          mass_tolerance_kg: {type: number, exclusiveMinimum: 0}
          match_design: {enum: [preliminary, optimised_paper]}
          match_phi_Max_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
      sobol:
        type: object
        additionalProperties: false
        required: [enabled, parameters, base_samples_log2, seed, bootstrap]
        properties:
          enabled: {type: boolean}
          parameters: {type: array, minItems: 1, uniqueItems: true, items: {$ref: "#/$defs/ufm_parameter"}}
          base_samples_log2: {type: integer, minimum: 1, maximum: 24}
          seed: {type: integer, minimum: 0}
          bootstrap: {type: integer, minimum: 1, maximum: 10000}
      disturbance:
        type: object
        additionalProperties: false
        required: [design, elastic_modulus_Pa, cable_area_m2, tilts_deg, azimuth_step_deg, wrenches, moment_ratio,
                   initial_norm_mg, norm_step_mg, sub_increments, max_levels, seed, sampling, moment_point,
                   ladder_search, worst_case_iterations, seed_study, readings_masses_kg]
        properties:
          design: {enum: [preliminary, optimised_paper]}
          elastic_modulus_Pa: {type: number, exclusiveMinimum: 0}
          cable_area_m2: {type: number, exclusiveMinimum: 0}
          tilts_deg:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0, exclusiveMaximum: 90}
          azimuth_step_deg: {type: number, exclusiveMinimum: 0, maximum: 360}
          wrenches: {type: integer, minimum: 1}
          moment_ratio: {type: number, minimum: 0}
          initial_norm_mg: {type: number, exclusiveMinimum: 0}
          norm_step_mg: {type: number, exclusiveMinimum: 0}
          sub_increments: {type: integer, minimum: 1}
          max_levels: {type: integer, minimum: 1}
          seed: {type: integer, minimum: 0}
          sampling: {enum: [angles, sphere]}
          moment_point: {enum: [platform, star]}
          ladder_search: {enum: [linear, bracket]}
          worst_case_iterations: {type: integer, minimum: 1}
          seed_study:
            type: object
            additionalProperties: false
            required: [seeds, window]
            properties:
              seeds: {type: integer, minimum: 1}
              window: {type: number, minimum: 0}
          readings_masses_kg:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
  aas:
    type: object
    additionalProperties: false
    required: [mechanism, attitude, aas, solver, poses, trajectories, force_vs_length, linearity, timing]
    properties:
      mechanism:
        type: object
        additionalProperties: false
        required: [anchor_radius_m, tower_radius_m, tower_height_m, elastic_modulus_Pa, cross_section_m2,
                   linear_density_kg_per_m, gravity_m_per_s2, mass_kg, mass_centre_m, reflector_radius_m,
                   pi_value, rotate_mass_centre]
        properties:
          anchor_radius_m: {type: number, exclusiveMinimum: 0}
          tower_radius_m: {type: number, exclusiveMinimum: 0}
          tower_height_m: {type: number, exclusiveMinimum: 0}
          elastic_modulus_Pa: {type: number, exclusiveMinimum: 0}
          cross_section_m2: {type: number, exclusiveMinimum: 0}
          linear_density_kg_per_m: {type: number, minimum: 0}
          gravity_m_per_s2: {type: number, exclusiveMaximum: 0}
          mass_kg: {type: number, exclusiveMinimum: 0}
          mass_centre_m: {$ref: "#/$defs/point_m"}
          reflector_radius_m: {type: number, exclusiveMinimum: 0}
          pi_value: {type: number, minimum: 3.14, maximum: 3.1416}
          rotate_mass_centre: {type: boolean}
      attitude:
        type: object
        additionalProperties: false
        required: [initial_factor, fit_to, table3_kN]
        properties:
          initial_factor: {type: number, minimum: 0, maximum: 1}
          fit_to: {enum: [iteration, aas]}
          table3_kN:
            type: object
            additionalProperties: false
            required: [iteration, aas]
            properties:
              iteration: {$ref: "#/$defs/six_forces_kN"}
              aas: {$ref: "#/$defs/six_forces_kN"}
      aas:
        type: object
        additionalProperties: false
        required: [length_factors]
        properties:
          length_factors:
            type: array
            items: {type: number, minimum: 0.5, maximum: 1.5}
            minItems: 2
            maxItems: 2
      solver:
        type: object
        additionalProperties: false
        required: [catenary_tol_m, iteration_tol_length_m, iteration_tol_force_N, max_iter]
        properties:
          catenary_tol_m: {type: number, exclusiveMinimum: 0}
          iteration_tol_length_m: {type: number, exclusiveMinimum: 0}
          iteration_tol_force_N: {type: number, exclusiveMinimum: 0}
          max_iter: {type: integer, minimum: 1}
      poses:
        type: object
        additionalProperties: false
        required: [K1_m, K2_m]
        properties:
          K1_m: {$ref: "#/$defs/point_m"}
          K2_m: {$ref: "#/$defs/point_m"}
      trajectories:
        type: object
        additionalProperties: false
        required: [nodes, line, circle]
        properties:
          nodes: {type: integer, minimum: 2}
          line:
            type: object
            additionalProperties: false
            required: [start_m, end_m]
            properties:
              start_m: {$ref: "#/$defs/point_m"}
              end_m: {$ref: "#/$defs/point_m"}
          circle:
            type: object
            additionalProperties: false
            required: [centre_m, radius_m, start_deg, end_deg]
            properties:
              centre_m: {$ref: "#/$defs/point_m"}
              radius_m: {type: number, exclusiveMinimum: 0}
              start_deg: {type: number, minimum: -360, maximum: 720}
              end_deg: {type: number, minimum: -360, maximum: 720}
      force_vs_length:
        type: object
        additionalProperties: false
        required: [pose, s0_factor_range, samples]
        properties:
          pose: {enum: [K1, K2]}
          s0_factor_range: {$ref: "#/$defs/length_factor_range"}
          samples: {type: integer, minimum: 3, maximum: 2001}
      linearity:
        type: object
        additionalProperties: false
        required: [focal_radius_m, zenith_max_deg, zenith_step_deg, azimuth_step_deg, s0_samples, s0_factor_ranges]
        properties:
          focal_radius_m: {type: number, exclusiveMinimum: 0}
          zenith_max_deg: {type: number, minimum: 0, maximum: 60}
          zenith_step_deg: {type: number, exclusiveMinimum: 0, maximum: 60}
          azimuth_step_deg: {type: number, exclusiveMinimum: 0, maximum: 360}
          s0_samples: {type: integer, minimum: 3, maximum: 1001}
          s0_factor_ranges:
            type: object
            additionalProperties: false
            required: [paper, taut]
            properties:
              paper: {$ref: "#/$defs/length_factor_range"}
              taut: {$ref: "#/$defs/length_factor_range"}
      timing:
        type: object
        additionalProperties: false
        required: [repeats]
        properties:
          repeats: {type: integer, minimum: 1, maximum: 100}
  aas_telemetry:
    type: object
    additionalProperties: false
    required: [telemetry_file, fit, limits, synthetic]
    properties:
      telemetry_file: {type: [string, "null"], minLength: 1, pattern: "\\.(csv|parquet)$"}
      fit:
        type: object
        additionalProperties: false
        required: [fit_method, confidence, rank_tol]
        properties:
          fit_method: {enum: [iteration, aas]}
          confidence: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          rank_tol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      limits:
        type: object
        additionalProperties: false
        required: [max_megabytes, max_samples, tension_bounds_kN, workspace]
        properties:
          max_megabytes: {type: number, exclusiveMinimum: 0}
          max_samples: {type: integer, minimum: 2}
          tension_bounds_kN:
            type: array
            items: {type: number, minimum: 0}
            minItems: 2
            maxItems: 2
          workspace:
            type: object
            additionalProperties: false
            required: [max_radius_m, z_range_m]
            properties:
              max_radius_m: {type: number, exclusiveMinimum: 0}
              z_range_m: {$ref: "#/$defs/bound_pair"}
      synthetic:
        type: object
        additionalProperties: false
        required: [circle, sample_interval_s, true_mass_centre_m, attitude_noise_deg, attitude_noise_harmonics,
                   force_error_relative, force_end, seed]
        properties:
          circle:
            type: object
            additionalProperties: false
            required: [centre_m, radius_m, start_deg, sweep_deg, samples]
            properties:
              centre_m: {$ref: "#/$defs/point_m"}
              radius_m: {type: number, minimum: 0}
              start_deg: {type: number}
              sweep_deg: {type: number, minimum: -360, maximum: 360, not: {const: 0}}
              samples: {type: integer, minimum: 2, maximum: 100000}
          sample_interval_s: {type: number, exclusiveMinimum: 0}
          true_mass_centre_m: {$ref: "#/$defs/point_m"}
          attitude_noise_deg: {type: number, minimum: 0, maximum: 10}
          attitude_noise_harmonics: {type: integer, minimum: 1, maximum: 1000}
          force_error_relative: {type: number, minimum: 0, maximum: 0.3}
          force_end: {enum: [cabin, tower]}
          seed: {type: integer, minimum: 0}
  cdfp:
    type: object
    $defs:  # used only by the cdfp section
      positive_pair:
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
      pair_angle_deg:
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 120}
        minItems: 2
        maxItems: 2
      cdfp_pairing:
        type: array
        items: {type: integer, minimum: 0, maximum: 5}
        minItems: 6
        maxItems: 6
      cdfp_geometry:
        type: object
        additionalProperties: false
        required: [r1_m, r2_m, distance_m, phi1_deg, phi2_deg, anchor_offset_deg, pairing]
        properties:
          r1_m: {type: number, exclusiveMinimum: 0}
          r2_m: {type: number, exclusiveMinimum: 0}
          distance_m: {type: number, exclusiveMinimum: 0}
          phi1_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 120}
          phi2_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 120}
          anchor_offset_deg: {type: number, minimum: 0, maximum: 120}
          pairing: {$ref: "#/properties/cdfp/$defs/cdfp_pairing"}
      branch_force_mg: {type: number, minimum: -1, maximum: 1}
      azimuths_deg:
        type: array
        items: {type: number, minimum: 0, exclusiveMaximum: 360}
        minItems: 3
        maxItems: 3
      wind_reading:
        type: object
        additionalProperties: false
        required: [name]
        properties:
          name: {type: string, minLength: 1}
          seeds: {type: integer, minimum: 1, maximum: 1000}
          drag_coefficient: {type: number, exclusiveMinimum: 0, maximum: 0.1}
          frequency_unit: {enum: [hz, rad]}
          filter_poles: {type: integer, minimum: 2, maximum: 8}
          scaling: {enum: [spectrum, unit_std]}
          law: {enum: [quadratic, linear]}
          dt_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          servo_noise: {type: boolean}
          servo_noise_kind: {enum: [clipped_gaussian, gaussian, uniform, none]}
          reoptimize_branch_forces: {type: boolean}
          burn_in_s: {type: number, minimum: 0}
          mean_speed_ms: {type: number, exclusiveMinimum: 0}
      planar_points_m:
        type: array
        minItems: 3
        maxItems: 3
        items:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 2
    additionalProperties: false
    required: [model, pitch_schedule, constraints, geometry_source, geometry, fit, maps, hulls, timing, planar_example,
               auxiliary, sweep, wind]
    properties:
      model:
        type: object
        additionalProperties: false
        required: [mass_kg, gravity, tension_min_N, tension_max_N]
        properties:
          mass_kg: {type: number, exclusiveMinimum: 0}
          gravity: {type: number, exclusiveMinimum: 0}
          tension_min_N: {type: number, minimum: 0}
          tension_max_N: {type: number, exclusiveMinimum: 0}
      pitch_schedule:
        type: object
        additionalProperties: false
        required: [phi_c_deg, ratio, z_break_deg, z_max_deg]
        properties:
          phi_c_deg: {type: number, minimum: 0, maximum: 90}
          ratio: {type: number, minimum: 0, maximum: 1}
          z_break_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
          z_max_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
      constraints:
        type: object
        additionalProperties: false
        required: [r1_max_m, r2_max_m, distance_m, distance_tolerance_m, min_spacing_m]
        properties:
          r1_max_m: {type: number, exclusiveMinimum: 0}
          r2_max_m: {type: number, exclusiveMinimum: 0}
          distance_m: {type: number, exclusiveMinimum: 0}
          distance_tolerance_m: {type: number, minimum: 0}
          min_spacing_m: {type: number, minimum: 0}
      geometry_source: {enum: [fitted, config]}
      geometry: {$ref: "#/properties/cdfp/$defs/cdfp_geometry"}
      fit:
        type: object
        additionalProperties: false
        required: [targets, bounds, layouts, starts, theta_step_deg, zenith_step_deg, max_nfev, profiles]
        properties:
          targets:
            type: object
            additionalProperties: false
            required: [fmi_max_mg, mmi_max_mgr, fmi_mean_50_mg, fmi_min_50_mg, fmi_std_50_mg, mmi_mean_50_mgr,
                       mmi_min_50_mgr, mmi_std_50_mgr, min_tension_N, weak_theta_deg]
            properties:
              fmi_max_mg: {type: number, exclusiveMinimum: 0}
              mmi_max_mgr: {type: number, exclusiveMinimum: 0}
              fmi_mean_50_mg: {type: number, exclusiveMinimum: 0}
              fmi_min_50_mg: {type: number, exclusiveMinimum: 0}
              fmi_std_50_mg: {type: number, exclusiveMinimum: 0}
              mmi_mean_50_mgr: {type: number, exclusiveMinimum: 0}
              mmi_min_50_mgr: {type: number, exclusiveMinimum: 0}
              mmi_std_50_mgr: {type: number, exclusiveMinimum: 0}
              min_tension_N: {type: number, exclusiveMinimum: 0}
              weak_theta_deg: {type: number, minimum: 0, exclusiveMaximum: 360}
          bounds:
            type: object
            additionalProperties: false
            required: [r1_m, r2_m, distance_m, phi1_deg, phi2_deg]
            properties:
              r1_m: {$ref: "#/properties/cdfp/$defs/positive_pair"}
              r2_m: {$ref: "#/properties/cdfp/$defs/positive_pair"}
              distance_m: {$ref: "#/properties/cdfp/$defs/positive_pair"}
              phi1_deg: {$ref: "#/properties/cdfp/$defs/pair_angle_deg"}
              phi2_deg: {$ref: "#/properties/cdfp/$defs/pair_angle_deg"}
          layouts:
            type: array
            minItems: 1
            items:
              type: array
              minItems: 2
              maxItems: 2
              prefixItems:
                - {type: number, minimum: 0, maximum: 120}
                - {$ref: "#/properties/cdfp/$defs/cdfp_pairing"}
          starts:
            type: array
            minItems: 1
            items:
              type: array
              items: {type: number, exclusiveMinimum: 0}
              minItems: 5
              maxItems: 5
          theta_step_deg: {type: number, exclusiveMinimum: 0, maximum: 60}
          zenith_step_deg: {type: number, exclusiveMinimum: 0, maximum: 50}
          max_nfev: {type: integer, minimum: 1, maximum: 500}
          profiles:
            type: object
            additionalProperties: false
            required: [points, angle_half_width_deg, max_nfev]
            properties:
              points: {type: integer, minimum: 2, maximum: 41}
              angle_half_width_deg: {type: number, exclusiveMinimum: 0, maximum: 60}
              max_nfev: {type: integer, minimum: 1, maximum: 200}
      maps:
        type: object
        additionalProperties: false
        required: [theta_step_deg, zenith_step_deg, zenith_max_deg, method1_theta_step_deg, method1_zenith_step_deg]
        properties:
          theta_step_deg: {type: number, exclusiveMinimum: 0, maximum: 60}
          zenith_step_deg: {type: number, exclusiveMinimum: 0, maximum: 50}
          zenith_max_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
          method1_theta_step_deg: {type: number, exclusiveMinimum: 0, maximum: 360}
          method1_zenith_step_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
      hulls:
        type: object
        additionalProperties: false
        required: [theta_deg, zenith_deg]
        properties:
          theta_deg: {type: number, minimum: 0, exclusiveMaximum: 360}
          zenith_deg: {type: number, minimum: 0, maximum: 90}
      timing:
        type: object
        additionalProperties: false
        required: [repeats, poses_deg]
        properties:
          repeats: {type: integer, minimum: 1, maximum: 100}
          poses_deg:
            type: array
            minItems: 1
            items:
              type: array
              minItems: 2
              maxItems: 2
              prefixItems:
                - {type: number, minimum: 0, exclusiveMaximum: 360}
                - {type: number, minimum: 0, maximum: 90}
      planar_example:
        type: object
        additionalProperties: false
        required: [outlets_m, anchors_m, weight_N, tension_min_N, tension_max_N]
        properties:
          outlets_m: {$ref: "#/properties/cdfp/$defs/planar_points_m"}
          anchors_m: {$ref: "#/properties/cdfp/$defs/planar_points_m"}
          weight_N: {type: number, exclusiveMinimum: 0}
          tension_min_N: {type: number, minimum: 0}
          tension_max_N: {type: number, exclusiveMinimum: 0}
      auxiliary:
        type: object
        additionalProperties: false
        required: [mmi_min_mgr, one_branch, three_branches, lp, slsqp, tradeoff_fmi_min_mg, timing_repeats, planar_branch]
        properties:
          mmi_min_mgr: {type: number, minimum: 0}
          tradeoff_fmi_min_mg: {type: number, minimum: 0, maximum: 10}
          timing_repeats: {type: integer, minimum: 1, maximum: 100}
          one_branch:
            type: object
            additionalProperties: false
            required: [base_height_m, ee_height_m, force_min_mg, force_max_mg]
            properties:
              base_height_m: {type: number}
              ee_height_m: {type: number}
              force_min_mg: {$ref: "#/properties/cdfp/$defs/branch_force_mg"}
              force_max_mg: {$ref: "#/properties/cdfp/$defs/branch_force_mg"}
          three_branches:
            type: object
            additionalProperties: false
            required: [base_radius_m, base_height_m, ee_radius_m, ee_height_m, base_azimuths_deg, ee_azimuths_deg,
                       force_min_mg, force_max_mg]
            properties:
              base_radius_m: {type: number, minimum: 0}
              base_height_m: {type: number}
              ee_radius_m: {type: number, minimum: 0}
              ee_height_m: {type: number}
              base_azimuths_deg: {$ref: "#/properties/cdfp/$defs/azimuths_deg"}
              ee_azimuths_deg: {$ref: "#/properties/cdfp/$defs/azimuths_deg"}
              force_min_mg: {$ref: "#/properties/cdfp/$defs/branch_force_mg"}
              force_max_mg: {$ref: "#/properties/cdfp/$defs/branch_force_mg"}
          lp:
            type: object
            additionalProperties: false
            required: [warm_start, workers, tol]
            properties:
              warm_start: {type: boolean}
              workers: {type: integer, minimum: 1, maximum: 64}
              tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          slsqp:
            type: object
            additionalProperties: false
            required: [start_mg, maxiter, ftol, zeniths_deg]
            properties:
              start_mg:
                type: array
                items: {$ref: "#/properties/cdfp/$defs/branch_force_mg"}
                minItems: 3
                maxItems: 3
              maxiter: {type: integer, minimum: 1, maximum: 10000}
              ftol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}
              zeniths_deg:
                type: array
                items: {type: number, minimum: 0, maximum: 90}
                maxItems: 10
          planar_branch:
            type: object
            additionalProperties: false
            required: [anchor, base_m, force_min_N, force_max_N, samples]
            properties:
              anchor: {type: integer, minimum: 0, maximum: 2}
              base_m:
                type: array
                items: {type: number}
                minItems: 2
                maxItems: 2
              force_min_N: {type: number}
              force_max_N: {type: number}
              samples: {type: integer, minimum: 3, maximum: 100001}
      sweep:
        type: object
        additionalProperties: false
        required: [theta_deg, zenith_start_deg, zenith_end_deg, rates_deg_s, dt_s, servo_noise_N, servo_noise_kind, seed,
                   jump_grid_deg, ensemble_seeds]
        properties:
          theta_deg: {type: number, minimum: 0, exclusiveMaximum: 360}
          zenith_start_deg: {type: number, minimum: 0, maximum: 90}
          zenith_end_deg: {type: number, minimum: 0, maximum: 90}
          rates_deg_s:
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 10}
            minItems: 1
            maxItems: 5
          dt_s: {type: number, exclusiveMinimum: 0, maximum: 100}
          servo_noise_N: {type: number, minimum: 0}
          servo_noise_kind: {enum: [clipped_gaussian, gaussian, uniform, none]}
          seed: {type: integer, minimum: 0}
          jump_grid_deg: {type: number, exclusiveMinimum: 0, maximum: 5}
          ensemble_seeds: {type: integer, minimum: 1, maximum: 10000}
      wind:
        type: object
        additionalProperties: false
        required: [theta_deg, zenith_deg, mean_speed_ms, area_m2, reference_force_N, reference_speed_ms, direction_start_deg,
                   direction_rate_deg_s, duration_s, dt_s, burn_in_s, law, scaling, reoptimize_branch_forces, servo_noise,
                   seed, davenport, ensemble_seeds, readings_seeds, readings]
        properties:
          theta_deg: {type: number, minimum: 0, exclusiveMaximum: 360}
          zenith_deg: {type: number, minimum: 0, maximum: 90}
          mean_speed_ms: {type: number, exclusiveMinimum: 0}
          area_m2: {type: number, exclusiveMinimum: 0}
          reference_force_N: {type: number, exclusiveMinimum: 0}
          reference_speed_ms: {type: number, exclusiveMinimum: 0}
          direction_start_deg: {type: number}
          direction_rate_deg_s: {type: number}
          duration_s: {type: number, exclusiveMinimum: 0, maximum: 86400}
          dt_s: {type: number, exclusiveMinimum: 0, maximum: 10}
          burn_in_s: {type: number, minimum: 0}
          law: {enum: [quadratic, linear]}
          scaling: {enum: [spectrum, unit_std]}
          reoptimize_branch_forces: {type: boolean}
          servo_noise: {type: boolean}
          seed: {type: integer, minimum: 0}
          davenport:
            type: object
            additionalProperties: false
            required: [length_scale_m, drag_coefficient, frequency_unit, filter_poles, fit_f_min_hz, fit_f_max_hz, fit_points]
            properties:
              length_scale_m: {type: number, exclusiveMinimum: 0}
              drag_coefficient: {type: number, exclusiveMinimum: 0, maximum: 0.1}
              frequency_unit: {enum: [hz, rad]}
              filter_poles: {type: integer, minimum: 2, maximum: 8}
              fit_f_min_hz: {type: number, exclusiveMinimum: 0}
              fit_f_max_hz: {type: number, exclusiveMinimum: 0}
              fit_points: {type: integer, minimum: 10, maximum: 10000}
          ensemble_seeds: {type: integer, minimum: 2, maximum: 10000}
          readings_seeds: {type: integer, minimum: 1, maximum: 1000}
          readings:
            type: array
            minItems: 1
            items: {$ref: "#/properties/cdfp/$defs/wind_reading"}
  uncertainty:
    description: bands on the scorecard rows fed by inferred values (workflow/rules/uncertainty.smk)
    type: object
    additionalProperties: false
    required: [enabled, ufm_mass_kg, ufm_design_search, cdfp_geometry, gust_drag_coefficient]
    properties:
      enabled: {type: boolean}
      ufm_design_search: {type: boolean}
      ufm_mass_kg:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, exclusiveMinimum: 0}
      cdfp_geometry:
        type: object
        additionalProperties: false
        required: [parameters, cost_ratio]
        properties:
          parameters: {type: array, uniqueItems: true, items: {enum: [r1_m, distance_m, phi1_deg, phi2_deg]}}
          cost_ratio: {type: number, minimum: 1}
      gust_drag_coefficient:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, exclusiveMinimum: 0}
  shards:
    description: how many units of a heavy study one job runs (execution only; results do not depend on it)
    type: object
    additionalProperties: false
    required: [ufm_sensitivity_parameters, ufm_disturbance_seeds, cdfp_wind_ensemble_seeds, ufm_sobol_designs,
               ufm_mass_scan_masses, ufm_optimize_restarts, design_restarts]
    properties:
      ufm_sensitivity_parameters: {type: integer, minimum: 1}
      ufm_disturbance_seeds: {type: integer, minimum: 1}
      cdfp_wind_ensemble_seeds: {type: integer, minimum: 1}
      ufm_sobol_designs: {type: integer, minimum: 1}
      ufm_mass_scan_masses: {type: integer, minimum: 1}
      ufm_optimize_restarts: {type: integer, minimum: 1}
      design_restarts: {type: integer, minimum: 1}
