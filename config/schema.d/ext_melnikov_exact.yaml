# schema of figures.ext_melnikov_exact (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [kappa, Omega, points]
properties:
  kappa: {type: number, exclusiveMinimum: 0}
  Omega:
    type: object
    additionalProperties: false
    required: [min, max, n]
    properties:
      min: {type: number, exclusiveMinimum: 0}
      max: {type: number, exclusiveMinimum: 0, maximum: 50}
      n: {type: integer, minimum: 2, maximum: 2000}
  points:
    type: array
    minItems: 1
    maxItems: 8
    items:
      type: object
      additionalProperties: false
      required: [alpha, beta, gamma, orbit, approximations]
      properties:
        alpha: {type: number, exclusiveMinimum: 0}
        beta: {type: number, exclusiveMinimum: 0}
        gamma: {type: number, minimum: -10, maximum: 10}
        orbit: {enum: [homoclinic, heteroclinic]}
        approximations:
          type: array
          maxItems: 3
          items: {enum: [duffing, pendulum, soft_duffing]}
