"""The Duffing approximation (44): one-harmonic balance, slow flow, backbone, printed forms
and the Duffing fit of a well, each against an independent route (quadrature, simulation of
the Duffing equation by solve_ivp, the exact free period of the full model)."""
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad, solve_ivp

import dipteran as D
from dipteran.forced import duffing
from dipteran.core.symbols import A_p, B, M0, Omega, Omega_n, epsilon, kappa, phi, s, xi


def _duffing_rhs(kap, xi_, eps, B_, s_, eta=0.0):
    """Normalized Duffing, typed here as the oracle: kappa x'' + 2(xi + eta x^2) x' + x +
    eps x^3 = B sin(s t)."""
    return lambda t, y: [y[1], (B_ * np.sin(s_ * t) - 2 * (xi_ + eta * y[0]**2) * y[1]
                                - y[0] - eps * y[0]**3) / kap]


def _steady_fundamental(kap, xi_, eps, B_, s_, y0, eta=0.0, periods=400):
    """Fundamental amplitude of the response after a long transient (solve_ivp, DOP853)."""
    T = 2 * np.pi / s_
    f = _duffing_rhs(kap, xi_, eps, B_, s_, eta)
    sol = solve_ivp(f, (0, periods * T), y0, method="DOP853", rtol=1e-11, atol=1e-12)
    t = periods * T + T * np.arange(256) / 256
    th = solve_ivp(f, (periods * T, (periods + 1) * T), sol.y[:, -1], method="DOP853",
                   rtol=1e-11, atol=1e-12, t_eval=t).y[0]
    c = np.fft.rfft(th) / 256
    return 2 * abs(c[1]), sol.y[:, -1]


def test_galerkin_balance_matches_numerical_projection():
    """The sympy projection (46) against scipy.quad of the residual times sin, cos."""
    bal = duffing.galerkin_balance()
    rng = np.random.default_rng(3)
    for _ in range(5):
        vals = dict(zip((A_p, Omega, Omega_n, kappa, epsilon, M0, phi, duffing.c_damp,
                         duffing.e_damp), rng.uniform(0.2, 2.0, 9)))
        a, W, On, kap, eps, m0, ph, c, e = vals.values()
        def res(T):
            th, thd, thdd = a * np.sin(W * T), a * W * np.cos(W * T), -a * W**2 * np.sin(W * T)
            return kap * thdd + (c + e * th**2) * thd + On**2 * (th + eps * th**3) \
                - m0 * np.sin(W * T + ph)
        P = 2 * np.pi / W
        for key, f in (("sin", np.sin), ("cos", np.cos)):
            num = quad(lambda T: res(T) * f(W * T), 0, P, epsabs=1e-13)[0] * 2 / P
            assert float(bal[key].subs(vals)) == pytest.approx(num, abs=1e-10)


def test_printed_44_damping_needs_omega_n_for_printed_46():
    """With the printed damping 2 xi theta', the cos balance is 2 xi Omega0 A = M0 sin(phi),
    i.e. 2 xi s A/Omega_n after dividing by Omega_n^2 -- not the printed 2 xi s A."""
    cos_eq = duffing.galerkin_balance()["cos"].subs({duffing.c_damp: 2 * xi, duffing.e_damp: 0})
    lhs = sp.expand((cos_eq + M0 * sp.sin(phi)) / Omega_n**2).subs(Omega, s * Omega_n)
    assert sp.simplify(lhs - 2 * xi * s * A_p / Omega_n) == 0


@pytest.mark.parametrize("eps,s_", [(0.02, 0.7), (-0.02, 1.3), (0.05, 1.6)])
def test_one_harmonic_amplitude_matches_simulated_duffing(eps, s_):
    """Weakly nonlinear: the derived relation's amplitude equals the simulated fundamental
    to O(eps^2 A^4) relative; the printed (47) (A^3 in the bracket) is off at O(eps A^2)."""
    kap, xi_, B_ = 1.0, 0.1, 0.5
    A = duffing.amplitudes(s_, xi_, eps, kap, B_)
    assert len(A) == 1
    sim, _ = _steady_fundamental(kap, xi_, eps, B_, s_, [0.0, 0.0])
    assert abs(A[0] - sim) / sim < 20 * eps**2 * sim**4 + 1e-7
    printed = duffing.amplitudes(s_, xi_, eps, kap, B_, "printed47")
    assert np.min(np.abs(printed - sim)) / sim > 5 * abs(abs(A[0] - sim) / sim)


def test_printed_48_is_derived_with_B_squared():
    """(48) squared is the derived relation with B -> B^2: equal at B = 1 only."""
    d = duffing.amplitude_relation("derived").subs(duffing.eta, 0)
    p48 = duffing.amplitude_relation("printed48")
    assert sp.simplify(p48 / 16 - d.subs(B, B**2)) == 0
    assert duffing.amplitudes(1.4, 0.1, 0.3, 1, 0.5, "printed48")[0] != pytest.approx(
        duffing.amplitudes(1.4, 0.1, 0.3, 1, 0.5)[0], rel=1e-3)


def test_slow_flow_stability_matches_simulation_in_the_jump_region():
    """Three amplitudes at one (s, xi): simulations started on the upper and lower
    solutions stay there, the middle one (slow-flow saddle) leaves it."""
    kap, xi_, eps, B_, s_ = 1.0, 0.02, 0.05, 0.1, 1.08
    A = duffing.amplitudes(s_, xi_, eps, kap, B_)
    assert len(A) == 3
    st = duffing.stable(A, s_, xi_, eps, kap)
    assert list(st) == [True, False, True]
    phases = duffing.phase(A, s_, xi_, eps, kap)
    for a, ph, ok in zip(A, phases, st):
        # response a sin(s t - ph) to forcing B sin(s t): x(0), x'(0)
        y0 = [a * np.sin(-ph), a * s_ * np.cos(-ph)]
        sim, _ = _steady_fundamental(kap, xi_, eps, B_, s_, y0, periods=250)
        assert (abs(sim - a) < 0.05 * a) == bool(ok), (a, sim, ok)


