$schema: "https://json-schema.org/draft/2020-12/schema"
description: fastcdpr configuration (config/config.yaml)
type: object
additionalProperties: false
required: [ufm]

$defs:
  length_m: {type: number}
  bound_pair:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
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
  pso:
    type: object
    additionalProperties: false
    required: [n_particles, iterations, seed, w, c1, c2, bound_handling]
    properties:
      n_particles: {type: integer, minimum: 2}
      iterations: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      w: {type: number, minimum: 0}
      c1: {type: number, minimum: 0}
      c2: {type: number, minimum: 0}
      bound_handling: {enum: [nearest, reflective, random, shrink, intermediate, periodic]}
      azimuth_every_deg: {type: number, exclusiveMinimum: 0, maximum: 360}

properties:
  ufm:
    type: object
    additionalProperties: false
    required: [model, designs, bounds, phimax]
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
            allOf: [{$ref: "#/$defs/pso"}]
            required: [azimuth_every_deg]
