type: object
additionalProperties: false
required: [backbone_points, histories, inputs]
properties:
  backbone_points: {type: integer, minimum: 5, maximum: 400}
  histories: {type: integer, minimum: 1, maximum: 4}
  inputs:
    type: object
    additionalProperties: false
    required: [cycles, predictions, fit, meta]
    properties:
      cycles: {type: string}
      predictions: {type: string}
      fit: {type: string}
      meta: {type: string}
