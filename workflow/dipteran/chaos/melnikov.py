"""Melnikov functions and chaos thresholds of the approximations (50), (55), (60), three ways.

For kappa theta'' + C theta' + V'(theta) = M0 sin(Omega_0 T) with a separatrix (theta_s,
omega_s) of the unperturbed system, the energy balance along the orbit shifted by T_0 is

    M(T_0) = int omega_s (-C omega_s + M0 sin(Omega_0 (T + T_0))) dT
           = -C J +- M0 F(Omega_0) {cos, sin}(Omega_0 T_0)          (homoclinic, heteroclinic)

(kappa times the Melnikov integral of the first-order system; the threshold does not depend
on that factor), with J = int omega_s^2 dT and F = 2 int_0^oo |omega_s| {sin, cos}(Omega_0 T) dT
(T = 0 at the orbit's symmetric point).  A simple zero exists when M0 > (C J / F) = xi_0 R,
R = 2 J / F the threshold ratio M0/xi_0 (C = 2 xi_0).

  * printed: the parts of Eqs. (53), (54), (58), (59), (63), (64) from `core.printed`, with the
    paper's undefined angles read as stated in PRINTED_READING;
  * corrected (`closed_form`): derived by sympy from the separatrix of `approximations`:
    |omega_s| = c f(lambda T) with f in {sech tanh, sech, sech^2}; J by x = tanh(u); F from the
    Fourier transforms of f, each derived by the residue theorem (`fourier_lemmas`);
  * numeric (`quadrature`): mpmath Gauss-Legendre quadrature of J and F along the separatrix.

The full model's own threshold is `melnikov_threshold` (dipteran.chaos.melnikov_exact,
re-exported here).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import sympy as sp

from dipteran.chaos.approximations import KEYS, Approximation, approximation
from dipteran.chaos.melnikov_exact import melnikov_threshold  # noqa: F401  (re-exported)
from dipteran.chaos.melnikov_orbit import HalfOrbit, System
from dipteran.core import printed
from dipteran.core.symbols import M0, Omega, T, T0, kappa, theta, theta_1, theta_3, xi, xi0

_u = sp.Symbol("u", real=True)
_a = sp.Symbol("a", positive=True)
#: the printed Melnikov function and threshold of each approximation
PRINTED = {"duffing": ("53", "54", "54.R1"), "pendulum": ("58", "59", "59.R2"),
           "soft_duffing": ("63", "64", "64.R3")}
#: how the paper's angles in (54), (59), (64) are read.  (54): theta_1 = 0 of Eq. (17) would
#: make R_1 = 0 cosh(oo); the orbit (52) is that of theta_3, so theta_1 -> theta_3.  (59): the
#: pendulum stands for regions I-III, where theta_3 of Eq. (17) does not exist; read as the
#: saddle angle theta_1 = pi named below Eq. (55).  (64): theta_1 = +-pi, as the text says.
PRINTED_READING = {"54": {theta_1: "theta_3"}, "59": {theta_3: sp.pi}, "64": {theta_1: sp.pi}}


# -- the Fourier transforms by residues ------------------------------------------------------------
@lru_cache(maxsize=None)
def fourier_lemmas() -> dict[str, sp.Expr]:
    """L_f(a) = int_R f(u) {cos, sin}(a u) du for f = sech, sech^2 (cos) and sech tanh (sin).

    Residue theorem on the rectangle R x [0, i pi]: sech(u + i pi) = -sech u, so
    (1 + e^(-pi a)) int e^(i a u) sech u du = 2 pi i Res_{i pi/2}; sech^2 is i pi periodic, so
    (1 - e^(-pi a)) int e^(i a u) sech^2 u du = 2 pi i Res_{i pi/2} (a double pole).  By parts,
    int sech u tanh u sin(a u) du = a int sech u cos(a u) du, as d(-sech u)/du = sech u tanh u."""
    if sp.simplify(sp.diff(-sp.sech(_u), _u) - sp.sech(_u) * sp.tanh(_u)) != 0:
        raise AssertionError("d(-sech)/du != sech tanh")
    pole = sp.I * sp.pi / 2
    res1 = sp.residue(sp.exp(sp.I * _a * _u) / sp.cosh(_u), _u, pole)
    res2 = sp.residue(sp.exp(sp.I * _a * _u) / sp.cosh(_u) ** 2, _u, pole)
    sech = sp.simplify((2 * sp.pi * sp.I * res1 / (1 + sp.exp(-sp.pi * _a))).rewrite(sp.cosh))
    sech2 = sp.simplify(2 * sp.pi * sp.I * res2 / (1 - sp.exp(-sp.pi * _a)))
    return {"sech": sech, "sech^2": sech2, "sech tanh": _a * sech}


_PROFILES = {"sech tanh": sp.sech(_u) * sp.tanh(_u), "sech": sp.sech(_u),
             "sech^2": sp.sech(_u) ** 2}


@dataclass(frozen=True)
class ClosedForm:
    """The corrected Melnikov quantities of one approximation (sympy, in its coefficients):
    |omega_s| = scale * profile(rate T); J = int omega_s^2 dT; F(Omega_0); melnikov: M(T_0) of
    the branch with the upper sign; ratio R = M0/xi_0 at threshold."""

    key: str
    profile: str
    scale: sp.Expr
    rate: sp.Expr
    J: sp.Expr
    F: sp.Expr
    melnikov: sp.Expr
    ratio: sp.Expr


def _profile(ap: Approximation):
    """(name, c) with |omega_s(T)| = c f(lambda T) for T > 0."""
    lam = ap.rate
    q = ap.speed.subs(T, _u / lam)
    for name, f in _PROFILES.items():
        c = sp.simplify(sp.simplify(q / f).rewrite(sp.exp))
        if not c.has(_u):
            return name, sp.simplify(-c if c.could_extract_minus_sign() else c)
    raise AssertionError(f"{ap.key}: omega_s = {ap.speed} is not c f(lambda T), f in "
                         f"{list(_PROFILES)}")


@lru_cache(maxsize=None)
def closed_form(key: str) -> ClosedForm:
    """The corrected Melnikov function and threshold of approximation `key`, derived."""
    ap = approximation(key)
    name, c = _profile(ap)
    lam = ap.rate
    x = sp.Symbol("x", real=True)
    # int f(u)^2 du with x = tanh u (du = dx/(1 - x^2), sech^2 = 1 - x^2)
    f2 = sp.expand(_PROFILES[name] ** 2).subs({sp.sech(_u) ** 2: 1 - x**2, sp.tanh(_u): x})
    f2 = f2.subs(sp.sech(_u), sp.sqrt(1 - x**2))
    Jf = sp.integrate(sp.cancel(f2 / (1 - x**2)), (x, -1, 1))
    J = sp.simplify(c**2 / lam * Jf)
    F = sp.simplify(c / lam * fourier_lemmas()[name].subs(_a, Omega / lam))
    trig = sp.cos if ap.orbit == "homoclinic" else sp.sin
    damp = ap.damping.subs({xi0: 1, xi: 1}) / 2          # C = 2 xi_0 (xi in (60))
    xi_sym = xi if key == "soft_duffing" else xi0
    mel = -2 * xi_sym * damp * J + M0 * F * trig(Omega * T0)
    return ClosedForm(key, name, c, lam, J, F, mel, sp.simplify(2 * J / F))


def corrected_ratio(key: str, values: dict, Omega_value) -> float:
    """R = M0/xi_0 at threshold, corrected closed form, at coefficients `values`."""
    return float(closed_form(key).ratio.subs(values).subs(Omega, Omega_value))


# -- as printed ------------------------------------------------------------------------------------
def printed_reading(number: str, values: dict) -> dict:
    """The substitutions that evaluate the printed Eq. `number` (PRINTED_READING) at the
    approximation's coefficients `values`."""
    out = {}
    for sym, rule in PRINTED_READING[number].items():
        out[sym] = values[theta_3] if rule == "theta_3" else rule
    return out


