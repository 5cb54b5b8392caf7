# schema of figures.fig21 (merged into config/schema.yaml): a Melnikov threshold figure (Sec. 5.3)
type: object
additionalProperties: false
required: [alpha, beta, gamma, kappa, Omega, xi, M0_max, xi_curves, Omega_curves, M0_curves, exact]
properties:
  alpha: {type: number, exclusiveMinimum: 0}
  beta: {type: number, exclusiveMinimum: 0}
  gamma: {type: number, minimum: -10, maximum: 10}
  kappa: {type: number, exclusiveMinimum: 0}
  Omega:
    type: object
    additionalProperties: false
    required: [min, max, n]
    properties:
      min: {type: number, exclusiveMinimum: 0}
      max: {type: number, exclusiveMinimum: 0, maximum: 50}
      n: {type: integer, minimum: 2, maximum: 2000}
  xi:
    type: object
    additionalProperties: false
    required: [min, max, n]
    properties:
      min: {type: number, minimum: 0}
      max: {type: number, exclusiveMinimum: 0, maximum: 10}
      n: {type: integer, minimum: 2, maximum: 500}
  M0_max: {type: number, exclusiveMinimum: 0}
  xi_curves: {type: array, minItems: 1, maxItems: 6, items: {type: number, exclusiveMinimum: 0}}
  Omega_curves: {type: array, minItems: 1, maxItems: 6, items: {type: number, exclusiveMinimum: 0}}
  M0_curves: {type: array, minItems: 1, maxItems: 6, items: {type: number, exclusiveMinimum: 0}}
  exact: {type: boolean}
