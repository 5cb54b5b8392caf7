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
  fig03:               # PEN_1 = PEN(0), PEN_2 = PEN(+-pi), Eq. (13a); caption of Fig. 3
    gamma: 0.0
    alpha_surface: {min: 0.02, max: 2.0, n: 81}    # the same grid for beta: the cusp
    beta_surface: {min: 0.02, max: 2.0, n: 81}     # ridge alpha = beta lies on grid nodes
    alpha_curves: {min: 0.005, max: 2.0, n: 400}
    curve_betas: [1.0, 2.0]     # panels (c) and (d)
  fig06:               # equilibria, Eqs. (15)-(17), and pitchforks; caption of Fig. 6
    panels:            # (a, b) and (c, d): surface + bifurcation diagram for one gamma each
      - {gamma: 0.5, letters: [a, b]}
      - {gamma: 0.0, letters: [c, d]}
    alpha_surface: {min: 0.02, max: 3.0, n: 91}
    beta_surface: {min: 0.02, max: 3.0, n: 91}
    beta_diagram: 2.0            # the text's pitchfork (theta, alpha) = (0, 1) at gamma = 0 needs beta = 2
    alpha_diagram: {min: 0.01, max: 3.5, n: 700}
  fig07:               # stiffness K(theta), Eq. (18); caption of Fig. 7
    beta: 1.0
    panels:
      - {gamma: 0.0, letters: [a, b]}
      - {gamma: 0.5, letters: [c, d]}
    alpha_surface: {min: 0.1, max: 2.5, n: 49}
    theta_surface_points: 120
    theta_points: 720
    alpha_curves: [0.5, 1.0, 1.5, 2.0, 2.5]
    K_clip: [-3.0, 3.0]          # display range; the table keeps the true values
  fig08:               # zero-stiffness set B0, Eq. (19); caption of Fig. 8
    beta: 1.0
    gamma_surface: [0.0, 1.6]    # the gamma range of the surface (a), drawn as level curves
    gamma_levels: 17
    theta_surface_points: 361    # the grids that are contoured for (a)
    alpha_surface: {min: 0.02, max: 2.5, n: 249}
    gamma_curves: [0.0, 0.5, 1.0, 1.5]
    theta_trace_points: 721      # the grid that is contoured, then polished to |K| <= 1e-12
    alpha_trace: {min: 0.02, max: 2.5, n: 497}
  fig09:               # stiffness at the equilibria, Eqs. (20)-(22); caption of Fig. 9
    gamma: 0.0
    alpha_surface: {min: 0.02, max: 2.0, n: 81}
    beta_surface: {min: 0.02, max: 2.0, n: 81}
    alpha_curves: {min: 0.005, max: 2.0, n: 800}
    beta_curves: [0.25, 0.5, 1.0, 1.5]
  fig10:               # bifurcation sets B1, B2, Eq. (24), and regions I-IV; caption of Fig. 10
    gamma_surface: [0.0, 1.0]    # the gamma window of the surfaces (a, b)
    alpha_surface: {min: 0.02, max: 2.0, n: 81}
    beta_surface: {min: 0.02, max: 2.0, n: 81}
    plane_gammas: [0.0, 0.05]    # panels (c) and (d)
    alpha_plane: {min: 0.01, max: 3.0, n: 300}
    beta_plane: {min: 0.01, max: 3.0, n: 300}
  fig15:               # amplitude-frequency surfaces of the Duffing approximation (44), Eqs. (46)-(49)
    B: 1.0             # B = M0/Omega_n^2 (the paper: B = 1)
    kappa: 1.0         # the paper: kappa = 1
    epsilons: [-0.05, 0.0, 0.05, 0.5]   # panels (a)-(d)
    xi: {min: 0.0, max: 0.5, n: 26}     # damping-ratio axis of the surfaces
    s_max: 3.0         # frequency-ratio axis 0 .. s_max
    A_max: 5.0         # amplitude axis 0 .. A_max (the surfaces are cut there; at xi = 0 the peak is infinite)
    A_points: 60       # amplitude points per sheet and xi (clustered at the peak)
    slices_xi: [0.05, 0.1, 0.2]   # the xi of the slices (e)-(h) and of the printed overlays
  fig11:               # p-q classification of singular points, Eqs. (25)-(31); caption of Fig. 11
    sets:              # parameter points whose equilibria are placed on the p-q plane (M0 = 0)
      - {alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.0}    # IV: saddles + centers
      - {alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.1}    # IV, damped: foci
      - {alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 2.0}    # IV, overdamped: nodes
      - {alpha: 1.0, beta: 1.5, gamma: 0.5, kappa: 2.0, xi: 0.0}    # kappa = 2: printed (25) differs
      - {alpha: 0.3, beta: 0.4, gamma: 0.0, kappa: 1.0, xi: 0.5}    # I: center at pi
    portraits:         # panels (b)-(e): set index (from 0) and equilibrium label of Eq. (17)
      - {set: 0, label: theta1}
      - {set: 2, label: theta3}
      - {set: 1, label: theta3}
      - {set: 0, label: theta3}
    window: 0.8        # half-width of each portrait in theta and omega
    p_max: 4.5
    q_range: [-2.0, 2.0]
  ext_region_map:      # regions I-IV (dipteran.regions) over alpha-beta for several gamma
    gammas: [-0.2, 0.0, 0.03, 0.05, 0.25, 1.0]
    alpha: {min: 0.01, max: 3.0, n: 241}
    beta: {min: 0.01, max: 3.0, n: 241}
    chunk: 482         # (gamma, beta) rows per chunk job (rules/sweeps.smk)
    inputs: {grid: results/bifurcation/ext_region_map.csv}
  ext_forced_response:  # forced response of the full model (10): 1-HB, H-HB, shooting, sweeps
    cases:             # one row each; Omega: the sweep and continuation range of Omega0
      - {name: prototype, alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.02, M0: 0.015,
         well: theta3, Omega: {min: 0.6, max: 1.2}, max_periods: 1000}
      - {name: prototype_escape, alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.02,
         M0: 0.02, well: theta3, Omega: {min: 0.6, max: 1.2}, max_periods: 1000}
      - {name: single_well, alpha: 2.5, beta: 1.0, gamma: 0.0, kappa: 1.0, xi: 0.05, M0: 0.03,
         well: theta1, Omega: {min: 0.8, max: 1.2}, max_periods: 400}
    sweep:             # brute-force sweeps: step in Omega0, strobe convergence, jump size (rad)
      step: 0.005
      tol: 1.0e-8
      jump_threshold: 0.05
    hb_tol: 1.0e-6     # H: the smallest with max |r(tau)| < hb_tol * M0 at the largest orbit
    H_max: 40
    ds_max: 0.01       # largest pseudo-arclength step (shooting and HB)
    chunk: 1           # cases per chunk job (rules/sweeps.smk): a case is the unit of work
    inputs: {responses: results/forced/ext_forced_response.json}
  fig05:               # Hamiltonian H, Eq. (14), surfaces and phase portraits; caption of Fig. 5
    beta: 1.0
    gamma: 0.0
    kappa: 1.0
    alphas: [0.5, 1.0, 1.5, 2.0]      # rows (a, b) ... (g, h)
    levels:            # orbit energies as fractions: small (well bottom -> lowest saddle level),
      small: [0.35, 0.75]   # middle (between two saddle levels), large (beyond the highest
      middle: [0.4]         # level, in units of highest level - well bottom)
      large: [0.3, 0.8]
    theta_points: 481
    surface_points: 61
  fig12:               # free vibration for three initial conditions; caption of Fig. 12
    alpha: 1.0         # not given in the paper: its prototype (Sec. 6), region IV
    beta: 1.5
    gamma: 0.0
    kappa: 1.0
    initial: [[0.01, 0.0], [0.5, 0.0], [0.0, 0.2]]   # (theta0, omega0) of the caption
    printed: [null, "35", "34"]   # printed form drawn beside each: theta_het (none), dn, cn
    T_end: 30.0
    points: 1201
  fig13:               # Omega_n = sqrt(K/kappa), Eq. (36), at the centers; caption of Fig. 13
    gamma: 0.0
    kappa: 1.0
    alpha: {min: 0.005, max: 3.0, n: 1200}
    betas: [0.25, 0.5, 1.0, 1.5]
    Omega_max: 2.2
  fig14:               # backbones of the free vibration from the exact period; Fig. 14, Eqs. (37)-(43)
    gamma: 0.0
    kappa: 1.0
    points: 20         # evenly spread energies per branch, plus log clusters at separatrix ends
    closest: 1.0e-10   # closest relative approach to a separatrix level
    rotation_span: 1.0 # rotation branch up to this many (H_top - H_min) above the top level
    panels:
      - title: "regions I-III: one well"
        letters: [a, c]
        points: [{alpha: 0.3, beta: 0.4}, {alpha: 2.5, beta: 1.0}, {alpha: 0.5, beta: 2.0}]
      - title: "region IV: double well"
        letters: [b, d]
        printed: true  # the printed recipe (37)-(41) along the in-well branch
        points: [{alpha: 1.0, beta: 1.5}, {alpha: 0.6, beta: 0.7}]
  fig16:               # double-well Duffing (50), H_3 of Eq. (51); caption of Fig. 16
    alpha: 1.0
    beta: 1.5
    gamma: 0.0
    kappa: 1.0
    levels: {small: [0.3, 0.7], large: [0.4, 1.2]}
    theta_points: 801
    surface_points: 61
  fig18:               # pendulum (55), H_4 of Eq. (56); caption of Fig. 18
    alpha: 2.5         # region II: center 0, saddles +-pi
    beta: 1.0
    gamma: 0.0
    kappa: 1.0
    levels: {small: [0.3, 0.7], large: [0.4, 1.2]}
    theta_points: 801
    surface_points: 61
  fig20:               # single-well soft Duffing (60), H_5 of Eq. (61); caption of Fig. 20
    alpha: 2.5
    beta: 1.0
    gamma: 0.0
    kappa: 1.0
    window: 1.25       # |theta| <= window * pi
    levels: {small: [0.3, 0.7], large: [0.4, 1.2]}
    theta_points: 801
    surface_points: 61
  ext_elliptic_error:  # elliptic forms against the full model; also results/tables/elliptic_vs_full.csv
    gamma: 0.0
    kappa: 1.0
    samples: 81        # times per period for the waveform error
    s: [0.02, 0.1, 0.3, 0.6, 0.9, 0.99, 1.01, 1.2, 2.0, 5.0]   # (H - H_min)/(H_s - H_min)
    points:
      - {alpha: 1.0, beta: 1.5, letters: [a, c], forms: [duffing, "34", "35"]}
      - {alpha: 2.5, beta: 1.0, letters: [b, d], forms: [soft_duffing, pendulum, "33"]}
  fig17:               # Melnikov threshold of the double-well Duffing (50), Eqs. (53)-(54)
    alpha: 1.0         # region IV (as Fig. 16): the homoclinic loops of the saddle 0
    beta: 1.5
    gamma: 0.0
    kappa: 1.0
    Omega: {min: 0.05, max: 5.0, n: 100}
    xi: {min: 0.0, max: 0.5, n: 26}
    M0_max: 2.0
    xi_curves: [0.1, 0.2, 0.3, 0.4]
    Omega_curves: [0.1, 0.2, 2.0, 5.0]
    M0_curves: [0.2, 0.4, 0.6, 0.8]
    exact: true        # the full model's threshold on the separatrix the approximation stands for
  fig19:               # Melnikov threshold of the pendulum (55), Eqs. (58)-(59)
    alpha: 2.5         # region II (as Fig. 18): center 0, heteroclinic orbits between +-pi
    beta: 1.0
    gamma: 0.0
    kappa: 1.0
    Omega: {min: 0.05, max: 5.0, n: 100}
    xi: {min: 0.0, max: 0.5, n: 26}
    M0_max: 2.0
    xi_curves: [0.1, 0.2, 0.3, 0.4]
    Omega_curves: [0.1, 0.2, 0.5, 1.0]
    M0_curves: [0.2, 0.4, 0.6, 0.8]
    exact: true
  fig21:               # Melnikov threshold of the soft single-well Duffing (60), Eqs. (63)-(64)
    alpha: 2.5         # region II (as Fig. 20)
    beta: 1.0
    gamma: 0.0
    kappa: 1.0
    Omega: {min: 0.05, max: 5.0, n: 100}
    xi: {min: 0.0, max: 0.5, n: 26}
    M0_max: 2.0
    xi_curves: [0.1, 0.2, 0.3, 0.4]
    Omega_curves: [0.1, 0.2, 2.0, 5.0]
    M0_curves: [0.2, 0.4, 0.6, 0.8]
    exact: true
  ext_melnikov_exact:  # exact first-order Melnikov thresholds of the full model (10) across regions
    kappa: 1.0
    Omega: {min: 0.05, max: 4.0, n: 80}
    points:            # orbit: homoclinic | heteroclinic; approximations drawn beside it
      - {alpha: 1.0, beta: 1.5, gamma: 0.0, orbit: homoclinic, approximations: [duffing]}
      - {alpha: 1.0, beta: 1.5, gamma: 0.3, orbit: homoclinic, approximations: [duffing]}
      - {alpha: 0.8, beta: 1.2, gamma: 0.0, orbit: homoclinic, approximations: [duffing]}
      - {alpha: 2.5, beta: 1.0, gamma: 0.0, orbit: heteroclinic, approximations: [pendulum, soft_duffing]}
      - {alpha: 0.3, beta: 0.5, gamma: 0.0, orbit: heteroclinic, approximations: [pendulum]}
      - {alpha: 1.0, beta: 1.5, gamma: 0.0, orbit: heteroclinic, approximations: []}
  fig01:               # the mechanism of Fig. 1(c) drawn from its geometry (the virtual prototype's a, b, l, d)
    angles: [0.3, 0.7, 1.6]     # theta (rad) of the three drawings
  fig22:               # static moment against theta: bench data, nominal and fitted theory, residuals
    theta_points: 721
    inputs:
      static: results/experiment/static.csv
      predictions: results/experiment/predictions.csv
      fit: results/experiment/fit.csv
      meta: results/experiment/meta.json
  fig23:               # free releases: amplitude-frequency over the exact backbone; time histories
    backbone_points: 40
    histories: 2                 # releases drawn as time histories (the first ones)
    inputs:
      cycles: results/experiment/cycles.csv
      predictions: results/experiment/predictions.csv
      fit: results/experiment/fit.csv
      meta: results/experiment/meta.json
  fig24:               # forced sweeps (any directions and levels) over the continued response of the fitted model
    inputs:
      sweeps: results/experiment/sweeps.csv
      theory: results/experiment/theory_forced.csv
      meta: results/experiment/meta.json
  ext_bench_records:   # raw forced records: time series, spectra, strobe points, well classes, FRFs
    inputs:
      records: results/experiment/records.csv
      strobe: results/experiment/strobe.csv
      traces: results/experiment/traces.csv
      frf: results/experiment/frf.csv
      meta: results/experiment/meta.json
  ext_tangency:        # first homoclinic/heteroclinic tangency from the manifolds vs Melnikov (full model)
    model: {alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.1}
    Omega: 1.0         # panels (a)-(c)
    factors: [0.5, 0.75, 1.0]   # (a, b): separation d at these multiples of the tangency M0
    xi:                # (c): the ratio tangency/(xi R) -> 1 as xi -> 0
      homoclinic: [0.1, 0.05, 0.02, 0.01, 0.005]
      heteroclinic: [0.1, 0.05, 0.02, 0.01, 0.005]
    Omega_curve: {min: 0.4, max: 2.0, n: 33}   # (d): Melnikov curves xi R(Omega0)
    Omega_points:      # (d): tangencies (above these the manifolds fold before every section)
      homoclinic: [0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.7]
      heteroclinic: [0.4, 0.6, 0.8, 1.0, 1.2, 1.3, 1.4, 1.5]
  ext_lyapunov_map:    # largest Lyapunov exponent over (Omega0, M0), chunk job + gather (rules/chaos.smk)
    model: {alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.1}
    fidelity: default  # or publication
    grids:
      default: {Omega: {min: 0.4, max: 2.0, n: 41}, M0: {min: 0.01, max: 0.6, n: 40},
                initial: 2, transient: 150, periods: 300}
      publication: {Omega: {min: 0.4, max: 2.0, n: 161}, M0: {min: 0.005, max: 0.6, n: 120},
                    initial: 4, transient: 500, periods: 2000}
    steps_per_period: 64   # RK4 (and at most DT_MAX = 0.08 per step)
    segments: 10       # batch means of the error bars
    seed: 20261215     # start states of grid point k: default_rng([seed, k])
    chunk: 164         # grid points per chunk job
    chaos_level: 0.01  # the contour lambda_1 = chaos_level
    melnikov_points: 81
    inputs: {grid: results/chaos/ext_lyapunov_map.csv}
  ext_basins:          # basins at the strobe phase below/above the homoclinic tangency, chunk job + gather
    model: {alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.1, Omega: 1.0}
    cases:
      - {name: below, M0: 0.08}
      - {name: above, M0: 0.125}
    window: {theta: [-2.0, 2.0], omega: [-1.2, 1.2]}
    fidelity: default  # or publication
    grids:
      default: {n: 160, periods: 40}
      publication: {n: 640, periods: 80}
    steps_per_period: 64
    chunk: 12800       # starts per chunk job
    inputs: {grid: results/chaos/ext_basins.csv}
  ext_poincare:        # stroboscopic sections of chaotic attractors (points from ext_lyapunov_map)
    model: {alpha: 1.0, beta: 1.5, gamma: 0.0, kappa: 1.0, xi: 0.1}
    periods: 10000
    transient: 500
    steps_per_period: 64
    points:
      - {Omega: 0.8, M0: 0.15, start: [0.5, 0.0]}
      - {Omega: 1.2, M0: 0.4, start: [0.5, 0.0]}
      - {Omega: 0.5, M0: 0.52, start: [0.5, 0.0]}

