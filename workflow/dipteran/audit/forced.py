"""Audit evidence of Section 5.2: Eqs. (44)-(49) and the backbone, printed against the
one-harmonic balance derived in `dipteran.forced.duffing`, with amplitudes from the printed and
the derived relations against simulation of the Duffing equation (normalized form, generated
by `duffing.normalized_rhs`, scipy's DOP853; not the full model, whose kernels come from
model.derived()), and, for the side definitions of (44), (46), against the full model's exact
free period (`conservative.period`)."""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dipteran.audit.engine import (Audited, Definition, Numeric, Symbolic, UpTo, at, fmt,
                                   residual, rhs)
from dipteran.core.numeric import evaluate
from dipteran.core.params import Params
from dipteran.core.symbols import A_p, B, K, M0, Omega, Omega_n, epsilon, kappa, phi, s, xi
from dipteran.forced import duffing
from dipteran.free.conservative import period
from dipteran.statics.landscape import equilibria

#: the test point of the relations (weakly nonlinear, one amplitude): normalized form
POINT = dict(kappa=1.0, xi=0.1, epsilon=0.05, B=0.5, s=1.3)
SINGLE = Params(2.5, 1.0)             # a single well (center 0, saddles +-pi), region II
PROTOTYPE = Params(1.0, 1.5)          # the paper's double well (centers theta_3,4)


def simulate_duffing(kappa_, xi_, eps, B_, s_, periods=400, eta=0.0):
    """Steady response of kappa x'' + 2 (xi + eta x^2) x' + x + eps x^3 = B sin(s t) from
    rest: (fundamental amplitude A, phase lag phi with x ~ A sin(s t - phi))."""
    f = duffing.normalized_rhs(kappa_, xi_, eps, B_, s_, eta)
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
    f = duffing.normalized_rhs(kappa_, 0.0, eps, 0.0, 1.0)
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


def evidence() -> list:
    return list(_evidence())


def _normalized_lines():
    """The derived balance (46) in the normalized reading (damping 2 xi Omega_n theta', in
    which the printed left side of the second line is right), divided by Omega_n^2:
    (cos line, sin line) as residuals, and the substitution s = Omega0/Omega_n."""
    bal = duffing.galerkin_balance()
    sub = {duffing.c_damp: 2 * xi * Omega_n, duffing.e_damp: 0, Omega: s * Omega_n}
    return (sp.expand(bal["sin"].subs(sub) / Omega_n**2),
            sp.expand(bal["cos"].subs(sub) / Omega_n**2), {Omega: s * Omega_n})


