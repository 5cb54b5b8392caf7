"""Linear stability of the equilibria of system (10) without forcing, Eqs. (25)-(31), Fig. 11.

The Jacobian is the derived one of the damped system (model "jacobian"); at an equilibrium
(theta*, 0) its trace is p = -(damping coefficient)/kappa and its determinant q = K/kappa.
The printed Eqs. (25)-(31) are the conservative case with kappa dropped (a21 = -K).
"""
from __future__ import annotations

import cmath
from dataclasses import dataclass

import mpmath

from dipteran.core.numeric import evaluate_mp
from dipteran.core.params import Params
from dipteran.statics.landscape import DPS, Equilibrium, equilibria

KINDS = ("saddle", "center", "stable focus", "unstable focus", "stable node", "unstable node",
         "stable degenerate node", "unstable degenerate node", "non-hyperbolic (q = 0)",
         "cusp (no linearization)")


@dataclass(frozen=True)
class Linearization:
    """One equilibrium with p = tr J, q = det J, Delta = p^2 - 4 q (Eq. 27), the eigenvalues
    (p +- sqrt(Delta))/2 and the kind read from (p, q) by `classify`."""

    equilibrium: Equilibrium
    trace: float
    det: float
    discriminant: float
    eigenvalues: tuple[complex, complex]
    kind: str


def classify(p: float, q: float, disc: float | None = None) -> str:
    """The textbook kind of a singular point from trace p and determinant q (Fig. 11(a));
    disc = p^2 - 4 q unless given (e.g. computed at higher precision)."""
    if q < 0:
        return "saddle"
    if q == 0:
        return "non-hyperbolic (q = 0)"
    if p == 0:
        return "center"
    side = "stable" if p < 0 else "unstable"
    disc = p * p - 4 * q if disc is None else disc
    if disc < 0:
        return f"{side} focus"
    return f"{side} node" if disc > 0 else f"{side} degenerate node"


def linearize(p: Params) -> list[Linearization]:
    """Every equilibrium of `statics.equilibria(p)` linearised with the damped Jacobian.

    Evaluated at DPS digits (theta = 0, pi exactly; theta_3,4 from cos_theta3), and a p, q or
    Delta below 10^(-DPS/2) in size is taken as 0, so that the exact zeros (the trace at 0 and
    pi, where the spring length rate vanishes) are not lost to rounding. The cusp alpha = beta
    at theta = 0 has no Jacobian: kind "cusp (no linearization)", p = q = nan.
    """
    if p.M0 != 0:
        raise ValueError(f"linearize: M0 = {p.M0}: the forced system (10) has no equilibria; "
                         f"use M0 = 0")
    out = []
    tiny = mpmath.mpf(10) ** (-DPS // 2)
    clean = lambda v: 0.0 if abs(v) < tiny else float(v)
    for e in equilibria(p):
        if e.cusp:
            nan = float("nan")
            out.append(Linearization(e, nan, nan, nan, (complex(nan), complex(nan)),
                                     "cusp (no linearization)"))
            continue
        with mpmath.workdps(DPS):
            if e.label in ("theta1", "theta2"):
                th = mpmath.mpf(0) if e.label == "theta1" else mpmath.pi
            else:
                th = mpmath.acos(evaluate_mp("cos_theta3", 0, p)) * (1 if e.theta > 0 else -1)
            tr = evaluate_mp("jacobian_trace", th, p)
            det = evaluate_mp("jacobian_det", th, p)
            disc = tr ** 2 - 4 * det
        tr, det, disc = clean(tr), clean(det), clean(disc)
        root = cmath.sqrt(disc)
        lams = ((tr + root) / 2, (tr - root) / 2)
        out.append(Linearization(e, tr, det, disc, lams, classify(tr, det, disc)))
    return out

