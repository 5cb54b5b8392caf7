# schema of figures.ext_region_map (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [chunk, inputs, gammas, alpha, beta]
properties:
  gammas:
    type: array
    minItems: 1
    maxItems: 9
    items: {type: number, minimum: -10, maximum: 10}
  alpha: {$ref: "#/$defs/range"}
  beta: {$ref: "#/$defs/range"}
  chunk: {type: integer, minimum: 1, maximum: 1000000}
  inputs:
    type: object
    additionalProperties: false
    required: [grid]
    properties:
      grid: {const: results/bifurcation/ext_region_map.csv}
