"""The virtual prototype and the identification: oracles are the prototype's known parameters,
an independent integrator (solve_ivp on the regularised prototype) for the kernels' exact
Coulomb half-swings, and the coverage of the reported 68 % intervals over 20 noise seeds."""
import numpy as np
import pytest

import dipteran as D
from dipteran.experiment import identify, synthetic
from dipteran.experiment.prototype import Prototype, holding_moment, simulate

PROTO = Prototype()
UNIT = PROTO.moment_unit()
TRUTH = synthetic.truth(PROTO)
ANGLES = np.arange(-165, 181, 15, dtype=float)


def test_prototype_has_the_papers_geometry_and_groups_by_hand():
    p = PROTO.params()
    # oracle: Eq. (7) read physically by hand: a/l, b/l, d^2/l^2, m g d/(k l^2), c/(2 sqrt(mk))
    assert (p.alpha, p.beta) == pytest.approx((1.0, 1.5))
    assert p.kappa == pytest.approx(PROTO.d**2 / PROTO.l**2)
    assert p.gamma == pytest.approx(PROTO.m * PROTO.g * PROTO.d / (PROTO.k * PROTO.l**2))
    assert p.xi == pytest.approx(PROTO.c / (2 * np.sqrt(PROTO.m * PROTO.k)))
    assert UNIT == pytest.approx(2 * PROTO.k * PROTO.l**2)


def test_holding_moment_without_friction_is_the_hand_typed_moment():
    from oracles import M
    th = np.linspace(-3.0, 3.0, 13)
    got = (holding_moment(PROTO, th, 0.0) + PROTO.bias) / UNIT
    p = PROTO.params()
    np.testing.assert_allclose(got, M(th, p.alpha, p.beta, p.gamma), atol=1e-12)
    # friction opposes the approach: up and down differ by 2 M_f
    np.testing.assert_allclose(holding_moment(PROTO, th, 1.0) - holding_moment(PROTO, th, -1.0),
                               2 * PROTO.friction, atol=1e-15)


def test_kernel_coulomb_half_swings_match_regularised_solve_ivp():
    """identify.release_model (kernels, exact sgn) against the prototype's own equation
    (solve_ivp, tanh-regularised friction) from the same release: an independent route."""
    p = PROTO.params()
    wn = PROTO.omega_n()
    T = np.linspace(0.0, 40.0, 400)
    th0 = 1.1
    kern = identify.release_model(p, PROTO.bias / UNIT, PROTO.friction / UNIT, th0, T)
    ref, _ = simulate(PROTO, th0, T / wn)
    np.testing.assert_allclose(kern, ref, atol=2e-4)


def _static_sample(seed):
    rng = np.random.default_rng(seed)
    table, meta = synthetic.static_moment(PROTO, rng, ANGLES)
    th = np.radians(table["angle_deg"].to_numpy())
    M = table["moment_Nmm"].to_numpy() * 1e-3 / UNIT
    u = table["u_moment_Nmm"].to_numpy() * 1e-3 / UNIT
    ua = np.radians(table["u_angle_deg"].to_numpy())
    s = np.where(table["approach"] == "up", 1.0, -1.0)
    return th, M, u, ua, s


def _fit_static(seed, n_boot=0):
    th, M, u, ua, s = _static_sample(seed)
    return identify.fit_static(th, M, u, ua, s, 1.0, 1.5, TRUTH["gamma"], n_boot=n_boot,
                               seed=seed)


def test_static_fit_recovers_the_prototype_within_its_uncertainty():
    fit = _fit_static(1, n_boot=40)
    for name, value in fit.values.items():
        err = fit.stderr[name]
        assert abs(value - TRUTH[name]) < 3 * err, (name, value, TRUTH[name], err)
        # covariance and bootstrap agree on the size of the error (within a factor 2)
        assert 0.5 < fit.bootstrap[name] / err < 2.0, (name, fit.bootstrap[name], err)
    assert 0.5 < fit.chisqr_dof < 2.0


def test_static_68_percent_intervals_cover_the_truth_over_20_seeds():
    hits = []
    for seed in range(20):
        fit = _fit_static(100 + seed)
        hits += [abs(fit.values[n] - TRUTH[n]) <= fit.stderr[n] for n in fit.values]
    frac = float(np.mean(hits))
    assert 0.50 <= frac <= 0.85, frac


def test_static_fit_cannot_separate_gamma_from_kl2_without_the_gravity_moment():
    """The documented non-identifiability: scaling alpha, beta by lam, sigma by 1/lam and
    shifting gamma leaves the moment unchanged (oracle: the hand-typed moment)."""
    from oracles import M
    th = np.linspace(-3, 3, 50)
    lam, al, be, ga, sg = 1.3, 1.0, 1.5, 0.04, 1.0
    ga2 = lam * (al * be + ga) - lam**2 * al * be
    np.testing.assert_allclose(sg * M(th, al, be, ga), sg / lam * M(th, lam * al, lam * be, ga2),
                               atol=1e-12)


def _release_data(seed, theta0_deg=60.0, window=25.0):
    from dipteran.experiment import processing
    rng = np.random.default_rng(seed)
    table, meta = synthetic.free_release(PROTO, rng, theta0_deg, 1.4)
    wn = PROTO.omega_n()
    T = table["t_ms"].to_numpy() * 1e-3 * wn
    th = np.radians(table["theta_deg"].to_numpy())
    r = processing.release("r", T, th, np.radians(0.1))
    m = r.t <= r.t_release + window
    return identify.ReleaseData(r.t[m] - r.t_release, r.theta[m], r.theta_release, r.noise)


def _fit_release(seed):
    """One release, the static parameters known to 1e-4 (the prior over identify.REFINED)."""
    static = {k: TRUTH[k] for k in ("alpha", "beta", "gamma", "sigma", "bias")}
    return identify.fit_releases([_release_data(seed)], static,
                                 np.diag([1e-4] * len(identify.REFINED)) ** 2)


def test_release_fit_recovers_kappa_xi_mu_within_its_uncertainty():
    fit = _fit_release(7)
    for name in ("kappa", "xi", "mu"):
        assert abs(fit.values[name] - TRUTH[name]) < 4 * fit.stderr[name], \
            (name, fit.values[name], TRUTH[name], fit.stderr[name])


def test_release_68_percent_intervals_cover_the_truth_over_20_seeds():
    hits = []
    for seed in range(20):
        fit = _fit_release(200 + seed)
        hits += [abs(fit.values[n] - TRUTH[n]) <= fit.stderr[n] for n in ("kappa", "xi", "mu")]
    frac = float(np.mean(hits))
    assert 0.50 <= frac <= 0.85, frac


def test_statistics_oracle_by_hand():
    s = identify.statistics([1.0, 2.0, 3.0], [1.0, 2.0, 4.0], [1.0, 1.0, 2.0], 1)
    assert s["rmse"] == pytest.approx(np.sqrt(1 / 3))
    assert s["r2"] == pytest.approx(1 - 1 / 2)
    assert s["chi2_dof"] == pytest.approx(0.25 / 2)
