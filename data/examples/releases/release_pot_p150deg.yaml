kind: free_release
synthetic: true
model: dipteran
title: Free release from 150 deg, pot (SYNTHETIC)
source: dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)
units:
  time: ms
columns:
  time: t_ms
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
instrument:
  name: potentiometer
  sample_rate: 240.0
  resolution:
    t_ms: 0.01
    pot_V: 0.001
geometry:
  a: 0.1
  b: 0.15
  l: 0.1
  d: 0.1
  m: 0.015
  k: 40.0
  g: 9.81
notes: 'SYNTHETIC. pot_V: noise sigma 0.001 V, resolution 0.001 V, drift 0.0002 V/s;
  ~1 % of the samples dropped (missing rows); sampling instants jittered (sigma 2e-05
  s) and stamped as taken, to 1e-05 s. Held at 150 deg (true angle), released from
  rest at 103.155 ms (true, truth.t_release in s).'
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
  theta_start: 2.617993878
  t_release: 0.1031549736