def printed_ratio(key: str, values: dict, Omega_value) -> float:
    """M0/xi_0 at threshold as printed: R_1, R_2, R_3 of Eqs. (54), (59), (64) over xi_0."""
    _, number, part = PRINTED[key]
    R = printed.part(part).expr.rhs
    xi_sym = xi0
    R = (R / xi_sym).subs(printed_reading(number, values))
    return float(R.subs({s: v for s, v in values.items() if s in R.free_symbols})
                 .subs(Omega, Omega_value))


def printed_melnikov(key: str, values: dict, sign: str = "plus") -> sp.Expr:
    """The printed M(T_0) of Eq. (53), (58) or (63) (sign 'plus' | 'minus' of its +-), read
    as PRINTED_READING of its threshold equation says (the printed (58), (63) carry no M0)."""
    mel_no, number, _ = PRINTED[key]
    expr = printed.part(f"{mel_no}.{sign}").expr.rhs
    return expr.subs(printed_reading(number, values)).subs(
        {s: v for s, v in values.items() if s in expr.free_symbols})


# -- numeric: quadrature along the separatrix --------------------------------------------------------
@dataclass(frozen=True)
class Quadrature:
    J: object
    F: object

    @property
    def ratio(self):
        return 2 * self.J / abs(self.F)


