# schema of figures.ext_tangency (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [model, Omega, factors, xi, Omega_curve, Omega_points]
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
      xi: {type: number, exclusiveMinimum: 0, maximum: 0.2}
  Omega: {type: number, minimum: 0.6, maximum: 3}
  factors:
    type: array
    minItems: 1
    maxItems: 3
    items: {type: number, exclusiveMinimum: 0, maximum: 1}
  xi:
    type: object
    additionalProperties: false
    required: [homoclinic, heteroclinic]
    properties:
      homoclinic:
        type: array
        minItems: 3
        maxItems: 10
        items: {type: number, exclusiveMinimum: 0, maximum: 0.2}
      heteroclinic:
        type: array
        minItems: 3
        maxItems: 10
        items: {type: number, exclusiveMinimum: 0, maximum: 0.2}
  Omega_curve:
    type: object
    additionalProperties: false
    required: [min, max, n]
    properties:
      min: {type: number, exclusiveMinimum: 0}
      max: {type: number, exclusiveMinimum: 0, maximum: 10}
      n: {type: integer, minimum: 2, maximum: 1001}
  Omega_points:
    type: object
    additionalProperties: false
    required: [homoclinic, heteroclinic]
    properties:
      homoclinic:
        type: array
        minItems: 1
        maxItems: 12
        items: {type: number, minimum: 0.4, maximum: 3}
      heteroclinic:
        type: array
        minItems: 1
        maxItems: 12
        items: {type: number, minimum: 0.4, maximum: 3}
