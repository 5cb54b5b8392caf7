kind: free_release
synthetic: true
model: dipteran
title: Free release from 100 deg, laser (SYNTHETIC)
source: dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)
units:
  time: ms
columns:
  time: t_ms
channels:
  laser_mm:
    role: response
    quantity: displacement
    unit: mm
    arm: 0.1
instrument:
  name: laser displacement sensor at radius 0.1 m (arc length)
  sample_rate: 500.0
  resolution:
    t_ms: 0.01
    laser_mm: 0.01
geometry:
  a: 0.1
  b: 0.15
  l: 0.1
  d: 0.1
  m: 0.015
  k: 40.0
  g: 9.81
notes: 'SYNTHETIC. laser_mm: noise sigma 0.02 mm, resolution 0.01 mm, range +-250
  mm (clipped beyond); ~1 % of the samples dropped (missing rows); sampling instants
  jittered (sigma 2e-05 s) and stamped as taken, to 1e-05 s. Held at 100 deg (true
  angle), released from rest at 100.611 ms (true, truth.t_release in s).'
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
  theta_start: 1.745329252
  t_release: 0.1006105497
