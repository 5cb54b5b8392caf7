# schema of figures.ext_forced_response (merged into config/schema.yaml)
type: object
additionalProperties: false
required: [chunk, inputs, cases, sweep, hb_tol, H_max, ds_max]
properties:
  cases:
    type: array
    minItems: 1
    maxItems: 3              # three colours and letters a-i (three panels per case)
    items:
      type: object
      additionalProperties: false
      required: [name, alpha, beta, gamma, kappa, xi, M0, well, Omega, max_periods]
      properties:
        name: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
        alpha: {type: number, exclusiveMinimum: 0, maximum: 10}
        beta: {type: number, exclusiveMinimum: 0, maximum: 10}
        gamma: {type: number, minimum: -10, maximum: 10}
        kappa: {type: number, exclusiveMinimum: 0, maximum: 100}
        xi: {type: number, exclusiveMinimum: 0, maximum: 5}
        M0: {type: number, exclusiveMinimum: 0, maximum: 10}
        well: {type: string, enum: [theta1, theta2, theta3, theta4]}
        Omega:
          type: object
          additionalProperties: false
          required: [min, max]
          ordered: [min, max]
          properties:
            min: {type: number, exclusiveMinimum: 0, maximum: 20}
            max: {type: number, exclusiveMinimum: 0, maximum: 20}
        max_periods: {type: integer, minimum: 10, maximum: 100000}
  sweep:
    type: object
    additionalProperties: false
    required: [step, tol, jump_threshold]
    properties:
      step: {type: number, exclusiveMinimum: 0, maximum: 1}
      tol: {type: number, exclusiveMinimum: 0, maximum: 0.001}
      jump_threshold: {type: number, exclusiveMinimum: 0, maximum: 10}
  hb_tol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
  H_max: {type: integer, minimum: 1, maximum: 200}
  ds_max: {type: number, exclusiveMinimum: 0, maximum: 1}
  chunk: {type: integer, minimum: 1, maximum: 1000000}
  inputs:
    type: object
    additionalProperties: false
    required: [responses]
    properties:
      responses: {const: results/forced/ext_forced_response.json}
