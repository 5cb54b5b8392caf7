"""Audit evidence of the chaos thresholds, Eqs. (53), (54), (58), (59), (63), (64).

Each threshold part R_i is compared symbolically with the corrected closed form of
`dipteran.chaos.melnikov` (derived by residues from the separatrix of the approximation), and
numerically with the mpmath quadrature of the Melnikov integral along that separatrix at test
points; each Melnikov function M(T_0) (which carries T_0, outside the engine's DOMAIN) by the
quadrature alone.  The paper's undefined angles are read as `melnikov.PRINTED_READING` says;
the printed M(T_0) uses sin(Omega_0 T_0): the derived one is written with the same phase
(T_0 shifted by a quarter period for the homoclinic orbit, whose omega is odd in T)."""
from __future__ import annotations

import math

import sympy as sp

from dipteran.audit.engine import Audited, Numeric, Symbolic
from dipteran.chaos import approximations as A
from dipteran.chaos import melnikov as M
from dipteran.core import printed
from dipteran.core.symbols import K, M0, Omega, T0, kappa, theta_1, theta_3, xi, xi0

#: test points of the Melnikov functions: (coefficients, xi_0, M0, Omega_0, T_0); the printed
#: (58), (63) carry no coefficient: their orbits (57), (62) are those of K_1 = kappa = 1 and
#: K = -kappa = -1 (the only setting in which the printed Hamiltonians (56), (61) hold)
POINTS = {
    "duffing": [({theta_3: 0.7227, A.k_3: 1.0, kappa: 1.0}, 0.1, 0.3, 0.5, 0.3),
                ({theta_3: 1.0, A.k_3: 1.0, kappa: 1.0}, 0.2, 0.5, 1.2, 1.1)],
    "pendulum": [({A.K_1: 1.0, A.theta_c: 0.0, kappa: 1.0}, 0.1, 0.3, 0.5, 0.3),
                 ({A.K_1: 1.0, A.theta_c: 0.0, kappa: 1.0}, 0.2, 0.5, 1.2, 1.1)],
    "soft_duffing": [({K: -1.0, kappa: 1.0}, 0.1, 0.3, 0.5, 0.3),
                     ({K: -1.0, kappa: 1.0}, 0.2, 0.5, 1.2, 1.1)],
}
#: the damping symbol of each approximation, and the printed one (the paper writes xi_0 in
#: all six equations, xi in (60))
XI = {"duffing": xi0, "pendulum": xi0, "soft_duffing": xi}


def _where(key, vals, z, m0, w, t0) -> str:
    coef = ", ".join(f"{k} = {float(v):g}" for k, v in vals.items())
    return f"{key} ({coef}), xi_0 = {z:g}, M0 = {m0:g}, Omega_0 = {w:g}, T_0 = {t0:g}"


def _melnikov_rows(key: str) -> list[Audited]:
    number = M.PRINTED[key][0]
    cf = M.closed_form(key)
    rows = []
    for sign, s in (("plus", 1), ("minus", -1)):
        pr_vals, q_vals, where = [], [], []
        for vals, z, m0, w, t0 in POINTS[key]:
            pr = M.printed_melnikov(key, vals, sign).subs({xi0: z, M0: m0, Omega: w, T0: t0})
            q = M.quadrature(key, vals, w)
            pr_vals.append(float(pr))
            q_vals.append(float(-2 * z * q.J + s * m0 * q.F * math.sin(w * t0)))
            where.append(_where(key, vals, z, m0, w, t0))
        shown = cf.melnikov.subs(sp.cos(Omega * T0), sp.sin(Omega * T0))
        shown = shown.subs(xi, xi0) if s > 0 else (shown - 2 * M0 * cf.F * sp.sin(Omega * T0)
                                                   ).subs(xi, xi0)
        rows.append(Audited(f"{number}.{sign}", (Numeric(
            tuple(pr_vals), tuple(q_vals), "quadrature",
            "; ".join(where) + ": printed M(T_0) against the mpmath quadrature of "
            "int omega_s (-2 xi_0 omega_s + M0 sin(Omega_0 (T + T_0))) dT"),),
            note="derived: M(T_0) = -2 xi_0 J +- M0 F(Omega_0) sin(Omega_0 T_0), J = int omega_s^2 "
                 "dT, F by residues (dipteran.chaos.melnikov); printed " + {
                     "duffing": "damping 4 theta_1^3/3 xi_0 lacks the 2 of 2 xi_0 (2J = 8 "
                                "theta_3^3/(3 sqrt(kappa))), its forcing has a spurious 1/theta_1, "
                                "and theta_1 stands for theta_3",
                     "pendulum": "damping 4 pi^3/3 xi_0 where 2J = 16 sqrt(K_1/kappa) belongs; "
                                 "its forcing term has no M0 and tanh for sech",
                     "soft_duffing": "damping 4 theta_1^3/3 xi_0 (theta_1 = pi) where 2J = 4 sqrt2 "
                                     "pi^3 sqrt(-K/kappa)/3 belongs; its forcing term has no M0 and "
                                     "sinh for csch"}[key],
            shown=shown))
    return rows


def _threshold_rows(key: str) -> list[Audited]:
    _, number, part_name = M.PRINTED[key]
    cf = M.closed_form(key)
    fixed = {"duffing": {A.k_3: 1}, "pendulum": {}, "soft_duffing": {}}[key]
    derived = (XI[key] * cf.ratio).subs(fixed).subs(xi, xi0)
    reading = {"duffing": {theta_1: theta_3}, "pendulum": {}, "soft_duffing": {theta_1: sp.pi}}
    constraint = (lambda q: q[K] < 0) if key == "soft_duffing" else None
    rows = []
    for name in (number, part_name):
        expr = printed.part(name).expr
        pr = expr.rhs.subs(reading[key])
        pr_vals, q_vals, where = [], [], []
        for vals, z, _, w, _ in POINTS[key]:
            pr_vals.append(float(z * M.printed_ratio(key, vals, w)))
            q_vals.append(float(z * M.quadrature(key, vals, w).ratio))
            where.append(_where(key, vals, z, 0, w, 0))
        rows.append(Audited(name, (
            Symbolic(pr, derived, constraint=constraint),
            Numeric(tuple(pr_vals), tuple(q_vals), "quadrature",
                    "; ".join(where) + ": printed M0 threshold against xi_0 * 2 J/|F| by mpmath "
                    "quadrature along the separatrix")),
            note={"duffing": "theta_1 read as theta_3 (theta_1 = 0 of Eq. (17) gives 0 cosh(oo)); "
                             "the corrected threshold is twice the printed at kappa = 1 (damping "
                             "2 xi_0), and kappa enters through the time scale theta_3/sqrt(kappa)",
                  "pendulum": "theta_3 does not exist where (55) applies (regions I-III); no "
                              "theta_3 makes coth(pi Omega_0/2) the cosh(pi Omega_0 sqrt(kappa/K_1)"
                              "/2) of the corrected threshold",
                  "soft_duffing": "theta_1 = pi as the text says; printed csch where sinh belongs: "
                                  "the printed threshold falls with Omega_0, the corrected grows "
                                  "exponentially"}[key]))
    return rows


def evidence() -> list:
    """One Spec per printed part of Eqs. (53), (54), (58), (59), (63), (64)."""
    out = []
    for key in A.KEYS:
        out += _melnikov_rows(key) + _threshold_rows(key)
    return out