def quadrature(key: str, values: dict, Omega_value, dps: int = 30) -> Quadrature:
    """J = int omega_s^2 dT and F = 2 int_0^oo |omega_s| {sin, cos}(Omega_0 T) dT by mpmath
    Gauss-Legendre along the closed-form separatrix of `key` (omega_s = d theta_s/dT by sympy,
    evaluated at dps digits), on [0, T_end] cut where |omega_s| < 10^-dps, in pieces of at most
    a quarter forcing period."""
    ap = approximation(key)
    speed = sp.lambdify(T, ap.speed.subs(values), "mpmath")
    trig = mpmath.sin if ap.orbit == "homoclinic" else mpmath.cos
    with mpmath.workdps(dps + 10):
        W = mpmath.mpf(Omega_value)
        lam = mpmath.mpf(sp.N(ap.rate.subs(values), dps + 10))
        T_end = (dps + 12) * mpmath.log(10) / lam
        n = int(mpmath.ceil(T_end / min(mpmath.pi / (2 * W), 1 / lam)))
        knots = mpmath.linspace(0, T_end, n + 1)
        J = 2 * mpmath.quad(lambda t: speed(t) ** 2, knots, method="gauss-legendre")
        F = 2 * mpmath.quad(lambda t: abs(speed(t)) * trig(W * t), knots, method="gauss-legendre")
    return Quadrature(J, F)


def separatrix_table(key: str, values: dict) -> HalfOrbit:
    """The separatrix of approximation `key` at coefficients `values`, tabulated from its
    energy by the same code as the full model's (`melnikov_orbit`), with c = C/xi_0 = 2."""
    ap = approximation(key)
    V = sp.lambdify(theta, ap.potential.subs(values), "mpmath")
    dV = sp.lambdify(theta, sp.diff(ap.potential, theta).subs(values), "mpmath")
    sys = System(V, dV, float(values[kappa]), lambda th: 2.0 + 0.0 * th)
    with mpmath.workdps(40):
        mid = mpmath.mpf(sp.N(ap.separatrix.subs(values).subs(T, 0), 40))
        s0 = mpmath.mpf(sp.N(ap.end_saddle.subs(values), 40))
    if ap.orbit == "homoclinic":          # from the turning point over the well theta_3
        return HalfOrbit(sys, mid, s0, True, [mpmath.mpf(float(values[theta_3]))])
    return HalfOrbit(sys, mid, s0, False, [])


