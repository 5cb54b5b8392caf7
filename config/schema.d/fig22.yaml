type: object
additionalProperties: false
required: [theta_points, inputs]
properties:
  theta_points: {type: integer, minimum: 51, maximum: 5001}
  inputs:
    type: object
    additionalProperties: false
    required: [static, predictions, fit, meta]
    properties:
      static: {type: string}
      predictions: {type: string}
      fit: {type: string}
      meta: {type: string}
