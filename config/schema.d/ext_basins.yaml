# schema of figures.ext_basins (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [model, cases, window, fidelity, grids, steps_per_period, chunk, inputs]
properties:
  model:
    type: object
    additionalProperties: false
    required: [alpha, beta, gamma, kappa, xi, Omega]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 10}
      beta: {type: number, exclusiveMinimum: 0, maximum: 10}
      gamma: {type: number, minimum: -10, maximum: 10}
      kappa: {type: number, exclusiveMinimum: 0, maximum: 100}
      xi: {type: number, exclusiveMinimum: 0, maximum: 5}
      Omega: {type: number, exclusiveMinimum: 0, maximum: 10}
  cases:
    type: array
    minItems: 1
    maxItems: 4
    items:
      type: object
      additionalProperties: false
      required: [name, M0]
      properties:
        name: {type: string, pattern: '^[a-z][a-z0-9_]*$'}
        M0: {type: number, exclusiveMinimum: 0, maximum: 10}
  window:
    type: object
    additionalProperties: false
    required: [theta, omega]
    properties:
      theta:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: -100, maximum: 100}
      omega:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: -100, maximum: 100}
  fidelity:
    enum: [default, publication]
  grids:
    type: object
    additionalProperties: false
    required: [default, publication]
    properties:
      default:
        type: object
        additionalProperties: false
        required: [n, periods]
        properties:
          n: {type: integer, minimum: 20, maximum: 4000}
          periods: {type: integer, minimum: 10, maximum: 100000}
      publication:
        type: object
        additionalProperties: false
        required: [n, periods]
        properties:
          n: {type: integer, minimum: 20, maximum: 4000}
          periods: {type: integer, minimum: 10, maximum: 100000}
  steps_per_period: {type: integer, minimum: 8, maximum: 10000}
  chunk: {type: integer, minimum: 1, maximum: 10000000}
  inputs:
    type: object
    additionalProperties: false
    required: [grid]
    properties:
      grid: {const: results/chaos/ext_basins.csv}
