# schema of figures.fig11 (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [sets, portraits, window, p_max, q_range]
indexInto: {items: portraits, field: set, list: sets}
properties:
  sets:
    type: array
    minItems: 1
    maxItems: 6
    items:
      type: object
      additionalProperties: false
      required: [alpha, beta, gamma, kappa, xi]
      properties:
        alpha: {type: number, exclusiveMinimum: 0}
        beta: {type: number, exclusiveMinimum: 0}
        gamma: {type: number, minimum: -10, maximum: 10}
        kappa: {type: number, exclusiveMinimum: 0}
        xi: {type: number, minimum: 0}
  portraits:
    type: array
    minItems: 4
    maxItems: 4
    items:
      type: object
      additionalProperties: false
      required: [set, label]
      properties:
        set: {type: integer, minimum: 0, maximum: 5}
        label: {enum: [theta1, theta2, theta3, theta4]}
  window: {type: number, exclusiveMinimum: 0, maximum: 3.2}
  p_max: {type: number, exclusiveMinimum: 0}
  q_range:
    type: array
    minItems: 2
    maxItems: 2
    increasing: true         # [low, high]
    items: {type: number}
