kind: forced_record
synthetic: true
model: duffing
title: Base excitation 0.3 m/s^2 at 6.5 Hz, sweep down, step 4 (SYNTHETIC)
source: dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)
units:
  time: s
  frequency: Hz
  acceleration: m/s^2
columns:
  time: t_s
channels:
  acc_abs_g:
    role: response
    quantity: acceleration
    unit: g
    frame: absolute
  vel_ms:
    role: response
    quantity: velocity
    unit: m/s
  disp_V:
    role: response
    quantity: voltage
    unit: V
    sensitivity:
      value: 1.0
      per:
        quantity: displacement
        unit: mm
  base_ms2:
    role: excitation
    quantity: acceleration
    unit: m/s^2
instrument:
  name: accelerometer on the mass; laser vibrometer (relative); displacement transducer;
    base accelerometer
  sample_rate: 64.0
  resolution:
    t_s: 0.0001
    acc_abs_g: 0.001
    vel_ms: 0.0001
    disp_V: 0.001
    base_ms2: 0.001
forcing:
  type: base
  level: 0.3
  frequency: 6.5
  direction: down
  step: 4
notes: 'SYNTHETIC. acc_abs_g: noise sigma 0.002 g, resolution 0.001 g, range +-3.5
  g (clipped beyond); vel_ms: noise sigma 0.0002 m/s, resolution 0.0001 m/s; disp_V:
  noise sigma 0.002 V, resolution 0.001 V, drift 0.0001 V/s; base_ms2: noise sigma
  0.005 m/s^2, resolution 0.001 m/s^2; ~1 % of the samples dropped (missing rows);
  sampling instants jittered (sigma 2e-05 s) and stamped as taken, to 0.0001 s. Model
  x'''' + c x'' + k1 x + k3 x^3 = -a_b(t), x relative to the base (m); acc_abs_g reads
  x'''' + a_b; disp_V drifts over the bench clock (the level''s sweep start). truth:
  amplitude, phase, mean of x over the last 10 periods, x ~ mean + amplitude sin(2
  pi f t + phase) against a_b = level sin(2 pi f t), t from the step''s start; motion:
  the attractor the step settles to; transient: relative change of the stroboscopic
  state over the last p periods (period-p); x_start, xdot_start at t = 0.'
truth:
  k1: -1263.3093633394
  k3: 140367707.03771532
  c: 2.0106192983
  amplitude: 0.0014935993
  phase: 0.4632646968
  mean: 0.0023263774
  motion: period-1
  well: intra-well (right)
  transient: 0.0007617512
  x_start: 0.0029289929
  xdot_start: 0.0626818604
  well_position: 0.003