# -- the derivation document ----------------------------------------------------------------------
_NAMES = {"duffing": "double-well Duffing (50)", "pendulum": "pendulum (55)",
          "soft_duffing": "single-well soft Duffing (60)"}


def derivation_markdown() -> str:
    """The Section 5.3 part of derivations.md: for each approximation the corrected separatrix,
    the residue lemmas, J, F, M(T_0) and the threshold, beside the printed threshold."""
    eq = lambda lhs, e: f"$$ {lhs} = {sp.latex(e)} $$\n"
    out = ["\n## Section 5.3: Melnikov thresholds (Eqs. 50-64)\n\n",
           "Energy balance along the separatrix $(\\theta_s, \\omega_s)$ shifted by $T_0$: "
           "$M(T_0) = \\int \\omega_s(-C\\omega_s + M_0\\sin\\Omega_0(T+T_0))\\,dT = -CJ \\pm "
           "M_0 F(\\Omega_0)\\,\\{\\cos,\\sin\\}(\\Omega_0 T_0)$ (homoclinic, heteroclinic), "
           "$J = \\int\\omega_s^2 dT$, $F = 2\\int_0^\\infty|\\omega_s|\\{\\sin,\\cos\\}"
           "(\\Omega_0 T)dT$; a simple zero needs $M_0 > \\xi_0 R$, $R = 2J/F$ ($C = 2\\xi_0$). "
           "Fourier transforms by the residue theorem ($a = \\Omega_0/\\lambda$):\n"]
    for name, expr in fourier_lemmas().items():
        f = {"sech": r"\operatorname{sech}u\cos au", "sech^2": r"\operatorname{sech}^2u\cos au",
             "sech tanh": r"\operatorname{sech}u\tanh u\sin au"}[name]
        out.append(eq(rf"\int_{{-\infty}}^{{\infty}} {f}\,du", expr))
    for key in KEYS:
        ap, cf = approximation(key), closed_form(key)
        out.append(f"\n### The {_NAMES[key]}\n\n")
        out.append(eq(r"\kappa\dot\omega", ap.force - ap.damping * sp.Symbol("omega")
                      + M0 * sp.sin(Omega * T)))
        out.append(f"{ap.orbit} separatrix (solves the ODE on the saddle's level, sympy):\n")
        out.append(eq(r"\theta_s(T)", ap.separatrix))
        out.append(eq(r"|\omega_s(T)|", cf.scale * _PROFILES[cf.profile].subs(_u, cf.rate * T)))
        out.append(eq("J", cf.J) + eq(r"F(\Omega_0)", cf.F) + eq("M(T_0)", cf.melnikov))
        _, number, part = PRINTED[key]
        out.append(f"threshold, corrected (printed Eq. ({number}): "
                   f"${sp.latex(printed.part(part).expr.rhs)}$):\n")
        out.append(eq(r"M_{0,\mathrm{crit}}", (xi if key == "soft_duffing" else xi0) * cf.ratio))
    out.append("\n### The full model (10)\n\nThe separatrices of (11) have no closed form; "
               "`dipteran.melnikov_threshold` tabulates them from $|\\omega(\\theta)| = "
               "\\sqrt{2(H_s - PEN(\\theta))/\\kappa}$ and takes $J_c = \\int c(\\theta)\\omega^2 dT$ "
               "with the model's damping $c = C/\\xi = 2(\\alpha\\beta\\sin\\theta)^2/\\Lambda^2$ and "
               "$F$ by quadrature, $R = J_c/|F|$ (`dipteran.chaos.melnikov_exact`).\n")
    return "".join(out)


__all__ = ["melnikov_threshold", "derivation_markdown", "separatrix_table", "KEYS", "ClosedForm", "closed_form", "corrected_ratio", "fourier_lemmas",
           "printed_ratio", "printed_melnikov", "quadrature", "Quadrature", "PRINTED",
           "PRINTED_READING"]
