# schema of figures.ext_poincare (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [model, periods, transient, steps_per_period, points]
properties:
  model:
    type: object
    additionalProperties: false
    required: [alpha, beta, gamma, kappa, xi]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 10}
      beta: {type: number, exclusiveMinimum: 0, maximum: 10}
      gamma: {type: number, minimum: -10, maximum: 10}
      kappa: {type: number, exclusiveMinimum: 0, maximum: 100}
      xi: {type: number, exclusiveMinimum: 0, maximum: 5}
  periods: {type: integer, minimum: 100, maximum: 1000000}
  transient: {type: integer, minimum: 0, maximum: 100000}
  steps_per_period: {type: integer, minimum: 8, maximum: 10000}
  points:
    type: array
    minItems: 1
    maxItems: 4
    items:
      type: object
      additionalProperties: false
      required: [Omega, M0, start]
      properties:
        Omega: {type: number, exclusiveMinimum: 0, maximum: 10}
        M0: {type: number, exclusiveMinimum: 0, maximum: 10}
        start: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
