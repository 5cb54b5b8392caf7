# schema of figures.fig09 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [gamma, alpha_surface, beta_surface, alpha_curves, beta_curves]
properties:
  gamma: {type: number, minimum: -10, maximum: 10}
  alpha_surface: {$ref: "#/$defs/range"}
  beta_surface: {$ref: "#/$defs/range"}
  alpha_curves: {$ref: "#/$defs/range"}
  beta_curves:
    type: array
    minItems: 1
    maxItems: 8
    items: {type: number, exclusiveMinimum: 0}
