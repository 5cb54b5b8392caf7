kind: forced_record
synthetic: true
model: duffing
title: Swept sine 5-9 Hz, base excitation 0.15 m/s^2 (SYNTHETIC)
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
  level: 0.15
  sweep:
    start: 5.0
    end: 9.0
notes: 'SYNTHETIC. acc_abs_g: noise sigma 0.002 g, resolution 0.001 g, range +-3.5
  g (clipped beyond); vel_ms: noise sigma 0.0002 m/s, resolution 0.0001 m/s; disp_V:
  noise sigma 0.002 V, resolution 0.001 V, drift 0.0001 V/s; base_ms2: noise sigma
  0.005 m/s^2, resolution 0.001 m/s^2; ~1 % of the samples dropped (missing rows);
  sampling instants jittered (sigma 2e-05 s) and stamped as taken, to 0.0001 s. Model
  x'''' + c x'' + k1 x + k3 x^3 = -a_b(t), x relative to the base (m); acc_abs_g reads
  x'''' + a_b; disp_V drifts over the bench clock (the level''s sweep start). Linear
  chirp a_b = level sin(2 pi (f0 t + (f1 - f0) t^2 / (2 T))), T = 60 s, from rest
  in the right well.'
truth:
  k1: -1263.3093633394
  k3: 140367707.03771532
  c: 2.0106192983
  x_start: 0.003
  xdot_start: 0.0
  well_position: 0.003
  well: intra-well (right)