def test_slow_flow_determinant_is_the_fold_condition():
    """det J = (dF/d(A^2)) / (4 kappa^2 s^2): it vanishes exactly at the folds."""
    det = duffing.slow_flow()["det"].subs(duffing.eta, 0)
    F = duffing.amplitude_relation("derived").subs(duffing.eta, 0)
    v = sp.Symbol("v", positive=True)
    dF = sp.diff(F.subs(A_p, sp.sqrt(v)), v).subs(v, A_p**2)
    assert sp.simplify(det - dF / (4 * kappa**2 * s**2)) == 0
    A, sf, xf = duffing.fold_curve(np.linspace(0.5, 5, 40), 0.05, 1.0, 1.0)
    assert len(A) > 5
    f = sp.lambdify((A_p, s, xi), F.subs({epsilon: 0.05, kappa: 1, B: 1}))
    for a, sv, xv in zip(A, sf, xf):
        assert abs(f(a, sv, xv)) < 1e-9
        if xv < 0.9 * xf.max():          # away from the cusp, where both folds merge
            # on either side of a fold the number of amplitudes is 1 and 3
            counts = {len(duffing.amplitudes(sv * (1 + d), xv, 0.05, 1, 1))
                      for d in (-1e-6, 1e-6)}
            assert counts == {1, 3}


def test_solution_count_agrees_with_amplitudes():
    rng = np.random.default_rng(7)
    for _ in range(200):
        sv, xv, eps = rng.uniform(0.05, 3), rng.uniform(0, 0.5), rng.choice([-0.05, 0.05, 0.5])
        assert int(duffing.solution_count(sv, xv, eps, 1.0, 1.0)) == \
            len(duffing.amplitudes(sv, xv, eps, 1.0, 1.0))


@pytest.mark.parametrize("eps", [0.3, -0.3])
def test_backbone_matches_free_duffing_frequency(eps):
    """The undamped, unforced Duffing oscillates at s(A) = sqrt((1 + 3/4 eps A^2)/kappa)
    up to O(eps^2 A^4); the printed s = 1 + 0.75 eps A^2 is off by ~ 3/8 eps A^2."""
    kap = 1.3
    for A in (0.2, 0.4):
        f = _duffing_rhs(kap, 0.0, eps, 0.0, 1.0)
        ev = lambda t, y: y[1]
        ev.direction = -1
        sol = solve_ivp(f, (0, 60), [A, 0.0], method="DOP853", rtol=1e-12, atol=1e-13,
                        events=ev)
        t = sol.t_events[0]
        omega = 2 * np.pi / np.mean(np.diff(t[t > 1e-9]))
        derived = duffing.backbone(A, eps, kap)
        assert abs(derived - omega) < 0.1 * eps**2 * A**4 + 1e-9
        assert abs(duffing.backbone(A, eps, kap, "printed") - omega) > 0.05


def test_phase_derived_is_atan2_printed_is_wrong_quadrant_above_resonance():
    kap, xi_, eps = 1.0, 0.1, 0.05
    below, above = 0.8, 1.5
    for sv in (below, above):
        A = duffing.amplitudes(sv, xi_, eps, kap, 1.0)[-1]
        ph = duffing.phase(A, sv, xi_, eps, kap)
        assert 0 < ph < np.pi
        pr = duffing.phase(A, sv, xi_, eps, kap, "printed")
        if sv == below:
            assert pr == pytest.approx(ph)
        else:
            assert pr == pytest.approx(ph - np.pi)


def test_effective_epsilon_predicts_the_exact_free_period_of_the_full_model():
    """omega^2/omega_0^2 - 1 - 3/4 eps A^2 = O(A^4) with the Lindstedt eps (which has the
    -10/9 mu2^2/mu1^2 of the asymmetric well), but only O(A^2) with eps = mu3/mu1."""
    p = D.Params(1.0, 1.5)
    fit = duffing.well_fit(p, "theta3")
    assert fit.mu2 != 0
    w0 = fit.Omega_n / np.sqrt(fit.kappa)
    res_eff, res_cub = [], []
    for A in (0.04, 0.02):
        orb = D.period(p, fit.center + A)          # starts at a turning point
        a, w = orb.amplitude, orb.frequency
        res_eff.append(abs(w**2 / w0**2 - 1 - 0.75 * fit.epsilon * a**2))
        res_cub.append(abs(w**2 / w0**2 - 1 - 0.75 * fit.epsilon_cubic * a**2))
    assert res_eff[0] / res_eff[1] > 10           # ~ 16: O(A^4)
    assert 3 < res_cub[0] / res_cub[1] < 5         # ~ 4: O(A^2)


def test_well_fit_rejects_saddles_and_unknown_labels():
    p = D.Params(1.0, 1.5)
    with pytest.raises(ValueError, match="saddle"):
        duffing.well_fit(p, "theta1")
    with pytest.raises(ValueError, match="no such equilibrium"):
        duffing.well_fit(D.Params(2.5, 1.0), "theta3")
    with pytest.raises(ValueError, match="form"):
        duffing.amplitude_relation("typo")
