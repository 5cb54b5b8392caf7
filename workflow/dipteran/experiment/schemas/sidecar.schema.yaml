$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  YAML sidecar of one bench CSV (same stem): what was measured, in which units, by which
  instrument, on which mechanism.  Units are checked by dipteran.experiment.units.
type: object
additionalProperties: false
required: [kind, synthetic, title, units, columns, instrument, geometry]
properties:
  kind: {enum: [static_moment, free_release, forced_sweep]}
  synthetic: {type: boolean}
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
    type: object
    additionalProperties: false
    required: [moment_amplitude]
    properties:
      moment_amplitude: {type: number, exclusiveMinimum: 0, description: "total moment about O, in units.moment"}
  directions:
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [up, down]}
  truth:
    description: synthetic data only - the virtual prototype's parameters in the units of system (10)
    type: object
    additionalProperties: {type: number}
