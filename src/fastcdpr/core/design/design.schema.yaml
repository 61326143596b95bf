# JSON Schema (draft 2020-12) of a fastcdpr design file (docs/design.md): a base robot (a robot
# file or a registered generator with its arguments), the parameters a search varies within
# their bounds, the task poses, the measures, the objective and constraints over them, and the
# search settings (passed on untouched to the optimiser). Units are in the key names.
$schema: https://json-schema.org/draft/2020-12/schema
title: fastcdpr design
type: object
additionalProperties: false
required: [name, robot, parameters, measures, objective]
$defs:
  number: {type: number, minimum: -1.0e+15, maximum: 1.0e+15}
  name: {type: string, minLength: 1, maxLength: 200}
  names: {type: array, items: {$ref: "#/$defs/name"}, minItems: 1, maxItems: 1000}
  bounds:
    type: array
    items: {$ref: "#/$defs/number"}
    minItems: 2
    maxItems: 2
    description: "[lower, upper] of the parameter"
  axis: {enum: [x, y, z]}
  range:
    type: array
    description: "[first, last, count] of evenly spaced values (count >= 1)"
    prefixItems: [{$ref: "#/$defs/number"}, {$ref: "#/$defs/number"}, {type: integer, minimum: 1, maximum: 100000}]
    minItems: 3
    maxItems: 3
  pattern_field:
    description: a fixed value, or {bounds} to make it a parameter
    oneOf:
      - {$ref: "#/$defs/number"}
      - {type: object, additionalProperties: false, required: [bounds], properties: {bounds: {$ref: "#/$defs/bounds"}}}
  parameter:
    type: object
    required: [name, kind]
    properties:
      name: {$ref: "#/$defs/name"}
      kind: {enum: [coordinate, scale, radius, pattern, tension, choice, argument]}
    allOf:
      - if: {properties: {kind: {const: coordinate}}}
        then:
          description: one coordinate (m) of named points, set to the parameter's value
          additionalProperties: false
          required: [points, axis, bounds]
          properties: {name: {}, kind: {}, points: {$ref: "#/$defs/names"}, axis: {$ref: "#/$defs/axis"},
                       bounds: {$ref: "#/$defs/bounds"}}
      - if: {properties: {kind: {const: scale}}}
        then:
          description: a factor (1 = the base) on the coordinates along axes of named points
          additionalProperties: false
          required: [points, bounds]
          properties: {name: {}, kind: {}, points: {$ref: "#/$defs/names"}, bounds: {$ref: "#/$defs/bounds"},
                       axes: {type: array, items: {$ref: "#/$defs/axis"}, minItems: 1, maxItems: 3, uniqueItems: true}}
      - if: {properties: {kind: {const: radius}}}
        then:
          description: the mean distance (m) of named points from the z axis, their azimuths and heights kept
          additionalProperties: false
          required: [points, bounds]
          properties: {name: {}, kind: {}, points: {$ref: "#/$defs/names"}, bounds: {$ref: "#/$defs/bounds"}}
      - if: {properties: {kind: {const: pattern}}}
        then:
          description: named points k = 0..n-1 at (r cos a_k, r sin a_k, h), a_k = phase + 360 k / n deg
          additionalProperties: false
          required: [points, radius_m, height_m, phase_deg]
          properties: {name: {}, kind: {}, points: {$ref: "#/$defs/names"}, radius_m: {$ref: "#/$defs/pattern_field"},
                       height_m: {$ref: "#/$defs/pattern_field"}, phase_deg: {$ref: "#/$defs/pattern_field"}}
      - if: {properties: {kind: {const: tension}}}
        then:
          description: the lower or upper tension bound (N) of named cables (all without cables)
          additionalProperties: false
          required: [bound, bounds]
          properties: {name: {}, kind: {}, bound: {enum: [min, max]}, cables: {$ref: "#/$defs/names"},
                       bounds: {$ref: "#/$defs/bounds"}}
      - if: {properties: {kind: {const: choice}}}
        then:
          description: which of the options (platform points) a cable attaches to; the parameter's box is [0, len(options)]
          additionalProperties: false
          required: [cable, options]
          properties: {name: {}, kind: {}, cable: {$ref: "#/$defs/name"}, options: {$ref: "#/$defs/names"}}
      - if: {properties: {kind: {const: argument}}}
        then:
          description: an argument of the robot generator
          additionalProperties: false
          required: [argument, bounds]
          properties: {name: {}, kind: {}, argument: {$ref: "#/$defs/name"}, bounds: {$ref: "#/$defs/bounds"}}
  measure:
    type: object
    required: [kind]
    properties:
      kind: {enum: [feasible_fraction, feasible_volume, min_fmi, min_mmi, tilt_capability, max_tension, tension_range,
                    min_stiffness, worst_disturbance, min_clearance, min_spacing, suspension_margin, linear]}
    allOf:
      - if: {properties: {kind: {const: feasible_volume}}}
        then: {additionalProperties: false, properties: {kind: {}, cell_volume_m3: {type: number, exclusiveMinimum: 0}}}
      - if: {properties: {kind: {enum: [min_stiffness, worst_disturbance]}}}
        then:
          additionalProperties: false
          required: [ea_N]
          properties: {kind: {}, ea_N: {type: number, exclusiveMinimum: 0, maximum: 1.0e+15},
                       ratio_m: {type: number, minimum: 0, maximum: 1.0e+6, description: moment-to-force ratio N_r (worst_disturbance)}}
      - if: {properties: {kind: {const: tilt_capability}}}
        then:
          additionalProperties: false
          required: [azimuth_deg, upper_deg, scan_step_deg, tolerance_deg]
          properties: {kind: {}, azimuth_deg: {$ref: "#/$defs/range"}, upper_deg: {type: number, exclusiveMinimum: 0, maximum: 90},
                       scan_step_deg: {type: number, exclusiveMinimum: 0}, tolerance_deg: {type: number, exclusiveMinimum: 0},
                       position_m: {type: array, items: {$ref: "#/$defs/number"}, minItems: 3, maxItems: 3}}
      - if: {properties: {kind: {const: min_spacing}}}
        then:
          additionalProperties: false
          required: [points]
          properties: {kind: {}, points: {$ref: "#/$defs/names"}, neighbours: {enum: [ring, all]}}
      - if: {properties: {kind: {const: suspension_margin}}}
        then:
          additionalProperties: false
          required: [frame_points, tilt]
          properties: {kind: {}, frame_points: {$ref: "#/$defs/names"}, tilt: {$ref: "#/$defs/name"}}
      - if: {properties: {kind: {const: linear}}}
        then:
          additionalProperties: false
          required: [terms]
          properties: {kind: {}, terms: {type: object, minProperties: 1, additionalProperties: {$ref: "#/$defs/number"}},
                       constant: {$ref: "#/$defs/number"}}
      - if: {properties: {kind: {enum: [feasible_fraction, min_fmi, min_mmi, max_tension, tension_range, min_clearance]}}}
        then: {additionalProperties: false, properties: {kind: {}}}
