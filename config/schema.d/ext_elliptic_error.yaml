# schema of figures.ext_elliptic_error (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [gamma, kappa, samples, s, points]
properties:
  gamma: {type: number, minimum: -10, maximum: 10}
  kappa: {type: number, exclusiveMinimum: 0}
  samples: {type: integer, minimum: 11, maximum: 2001}
  s:
    type: array
    minItems: 2
    maxItems: 40
    increasing: true         # a grid of energies, walked in order
    items: {type: number, exclusiveMinimum: 0, maximum: 100}
  points:
    type: array
    minItems: 1
    maxItems: 3
    distinctLetters: true
    items:
      type: object
      additionalProperties: false
      required: [alpha, beta, letters, forms]
      properties:
        alpha: {type: number, exclusiveMinimum: 0}
        beta: {type: number, exclusiveMinimum: 0}
        letters:
          type: array
          minItems: 2
          maxItems: 2
          items: {type: string, pattern: "^[a-z]$"}
        forms:
          type: array
          minItems: 1
          maxItems: 6
          items: {enum: [duffing, soft_duffing, pendulum, "33", "34", "35"]}
