type: object
additionalProperties: false
required: [angles]
properties:
  angles: {type: array, minItems: 1, maxItems: 4, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 3.1416}}
