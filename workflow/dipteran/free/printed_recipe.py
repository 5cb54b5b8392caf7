"""The paper's recipe (37)-(41) for the free period and frequency, evaluated exactly as
printed (`printed_recipe`), and the period from rest by event-located integration
(`ode_period`): the two routes the audit and Fig. 14 set beside the exact quadrature."""
from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from dipteran.core import printed
from dipteran.core.params import Params
from dipteran.core.symbols import H, alpha, beta, gamma, theta
from dipteran.free.conservative import DPS, orbit, travel_time
from dipteran.integrate.simulate import Event, simulate
from dipteran.statics.landscape import equilibria


def _f(x, digits=10) -> str:
    return f"{float(x):.{digits}g}"


# -- the printed recipe (37)-(41) ---------------------------------------------------------------
@lru_cache(maxsize=None)
def _printed_functions():
    """mpmath callables of the printed recipe: V of (37) (integrand = 1/sqrt(2 (H - V)), so
    V = ((sqrt(D) - 1)^2 + gamma (1 - cos theta))/2, read off the printed integrand), V', and
    cos(theta_ini), cos(theta_fin) of (38)."""
    integrand = printed.part("37").expr.rhs.function
    V = sp.simplify(H - 1 / (2 * integrand**2))
    if V.has(H):
        raise AssertionError(f"printed integrand (37) is not 1/sqrt(2 (H - V)): {V}")
    args = (theta, alpha, beta, gamma)
    cosines = [sp.cos(printed.part(n).expr.rhs) for n in ("38.ini", "38.fin")]
    return (sp.lambdify(args, V, modules="mpmath"),
            sp.lambdify(args, sp.diff(V, theta), modules="mpmath"),
            sp.lambdify((H, alpha, beta), cosines, modules="mpmath"))


class _PrintedPotential:
    """V of the printed integrand (37) at p, in the form conservative.travel_time takes
    (kappa = 1: the printed integrand has no kappa)."""

    def __init__(self, p: Params):
        self._V, self._dV, _ = _printed_functions()
        self.vals = [mpmath.mpf(v) for v in (p.alpha, p.beta, p.gamma)]
        self.kappa = mpmath.mpf(1)

    def __call__(self, th):
        return self._V(th, *self.vals)

    def moment(self, th):
        return self._dV(th, *self.vals)


def printed_recipe(p: Params, energy: float) -> dict:
    """The paper's recipe for the free vibration at energy H, as printed: theta_ini, theta_fin
    by (38); A_f by (39); T = T_fin - T_ini by (37) (the printed integrand, between the
    printed turning points) and (40); Omega = 2 pi/(T_fin - T_ini) by (41).  ValueError where
    (38) has no real turning points (the arccos argument leaves [-1, 1])."""
    with mpmath.workdps(DPS):
        E = mpmath.mpf(energy)
        args = _printed_functions()[2](E, mpmath.mpf(p.alpha), mpmath.mpf(p.beta))
        for name, arg in zip(("38.ini", "38.fin"), args):
            if not -1 <= arg <= 1:
                raise ValueError(f"printed_recipe: Eq. ({name}) has no real turning point at "
                                 f"H = {energy} for {p} (arccos argument {_f(arg)})")
        th_ini, th_fin = (mpmath.acos(a) for a in args)
        lo, hi = sorted((th_ini, th_fin))
        centers = [mpmath.mpf(e.theta) for e in equilibria(p) if lo < e.theta < hi]
        half = travel_time(_PrintedPotential(p), E, lo, hi, centers)
        return {"theta_ini": float(th_ini), "theta_fin": float(th_fin),
                "A_f": float(abs(th_fin - th_ini) / 2), "T": float(half),
                "Omega": float(2 * mpmath.pi / half)}


def ode_period(p: Params, theta0: float, guess: float | None = None) -> float:
    """The period from rest at theta0 by integration: the second zero of omega (event located
    on DOP853's dense output, rtol 1e-12); guess: an upper estimate / 1.5 of the period."""
    guess = orbit(p, theta0).period if guess is None else guess
    traj = simulate(p.replace(xi=0.0, M0=0.0), (theta0, 0.0), 1.5 * guess, rtol=1e-12,
                    atol=1e-14, events=[Event("omega", 0.0, 0, 2)])
    return float(traj.events[0].t[1])
