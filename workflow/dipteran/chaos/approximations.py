"""The three approximations of Section 5.3 as systems of their own, written once in sympy.

Each is  kappa theta'' + C theta' + V'(theta) = M0 sin(Omega_0 T)  with constant damping
C = 2 xi_0 (xi in (60)) and a potential V integrated from the printed right-hand side:

  * "duffing", Eq. (50):  kappa omega' = -2 xi_0 omega - k_3 theta (theta - theta_3)(theta - theta_4)
    + M0 sin(Omega_0 T), theta_4 = -theta_3 (the model's symmetry).  The paper prints k_3 = 1;
    k_3 is kept as a symbol so that a well of (10) can be fitted (k_3 = -K(0)/theta_3^2 keeps
    the wells at +-theta_3 and the saddle stiffness K(0); `coefficients(..., fit=True)`).
  * "pendulum", Eq. (55):  kappa omega' = -2 xi_0 omega - K_1 sin(theta - theta_c) + M0 sin(...).
    As printed theta_c = 0 and K_1 = K(theta_1) with theta_1 = pi; corrected: theta_c is the
    model's center (0 in regions II, III; pi in I) and K_1 = K(theta_c) > 0 (dipteran.audit.free).
  * "soft_duffing", Eq. (60):  kappa omega' = -2 xi omega - K theta (theta - pi)(theta + pi) + ...
    with K = -K(0)/pi^2 < 0 (center 0 with the model's stiffness, saddles +-pi; the paper leaves
    K open).

The numeric coefficients at a model point come from `dipteran.free.elliptic` (the same choices
as Figs. 16, 18, 20).  `separatrix` is the closed-form orbit of the unperturbed system
through its saddle(s), derived here as the Jacobi limit m -> 1 of `free.elliptic` and checked
by sympy (`separatrix_residual`: zero ODE residual and the saddle's energy); the printed
orbits (52), (57), (62) and Hamiltonians (51), (56), (61) are kept beside them for the audit.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from dipteran.core import printed
from dipteran.core.params import Params
from dipteran.core.symbols import (K, M0, Omega, T, kappa, omega, theta, theta_3, theta_4, xi,
                                   xi0)
from dipteran.free import elliptic
from dipteran.statics.landscape import equilibria

K_1 = printed.K_1
k_3 = sp.Symbol("k_3", positive=True)            # cubic coefficient of (50); printed: 1
theta_c = sp.Symbol("theta_c", real=True)        # the pendulum's center
KEYS = ("duffing", "pendulum", "soft_duffing")
EQUATION = {"duffing": "50", "pendulum": "55", "soft_duffing": "60"}
#: the Melnikov orbit each approximation stands for in the full model (10)
ORBIT = {"duffing": "homoclinic", "pendulum": "heteroclinic", "soft_duffing": "heteroclinic"}


@dataclass(frozen=True)
class Approximation:
    """One approximation: kappa omega' = force - C omega + M0 sin(Omega_0 T), V' = -force.

    saddle: the angle the separatrix leaves (T -> -oo) and ends at (T -> +oo: end_saddle);
    separatrix: theta_s(T) with T = 0 at its symmetric point (the turning point of a homoclinic
    loop, the midpoint of a heteroclinic connection); rate: the saddle's exponent lambda."""

    key: str
    equation: str
    orbit: str
    force: sp.Expr
    potential: sp.Expr
    damping: sp.Expr
    saddle: sp.Expr
    end_saddle: sp.Expr
    separatrix: sp.Expr
    rate: sp.Expr
    hamiltonian: sp.Expr
    printed_hamiltonian: sp.Expr
    printed_separatrix: sp.Expr
    symbols: tuple[sp.Symbol, ...]

    @property
    def speed(self) -> sp.Expr:
        """omega_s(T) = d theta_s/dT."""
        return sp.diff(self.separatrix, T)

    def first_order(self) -> tuple[sp.Expr, sp.Expr]:
        """(theta', omega') of the damped, forced system (for kernels and Lyapunov code)."""
        forcing = M0 * sp.sin(Omega * T)
        return omega, (self.force - self.damping * omega + forcing) / kappa


def _printed_force(number: str) -> sp.Expr:
    """kappa omega' of the printed approximation without damping and forcing."""
    rhs = printed.part(f"{number}.omega").expr.rhs
    return sp.expand(rhs.subs({M0: 0, xi0: 0, xi: 0}))


def _potential(force: sp.Expr, origin) -> sp.Expr:
    """V(theta) = -int_origin^theta force (the constant is irrelevant)."""
    u = sp.Dummy("u")
    return sp.simplify(-sp.integrate(force.subs(theta, u), (u, origin, theta)))


