kind: static_moment
synthetic: true
title: Static moment against angle (SYNTHETIC)
source: dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)
units:
  angle: deg
  moment: N*mm
columns:
  angle: angle_deg
  moment: moment_Nmm
  moment_uncertainty: u_moment_Nmm
  angle_uncertainty: u_angle_deg
  direction: approach
instrument:
  name: handheld dynamometer on a 100 mm lever; protractor
  resolution:
    moment: 1.0
    angle: 1.0
geometry:
  a: 0.1
  b: 0.15
  l: 0.1
  d: 0.1
  m: 0.015
  k: 40.0
  g: 9.81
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
