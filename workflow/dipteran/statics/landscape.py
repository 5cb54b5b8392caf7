"""Statics of the conservative system (11): potential, moment, stiffness and equilibria.

All values come from the expressions that `model` derives from the Lagrangian.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp

from dipteran.core.numeric import evaluate, evaluate_mp, expression
from dipteran.core.params import Params
from dipteran.core.symbols import alpha, beta, theta

#: working precision (decimal digits) for equilibrium existence and classification
DPS = 60


def potential(theta, p: Params) -> np.ndarray:
    """PEN(theta), Eq. (12) derived: the potential energy over 2 k l^2."""
    return evaluate("potential", theta, p)


def moment(theta, p: Params) -> np.ndarray:
    """M_s(theta) = dPEN/dtheta, Eq. (13b) derived (the restoring moment)."""
    _refuse_cusp(theta, p, "moment")
    return evaluate("moment", theta, p)


def stiffness(theta, p: Params) -> np.ndarray:
    """K(theta) = dM_s/dtheta, Eq. (18) derived."""
    _refuse_cusp(theta, p, "stiffness")
    return evaluate("stiffness", theta, p)


def cusp_limits(p: Params) -> tuple[float, float]:
    """One-sided limits M_s(0-), M_s(0+) where alpha = beta (the spring length vanishes)."""
    if p.alpha != p.beta:
        raise ValueError(f"cusp_limits: alpha = {p.alpha} != beta = {p.beta}: M_s is smooth at 0")
    lo, hi = _cusp_limit_exprs()
    return float(lo.subs(beta, p.beta)), float(hi.subs(beta, p.beta))


@lru_cache(maxsize=None)
def _cusp_limit_exprs():
    """lim M_s(theta -> 0-+) at alpha = beta, taken by sympy from the derived moment."""
    m = expression("moment").subs(alpha, beta)
    return sp.limit(m, theta, 0, "-"), sp.limit(m, theta, 0, "+")


def _refuse_cusp(theta, p: Params, what: str):
    """alpha = beta makes the spring length vanish at theta = 0 (mod 2 pi): M_s jumps there."""
    if p.alpha == p.beta and np.any(np.isclose(np.mod(np.asarray(theta, float) + np.pi,
                                                        2 * np.pi) - np.pi, 0.0, atol=0.0)):
        raise ValueError(
            f"{what}: alpha = beta = {p.alpha} makes the spring length vanish at theta = 0, "
            f"where the moment jumps from +beta to -beta (see cusp_limits); "
            f"evaluate on either side of theta = 0")


def hamiltonian(theta, omega, p: Params) -> np.ndarray:
    """H(theta, omega) = kappa omega^2/2 + PEN(theta), Eq. (14) derived."""
    return evaluate("hamiltonian", theta, p, omega_values=omega)


@dataclass(frozen=True)
class Equilibrium:
    """One equilibrium (theta, 0) of system (11) in (-pi, pi].

    label: the paper's name of Eq. (17): theta1 = 0, theta2 = pi, theta3/theta4 = +-acos(.)
    kind: "center" or "saddle"; degenerate: the stiffness vanishes and the kind was read from
    the leading nonzero Taylor term of the moment; cusp: the spring length vanishes there
    (alpha = beta at theta = 0), the moment jumps, and stiffness is -inf.
    """

    theta: float
    stiffness: float
    kind: str
    label: str
    degenerate: bool = False
    cusp: bool = False


def equilibria(p: Params) -> list[Equilibrium]:
    """Every equilibrium in (-pi, pi], sorted by theta, with stiffness and kind."""
    with mpmath.workdps(DPS):
        found = [(mpmath.mpf(0), "theta1"), (mpmath.pi, "theta2")]
        if evaluate_mp("theta3_exists", 0, p):                 # Eq. (17), derived
            th3 = mpmath.acos(evaluate_mp("cos_theta3", 0, p))
            # the root of the squared equation must be a root of the moment itself
            if abs(evaluate_mp("moment_bracket", th3, p)) < mpmath.mpf(10) ** (-DPS // 2):
                found += [(th3, "theta3"), (-th3, "theta4")]
        out = [_classify(th, label, p) for th, label in found]
    return sorted(out, key=lambda e: e.theta)


def _classify(th, label: str, p: Params) -> Equilibrium:
    if label == "theta1" and p.alpha == p.beta:
        return Equilibrium(0.0, float("-inf"), "saddle", label, cusp=True)
    tiny = mpmath.mpf(10) ** (-DPS // 2)
    K = evaluate_mp("stiffness", th, p)
    theta_f = float(th)
    if abs(K) > tiny:
        return Equilibrium(theta_f, float(K), "center" if K > 0 else "saddle", label)
    for order in range(2, 12):
        dM = evaluate_mp(f"moment@{order}", th, p)
        if abs(dM) > tiny:
            # PEN ~ dM/(order+1)! (theta - th)^(order+1): a minimum only for an even power
            center = order % 2 == 1 and dM > 0
            return Equilibrium(theta_f, 0.0, "center" if center else "saddle", label,
                               degenerate=True)
    raise ValueError(f"equilibrium {label} at theta = {theta_f} of {p}: moment flat to order 11")
