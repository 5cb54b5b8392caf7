# schema of figures.ext_lyapunov_map (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [model, fidelity, grids, steps_per_period, segments, seed, chunk, chaos_level, melnikov_points,
  inputs]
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
        required: [Omega, M0, initial, transient, periods]
        properties:
          Omega:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, exclusiveMinimum: 0, maximum: 10}
              max: {type: number, exclusiveMinimum: 0, maximum: 10}
              n: {type: integer, minimum: 2, maximum: 1001}
          M0:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, exclusiveMinimum: 0, maximum: 10}
              max: {type: number, exclusiveMinimum: 0, maximum: 10}
              n: {type: integer, minimum: 2, maximum: 1001}
          initial: {type: integer, minimum: 1, maximum: 16}
          transient: {type: integer, minimum: 0, maximum: 100000}
          periods: {type: integer, minimum: 20, maximum: 100000}
      publication:
        type: object
        additionalProperties: false
        required: [Omega, M0, initial, transient, periods]
        properties:
          Omega:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, exclusiveMinimum: 0, maximum: 10}
              max: {type: number, exclusiveMinimum: 0, maximum: 10}
              n: {type: integer, minimum: 2, maximum: 1001}
          M0:
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {type: number, exclusiveMinimum: 0, maximum: 10}
              max: {type: number, exclusiveMinimum: 0, maximum: 10}
              n: {type: integer, minimum: 2, maximum: 1001}
          initial: {type: integer, minimum: 1, maximum: 16}
          transient: {type: integer, minimum: 0, maximum: 100000}
          periods: {type: integer, minimum: 20, maximum: 100000}
  steps_per_period: {type: integer, minimum: 8, maximum: 10000}
  segments: {type: integer, minimum: 2, maximum: 100}
  seed: {type: integer, minimum: 0}
  chunk: {type: integer, minimum: 1, maximum: 1000000}
  chaos_level: {type: number, minimum: 0, maximum: 1}
  melnikov_points: {type: integer, minimum: 2, maximum: 2001}
  inputs:
    type: object
    additionalProperties: false
    required: [grid]
    properties:
      grid: {const: results/chaos/ext_lyapunov_map.csv}