# bench data (Section 6): a folder of CSV + YAML sidecars, validated before any job
# (data/experimental/README.md); `snakemake --config experimental_dir=PATH` for your own
# what a sweep may cost before it is refused at parse (dipteran.pipeline.chunks.check_budget):
# the estimate of the whole sweep in CPU hours, and of one chunk job in hours; raise them for
# a cluster run
budget: {cpu_hours: 200, job_hours: 24}
experimental_dir: data/experimental
experiment:            # processing and identification of the bench data (dipteran.experiment)
  seed: 20261215       # bootstrap draws
  static_bootstrap: 100    # refits of the static curve on resampled readings
  release_bootstrap: 4     # refits of the releases on resampled residuals (each ~1-3 s)
  release_window: 30.0     # dimensionless time after each release that the time-domain fit uses
  continuation_ds_max: 0.02    # largest pseudo-arclength step of the forced theory
  synthetic:           # the opt-in target synthetic_data: the virtual prototype measured
    seed: 20261215
    static_angles_deg: [-165, -150, -135, -120, -105, -90, -75, -60, -45, -30, -15, 0, 15, 30,
                        45, 60, 75, 90, 105, 120, 135, 150, 165, 180]
    releases_deg: [60, 100, 150, -120]
    release_duration: 4.0    # s
    sweep: {f_min: 5.0, f_max: 9.0, f_step: 0.1, moment_amplitude: 0.015, periods: 60, settle: 0.02}
    # raw forced records in the shipped set too: a low-branch step, both branches at 7.6 Hz
    # (up: low; down: resonant, at 64 samples/s), and the step after the up sweep's jump
    shipped_records: [step_up06_7p00Hz, step_up08_7p60Hz, step_down05_7p60Hz, step_up09_7p90Hz]
    raw:                   # raw time series of the virtual bench's instruments (data/examples/)
      forced_records:      # the robot under a moment m0 sin(2 pi f t), stepped up then down
        moment_amplitude: 0.015          # N m, total about O
        f_min: 5.5                       # Hz
        f_max: 8.8
        steps: 12                        # per direction (0.3 Hz apart)
        periods: 40                      # drive periods per step, its transient included
        truth_periods: 10                # truth amplitude/phase/well: the last periods
        motion_tol: 0.01                 # truth motion: strobe states repeat to this (relative)
        settle_periods: 80               # truth motion: of the attractor, continued this far
        sample_rate: 240.0               # samples/s
        slow_rate: 64.0                  # samples/s of the slow_steps (7.3 and 8.4 per period)
        slow_steps: {up: [12], down: [5]}
        no_excitation_steps: {up: [4, 10], down: [3, 9]}   # moment sensor not recorded
        pot: {sensitivity: 0.8, noise: 0.001, resolution: 0.001, drift: 2.0e-4}  # V/rad, V, V, V/s
        acc: {arm: 0.1, noise: 0.01, resolution: 0.002, range: 10.0}             # m, g, g, g
        moment: {noise: 2.0e-5, resolution: 1.0e-5}                             # N m
        drop: 0.01                       # fraction of samples dropped
        timing: {jitter: 2.0e-5, time_resolution: 1.0e-4}                       # s
      releases:            # free releases from rest, one sensor each
        duration: 4.0                    # s
        hold: 0.1                        # s held before the release
        records:
          - {theta0_deg: 100, sensor: laser}
          - {theta0_deg: -120, sensor: laser}
          - {theta0_deg: 150, sensor: pot}
          - {theta0_deg: 60, sensor: pot}
        laser: {arm: 0.1, sample_rate: 500.0, noise: 0.02, resolution: 0.01, range: 250.0}  # m, S/s, mm
        pot: {sample_rate: 240.0, sensitivity: 0.8, noise: 0.001, resolution: 0.001, drift: 2.0e-4}
        drop: 0.01
        timing: {jitter: 2.0e-5, time_resolution: 1.0e-5}                       # s (t in ms)
      duffing_base:        # a bistable cantilever x'' + c x' + k1 x + k3 x^3 = -a_b(t)
        well: 0.003                      # m: wells at +-well
        well_frequency: 8.0              # Hz: small oscillation in a well (k1 = -omega_w^2/2)
        damping_ratio: 0.02              # c = 2 zeta omega_w
        levels: [0.3, 1.0]               # m/s^2: base acceleration amplitudes
        frequencies: [5.0, 6.0, 6.5, 7.0, 8.0, 9.0]   # Hz, stepped up then down per level
        periods: 40
        truth_periods: 10
        motion_tol: 0.01
        settle_periods: 80
        sample_rate: 64.0                # samples/s (7.1-12.8 per period)
        chirp: {level: 0.15, start: 5.0, end: 9.0, duration: 60.0}   # m/s^2, Hz, Hz, s
        acc: {noise: 0.002, resolution: 0.001, range: 3.5}           # g (on the mass, absolute)
        vel: {noise: 2.0e-4, resolution: 1.0e-4}                     # m/s (vibrometer, relative)
        disp: {sensitivity: 1.0, noise: 0.002, resolution: 0.001, drift: 1.0e-4}  # V/mm, V, V, V/s
        base: {noise: 0.005, resolution: 0.001}                      # m/s^2 (base accelerometer)
        drop: 0.01
        timing: {jitter: 2.0e-5, time_resolution: 1.0e-4}
