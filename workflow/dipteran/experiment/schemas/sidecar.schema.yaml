$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  YAML sidecar of one bench CSV (same stem): what was measured, in which units, by which
  instrument, on which mechanism.  Units are checked by dipteran.experiment.units.
type: object
additionalProperties: false
required: [kind, synthetic, title, units, columns, instrument]
properties:
  kind: {enum: [static_moment, free_release, forced_sweep, forced_record]}
  synthetic: {type: boolean}
  model:
    description: >
      the model class the data are fitted with: dipteran (the mechanism of Fig. 1(c), needs
      geometry) or duffing (the cubic double-well x'' + c x' + k1 x + k3 x^3 = f(t), for a
      bench without this geometry); one per folder
    enum: [dipteran, duffing]
  title: {type: string, minLength: 1}
  source: {type: string}
  notes: {type: string}
  units:
    type: object
    additionalProperties: {type: string}
  columns:
    description: canonical field name -> the CSV's column name
    type: object
    additionalProperties: {type: string, minLength: 1}
  instrument:
    type: object
    additionalProperties: false
    required: [name, resolution]
    properties:
      name: {type: string}
      resolution:
        description: quantity -> smallest step of the reading, in the file's units
        type: object
        additionalProperties: {type: number, exclusiveMinimum: 0}
      frame_rate: {type: number, exclusiveMinimum: 0, description: "frames per second"}
      sample_rate: {type: number, exclusiveMinimum: 0, description: "samples per second"}
  channels:
    description: >
      raw records (forced_record, free_release): every CSV column but time, by its name: what
      it measures and in which unit
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [role, quantity, unit]
      properties:
        role: {enum: [response, excitation]}
        quantity: {enum: [angle, displacement, velocity, acceleration, voltage, moment]}
        unit: {type: string}
        arm: {type: number, exclusiveMinimum: 0, description: "m: radius of a linear sensor on the wing"}
        frame:
          enum: [relative, absolute]
          description: relative to the frame (default) or absolute (needs an excitation channel)
        sensitivity:
          type: object
          additionalProperties: false
          required: [value, per]
          properties:
            value: {type: number, exclusiveMinimum: 0, description: "volts per unit of `per`"}
            per:
              type: object
              additionalProperties: false
              required: [quantity, unit]
              properties:
                quantity: {enum: [angle, displacement, velocity, acceleration, moment]}
                unit: {type: string}
  geometry:
    description: the mechanism of Fig. 1(c), SI units (m, kg, N/m, m/s^2)
    type: object
    additionalProperties: false
    required: [a, b, l, d, m, k]
    properties:
      a: {type: number, exclusiveMinimum: 0}
      b: {type: number, exclusiveMinimum: 0}
      l: {type: number, exclusiveMinimum: 0}
      d: {type: number, exclusiveMinimum: 0}
      m: {type: number, exclusiveMinimum: 0}
      k: {type: number, exclusiveMinimum: 0}
      g: {type: number, minimum: 0}
  forcing:
    description: >
      forced_sweep: {moment_amplitude}; forced_record: {type, level, frequency or sweep,
      direction, step}
    type: object
    additionalProperties: false
    properties:
      moment_amplitude: {type: number, exclusiveMinimum: 0, description: "total moment about O, in units.moment"}
      type:
        enum: [moment, base]
        description: a moment about O (level in units.moment) or a base acceleration (units.acceleration)
      level: {type: number, exclusiveMinimum: 0, description: "zero-to-peak amplitude of the drive"}
      frequency: {type: number, exclusiveMinimum: 0, description: "a stepped drive, in units.frequency"}
      sweep:
        description: a linear swept sine over the record, in units.frequency
        type: object
        additionalProperties: false
        required: [start, end]
        properties:
          start: {type: number, exclusiveMinimum: 0}
          end: {type: number, exclusiveMinimum: 0}
      direction: {enum: [up, down]}
      step: {type: integer, minimum: 0}
  directions:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [up, down]}
  truth:
    description: synthetic data only - the virtual prototype's parameters in the units of system (10)
    type: object
    additionalProperties: {type: [number, string]}
allOf:
  - if: {properties: {kind: {const: forced_record}}}
    then:
      required: [forcing, channels]
      properties:
        forcing:
          required: [type, level]
          oneOf: [{required: [frequency]}, {required: [sweep]}]
  - if: {properties: {kind: {const: forced_sweep}}}
    then:
      required: [forcing, directions]
      properties: {forcing: {required: [moment_amplitude]}}
  - if: {properties: {kind: {enum: [static_moment, forced_sweep]}}}
    then: {not: {required: [channels]}}
  - if: {not: {required: [model]}}
    then: {required: [geometry]}
  - if: {properties: {model: {const: dipteran}}, required: [model]}
    then: {required: [geometry]}
