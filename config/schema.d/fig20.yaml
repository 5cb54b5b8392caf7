# schema of figures.fig20 (merged into config/schema.yaml): the approximation layout + window
type: object
additionalProperties: false
required: [alpha, beta, gamma, kappa, window, levels, theta_points, surface_points]
properties:
  alpha: {type: number, exclusiveMinimum: 0}
  beta: {type: number, exclusiveMinimum: 0}
  gamma: {type: number, minimum: -10, maximum: 10}
  kappa: {type: number, exclusiveMinimum: 0}
  window: {type: number, minimum: 1.0, maximum: 3.0}
  levels: {$ref: "#/$defs/approximation_levels"}
  theta_points: {type: integer, minimum: 51, maximum: 5001}
  surface_points: {type: integer, minimum: 11, maximum: 201}
