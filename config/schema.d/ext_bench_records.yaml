type: object
additionalProperties: false
required: [inputs]
properties:
  inputs:
    type: object
    additionalProperties: false
    required: [records, strobe, traces, frf, meta]
    properties:
      records: {type: string}
      strobe: {type: string}
      traces: {type: string}
      frf: {type: string}
      meta: {type: string}
