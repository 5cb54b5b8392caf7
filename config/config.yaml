# Every figure's parameters (paper values by default) and the fidelity of every computation.
# Validated against config/schema.yaml before any job runs.

audit:
  points: 200          # random parameter points per equation where symbolic checks are inconclusive
  dps: 30              # decimal digits for those evaluations
  seed: 20240613       # random parameter points are reproducible

figures:
  fig02:               # potential energy PEN(theta), Eq. (12); caption of Fig. 2
    beta: 1.0
    panels:            # (a, b) and (c, d): surface + curves for one gamma each
      - {gamma: 0.5, letters: [a, b]}
      - {gamma: 0.0, letters: [c, d]}
    alpha_surface: {min: 0.1, max: 2.5, n: 49}
    theta_points: 241
    alpha_curves: [0.5, 1.0, 1.5, 2.0]
  fig04:               # moment of force M_s(theta), Eq. (13b); caption of Fig. 4 (see its caption)
    beta: 1.0
    panels:
      - {gamma: 0.5, letters: [a, b]}
      - {gamma: 0.0, letters: [c, d]}
    alpha_surface: {min: 0.1, max: 3.0, n: 59}
    theta_points: 241
    alpha_curves: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
