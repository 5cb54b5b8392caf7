# schema of figures.fig03 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [gamma, alpha_surface, beta_surface, alpha_curves, curve_betas]
properties:
  gamma: {type: number, minimum: -10, maximum: 10}
  alpha_surface: {$ref: "#/$defs/range"}
  beta_surface: {$ref: "#/$defs/range"}
  alpha_curves: {$ref: "#/$defs/range"}
  curve_betas:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, exclusiveMinimum: 0}
