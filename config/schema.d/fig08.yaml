# schema of figures.fig08 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [beta, gamma_surface, gamma_levels, theta_surface_points, alpha_surface, gamma_curves,
           theta_trace_points, alpha_trace]
properties:
  beta: {type: number, exclusiveMinimum: 0}
  gamma_surface:
    type: array
    minItems: 2
    maxItems: 2
    increasing: true         # [low, high]
    items: {type: number, minimum: -10, maximum: 10}
  gamma_levels: {type: integer, minimum: 2, maximum: 60}
  theta_surface_points: {type: integer, minimum: 21, maximum: 2001}
  alpha_surface: {$ref: "#/$defs/range"}
  gamma_curves:
    type: array
    minItems: 1
    maxItems: 8
    items: {type: number, minimum: -10, maximum: 10}
  theta_trace_points: {type: integer, minimum: 21, maximum: 5001}
  alpha_trace: {$ref: "#/$defs/range"}