@lru_cache(maxsize=None)
def approximation(key: str) -> Approximation:
    """The approximation `key` ('duffing', 'pendulum', 'soft_duffing'), corrected where the
    audit of (50)-(62) finds the printed orbits and Hamiltonians wrong."""
    if key not in KEYS:
        raise ValueError(f"approximation: key = {key!r}: must be one of {list(KEYS)}")
    if key == "duffing":
        force = sp.expand(k_3 * _printed_force("50").subs(theta_4, -theta_3))
        lam = theta_3 * sp.sqrt(k_3 / kappa)
        sep = sp.sqrt(2) * theta_3 * sp.sech(lam * T)           # elliptic 'sech', m = 1
        saddle = end = sp.Integer(0)
        syms = (theta_3, k_3, kappa)
        printed_H, printed_sep = printed.part("51").expr.rhs, printed.part("52.theta").expr.rhs
    elif key == "pendulum":
        force = _printed_force("55").subs(theta, theta - theta_c)
        lam = sp.sqrt(K_1 / kappa)
        sep = theta_c + 2 * sp.atan(sp.sinh(lam * T))           # elliptic 'gd'
        saddle, end = theta_c - sp.pi, theta_c + sp.pi
        syms = (K_1, theta_c, kappa)
        printed_H, printed_sep = (printed.part("56").expr.rhs,
                                  printed.part("57.theta.plus").expr.rhs)
    else:
        force = _printed_force("60")
        lam = sp.pi * sp.sqrt(-K / (2 * kappa))
        sep = sp.pi * sp.tanh(lam * T)                          # elliptic 'tanh'
        saddle, end = -sp.pi, sp.pi
        syms = (K, kappa)
        printed_H, printed_sep = (printed.part("61").expr.rhs,
                                  printed.part("62.theta.plus").expr.rhs)
    V = _potential(force, saddle)
    damping = 2 * (xi if key == "soft_duffing" else xi0)
    return Approximation(key, EQUATION[key], ORBIT[key], force, V, damping, saddle, end, sep,
                         lam, kappa * omega**2 / 2 + V, printed_H, printed_sep, syms)


def separatrix_residual(ap: Approximation) -> tuple[sp.Expr, sp.Expr]:
    """(kappa theta_s'' - force(theta_s), H(theta_s, omega_s) - V(saddle)) simplified by sympy:
    both are 0 for the corrected separatrix (checked in the tests), with the coefficient signs
    that make the orbit exist (K_1 > 0, K < 0)."""
    pos = {K: -sp.Symbol("Kneg", positive=True), K_1: sp.Symbol("K1pos", positive=True)}
    sep, force, H = (e.subs(pos) for e in (ap.separatrix, ap.force, ap.hamiltonian))
    ode = kappa * sp.diff(sep, T, 2) - force.subs(theta, sep)
    energy = H.subs({omega: sp.diff(sep, T), theta: sep}) - ap.potential.subs(pos).subs(
        theta, ap.saddle.subs(pos))
    u, z = sp.Dummy("u", real=True), sp.Dummy("z", positive=True)
    lam = ap.rate.subs(pos)

    def simp(e):       # in u = lambda T, then z = exp(u): a rational function of z
        e = sp.expand_trig(e.subs(T, u / lam))
        return sp.simplify(sp.cancel(sp.expand(e.rewrite(sp.exp).subs(sp.exp(u), z))))

    return simp(ode), simp(energy)


def coefficients(key: str, p: Params, variant: str = "corrected", fit: bool = False) -> dict:
    """The coefficients of approximation `key` at the model point p (plus kappa).

    corrected: theta_3 of the model and k_3 = 1 as printed (fit=True: k_3 = -K(0)/theta_3^2,
    the cubic fit of the well); the pendulum centred on the model's center with K_1 = K(theta_c);
    the soft Duffing with K = -K(0)/pi^2.  printed: the pendulum's K_1 = K(pi), theta_c = 0
    (below Eq. (55)); the others as corrected (the paper gives no other reading)."""
    if variant not in ("printed", "corrected"):
        raise ValueError(f"coefficients: variant = {variant!r}: must be 'printed' or 'corrected'")
    if key == "duffing":
        duff = elliptic.double_well_duffing(p)
        th3 = float(sp.sqrt(duff.a))
        k3 = 1.0
        if fit:
            K0 = next(e.stiffness for e in equilibria(p) if e.label == "theta1")
            k3 = -K0 / th3**2
        return {theta_3: th3, k_3: k3, kappa: p.kappa}
    if key == "pendulum":
        if variant == "printed":
            Kpi = next(e.stiffness for e in equilibria(p) if e.label == "theta2")
            return {K_1: Kpi, theta_c: 0.0, kappa: p.kappa}
        pend = elliptic.pendulum(p)
        return {K_1: pend.K1, theta_c: pend.center, kappa: p.kappa}
    if key == "soft_duffing":
        return {K: elliptic.soft_duffing(p).b, kappa: p.kappa}
    raise ValueError(f"coefficients: key = {key!r}: must be one of {list(KEYS)}")
