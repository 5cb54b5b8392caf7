kind: free_release
synthetic: true
title: Free release from -120 deg (SYNTHETIC)
source: dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)
units:
  time: ms
  angle: deg
columns:
  time: t_ms
  angle: theta_deg
instrument:
  name: camera tracking
  frame_rate: 240.0
  resolution:
    angle: 0.1
    time: 4.166666666666667
geometry:
  a: 0.1
  b: 0.15
  l: 0.1
  d: 0.1
  m: 0.015
  k: 40.0
  g: 9.81
notes: released at 102.287 ms (true), omega0 = 0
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
