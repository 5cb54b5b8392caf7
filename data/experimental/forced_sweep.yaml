kind: forced_sweep
synthetic: true
title: Stepped frequency sweeps, up and down (SYNTHETIC)
source: dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)
units:
  frequency: Hz
  angle: deg
  moment: N*mm
columns:
  frequency: f_Hz
  amplitude: amp_deg
  amplitude_uncertainty: u_amp_deg
  direction: sweep
instrument:
  name: camera tracking; shaker moment
  frame_rate: 240.0
  resolution:
    angle: 0.1
geometry:
  a: 0.1
  b: 0.15
  l: 0.1
  d: 0.1
  m: 0.015
  k: 40.0
  g: 9.81
forcing:
  moment_amplitude: 15.0
directions:
- up
- down
notes: 60 forcing periods per step; steady amplitude by processing.steady_amplitude
  (tol 0.02)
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
