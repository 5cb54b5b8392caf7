# schema of figures.fig07 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [beta, panels, alpha_surface, theta_surface_points, theta_points, alpha_curves, K_clip]
properties:
  beta: {type: number, exclusiveMinimum: 0}
  panels: {type: array, minItems: 1, maxItems: 4, distinctLetters: true,
           items: {$ref: "#/$defs/panel"}}
  alpha_surface: {$ref: "#/$defs/range"}
  theta_surface_points: {type: integer, minimum: 10, maximum: 2000}
  theta_points: {type: integer, minimum: 10, maximum: 5000}
  alpha_curves:
    type: array
    minItems: 1
    maxItems: 10
    items: {type: number, exclusiveMinimum: 0}
  K_clip:
    type: array
    minItems: 2
    maxItems: 2
    increasing: true         # [low, high] of the display range
    items: {type: number}
