"""Evidence for the audit of Section 5.2: Eqs. (44)-(49) and the backbone, printed against
the one-harmonic balance derived in `dipteran.forced.duffing`, with amplitudes from the printed and
the derived relations against simulation.

`audit_evidence()` returns one free_audit.Evidence row per printed part.  The simulations
are of the Duffing equation (44) itself (normalized form, scipy's DOP853: it is not the full
model, whose kernels are generated from model.derived()), and, for the side definitions of
(44) and (46), of the full model (the exact free period, `conservative.period`).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dipteran.forced import duffing

from dipteran.core import printed
from dipteran.free.conservative import period
from dipteran.audit.free import Evidence
from dipteran.core.numeric import evaluate
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria
from dipteran.core.symbols import A_p, K, M0, Omega, Omega_n, epsilon, kappa, phi, s, xi

#: the test point of the relations (weakly nonlinear, one amplitude): normalized form
POINT = dict(kappa=1.0, xi=0.1, epsilon=0.05, B=0.5, s=1.3)
SINGLE = Params(2.5, 1.0)             # a single well (center 0, saddles +-pi), region II
PROTOTYPE = Params(1.0, 1.5)          # the paper's double well (centers theta_3,4)


def _g(x, d=6) -> str:
    return f"{float(x):.{d}g}"


def simulate_duffing(kappa_, xi_, eps, B_, s_, periods=400, eta=0.0):
    """Steady response of kappa x'' + 2 (xi + eta x^2) x' + x + eps x^3 = B sin(s t) from
    rest: (fundamental amplitude A, phase lag phi with x ~ A sin(s t - phi))."""
    f = lambda t, y: [y[1], (B_ * np.sin(s_ * t) - 2 * (xi_ + eta * y[0]**2) * y[1] - y[0]
                             - eps * y[0]**3) / kappa_]
    T = 2 * np.pi / s_
    y = solve_ivp(f, (0, periods * T), [0.0, 0.0], method="DOP853", rtol=1e-11,
                  atol=1e-12).y[:, -1]
    t = periods * T + T * np.arange(512) / 512
    x = solve_ivp(f, (t[0], t[0] + T), y, method="DOP853", rtol=1e-11, atol=1e-12,
                  t_eval=t).y[0]
    c = 2 * np.fft.rfft(x)[1] / 512           # x ~ Re(c e^{i s t'}) over the last period
    # A sin(s t - phi) = A cos(s t - phi - pi/2): c = A e^{-i(phi + pi/2)}
    return float(abs(c)), float(np.mod(-np.angle(c) - np.pi / 2, 2 * np.pi))


def free_duffing_frequency(kappa_, eps, A) -> float:
    """Frequency of the free, undamped Duffing oscillation of amplitude A (simulation)."""
    f = lambda t, y: [y[1], -(y[0] + eps * y[0]**3) / kappa_]
    ev = lambda t, y: y[1]
    ev.direction = -1
    t = solve_ivp(f, (0, 80), [A, 0.0], method="DOP853", rtol=1e-12, atol=1e-13,
                  events=ev).t_events[0]
    return float(2 * np.pi / np.mean(np.diff(t[t > 1e-9])))


def measured_epsilon(p: Params, label: str, A: float = 0.02) -> float:
    """epsilon read off the exact free period of the full model: (omega^2/omega_0^2 - 1) /
    (3/4 a^2) at half peak-to-peak a near A (omega_0^2 = K/kappa at the center)."""
    fit = duffing.well_fit(p, label)
    orb = period(p, fit.center + A)
    w0sq = fit.Omega_n**2 / fit.kappa
    return float((orb.frequency**2 / w0sq - 1) / (0.75 * orb.amplitude**2))


@lru_cache(maxsize=1)
def audit_evidence() -> tuple[Evidence, ...]:
    """Every row of Section 5.2, in paper order."""
    k_, x_, e_, b_, s_ = (POINT[n] for n in ("kappa", "xi", "epsilon", "B", "s"))
    A_sim, phi_sim = simulate_duffing(k_, x_, e_, b_, s_)
    A_der = duffing.amplitudes(s_, x_, e_, k_, b_)
    A_47 = duffing.amplitudes(s_, x_, e_, k_, b_, "printed47")
    A_48 = duffing.amplitudes(s_, x_, e_, k_, b_, "printed48")
    assert len(A_der) == 1
    A_der = A_der[0]
    point = f"kappa={k_:g}, xi={x_:g}, epsilon={e_:g}, B={b_:g}, s={s_:g}"
    # (60)'s K for the single well SINGLE (K(0) > 0 there): K_60 = -K(0)/pi^2 < 0
    K0 = next(e.stiffness for e in equilibria(SINGLE) if e.label == "theta1")
    K_60 = -K0 / np.pi**2
    sign_ce = (f"single well alpha=2.5, beta=1: (60) has K = -K(0)/pi^2 = {_g(K_60)}; printed "
               f"Omega_n^2 = K pi^2 = {_g(K_60 * np.pi**2)} < 0 (no real frequency), derived "
               f"-K pi^2 = {_g(-K_60 * np.pi**2)} = K(0), Omega_n = {_g(np.sqrt(K0))}")
    bal = duffing.galerkin_balance()
    # (46) in the literal reading (damping 2 xi theta'), divided by Omega_n^2
    lit = {duffing.c_damp: 2 * xi, duffing.e_damp: 0, Omega: s * Omega_n}
    cos_lit = sp.expand((bal["sin"] + M0 * sp.cos(phi)).subs(lit) / Omega_n**2)
    sin_lit = sp.expand((bal["cos"] + M0 * sp.sin(phi)).subs(lit) / Omega_n**2)
    # residuals of (46) at the simulated response, with Omega_n = 2 (the literal reading)
    On, m0 = 2.0, b_ * 4.0
    W = s_ * On
    num = {A_p: A_sim, s: s_, kappa: k_, epsilon: e_, xi: x_ * On, Omega_n: On, M0: m0,
           Omega: W, phi: phi_sim}
    res_cos_der = float((cos_lit - M0 / Omega_n**2 * sp.cos(phi)).subs(num))
    pr46c = printed.part("46.cos").expr
    res_cos_pr = float((pr46c.lhs - pr46c.rhs).subs(num))
    pr46s = printed.part("46.sin").expr
    res_sin_der = float((sin_lit - M0 / Omega_n**2 * sp.sin(phi)).subs(num))
    res_sin_pr = float((pr46s.lhs - pr46s.rhs).subs({**num, xi: x_}))
    # the phase (49) and the backbone
    ph_der = float(duffing.phase(A_der, s_, x_, e_, k_))
    ph_pr = float(duffing.phase(A_der, s_, x_, e_, k_, "printed"))
    bb_eps, bb_A = 0.3, 1.0
    w_free = free_duffing_frequency(1.0, bb_eps, bb_A)
    bb_der = float(duffing.backbone(bb_A, bb_eps, 1.0))
    bb_pr = float(duffing.backbone(bb_A, bb_eps, 1.0, "printed"))
    # the side definitions: (60) rewritten as (44), and the full model's wells
    K60 = sp.Symbol("K_60", negative=True)
    restoring = K60 * sp.Symbol("u") * (sp.Symbol("u")**2 - sp.pi**2)
    poly = sp.Poly(sp.expand(restoring), sp.Symbol("u"))
    On2_60 = poly.coeff_monomial(sp.Symbol("u"))
    eps_60 = sp.simplify(poly.coeff_monomial(sp.Symbol("u")**3) / On2_60)
    fit_s, fit_p = duffing.well_fit(SINGLE, "theta1"), duffing.well_fit(PROTOTYPE, "theta3")
    eps_meas_s = measured_epsilon(SINGLE, "theta1")
    eps_meas_p = measured_epsilon(PROTOTYPE, "theta3")
    K_s = fit_s.K1                                     # K(0) of the single well
    eps_printed_s = float(printed.part("44.epsilon").expr.rhs.subs(K, K_s))
    static = 0.25                                      # M0 = 1, Omega_n = 2: M0/Omega_n^2
    B_printed = float(printed.part("47.B").expr.rhs.subs({M0: 1.0, Omega_n: 2.0}))
    A_quasi, _ = simulate_duffing(1.0, 0.1, 0.0, static, 0.01, periods=3)
    return (
        Evidence("44", "definition",
                 "kappa u'' + C(theta_c) u' + Omega_n^2 (u + epsilon u^3) = M0 sin(Omega0 T + "
                 "phi), u = theta - theta_c: the Duffing fit of a well centred at theta_c "
                 "(dipteran.forced.duffing.well_fit)",
                 "",
                 f"an approximation of (10) about a center theta_c (u = theta - theta_c); the "
                 f"damping of (10) there is C(theta_c) = 2 xi (alpha beta sin theta_c)^2/"
                 f"D(theta_c), which is 2 xi x {_g(_damping_ratio(PROTOTYPE, fit_p.center), 5)} at "
                 f"theta_3 of alpha=1, beta=1.5 and 0 at a single well's center (sin 0 = 0): "
                 f"small oscillations there are undamped to first order. Checked: the 1-HB of "
                 f"the fit matches shooting of (10) to the predicted second-order error "
                 f"(tests/test_forced_response.py)"),
        Evidence("44.omega0", "agrees_up_to", "Omega_n = pi sqrt(-K) with (60)'s K < 0; the "
                 "linear natural frequency of (44) is Omega_n/sqrt(kappa)",
                 sign_ce,
                 "the same as 46.Omega_n (pi sqrt(K) = Omega_n for K := -K_(60) > 0); the name "
                 "omega_0 is Table 1's dimensional driving frequency, and kappa = 1 is needed "
                 "for it to be the natural frequency of (44)"),
        Evidence("44.epsilon", "disagrees", f"epsilon = {eps_60} (from (60): "
                 f"K theta (theta^2 - pi^2) = Omega_n^2 (theta + epsilon theta^3) gives "
                 f"Omega_n^2 = {On2_60}, epsilon = {eps_60}, independent of K); for the full "
                 f"model epsilon = K3/K1 - 10/9 K2^2/K1^2 of the moment's Taylor series",
                 f"K(60) = -1: (60) gives epsilon = {_g(-1 / np.pi**2)}, the printed -K/pi = "
                 f"{_g(1 / np.pi)}; single well alpha=2.5, beta=1 (K(0) = {_g(K_s)}): the "
                 f"exact free period of (10) gives epsilon = {_g(eps_meas_s)} (hardening), the "
                 f"Taylor fit {_g(fit_s.epsilon)}, (60) {_g(-1 / np.pi**2)}, the printed "
                 f"-K(0)/pi = {_g(eps_printed_s)}",
                 f"epsilon multiplies theta^2 and must be K-free; the paper's single well is "
                 f"hardening near its center, not soft. At theta_3 of alpha=1, beta=1.5: "
                 f"measured {_g(eps_meas_p)}, fit {_g(fit_p.epsilon)} (the cubic term alone "
                 f"K3/K1 = {_g(fit_p.epsilon_cubic)})"),
        Evidence("45", "definition", "theta = A_p sin(Omega0 T) (the one-harmonic trial "
                 "solution; about theta_c with a constant term for the off-centre wells of "
                 "the full model)", "", "the ansatz of the harmonic balance"),
        Evidence("46.cos", "disagrees", "A_p (1 - kappa s^2) + 3/4 epsilon A_p^3 = "
                 "(M0/Omega_n^2) cos(phi)",
                 f"simulated response of (44) (Omega_n = 2, M0 = {_g(m0)}, {point}): A = "
                 f"{_g(A_sim)}, phi = {_g(phi_sim)}; residual of the derived line "
                 f"{_g(res_cos_der, 3)}, of the printed (M0/Omega0) {_g(res_cos_pr, 3)}",
                 "Galerkin projection on sin (sympy, duffing.galerkin_balance); the printed "
                 "M0/Omega0 should be M0/Omega_n^2 = B"),
        Evidence("46.sin", "disagrees", "2 xi s A_p = (M0/Omega_n^2) sin(phi) for the damping "
                 "2 xi Omega_n theta' (with the printed 2 xi theta': 2 xi (s/Omega_n) A_p)",
                 f"same simulation: residual of the derived line {_g(res_sin_der, 3)}, of the "
                 f"printed {_g(res_sin_pr, 3)}",
                 "projection on cos; the left side as printed fits the damping 2 xi Omega_n "
                 "theta', the right side should be M0/Omega_n^2"),
        Evidence("46.Omega_n", "agrees_up_to", "Omega_n^2 = -K pi^2 for (60) (K < 0); for "
                 "the full model Omega_n^2 = K(theta_c), the stiffness at the well's center",
                 sign_ce, "the sign convention of K: with (60)'s K < 0 the printed K pi^2 is "
                 "negative; it holds for K := -K_(60)"),
        Evidence("46.s", "definition", "s = Omega0/Omega_n", "", "resonance at kappa s^2 = 1"),
        Evidence("47", "disagrees", "((1 - kappa s^2 + 3/4 epsilon A_p^2)^2 + (2 xi s)^2) A_p^2 "
                 "= B^2",
                 f"{point}: simulated A = {_g(A_sim)}, derived {_g(A_der)}, printed (A_p^3 in "
                 f"the bracket) {', '.join(_g(a) for a in A_47)}",
                 f"the printed A_p^3 is a typo for A_p^2 (sum of squares of 46, derived); "
                 f"derived error {_g(abs(A_der - A_sim) / A_sim, 2)} (O(epsilon^2 A^4)), printed "
                 f"{_g(np.min(np.abs(A_47 - A_sim)) / A_sim, 2)}"),
        Evidence("47.B", "disagrees", "B = M0/Omega_n^2 (the static deflection)",
                 f"M0 = 1, Omega_n = 2, epsilon = 0: quasi-static response (s = 0.01, "
                 f"simulated) A = {_g(A_quasi, 4)} = M0/Omega_n^2, printed B = {_g(B_printed)}",
                 "with B = M0/Omega_n, A(s -> 0) = B would be off by the factor Omega_n"),
        Evidence("48", "disagrees", "A_p = B/sqrt((1 - kappa s^2 + 3/4 epsilon A_p^2)^2 + "
                 "(2 xi s)^2)",
                 f"{point}: simulated {_g(A_sim)}, derived {_g(A_der)}, printed (B^2) "
                 f"{', '.join(_g(a) for a in A_48)}",
                 "the printed B^2 should be B (the square root of (47)); the same at B = 1, "
                 "as in Fig. 15"),
        Evidence("49", "agrees_up_to", "phi = atan2(2 xi s, 1 - kappa s^2 + 3/4 epsilon "
                 "A_p^2) in (0, pi)",
                 f"{point}: simulated phi = {_g(phi_sim)}, derived {_g(ph_der)}, printed "
                 f"arctan {_g(ph_pr)} (= derived - pi)",
                 "the quotient of (46) derived; arctan must be the two-argument atan2: above "
                 "the backbone (denominator < 0) the printed value is off by pi"),
        Evidence("backbone", "disagrees", "s = sqrt((1 + 3/4 epsilon a^2)/kappa) (~ 1 + 3/8 "
                 "epsilon a^2 for kappa = 1, small epsilon a^2)",
                 f"epsilon = {bb_eps}, kappa = 1, a = {bb_A}: free Duffing (simulated) "
                 f"{_g(w_free)}, derived {_g(bb_der)}, printed 1 + 0.75 epsilon a^2 = "
                 f"{_g(bb_pr)}",
                 "the printed form is the expansion of s^2, not of s (factor 2 in the "
                 "correction); xi = B = 0 limit of the derived relation"),
    )


def _damping_ratio(p: Params, theta_c: float) -> float:
    """C(theta_c)/(2 xi): the geometric damping at a center relative to the printed 2 xi."""
    return float(evaluate("damping_coefficient", np.array([theta_c]), p.replace(xi=1.0))[0] / 2)