@lru_cache(maxsize=1)
def _evidence() -> tuple:
    k_, x_, e_, b_, s_ = (POINT[n] for n in ("kappa", "xi", "epsilon", "B", "s"))
    A_sim, phi_sim = simulate_duffing(k_, x_, e_, b_, s_)
    A_der = duffing.amplitudes(s_, x_, e_, k_, b_)
    A_47 = duffing.amplitudes(s_, x_, e_, k_, b_, "printed47")
    A_48 = duffing.amplitudes(s_, x_, e_, k_, b_, "printed48")
    if len(A_der) != 1:
        raise AssertionError(f"the test point {POINT} must have one derived amplitude")
    A_der = float(A_der[0])
    point = f"kappa={k_:g}, xi={x_:g}, epsilon={e_:g}, B={b_:g}, s={s_:g}"
    near = lambda roots: float(roots[np.argmin(np.abs(roots - A_sim))])
    # (60) written as (44): K theta (theta^2 - pi^2) = Omega_n^2 (theta + epsilon theta^3)
    u = sp.Symbol("u")
    poly = sp.Poly(sp.expand(K * u * (u**2 - sp.pi**2)), u)
    On2_60 = poly.coeff_monomial(u)
    eps_60 = sp.simplify(poly.coeff_monomial(u**3) / On2_60)
    K0 = next(e.stiffness for e in equilibria(SINGLE) if e.label == "theta1")
    K_60 = -K0 / np.pi**2
    sign_ce = (f"single well {at(SINGLE)}: (60) has K = -K(0)/pi^2 = {fmt(K_60, 6)}; "
               f"printed K pi^2 = {fmt(K_60 * np.pi**2, 6)} < 0 (no real frequency), derived "
               f"-K pi^2 = K(0) = {fmt(-K_60 * np.pi**2, 6)}")
    flip_K = UpTo("the sign convention of K (K := -K_(60) > 0)", printed={K: -K})
    soft = lambda q: q[K] < 0
    cos_line, sin_line, sub = _normalized_lines()
    fit_s, fit_p = duffing.well_fit(SINGLE, "theta1"), duffing.well_fit(PROTOTYPE, "theta3")
    eps_meas_s = measured_epsilon(SINGLE, "theta1")
    eps_meas_p = measured_epsilon(PROTOTYPE, "theta3")
    static = {M0: 1.0, Omega_n: 2.0}
    A_quasi, _ = simulate_duffing(1.0, 0.1, 0.0, 0.25, 0.01, periods=3)   # B = M0/Omega_n^2
    B_static = sp.solve(cos_line.subs({s: 0, epsilon: 0, phi: 0}), A_p)[0]
    G = sp.expand((duffing.amplitude_relation().subs(duffing.eta, 0) + B**2) / A_p**2)
    num, den = duffing.phase_terms()
    ph_der = float(duffing.phase(A_der, s_, x_, e_, k_))
    ph_pr = float(duffing.phase(A_der, s_, x_, e_, k_, "printed"))
    bb_eps, bb_A = 0.3, 1.0
    w_free = free_duffing_frequency(1.0, bb_eps, bb_A)
    atan2 = UpTo("arctan read as the two-argument atan2 (the quadrant of phi)",
                 printed=lambda e: e.replace(sp.atan, lambda z: sp.atan2(
                     *sp.fraction(sp.together(z)))))
    return (
        Definition("44", None,
                   f"kappa u'' + C(theta_c) u' + Omega_n^2 (u + epsilon u^3) = M0 sin(Omega0 T "
                   f"+ phi), u = theta - theta_c: an approximation of (10) about a center "
                   f"(dipteran.forced.duffing.well_fit); the damping of (10) there is "
                   f"C(theta_c) = 2 xi (alpha beta sin theta_c)^2/D(theta_c), 2 xi x "
                   f"{fmt(_damping_ratio(PROTOTYPE, fit_p.center), 5)} at theta_3 of "
                   f"{at(PROTOTYPE)} and 0 at a single well's center (sin 0 = 0)"),
        Audited("44.omega0", (Symbolic(rhs("44.omega0"), sp.sqrt(On2_60 / kappa),
                                       constraint=soft, up_to=(UpTo(
                                           flip_K.label + "; kappa = 1", printed={K: -K},
                                           both={kappa: 1}),)),),
                f"the linear natural frequency of (44) with (60)'s K < 0 is Omega_n/sqrt(kappa), "
                f"Omega_n^2 = {On2_60}; the name omega_0 is Table 1's dimensional driving "
                f"frequency; {sign_ce}"),
        Audited("44.epsilon", (Symbolic(rhs("44.epsilon"), eps_60),),
                f"(60) as (44): Omega_n^2 = {On2_60}, epsilon = {eps_60}, independent of K; "
                f"single well {at(SINGLE)} (K(0) = {fmt(fit_s.Omega_n**2, 6)}): the exact "
                f"free period of (10) gives epsilon = {fmt(eps_meas_s, 6)} (hardening), the "
                f"Taylor fit {fmt(fit_s.epsilon, 6)}; at theta_3 of {at(PROTOTYPE)}: measured "
                f"{fmt(eps_meas_p, 6)}, fit {fmt(fit_p.epsilon, 6)} (mu3/mu1 = "
                f"{fmt(fit_p.epsilon_cubic, 6)})"),
        Definition("45", None, "the one-harmonic trial solution of the harmonic balance (about "
                               "theta_c with a constant term for the off-centre wells of the "
                               "full model)"),
        Audited("46.cos", (Symbolic(residual("46.cos").subs(sub), cos_line,
                                    mode="proportional"),),
                f"Galerkin projection on sin (duffing.galerkin_balance); the printed M0/Omega0 "
                f"should be M0/Omega_n^2 = B; simulated response of (44) at {point}: A = "
                f"{fmt(A_sim, 6)}, phi = {fmt(phi_sim, 6)}", sp.Eq(cos_line, 0)),
        Audited("46.sin", (Symbolic(residual("46.sin").subs(sub), sin_line,
                                    mode="proportional"),),
                "projection on cos, for the damping 2 xi Omega_n theta' (with the printed 2 xi "
                "theta' the left side would be 2 xi (s/Omega_n) A_p); the right side should be "
                "M0/Omega_n^2", sp.Eq(sin_line, 0)),
        Audited("46.Omega_n", (Symbolic(rhs("46.Omega_n"), On2_60, constraint=soft,
                                        up_to=(flip_K,)),),
                f"(60) as (44): Omega_n^2 = -K pi^2 with K < 0; for the full model Omega_n^2 = "
                f"K(theta_c), the stiffness at the well's center; {sign_ce}"),
        Definition("46.s", None, "s = Omega0/Omega_n; resonance at kappa s^2 = 1"),
        Audited("47", (Symbolic(residual("47"), duffing.amplitude_relation().subs(duffing.eta,
                                                                                  0),
                                mode="proportional"),
                       Numeric(near(A_47), A_sim, "one_harmonic",
                               f"{point}: the amplitude by (47) nearest the simulated one / "
                               f"the simulated amplitude")),
                f"sum of squares of (46), derived; the printed A_p^3 in the bracket is a typo for "
                f"A_p^2; the derived relation gives {fmt(A_der, 6)}, rel. error "
                f"{fmt(abs(A_der - A_sim) / A_sim, 2)} (O(epsilon^2 A^4))"),
        Audited("47.B", (Symbolic(rhs("47.B"), B_static),
                         Numeric(float(rhs("47.B").subs(static)), A_quasi, "one_harmonic",
                                 "M0 = 1, Omega_n = 2, epsilon = 0: printed B / the simulated "
                                 "quasi-static (s = 0.01) amplitude")),
                "the static deflection (s -> 0 of the derived cos line); with B = M0/Omega_n, "
                "A(s -> 0) = B would be off by the factor Omega_n", sp.Eq(B, B_static)),
        Audited("48", (Symbolic(rhs("48"), B / sp.sqrt(G), constraint=lambda q: q[B] > 0),
                       Numeric(near(A_48), A_sim, "one_harmonic",
                               f"{point}: the amplitude by (48) nearest the simulated one / "
                               f"the simulated amplitude")),
                "the square root of the derived (47): the printed B^2 should be B (the same "
                "at B = 1, as in Fig. 15)", sp.Eq(A_p, B / sp.sqrt(G))),
        Audited("49", (Symbolic(rhs("49"), sp.atan2(num, den), up_to=(atan2,)),
                       Numeric(ph_der, phi_sim, "one_harmonic",
                               f"{point}: the derived phase / the simulated phase")),
                f"the quotient of (46) derived; above the backbone (denominator < 0) the printed "
                f"arctan is off by pi: at {point} printed {fmt(ph_pr, 6)}, derived "
                f"{fmt(ph_der, 6)}", sp.Eq(phi, sp.atan2(num, den))),
        Audited("backbone", (Symbolic(rhs("backbone"), duffing.backbone_expr()),
                             Numeric(float(rhs("backbone").subs({epsilon: bb_eps, A_p: bb_A})),
                                     w_free, "one_harmonic",
                                     f"epsilon = {bb_eps}, kappa = 1, a = {bb_A}: printed s / "
                                     f"the simulated free Duffing frequency")),
                f"the xi = B = 0 limit of the derived relation; the printed form is the "
                f"expansion of s^2, not of s (factor 2 in the correction); derived "
                f"{fmt(float(duffing.backbone(bb_A, bb_eps, 1.0)), 6)}",
                sp.Eq(s, duffing.backbone_expr())),
    )


def _damping_ratio(p: Params, theta_c: float) -> float:
    """C(theta_c)/(2 xi): the geometric damping at a center relative to the printed 2 xi."""
    return float(evaluate("damping_coefficient", np.array([theta_c]), p.replace(xi=1.0))[0] / 2)
