# schema of figures.fig13 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [gamma, kappa, alpha, betas, Omega_max]
properties:
  gamma: {type: number, minimum: -10, maximum: 10}
  kappa: {type: number, exclusiveMinimum: 0}
  alpha: {$ref: "#/$defs/range"}
  betas:
    type: array
    minItems: 1
    maxItems: 8
    items: {type: number, exclusiveMinimum: 0}
  Omega_max: {type: number, exclusiveMinimum: 0}
