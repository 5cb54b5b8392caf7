$schema: "https://json-schema.org/draft/2020-12/schema"
description: dipteran pipeline configuration
type: object
additionalProperties: false
required: [audit, budget, figures]
$defs:
  steps_by_direction:      # experiment.synthetic.raw: step numbers (1-based) per sweep direction
    type: object
    additionalProperties: false
    properties:
      up: {type: array, items: {type: integer, minimum: 1}, uniqueItems: true}
      down: {type: array, items: {type: integer, minimum: 1}, uniqueItems: true}
  sensor:                  # a virtual sensor: Gaussian noise and resolution, in its unit
    type: object
    required: [noise, resolution]
    properties:
      noise: {type: number, minimum: 0}
      resolution: {type: number, exclusiveMinimum: 0}
      sample_rate: {type: number, exclusiveMinimum: 0}
  sensor_range:
    allOf: [{$ref: "#/$defs/sensor"}]
    required: [range]
    properties: {range: {type: number, exclusiveMinimum: 0}}
  sensor_arm_range:
    allOf: [{$ref: "#/$defs/sensor"}]
    required: [arm, range]
    properties:
      arm: {type: number, exclusiveMinimum: 0}
      range: {type: number, exclusiveMinimum: 0}
  pot:                     # a voltage sensor: sensitivity (V per rad or per mm) and drift (V/s)
    allOf: [{$ref: "#/$defs/sensor"}]
    required: [sensitivity, drift]
    properties:
      sensitivity: {type: number, exclusiveMinimum: 0}
      drift: {type: number}
  timing:
    type: object
    additionalProperties: false
    required: [jitter, time_resolution]
    properties:
      jitter: {type: number, minimum: 0}
      time_resolution: {type: number, exclusiveMinimum: 0}
  range:
    type: object
    additionalProperties: false
    required: [min, max, n]
    ordered: [min, max]          # min < max (dipteran.pipeline.config: cross-field keywords)
    properties:
      min: {type: number, exclusiveMinimum: 0}
      max: {type: number, exclusiveMinimum: 0}
      n: {type: integer, minimum: 2, maximum: 2001}
  panel:
    type: object
    additionalProperties: false
    required: [gamma, letters]
    properties:
      gamma: {type: number, minimum: -10, maximum: 10}
      letters:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: string, pattern: "^[a-z]$"}
  fractions:               # fractions of an energy band, strictly inside it
    type: array
    maxItems: 6
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  alpha_beta:
    type: object
    additionalProperties: false
    required: [alpha, beta]
    properties:
      alpha: {type: number, exclusiveMinimum: 0}
      beta: {type: number, exclusiveMinimum: 0}
  approximation_levels:    # orbit energies of Figs. 16-20 (fractions of separatrix - bottom)
    type: object
    additionalProperties: false
    required: [small, large]
    properties:
      small: {$ref: "#/$defs/fractions"}
      large: {type: array, maxItems: 6, items: {type: number, exclusiveMinimum: 0, maximum: 10}}
  approximation_figure:    # Figs. 16, 18: one approximation of Section 5.3 at a model point
    type: object
    additionalProperties: false
    required: [alpha, beta, gamma, kappa, levels, theta_points, surface_points]
    properties:
      alpha: {type: number, exclusiveMinimum: 0}
      beta: {type: number, exclusiveMinimum: 0}
      gamma: {type: number, minimum: -10, maximum: 10}
      kappa: {type: number, exclusiveMinimum: 0}
      levels: {$ref: "#/$defs/approximation_levels"}
      theta_points: {type: integer, minimum: 51, maximum: 5001}
      surface_points: {type: integer, minimum: 11, maximum: 201}
  curve_figure:
    type: object
    additionalProperties: false
    required: [beta, panels, alpha_surface, theta_points, alpha_curves]
    properties:
      beta: {type: number, exclusiveMinimum: 0}
      panels: {type: array, minItems: 1, maxItems: 4, distinctLetters: true,
               items: {$ref: "#/$defs/panel"}}
      alpha_surface: {$ref: "#/$defs/range"}
      theta_points: {type: integer, minimum: 11, maximum: 5001}
      alpha_curves:
        type: array
        minItems: 1
        maxItems: 12
        items: {type: number, exclusiveMinimum: 0}
