# schema of figures.ext_region_map (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [gammas, alpha, beta]
properties:
  gammas:
    type: array
    minItems: 1
    maxItems: 9
    items: {type: number, minimum: -10, maximum: 10}
  alpha: {$ref: "#/$defs/range"}
  beta: {$ref: "#/$defs/range"}
