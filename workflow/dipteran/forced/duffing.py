"""The Duffing approximation (44) of Section 5.2: one-harmonic balance, slow flow, backbone,
the printed relations (46)-(49) evaluated as printed, and the Duffing fit of a well.

Every relation is derived here by sympy from the Duffing equation

    kappa theta'' + (c + e theta^2) theta' + Omega_n^2 (theta + epsilon theta^3) = M0 sin(Omega0 T + phi)

(Eq. (44) with a general damping coefficient c, and e = 0; the printed (44) has c = 2 xi.  The
quadratic damping e theta^2 is needed only by the Duffing fit of a well of the full model,
whose geometric damping varies with the angle).  Dividing by Omega_n^2 and measuring time in
1/Omega_n gives the normalized form used by Fig. 15,

    kappa x'' + 2 (xi + eta x^2) x' + x + epsilon x^3 = B sin(s t),
    s = Omega0/Omega_n, B = M0/Omega_n^2, c = 2 xi Omega_n, e = 2 eta Omega_n,

in which xi is the damping ratio relative to Omega_n (Fig. 15: eta = 0).  This is the reading
in which the printed (46, second line) "2 xi s A_p" is right; with the printed damping 2 xi
theta' it would be 2 xi s A_p/Omega_n.  The printed forms come from `printed`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from dipteran.core import printed
from dipteran.core.numeric import evaluate
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria
from dipteran.core.symbols import A_p, B, M0, Omega, Omega_n, epsilon, kappa, phi, s, xi

tau = sp.Symbol("tau", real=True)             # Omega0 T, the forcing phase angle
c_damp = sp.Symbol("c", nonnegative=True)     # damping coefficient of the Duffing equation
e_damp = sp.Symbol("e", real=True)            # its quadratic part: (c + e theta^2) theta'
eta = sp.Symbol("eta", real=True)             # e normalized: e = 2 eta Omega_n
a1, a2 = sp.symbols("a_1 a_2", real=True)     # slow-flow coordinates x = a1 sin(tau) + a2 cos(tau)
u = sp.Symbol("u", positive=True)             # s^2
mu1, mu2, mu3 = sp.symbols("mu_1 mu_2 mu_3", real=True)  # Taylor coefficients M_s^(n)/n! at a well
FORMS = ("derived", "printed47", "printed48")
_ARGS = (A_p, s, xi, epsilon, kappa, eta)


def _average(f) -> sp.Expr:
    """(1/2pi) int_0^2pi f dtau of a trigonometric polynomial in tau: the z^0 coefficient of
    f with cos tau = (z + 1/z)/2, sin tau = (z - 1/z)/(2i), z = exp(i tau)."""
    z = sp.Symbol("z")
    g = sp.expand(sp.expand_trig(sp.expand(f)))
    g = sp.expand(g.subs({sp.sin(tau): (z - 1 / z) / (2 * sp.I), sp.cos(tau): (z + 1 / z) / 2}))
    if g.has(tau):
        raise AssertionError(f"_average: not a trigonometric polynomial in tau: {f}")
    return sp.simplify(g.coeff(z, 0))


x_, v_, a_, t_ = sp.symbols("x v a t", real=True)   # normalized angle, rate, acceleration, time


def equation(x, v, acc, phase) -> sp.Expr:
    """The Duffing equation (44) with damping (c + e x^2) x', as a residual (= 0): the one
    place it is written (module docstring); phase = Omega0 T (+ phi)."""
    return (kappa * acc + (c_damp + e_damp * x**2) * v + Omega_n**2 * (x + epsilon * x**3)
            - M0 * sp.sin(phase))


#: the normalized form: Omega_n = 1 (time in 1/Omega_n), c = 2 xi, e = 2 eta, M0 = B, Omega0 = s
NORMALIZED = {Omega_n: 1, c_damp: 2 * xi, e_damp: 2 * eta, M0: B}


@lru_cache(maxsize=None)
def _normalized_acceleration():
    acc = sp.solve(equation(x_, v_, a_, s * t_).subs(NORMALIZED), a_)[0]
    return sp.lambdify((t_, x_, v_, kappa, xi, epsilon, B, s, eta), acc, "math")


def normalized_rhs(kappa_, xi_, eps, B_, s_, eta_=0.0):
    """f(t, (x, x')) of the normalized Duffing equation kappa x'' + 2 (xi + eta x^2) x' + x +
    epsilon x^3 = B sin(s t), generated from `equation` (for scipy's solve_ivp)."""
    acc = _normalized_acceleration()
    return lambda t, y: (y[1], acc(t, y[0], y[1], kappa_, xi_, eps, B_, s_, eta_))


@lru_cache(maxsize=None)
def galerkin_balance() -> dict[str, sp.Expr]:
    """Eq. (46) derived: the residual of (44) (damping (c + e theta^2) theta') with theta =
    A_p sin(Omega0 T), projected on sin and cos (each '= 0').  The printed (44): c = 2 xi, e = 0."""
    theta_ = A_p * sp.sin(tau)
    d = lambda f: Omega * sp.diff(f, tau)            # d/dT = Omega0 d/dtau
    res = equation(theta_, d(theta_), d(d(theta_)), tau + phi)
    return {"sin": sp.expand(2 * _average(res * sp.sin(tau))),
            "cos": sp.expand(2 * _average(res * sp.cos(tau)))}


@lru_cache(maxsize=None)
def _derived_relation() -> sp.Expr:
    """Eq. (47) derived: eliminate phi (cos^2 + sin^2 = 1) from the balance, normalized form."""
    bal = galerkin_balance()
    m_cos = sp.solve(bal["sin"], sp.cos(phi))[0] * M0   # M0 cos(phi)
    m_sin = sp.solve(bal["cos"], sp.sin(phi))[0] * M0   # M0 sin(phi)
    rel = (m_cos**2 + m_sin**2 - M0**2) / Omega_n**4
    rel = rel.subs({Omega: s * Omega_n, M0: B * Omega_n**2, c_damp: 2 * xi * Omega_n,
                    e_damp: 2 * eta * Omega_n})
    return sp.expand(sp.simplify(rel))


@lru_cache(maxsize=None)
def amplitude_relation(form: str = "derived") -> sp.Expr:
    """The amplitude-frequency relation F(A_p, s, xi, epsilon, kappa, B[, eta]) = 0: 'derived'
    (the one-harmonic balance), 'printed47' or 'printed48' (as printed; (48) squared, A_p > 0;
    they have no eta)."""
    if form == "derived":
        return _derived_relation()
    if form == "printed47":
        eq = printed.part("47").expr
        return sp.expand(eq.lhs - eq.rhs)
    if form == "printed48":
        eq = printed.part("48").expr
        return sp.expand(sp.numer(sp.together(eq.lhs**2 - eq.rhs**2)))
    raise ValueError(f"form = {form!r}: must be one of {FORMS}")


@lru_cache(maxsize=None)
def _frequency_roots(form: str):
    """The relation is quadratic in u = s^2: its two roots u_-(A), u_+(A), lambdified."""
    rel = sp.expand(amplitude_relation(form).subs(s, sp.sqrt(u)))
    poly = sp.Poly(rel, u)
    if poly.degree() != 2:
        raise AssertionError(f"relation {form} is not quadratic in s^2: {rel}")
    c2, c1, c0 = poly.all_coeffs()
    disc = sp.expand(c1**2 - 4 * c2 * c0)
    fn = lambda e: sp.lambdify((A_p, xi, epsilon, kappa, B, eta), e, modules="numpy")
    return fn(c2), fn(c1), fn(disc)


def frequencies(A, xi_, eps, kappa_, B_, form: str = "derived", eta_: float = 0.0):
    """Frequency ratios s_-(A) <= s_+(A) at which the amplitude A solves the relation `form`
    (NaN where there is none): the two sheets of the response surface over (A, xi)."""
    c2f, c1f, discf = _frequency_roots(form)
    A, xi_ = np.broadcast_arrays(np.asarray(A, float), np.asarray(xi_, float))
    with np.errstate(invalid="ignore", divide="ignore"):
        c2, c1, disc = (np.broadcast_to(f(A, xi_, eps, kappa_, B_, eta_), A.shape)
                        for f in (c2f, c1f, discf))
        root = np.sqrt(np.where(disc >= 0, disc, np.nan))
        u_lo, u_hi = (-c1 - root) / (2 * c2), (-c1 + root) / (2 * c2)
        s_lo = np.sqrt(np.where(u_lo > 0, u_lo, np.nan))
        s_hi = np.sqrt(np.where(u_hi > 0, u_hi, np.nan))
    return s_lo, s_hi


@lru_cache(maxsize=None)
def _amplitude_poly(form: str):
    poly = sp.Poly(amplitude_relation(form).subs(eta, 0), A_p)
    return [sp.lambdify((s, xi, epsilon, kappa, B), cf, modules="math") for cf in poly.all_coeffs()]


def amplitudes(s_, xi_, eps, kappa_, B_, form: str = "derived") -> np.ndarray:
    """Every amplitude A > 0 solving the relation `form` at one (s, xi), ascending."""
    coeffs = [float(f(s_, xi_, eps, kappa_, B_)) for f in _amplitude_poly(form)]
    roots = np.roots(np.trim_zeros(coeffs, "f"))
    real = roots[np.abs(roots.imag) <= 1e-9 * np.maximum(1.0, np.abs(roots))].real
    return np.sort(real[real > 0])


@lru_cache(maxsize=None)
def _cubic_in_A2():
    """The derived relation (eta = 0) as a cubic in v = A_p^2: its coefficients, lambdified."""
    v = sp.Symbol("v", positive=True)
    poly = sp.Poly(sp.expand(amplitude_relation("derived").subs(eta, 0).subs(A_p, sp.sqrt(v))), v)
    if poly.degree() != 3:
        raise AssertionError(f"derived relation is not cubic in A_p^2: {poly}")
    return [sp.lambdify((s, xi, epsilon, kappa, B), cf, modules="numpy") for cf in poly.all_coeffs()]


def solution_count(s_, xi_, eps, kappa_, B_) -> np.ndarray:
    """Number of amplitudes A > 0 of the derived relation at each (s, xi) (broadcast): 3 in
    the multivalued (jump) region, else 1.  Roots of the cubic in A^2, batched."""
    s_, xi_ = np.broadcast_arrays(np.asarray(s_, float), np.asarray(xi_, float))
    c = [np.broadcast_to(f(s_, xi_, eps, kappa_, B_), s_.shape) for f in _cubic_in_A2()]
    if eps == 0:                         # linear in A^2: one root
        return np.ones(s_.shape, int)
    comp = np.zeros(s_.shape + (3, 3))
    comp[..., 0, :] = -np.stack(c[1:], axis=-1) / c[0][..., None]
    comp[..., 1, 0] = comp[..., 2, 1] = 1.0
    r = np.linalg.eigvals(comp)
    real = (np.abs(r.imag) <= 1e-9 * np.maximum(1.0, np.abs(r))) & (r.real > 0)
    return real.sum(axis=-1)


@lru_cache(maxsize=None)
def slow_flow() -> dict[str, sp.Expr]:
    """First-order averaging (van der Pol) of the normalized Duffing equation with forcing
    B sin(s t): x = a1 sin(s t) + a2 cos(s t), x' = s (a1 cos - a2 sin).  Returns the slow
    flow (da1/dt, da2/dt), its Jacobian, and trace and determinant as functions of A_p (the
    unforced averaged flow commutes with rotations of (a1, a2), so they do not depend on the
    phase)."""
    x = a1 * sp.sin(tau) + a2 * sp.cos(tau)
    xd = s * (a1 * sp.cos(tau) - a2 * sp.sin(tau))
    # kappa x'' = -kappa s^2 x + kappa s (a1' cos - a2' sin) and the equation give G:
    G = kappa * s**2 * x - 2 * (xi + eta * x**2) * xd - (x + epsilon * x**3) + B * sp.sin(tau)
    f = sp.Matrix([_average(G * sp.cos(tau)), -_average(G * sp.sin(tau))]) / (kappa * s)
    jac = f.jacobian([a1, a2])
    polar = {a1: A_p * sp.cos(sp.Symbol("psi")), a2: A_p * sp.sin(sp.Symbol("psi"))}
    trace = sp.simplify(jac.trace().subs(polar))
    det = sp.factor(sp.simplify(jac.det().subs(polar)))
    if trace.has(sp.Symbol("psi")) or det.has(sp.Symbol("psi")):
        raise AssertionError("slow-flow trace/determinant depend on the phase")
    return {"flow": f, "jacobian": jac, "trace": trace, "det": det}


@lru_cache(maxsize=None)
def _trace_det_fns():
    """Trace, and the numerator of the determinant (its denominator kappa^2 s^2 > 0 would
    divide by zero at the quasi-static edge s = 0)."""
    sf = slow_flow()
    num, den = sp.fraction(sp.together(sf["det"]))
    if sp.simplify(den / (kappa**2 * s**2)).free_symbols:
        raise AssertionError(f"slow-flow determinant: unexpected denominator {den}")
    return (sp.lambdify(_ARGS, sf["trace"], modules="numpy"),
            sp.lambdify(_ARGS, num * sp.sign(den / (kappa**2 * s**2)), modules="numpy"))


def stable(A, s_, xi_, eps, kappa_, eta_: float = 0.0) -> np.ndarray:
    """Stability of the one-harmonic solution A at s from the slow-flow Jacobian: stable iff
    its trace <= 0 and determinant > 0 (det < 0: a saddle, the middle branch between folds;
    with eta = 0 the trace is -2 xi/kappa; at xi = eta = 0 a stable point is a center)."""
    tr, det = (np.asarray(f(A, s_, xi_, eps, kappa_, eta_)) for f in _trace_det_fns())
    return (tr <= 0) & (det > 0)


@lru_cache(maxsize=None)
def _fold_fns(form: str):
    """Folds: F = 0 and dF/dA = 0.  F is linear in w = xi^2, so w and u = s^2 follow for
    each A from one polynomial equation in u (lambdified as its coefficients)."""
    w = sp.Symbol("w")
    rel = amplitude_relation(form).subs(eta, 0)
    F = sp.expand(rel.subs(xi, sp.sqrt(w)).subs(s, sp.sqrt(u)))
    w_of_u = sp.solve(F, w)[0]
    dF = sp.expand(sp.diff(rel, A_p).subs(xi, sp.sqrt(w)).subs(s, sp.sqrt(u)))
    eq = sp.numer(sp.together(dF.subs(w, w_of_u)))
    coeffs = sp.Poly(sp.expand(eq), u).all_coeffs()
    fn = lambda e: sp.lambdify((A_p, epsilon, kappa, B), e, modules="math")
    return [fn(cf) for cf in coeffs], sp.lambdify((A_p, u, epsilon, kappa, B), w_of_u, "math")


def fold_curve(A, eps, kappa_, B_, form: str = "derived"):
    """Folds of the relation `form`, parametrized by their amplitude A: arrays (A, s, xi)
    of every real fold with s > 0, xi >= 0 (the boundary of the multivalued region)."""
    coeffs, w_fn = _fold_fns(form)
    out = []
    for a in np.atleast_1d(np.asarray(A, float)):
        cf = np.trim_zeros([float(f(a, eps, kappa_, B_)) for f in coeffs], "f")
        if len(cf) < 2:
            continue
        for r in np.roots(cf):
            if abs(r.imag) > 1e-12 * max(1, abs(r)) or r.real <= 0:
                continue
            w = w_fn(a, r.real, eps, kappa_, B_)
            if w >= 0:
                out.append((a, np.sqrt(r.real), np.sqrt(w)))
    return tuple(np.array(col) for col in zip(*out)) if out else (np.array([]),) * 3


@lru_cache(maxsize=None)
def _backbone_fns():
    """Backbone: the undamped, unforced limit (xi = B = 0) of the derived relation divided by
    A^2, solved for s; the printed backbone from printed.part('backbone')."""
    rel = sp.expand(amplitude_relation("derived").subs({xi: 0, eta: 0, B: 0}) / A_p**2)
    sols = sp.solve(rel, s)
    if len(sols) != 1:
        raise AssertionError(f"backbone: expected one positive root, got {sols}")
    bb_printed = printed.part("backbone").expr.rhs
    args = (A_p, epsilon, kappa)
    return (sp.lambdify(args, sols[0], "numpy"), sp.lambdify(args, bb_printed, "numpy"), sols[0])


def backbone_expr() -> sp.Expr:
    """The derived backbone s(A_p, epsilon, kappa) (sympy)."""
    return _backbone_fns()[2]


def backbone(A, eps, kappa_, form: str = "derived") -> np.ndarray:
    """Backbone s(A): 'derived' s = sqrt((1 + 3/4 eps A^2)/kappa) (NaN where that is < 0);
    'printed' s = 1 + 0.75 eps A^2 as printed after Eq. (49)."""
    derived_fn, printed_fn, _ = _backbone_fns()
    with np.errstate(invalid="ignore"):
        if form == "derived":
            return np.asarray(derived_fn(np.asarray(A, float), eps, kappa_), float)
        if form == "printed":
            return np.asarray(printed_fn(np.asarray(A, float), eps, kappa_), float)
    raise ValueError(f"form = {form!r}: must be 'derived' or 'printed'")


@lru_cache(maxsize=None)
def phase_terms() -> tuple[sp.Expr, sp.Expr]:
    """(M0 sin phi, M0 cos phi)/(A_p Omega_n^2) from the balance, normalized form (eta = 0):
    phi = atan2 of the two (sympy)."""
    bal = galerkin_balance()
    num = (sp.solve(bal["cos"], sp.sin(phi))[0] * M0)
    den = (sp.solve(bal["sin"], sp.cos(phi))[0] * M0)
    sub = {Omega: s * Omega_n, c_damp: 2 * xi * Omega_n, e_damp: 0}
    return tuple(sp.simplify(e.subs(sub) / (A_p * Omega_n**2)) for e in (num, den))


@lru_cache(maxsize=None)
def _phase_fns():
    """Eq. (49) derived: the forcing phase phi at which A_p sin(Omega0 T) is the response,
    phi = atan2(M0 sin(phi), M0 cos(phi)) from the balance (normalized form); and as printed."""
    num, den = phase_terms()
    args = (A_p, s, xi, epsilon, kappa)
    return (sp.lambdify(args, num, "numpy"), sp.lambdify(args, den, "numpy"),
            sp.lambdify(args, printed.part("49").expr.rhs, "numpy"))


def phase(A, s_, xi_, eps, kappa_, form: str = "derived") -> np.ndarray:
    """Phase phi in (0, pi) by which the forcing leads the response (derived, atan2), or the
    printed arctan of Eq. (49) (in (-pi/2, pi/2): wrong quadrant above the backbone)."""
    num, den, pr = _phase_fns()
    if form == "derived":
        return np.arctan2(num(A, s_, xi_, eps, kappa_), den(A, s_, xi_, eps, kappa_))
    if form == "printed":
        return np.asarray(pr(A, s_, xi_, eps, kappa_), float)
    raise ValueError(f"form = {form!r}: must be 'derived' or 'printed'")


# -- the Duffing fit of a well of the full model ---------------------------------------------
@lru_cache(maxsize=None)
def effective_epsilon_expr() -> sp.Expr:
    """epsilon of the Duffing fit of kappa u'' + mu1 u + mu2 u^2 + mu3 u^3 = 0 (the moment's
    Taylor series about a well's center, mu_n = M_s^(n)/n!; mu1 = K there): the
    Lindstedt-Poincare frequency to O(a^2), omega^2 = (mu1/kappa)(1 + 3/4 epsilon a^2),
    derived here; mu2 = 0 gives epsilon = mu3/mu1."""
    a, w2, p0, p2 = sp.symbols("a w_2 p_0 p_2", real=True)
    L = lambda v: mu1 * sp.diff(v, tau, 2) + mu1 * v        # kappa omega0^2 = mu1
    u1 = a * sp.cos(tau)
    u2 = p0 + p2 * sp.cos(2 * tau)
    r2 = L(u2) + mu2 * u1**2
    sol = sp.solve([_average(r2), _average(r2 * sp.cos(2 * tau))], [p0, p2])
    u2 = u2.subs(sol)
    r3 = -kappa * w2 * sp.diff(u1, tau, 2) - 2 * mu2 * u1 * u2 - mu3 * u1**3
    w2_sol = sp.solve(_average(r3 * sp.cos(tau)), w2)[0]
    return sp.expand(sp.simplify(4 * kappa * w2_sol / (3 * mu1 * a**2)))


@dataclass(frozen=True)
class DuffingFit:
    """The Duffing approximation of one well of the full model (10), about its center:
    Omega_n^2 = mu1 (the stiffness there), epsilon from the Taylor coefficients mu1, mu2, mu3 of
    the derived moment (effective_epsilon_expr; epsilon_cubic = mu3/mu1 ignores the asymmetry
    mu2; named mu so as not to collide with K_1, K_2, K_3 = K(0), K(pi), K(theta_3));
    damping (c + e u^2) u' from the Taylor series c + c1 u + e u^2 of the derived geometric
    damping coefficient (c1 drops out of the one-harmonic balance; its coupling with the mean
    shift of an asymmetric well, O(K2 c1 A^2), is neglected); xi = c/(2 Omega_n), eta =
    e/(2 Omega_n) normalized."""

    label: str
    center: float
    kappa: float
    Omega_n: float
    epsilon: float
    epsilon_cubic: float
    xi: float
    eta: float
    mu1: float
    mu2: float
    mu3: float

    def B(self, M0_: float) -> float:
        """B = M0/Omega_n^2, the static deflection."""
        return M0_ / self.Omega_n**2

    def response(self, M0_: float, A):
        """The one-harmonic response curve at forcing M0 over the amplitudes A: the two
        branches Omega0_-(A) <= Omega0_+(A) (NaN where none) and their stability flags."""
        A = np.asarray(A, float)
        lo, hi = frequencies(A, self.xi, self.epsilon, self.kappa, self.B(M0_), eta_=self.eta)
        st = [stable(A, sv, self.xi, self.epsilon, self.kappa, self.eta) & np.isfinite(sv)
              for sv in (lo, hi)]
        return lo * self.Omega_n, hi * self.Omega_n, st[0], st[1]


def well_fit(p: Params, label: str) -> DuffingFit:
    """Duffing fit of the well around the center with Eq. (17) label (e.g. 'theta3')."""
    eqs = {e.label: e for e in equilibria(p)}
    if label not in eqs:
        raise ValueError(f"well_fit: label = {label!r}: no such equilibrium of {p}; "
                         f"equilibria here: {sorted(eqs)}")
    e = eqs[label]
    if e.kind != "center" or e.degenerate:
        raise ValueError(f"well_fit: {label} at theta = {e.theta:.6g} is a {e.kind}"
                         f"{' (degenerate)' if e.degenerate else ''}, not a well's center")
    th = np.array([e.theta])
    t1, t2, t3 = (float(evaluate(f"moment@{n}", th, p)[0]) / math.factorial(n)
                  for n in (1, 2, 3))
    eps = float(effective_epsilon_expr().subs({mu1: t1, mu2: t2, mu3: t3, kappa: p.kappa}))
    c0 = float(evaluate("damping_coefficient", th, p)[0])
    c2 = float(evaluate("damping_coefficient@2", th, p)[0]) / 2
    om = math.sqrt(t1)
    return DuffingFit(label, e.theta, p.kappa, om, eps, t3 / t1, c0 / (2 * om), c2 / (2 * om),
                      t1, t2, t3)
