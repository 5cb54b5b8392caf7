type: object
additionalProperties: false
required: [inputs]
properties:
  inputs:
    type: object
    additionalProperties: false
    required: [sweeps, theory, meta]
    properties:
      sweeps: {type: string}
      theory: {type: string}
      meta: {type: string}
