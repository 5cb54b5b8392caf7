kind: forced_record
synthetic: true
model: dipteran
title: Stepped sine 7.9 Hz, sweep up, step 9 (SYNTHETIC)
source: dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)
units:
  time: s
  frequency: Hz
  moment: N*m
columns:
  time: t_s
channels:
  pot_V:
    role: response
    quantity: voltage
    unit: V
    sensitivity:
      value: 0.8
      per:
        quantity: angle
        unit: rad
  acc_g:
    role: response
    quantity: acceleration
    unit: g
    arm: 0.1
  m_Nm:
    role: excitation
    quantity: moment
    unit: N*m
instrument:
  name: potentiometer; tip accelerometer; moment sensor
  sample_rate: 240.0
  resolution:
    t_s: 0.0001
    pot_V: 0.001
    acc_g: 0.002
    m_Nm: 1.0e-05
geometry:
  a: 0.1
  b: 0.15
  l: 0.1
  d: 0.1
  m: 0.015
  k: 40.0
  g: 9.81
forcing:
  type: moment
  level: 0.015
  frequency: 7.9
  direction: up
  step: 9
notes: 'SYNTHETIC. pot_V: noise sigma 0.001 V, resolution 0.001 V, drift 0.0002 V/s;
  acc_g: noise sigma 0.01 g, resolution 0.002 g, range +-10 g (clipped beyond); m_Nm:
  noise sigma 2e-05 N*m, resolution 1e-05 N*m; ~1 % of the samples dropped (missing
  rows); sampling instants jittered (sigma 2e-05 s) and stamped as taken, to 0.0001
  s. Drive m0 sin(2 pi f t), t from the step''s start (an integer number of periods
  per step: the drive''s phase is continuous). Pot drift over the bench clock (sweep
  start). truth: amplitude, phase, mean of the true angle over the last 10 periods,
  theta ~ mean + amplitude sin(2 pi f t + phase); motion: the attractor the step settles
  to; transient: relative change of the stroboscopic state over the last p periods
  (period-p); theta_start, thetadot_start the true state at t = 0.'
truth:
  alpha: 1.0
  beta: 1.5
  gamma: 0.0367875
  sigma: 1.0
  delta: 0.015
  bias: 0.004
  mu_s: 0.003
  kappa: 1.0
  xi: 0.0200000021
  mu: 0.003
  delta_cam: 0.015
  amplitude: 0.3357025145
  phase: -2.1040579622
  mean: 0.6799997752
  motion: period-1
  well: intra-well (right)
  transient: 0.0069702719
  theta_start: 0.644529068
  thetadot_start: 5.2605945816
  saddle: -0.00273384