properties:
  resources:
    # threads and resources of rules (workflow/rules/common.smk rule_resources): `default`
    # for every rule, then RULE (a figure name, audit, report, ...) overrides
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        threads: {type: integer, minimum: 1, maximum: 256}
        mem_mb: {type: integer, minimum: 100, maximum: 1000000}
        runtime: {type: integer, minimum: 1, maximum: 10080}
  audit:
    type: object
    additionalProperties: false
    required: [points, dps, seed]
    properties:
      points: {type: integer, minimum: 200, maximum: 100000}
      dps: {type: integer, minimum: 30, maximum: 200}
      seed: {type: integer, minimum: 0}
  budget:
    description: the largest estimated cost of a chunked sweep (pipeline.chunks.check_budget)
    type: object
    additionalProperties: false
    required: [cpu_hours, job_hours]
    properties:
      cpu_hours: {type: number, exclusiveMinimum: 0}
      job_hours: {type: number, exclusiveMinimum: 0}
  experimental_dir:
    description: folder of bench CSVs with YAML sidecars (data/experimental/README.md)
    type: string
    minLength: 1
  experiment:
    type: object
    additionalProperties: false
    required: [seed, static_bootstrap, release_bootstrap, release_window, continuation_ds_max, synthetic]
    properties:
      seed: {type: integer, minimum: 0}
      static_bootstrap: {type: integer, minimum: 0, maximum: 10000}
      release_bootstrap: {type: integer, minimum: 0, maximum: 1000}
      release_window: {type: number, exclusiveMinimum: 0}
      continuation_ds_max: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      synthetic:
        type: object
        additionalProperties: false
        required: [seed, static_angles_deg, releases_deg, release_duration, sweep]
        properties:
          seed: {type: integer, minimum: 0}
          static_angles_deg: {type: array, minItems: 8, items: {type: number, minimum: -180, maximum: 180}}
          releases_deg: {type: array, minItems: 1, items: {type: integer, minimum: -179, maximum: 179}}
          release_duration: {type: number, exclusiveMinimum: 0.5, maximum: 30}
          sweep:
            type: object
            additionalProperties: false
            required: [f_min, f_max, f_step, moment_amplitude, periods, settle]
            properties:
              f_min: {type: number, exclusiveMinimum: 0}
              f_max: {type: number, exclusiveMinimum: 0}
              f_step: {type: number, exclusiveMinimum: 0}
              moment_amplitude: {type: number, exclusiveMinimum: 0, description: "N m, total about O"}
              periods: {type: integer, minimum: 10, maximum: 1000}
              settle: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          shipped_records:
            description: steps of raw.forced_records also written into the shipped set
            type: array
            uniqueItems: true
            items: {type: string}
          raw:
            description: raw time series of the virtual bench (synthetic.write_raw; data/examples/)
            type: object
            additionalProperties: false
            properties:
              forced_records:
                type: object
                additionalProperties: false
                required: [moment_amplitude, f_min, f_max, steps, periods, truth_periods, motion_tol,
                           settle_periods, sample_rate, slow_rate, slow_steps, no_excitation_steps,
                           pot, acc, moment, drop, timing]
                properties:
                  moment_amplitude: {type: number, exclusiveMinimum: 0}
                  f_min: {type: number, exclusiveMinimum: 0}
                  f_max: {type: number, exclusiveMinimum: 0}
                  steps: {type: integer, minimum: 1, maximum: 200}
                  periods: {type: integer, minimum: 8, maximum: 1000}
                  truth_periods: {type: integer, minimum: 2}
                  motion_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5}
                  settle_periods: {type: integer, minimum: 0, maximum: 10000}
                  sample_rate: {type: number, exclusiveMinimum: 0}
                  slow_rate: {type: number, exclusiveMinimum: 0}
                  slow_steps: {$ref: "#/$defs/steps_by_direction"}
                  no_excitation_steps: {$ref: "#/$defs/steps_by_direction"}
                  pot: {$ref: "#/$defs/pot"}
                  acc: {$ref: "#/$defs/sensor_arm_range"}
                  moment: {$ref: "#/$defs/sensor"}
                  drop: {type: number, minimum: 0, maximum: 0.5}
                  timing: {$ref: "#/$defs/timing"}
              releases:
                type: object
                additionalProperties: false
                required: [duration, hold, records, laser, pot, drop, timing]
                properties:
                  duration: {type: number, exclusiveMinimum: 0.5, maximum: 30}
                  hold: {type: number, exclusiveMinimum: 0}
                  records:
                    type: array
                    minItems: 1
                    items:
                      type: object
                      additionalProperties: false
                      required: [theta0_deg, sensor]
                      properties:
                        theta0_deg: {type: integer, minimum: -179, maximum: 179}
                        sensor: {enum: [laser, pot]}
                  laser:
                    allOf: [{$ref: "#/$defs/sensor_arm_range"}]
                    required: [sample_rate]
                  pot:
                    allOf: [{$ref: "#/$defs/pot"}]
                    required: [sample_rate]
                  drop: {type: number, minimum: 0, maximum: 0.5}
                  timing: {$ref: "#/$defs/timing"}
              duffing_base:
                type: object
                additionalProperties: false
                required: [well, well_frequency, damping_ratio, levels, frequencies, periods,
                           truth_periods, motion_tol, settle_periods, sample_rate, chirp, acc, vel,
                           disp, base, drop, timing]
                properties:
                  well: {type: number, exclusiveMinimum: 0}
                  well_frequency: {type: number, exclusiveMinimum: 0}
                  damping_ratio: {type: number, minimum: 0}
                  levels: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
                  frequencies: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
                  periods: {type: integer, minimum: 8, maximum: 1000}
                  truth_periods: {type: integer, minimum: 2}
                  motion_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5}
                  settle_periods: {type: integer, minimum: 0, maximum: 10000}
                  sample_rate: {type: number, exclusiveMinimum: 0}
                  chirp:
                    type: object
                    additionalProperties: false
                    required: [level, start, end, duration]
                    properties:
                      level: {type: number, exclusiveMinimum: 0}
                      start: {type: number, exclusiveMinimum: 0}
                      end: {type: number, exclusiveMinimum: 0}
                      duration: {type: number, exclusiveMinimum: 0}
                  acc: {$ref: "#/$defs/sensor_range"}
                  vel: {$ref: "#/$defs/sensor"}
                  disp: {$ref: "#/$defs/pot"}
                  base: {$ref: "#/$defs/sensor"}
                  drop: {type: number, minimum: 0, maximum: 0.5}
                  timing: {$ref: "#/$defs/timing"}
  figures:
    # one block per figure; the schema of figures.NAME is config/schema.d/NAME.yaml, merged
    # in by dipteran.config.load_schema (every figure with a schema must be configured)
    type: object
    additionalProperties: false
