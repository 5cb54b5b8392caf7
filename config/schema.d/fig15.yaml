# schema of figures.fig15 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [B, kappa, epsilons, xi, s_max, A_max, A_points, slices_xi]
properties:
  B: {type: number, exclusiveMinimum: 0, maximum: 100}
  kappa: {type: number, exclusiveMinimum: 0, maximum: 100}
  epsilons:
    type: array
    minItems: 1
    maxItems: 4              # surfaces and slices take two letters of a-h per epsilon
    items: {type: number, minimum: -10, maximum: 10}
  xi:
    type: object
    additionalProperties: false
    required: [min, max, n]
    ordered: [min, max]
    properties:
      min: {type: number, minimum: 0}
      max: {type: number, exclusiveMinimum: 0, maximum: 5}
      n: {type: integer, minimum: 2, maximum: 401}
  s_max: {type: number, exclusiveMinimum: 0, maximum: 20}
  A_max: {type: number, exclusiveMinimum: 0, maximum: 100}
  A_points: {type: integer, minimum: 10, maximum: 2001}
  slices_xi:
    type: array
    minItems: 1
    maxItems: 3
    items: {type: number, exclusiveMinimum: 0, maximum: 5}
