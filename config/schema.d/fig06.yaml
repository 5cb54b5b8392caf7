# schema of figures.fig06 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [panels, alpha_surface, beta_surface, beta_diagram, alpha_diagram]
properties:
  panels: {type: array, minItems: 1, maxItems: 4, distinctLetters: true,
           items: {$ref: "#/$defs/panel"}}
  alpha_surface: {$ref: "#/$defs/range"}
  beta_surface: {$ref: "#/$defs/range"}
  beta_diagram: {type: number, exclusiveMinimum: 0}
  alpha_diagram: {$ref: "#/$defs/range"}