properties:
  name: {$ref: "#/$defs/name"}
  description: {type: string}
  robot:
    description: the base design, a robot file (path relative to this file, inside its folder), a shipped robot or a generator
    oneOf:
      - {type: object, additionalProperties: false, required: [file], properties: {file: {type: string, minLength: 1}}}
      - {type: object, additionalProperties: false, required: [shipped], properties: {shipped: {$ref: "#/$defs/name"}}}
      - type: object
        additionalProperties: false
        required: [generator, arguments]
        properties:
          generator: {$ref: "#/$defs/name"}
          arguments: {type: object, additionalProperties: {$ref: "#/$defs/number"}}
  parameters: {type: array, minItems: 1, maxItems: 1000, items: {$ref: "#/$defs/parameter"}}
  task:
    description: the poses of the measures (one of grid, list, region or angles)
    type: object
    additionalProperties: false
    minProperties: 1
    maxProperties: 1
    properties:
      grid:
        type: object
        additionalProperties: false
        required: [x_m, y_m, z_m, orientation]
        properties:
          x_m: {$ref: "#/$defs/range"}
          y_m: {$ref: "#/$defs/range"}
          z_m: {$ref: "#/$defs/range"}
          orientation: {type: array, items: {$ref: "#/$defs/number"}, minItems: 3, maxItems: 4, description: rad, the robot's convention}
      list:
        type: array
        minItems: 1
        maxItems: 100000
        items: {type: array, items: {$ref: "#/$defs/number"}, minItems: 6, maxItems: 7, description: "[x, y, z] m then the orientation (rad)"}
      region:
        type: object
        additionalProperties: false
        required: [lower, upper, samples, seed]
        properties:
          lower: {type: array, items: {$ref: "#/$defs/number"}, minItems: 6, maxItems: 7}
          upper: {type: array, items: {$ref: "#/$defs/number"}, minItems: 6, maxItems: 7}
          samples: {type: integer, minimum: 1, maximum: 1000000}
          seed: {type: integer, minimum: 0}
      angles:
        type: object
        additionalProperties: false
        required: [azimuth_deg, tilt_deg]
        description: poses by azimuth and tilt (a generator's own pose map, else a tilt at position_m)
        properties:
          azimuth_deg: {$ref: "#/$defs/range"}
          tilt_deg: {$ref: "#/$defs/range"}
          position_m: {type: array, items: {$ref: "#/$defs/number"}, minItems: 3, maxItems: 3}
  measures:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/measure"}
  objective:
    type: object
    additionalProperties: false
    required: [goals]
    properties:
      goals:
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [measure, sense]
          properties: {measure: {$ref: "#/$defs/name"}, sense: {enum: [max, min]}, weight: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}}
      combine: {enum: [weighted, lexicographic]}
  constraints:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [measure]
      minProperties: 2
      properties: {measure: {$ref: "#/$defs/name"}, lower: {$ref: "#/$defs/number"}, upper: {$ref: "#/$defs/number"}}
  search:
    type: object
    additionalProperties: false
    properties:
      pso:
        type: object
        additionalProperties: false
        properties:
          n_particles: {type: integer, minimum: 1, maximum: 100000}
          iterations: {type: integer, minimum: 1, maximum: 1000000}
          seed: {type: integer, minimum: 0}
          w: {type: number, minimum: 0, maximum: 10}
          c1: {type: number, minimum: 0, maximum: 10}
          c2: {type: number, minimum: 0, maximum: 10}
          bound_handling: {enum: [nearest, random, shrink, reflective, intermediate, periodic]}
      restarts: {type: integer, minimum: 1, maximum: 10000}
      polish:
        type: object
        additionalProperties: false
        properties: {max_evaluations: {type: integer, minimum: 0, maximum: 1000000}}
      check:
        type: object
        additionalProperties: false
        properties:
          points_per_axis: {type: integer, minimum: 2, maximum: 1000}
          span: {type: number, exclusiveMinimum: 0, maximum: 1}
      pareto:
        type: object
        additionalProperties: false
        required: [measure, sense, epsilons]
        properties:
          measure: {$ref: "#/$defs/name"}
          sense: {enum: [max, min]}
          epsilons: {type: array, minItems: 1, maxItems: 10000, items: {$ref: "#/$defs/number"}}
