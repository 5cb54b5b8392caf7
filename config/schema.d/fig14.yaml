# schema of figures.fig14 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [gamma, kappa, points, closest, rotation_span, panels]
properties:
  gamma: {type: number, minimum: -10, maximum: 10}
  kappa: {type: number, exclusiveMinimum: 0}
  points: {type: integer, minimum: 2, maximum: 200}
  closest: {type: number, minimum: 1.0e-12, maximum: 0.1}
  rotation_span: {type: number, exclusiveMinimum: 0, maximum: 100}
  panels:
    type: array
    minItems: 1
    maxItems: 3
    distinctLetters: true
    items:
      type: object
      additionalProperties: false
      required: [title, letters, points]
      properties:
        title: {type: string}
        letters:
          type: array
          minItems: 2
          maxItems: 2
          items: {type: string, pattern: "^[a-z]$"}
        printed: {type: boolean}
        points:
          type: array
          minItems: 1
          maxItems: 6
          items: {$ref: "#/$defs/alpha_beta"}
