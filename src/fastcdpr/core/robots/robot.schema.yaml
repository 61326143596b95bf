# JSON Schema (draft 2020-12) of a fastcdpr robot file. Units are in the key names; the base
# frame is the frame of the frame points, the platform frame that of the platform points.
$schema: https://json-schema.org/draft/2020-12/schema
title: fastcdpr robot
type: object
additionalProperties: false
required: [name, gravity_m_per_s2, pose, frame_points_m, platform_points_m, platform, cables]
# Every number is bounded to a physically meaningful range (NaN, infinity and integers too
# large for a float are refused by the loader), so that no product or square of them
# overflows: coordinates within +-1e6 m, tensions and forces up to 1e15 N (CASPR writes 1e10 N
# for "no limit"), masses up to 1e9 kg, radii up to 1e3 m (docs/input_files.md).
$defs:
  coordinate: {type: number, minimum: -1.0e+6, maximum: 1.0e+6}
  force: {type: number, minimum: -1.0e+15, maximum: 1.0e+15}
  radius: {type: number, exclusiveMinimum: 0, maximum: 1.0e+3}
  point:
    type: array
    items: {$ref: "#/$defs/coordinate"}
    minItems: 3
    maxItems: 3
  points:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/point"}
  tension: {$ref: "#/$defs/force", minimum: 0}
  cable_keys:
    # the keys every cable model shares; fastcdpr.core.robots.schema.robot_schema adds the enum of
    # ``model`` and each registered model's own keys (fastcdpr.core.cables.registry)
    type: object
    additionalProperties: false
    properties:
      name: {type: string, minLength: 1}
      model: {}
      platform_point: {type: string}
      ea_N: {$ref: "#/$defs/force", exclusiveMinimum: 0, description: axial stiffness E A (catenary; optional elsewhere, for stiffness)}
      tension_min_N: {$ref: "#/$defs/tension"}
      tension_max_N: {$ref: "#/$defs/tension"}
properties:
  name: {type: string, minLength: 1}
  description: {type: string}
  source: {type: string, description: where the numbers come from (citation)}
  gravity_m_per_s2:
    type: number
    minimum: 0
    maximum: 1.0e+3
    description: magnitude of gravity, acting along -z of the world frame (the base frame unless a pose gives the base rotation)
  pose:
    type: object
    additionalProperties: false
    required: [orientation]
    properties:
      orientation:
        enum: [tilt_torsion, zyz, zyx, xyz, quaternion]
        description: >-
          how a pose vector [x, y, z, ...] (m, rad) gives the platform rotation:
          tilt_torsion [azimuth, tilt, torsion]; zyz / zyx / xyz intrinsic Euler angles;
          quaternion [q0, q1, q2, q3] scalar first
  frame_points_m: {$ref: "#/$defs/points"}
  platform_points_m: {$ref: "#/$defs/points"}
  platform:
    type: object
    additionalProperties: false
    required: [mass_kg]
    properties:
      mass_kg: {type: number, minimum: 0, maximum: 1.0e+9}
      centre_of_mass_m: {$ref: "#/$defs/point"}
      centre_of_mass_frame:
        enum: [platform, base]
        description: >-
          platform (default): the centre of mass turns with the platform; base: its offset
          from the platform origin is held in base axes (the reading of the aas paper's equilibrium)
      body_edges:
        type: array
        description: edges of the platform body as pairs of platform point names (cable-platform interference)
        items: {type: array, items: {type: string}, minItems: 2, maxItems: 2}
  cable_defaults:
    $ref: "#/$defs/cable_keys"
    description: keys shared by every cable (a cable's own keys win)
  cables:
    type: array
    minItems: 1
    items:
      $ref: "#/$defs/cable_keys"
      required: [name]
  cable_sets:
    type: object
    description: named subsets of the cables (cable names)
    additionalProperties: {type: array, items: {type: string}, minItems: 1}
  auxiliary_branches:
    type: array
    description: rigid force-controlled struts from a frame point to a platform point (cdfp paper)
    items:
      type: object
      additionalProperties: false
      required: [name, frame_point, platform_point, force_min_N, force_max_N]
      properties:
        name: {type: string}
        frame_point: {type: string}
        platform_point: {type: string}
        force_min_N: {$ref: "#/$defs/force"}
        force_max_N: {$ref: "#/$defs/force"}
