# schema of figures.fig10 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [gamma_surface, alpha_surface, beta_surface, plane_gammas, alpha_plane, beta_plane]
properties:
  gamma_surface:
    type: array
    minItems: 2
    maxItems: 2
    increasing: true         # [low, high]
    items: {type: number, minimum: -10, maximum: 10}
  alpha_surface: {$ref: "#/$defs/range"}
  beta_surface: {$ref: "#/$defs/range"}
  plane_gammas:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, minimum: -10, maximum: 10}
  alpha_plane: {$ref: "#/$defs/range"}
  beta_plane: {$ref: "#/$defs/range"}
