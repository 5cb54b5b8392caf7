# schema of figures.fig05 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [beta, gamma, kappa, alphas, levels, theta_points, surface_points]
properties:
  beta: {type: number, exclusiveMinimum: 0}
  gamma: {type: number, minimum: -10, maximum: 10}
  kappa: {type: number, exclusiveMinimum: 0}
  alphas:
    type: array
    minItems: 1
    maxItems: 4              # rows (a, b) ... (g, h): two letters of a-h per alpha
    items: {type: number, exclusiveMinimum: 0}
  levels:
    type: object
    additionalProperties: false
    required: [small, middle, large]
    properties:
      small: {$ref: "#/$defs/fractions"}
      middle: {$ref: "#/$defs/fractions"}
      large: {type: array, maxItems: 6, items: {type: number, exclusiveMinimum: 0, maximum: 10}}
  theta_points: {type: integer, minimum: 51, maximum: 5001}
  surface_points: {type: integer, minimum: 11, maximum: 201}
