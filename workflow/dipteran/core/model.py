"""The mechanism of Section 2 as a Lagrangian, and every expression derived from it.

Physical reading (Fig. 1(c), Table 1).  The robot is symmetric about the line OC:
two rigid wings OA and OB, hinged at O, turn by the same angle theta (OA clockwise, OB
counter-clockwise) from OC, so one coordinate describes both.  Each wing carries
  * a lumped mass m at the radius of inertia d, hanging below O at theta = 0,
  * one linear spring (stiffness k, free length l) from its joint point (A or B, |OA| = a)
    to the fixed point C (|OC| = b),
  * one linear viscous damper c parallel to that spring (acting on the spring's rate),
  * one driving moment m0 sin(omega0 t + phi).
So KE = 2 * (1/2) m d^2 thetadot^2 = (1/2) I thetadot^2 with I = 2 m d^2 (the paper's I),
PE = 2 * (1/2) k (L - l)^2 + 2 m g d (1 - cos theta), Psi = 2 * (1/2) c Ldot^2 and
Q = 2 m0 sin(omega0 t + phi), where L = sqrt(a^2 + b^2 - 2 a b cos theta) is the length of
each spring.  This is the reading under which the paper's Eqs. (2) and (4) count two springs
and two moments, I = 2 m d^2 is the inertia of both wings, and the dimensionless system (10)
follows with the paper's xi, M0, Omega0 and omega_n of Eq. (7); it fixes kappa = I/(2 m l^2)
= d^2/l^2 and gamma = m g d/(k l^2) (the audit reports where Eq. (7) prints otherwise).

Everything else here -- equations of motion, potential, moment, stiffness, Hamiltonian,
equilibria with existence conditions, bifurcation sets, Jacobian -- is derived by sympy
from these four energies, never typed in.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from dipteran.core.cache import cached
from dipteran.core.symbols import (K, lam, M0, Omega, a, alpha, b, beta, c, d, g, gamma, k, kappa,
                      l, m, m0, omega, omega0, omega_n, omega_T, phi, t, T, theta,
                      theta_T, theta_TT, xi)

# -- the Lagrangian, dimensional ------------------------------------------------------------
th = sp.Function("theta")(t)                   # theta(t), the generalized coordinate
thd = th.diff(t)
spring_length = sp.sqrt(a**2 + b**2 - 2 * a * b * sp.cos(th))   # |AC| = |BC|
N_WINGS = 2                                    # springs, dampers, masses, moments: one per wing

kinetic = N_WINGS * sp.Rational(1, 2) * m * d**2 * thd**2
potential_elastic = N_WINGS * sp.Rational(1, 2) * k * (spring_length - l) ** 2
potential_gravity = N_WINGS * m * g * d * (1 - sp.cos(th))
rayleigh = N_WINGS * sp.Rational(1, 2) * c * spring_length.diff(t) ** 2
generalized_force = N_WINGS * m0 * sp.sin(omega0 * t + phi)
lagrangian = kinetic - (potential_elastic + potential_gravity)
inertia = sp.simplify(2 * kinetic / thd**2)    # I = 2 m d^2


def euler_lagrange(L, Psi, Q, q, time):
    """d/dt dL/dqdot - dL/dq + dPsi/dqdot - Q, the residual of the Lagrange equation (5)."""
    qd = q.diff(time)
    return sp.diff(L.diff(qd), time) - L.diff(q) + Psi.diff(qd) - Q


#: dimensional equation of motion, residual form (= 0); Eq. (6) derived
eom_dimensional = sp.expand(euler_lagrange(lagrangian, rayleigh, generalized_force, th, t))

# -- nondimensionalisation (Eqs. 7-8, derived) -----------------------------------------------
#: physical parameters in terms of the dimensionless ones, with l, k, m as units
DIMENSIONLESS = {
    a: alpha * l,
    b: beta * l,
    d: sp.sqrt(kappa) * l,                     # kappa = I/(2 m l^2) = d^2/l^2
    g: gamma * k * l**2 / (m * sp.sqrt(kappa) * l),   # gamma = m g d/(k l^2)
    c: 2 * xi * sp.sqrt(m * k),                # xi = c/(2 sqrt(m k))
    m0: M0 * k * l**2,                         # M0 = m0/(k l^2)
    omega0: Omega * sp.sqrt(k / m),            # Omega0 = omega0/omega_n
}
OMEGA_N = sp.sqrt(k / m)                       # omega_n, the time unit: T = omega_n t
#: the dimensionless groups as functions of the physical parameters
GROUPS = {
    alpha: a / l, beta: b / l, kappa: inertia / (2 * m * l**2), gamma: m * g * d / (k * l**2),
    xi: c / (2 * sp.sqrt(m * k)), M0: m0 / (k * l**2), Omega: omega0 / OMEGA_N,
}
#: the factor by which the dimensional equation is divided (N_WINGS k l^2)
MOMENT_UNIT = N_WINGS * k * l**2


def _dimensionless_eom() -> sp.Expr:
    """Eq. (6) with theta(t) = Theta(omega_n t) and Eq. (7) substituted, divided by 2 k l^2.

    Returned expanded, as a residual in theta, theta_T = dtheta/dT, theta_TT and T.
    """
    expr = eom_dimensional.subs({th.diff(t, 2): OMEGA_N**2 * theta_TT,
                                 th.diff(t): OMEGA_N * theta_T})
    expr = expr.subs(th, theta).subs(DIMENSIONLESS).subs(t, T / OMEGA_N)
    expr = sp.expand(expr / MOMENT_UNIT)
    # sqrt(l^2 (...)) -> l sqrt(...): l > 0
    return sp.expand(sp.powdenest(sp.factor_terms(expr), force=True))


def _split(eom: sp.Expr):
    """Split kappa*theta_TT + C(theta)*theta_T + M(theta) - F(T) into (kappa, C, M, F)."""
    terms = sp.Add.make_args(sp.expand(eom))
    pick = lambda pred: sp.Add(*[u for u in terms if pred(u)])
    inert = sp.simplify(pick(lambda u: u.has(theta_TT)) / theta_TT)
    damp = sp.simplify(pick(lambda u: u.has(theta_T)) / theta_T)
    forcing = sp.simplify(-pick(lambda u: u.has(T)))
    moment = sp.simplify(pick(lambda u: not (u.has(theta_TT) or u.has(theta_T) or u.has(T))))
    return inert, damp, moment, forcing


@lru_cache(maxsize=None)
@cached("core/model.py", "core/symbols.py")    # once per tree, shared by jobs and tests
def derived() -> dict[str, sp.Expr]:
    """Every derived expression, keyed by name (dimensionless)."""
    inert, damping_coeff, moment_eom, forcing = _split(_dimensionless_eom())
    D = alpha**2 + beta**2 - 2 * alpha * beta * sp.cos(theta)   # (spring length / l)^2
    # the dimensionless potential energy PE/(2 k l^2), zero-free constant dropped
    V = ((potential_elastic + potential_gravity) / MOMENT_UNIT).subs(th, theta)
    pen = sp.expand(sp.powdenest(sp.factor_terms(sp.expand(V.subs(DIMENSIONLESS))), force=True))
    moment = sp.diff(pen, theta)
    if sp.simplify(moment - moment_eom) != 0:
        raise AssertionError("the restoring term of the EOM is not dPEN/dtheta")
    stiffness = sp.diff(pen, theta, 2)
    hamiltonian = sp.Rational(1, 2) * inert * omega**2 + pen
    # first-order system (10): y = (theta, omega)
    rhs_theta = omega
    rhs_omega = (-damping_coeff * omega - moment + forcing) / inert
    jac = sp.Matrix([rhs_theta, rhs_omega]).jacobian([theta, omega])
    # conservative linearisation: J = [[0, 1], [-K/kappa, 0]] at any equilibrium
    j0 = jac.subs({xi: 0, M0: 0, omega: 0})
    if sp.simplify(j0[1, 0] + stiffness / inert) != 0 or j0[1, 1] != 0:
        raise AssertionError("conservative Jacobian is not [[0, 1], [-K/kappa, 0]]")
    j_k = sp.Matrix([[0, 1], [-K / inert, 0]])
    char_poly = sp.expand((lam * sp.eye(2) - j_k).det())
    eigen = j_k.eigenvects()
    # equilibria: moment = sin(theta) * bracket(cos theta); bracket = 0 gives cos(theta_3)
    bracket = sp.simplify(sp.expand(moment / sp.sin(theta)))
    x = sp.Symbol("x", real=True)
    roots = sp.solve(sp.Eq(bracket.subs(sp.cos(theta), x), 0), x)
    if len(roots) != 1:
        raise AssertionError(f"expected one root for cos(theta_3), got {roots}")
    cos3 = sp.simplify(roots[0])
    # that root is an equilibrium only where the spring length it implies is positive (the
    # bracket was solved for sqrt(D) = L3) and cos(theta_3) is a cosine
    L = sp.Symbol("L", positive=True)
    lengths = sp.solve(bracket.subs(sp.sqrt(D), L), L)
    if len(lengths) != 1:
        raise AssertionError(f"expected one spring length at theta_3, got {lengths}")
    theta3_exists = sp.And(lengths[0] > 0, cos3 > -1, cos3 < 1)
    # K at theta_3,4, simplified where theta_3 exists (alpha beta + gamma = P > 0)
    P = sp.Symbol("P", positive=True)
    k3 = stiffness.subs(sp.sin(theta) ** 2, 1 - sp.cos(theta) ** 2).subs(sp.cos(theta), cos3)
    k3 = sp.factor(sp.simplify(k3.subs(gamma, P - alpha * beta))).subs(P, alpha * beta + gamma)
    k0 = sp.simplify(stiffness.subs(theta, 0))
    kpi = sp.simplify(stiffness.subs(theta, sp.pi))
    return {
        "inertia": inert,                       # kappa
        "damping_coefficient": damping_coeff,   # 2 xi (alpha beta sin)^2 / D
        "forcing": forcing,                     # M0 sin(Omega0 T + phi)
        "spring_length_sq": D,
        "potential": pen,                       # PEN, Eq. (12)
        "moment": moment,                       # M_s, Eq. (13b)
        "stiffness": stiffness,                 # K, Eq. (18)
        "hamiltonian": hamiltonian,             # H, Eq. (14)
        "rhs_theta": rhs_theta,                 # system (10)
        "rhs_omega": rhs_omega,
        "jacobian": jac,                        # damped and forced; (25) at xi = M0 = 0
        "jacobian_K": j_k,                      # (25): conservative, in terms of K
        "characteristic_polynomial": char_poly, # (26): det(lambda I - J)
        "eigenvalues": [ev for ev, _, _ in eigen],      # (27), (28), (30)
        "eigenvectors": [sp.simplify(vs[0] / vs[0][0]) for _, _, vs in eigen],  # (29), (31)
        "moment_bracket": bracket,              # M_s / sin(theta)
        "cos_theta3": cos3,                     # Eq. (17): theta_3,4 = +-acos(cos_theta3)
        "spring_length_theta3": lengths[0],     # sqrt(D) at theta_3,4 (Eq. 17 derived)
        "theta3_exists": theta3_exists,         # where theta_3,4 exist (Eq. 17 derived)
        "PEN1": sp.simplify(pen.subs(theta, 0)),        # Eq. (13a)
        "PEN2": sp.simplify(pen.subs(theta, sp.pi)),
        "K1": k0,                               # Eq. (21): K at theta = 0
        "K2": kpi,                              # K at theta = pi
        "K3": k3,                  # Eq. (22): K at theta_3,4
        # K is linear in gamma: each zero set solved for gamma gives an explicit surface
        "gamma_B0": _solve_gamma(stiffness),    # Eq. (19): K(theta) = 0
        "gamma_B1": _solve_gamma(k0),           # Eq. (24) B1: K(0) = 0
        "gamma_B2": _solve_gamma(kpi),          # Eq. (24) B2: K(pi) = 0
        # trace p and determinant q of the full Jacobian (26), at omega = 0 for an equilibrium
        "jacobian_trace": jac.trace(),
        "jacobian_det": jac[0, 0] * jac[1, 1] - jac[0, 1] * jac[1, 0],
    }


def _solve_gamma(expr: sp.Expr) -> sp.Expr:
    """The one gamma that makes expr vanish (expr is linear in gamma)."""
    roots = sp.solve(expr, gamma)
    if len(roots) != 1:
        raise AssertionError(f"expected one gamma root of {expr}, got {roots}")
    return roots[0]


