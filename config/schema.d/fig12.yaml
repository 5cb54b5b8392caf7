# schema of figures.fig12 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [alpha, beta, gamma, kappa, initial, printed, T_end, points]
sameLength: [initial, printed]   # one printed form (or null) beside each initial condition
properties:
  alpha: {type: number, exclusiveMinimum: 0}
  beta: {type: number, exclusiveMinimum: 0}
  gamma: {type: number, minimum: -10, maximum: 10}
  kappa: {type: number, exclusiveMinimum: 0}
  initial:
    type: array
    minItems: 1
    maxItems: 6
    items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
  printed:
    type: array
    minItems: 1
    maxItems: 6
    items: {enum: [null, "33", "34", "35"]}
  T_end: {type: number, exclusiveMinimum: 0, maximum: 1000}
  points: {type: integer, minimum: 11, maximum: 20001}
