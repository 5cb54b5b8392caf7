"""The exact first-order Melnikov threshold of the full model (10), on its own separatrices.

System (10) is kappa theta'' + xi c(theta) theta' + PEN'(theta) = M0 sin(Omega_0 T + phi) with
the geometric damping c(theta) = C(theta)/xi = 2 (alpha beta sin theta)^2 / Lambda^2
(`model.derived()["damping_coefficient"]`), which vanishes at the saddles 0 and pi.  Its
separatrices are known only numerically; `melnikov_orbit.HalfOrbit` tabulates them from the
energy.  The Melnikov function of a separatrix (T_0 the phase shift, phi absorbed in it) is

    M(T_0) = -xi J_c +- M0 F(Omega_0) {cos, sin}(Omega_0 T_0),   J_c = int c omega^2 dT,

so a transverse intersection of the manifolds needs M0 > xi R(Omega_0), R = J_c/|F|: at small
xi the critical forcing is M0_crit = p.xi * R + O(xi^2) (first order in (xi, M0)).  F may change
sign with Omega_0; there R = oo (the first-order term vanishes).

Orbits (the structure of `bifurcation.regions`):
  * "homoclinic": region IV only, the loop of the lower of the saddles 0, pi around the well
    theta_3 (the paper's case: saddle 0, when PEN(0) < PEN(pi)); it turns before the other saddle.
  * "heteroclinic": the connection between consecutive copies of the highest saddle across a
    well: theta = -pi -> pi around the center 0 (regions II, III), 0 -> 2 pi around the center
    pi (region I), and the outer separatrix of region IV over the lower saddle.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np

from dipteran.bifurcation.regions import region
from dipteran.chaos.melnikov_orbit import DPS, HalfOrbit, System
from dipteran.core.numeric import evaluate, evaluate_mp, mpmath_fn
from dipteran.core.params import Params

ORBITS = ("homoclinic", "heteroclinic")
ROUTES = ("theta", "time")
#: trig(Omega T) of F: the homoclinic omega is odd in T, the heteroclinic omega even
TRIG = {"homoclinic": "sin", "heteroclinic": "cos"}


@dataclass(frozen=True)
class Separatrix:
    """The separatrix `orbit` of p: its saddle, symmetric point and table (`half`)."""

    orbit: str
    saddle: float
    theta_a: float
    energy: float
    region: str
    half: HalfOrbit


def _system(p: Params) -> System:
    vals = [mpmath.mpf(v) for v in p.values()]
    pen, mom = mpmath_fn("potential"), mpmath_fn("moment")
    q = p.replace(xi=1.0, M0=0.0)
    return System(lambda th: pen(th, 0, 0, *vals), lambda th: mom(th, 0, 0, *vals), p.kappa,
                  lambda th: evaluate("damping_coefficient", th, q))


def separatrix(p: Params, orbit: str = "homoclinic") -> Separatrix:
    """The separatrix `orbit` of the conservative system (11) at p, tabulated (cached: xi, M0,
    Omega, phi of p do not enter).  ValueError naming the orbit and the region where it does
    not exist."""
    if orbit not in ORBITS:
        raise ValueError(f"melnikov: orbit = {orbit!r}: must be one of {list(ORBITS)}")
    return _separatrix(p.alpha, p.beta, p.gamma, p.kappa, orbit)


@lru_cache(maxsize=64)
def _separatrix(alpha, beta, gamma, kappa, orbit) -> Separatrix:
    p = Params(alpha, beta, gamma, kappa)
    reg = region(p)
    where = (f"at alpha = {alpha:g}, beta = {beta:g}, gamma = {gamma:g} (region {reg.label}: "
             f"centers {list(reg.centers)}, saddles {list(reg.saddles)})")
    if reg.label in ("B1", "B2"):
        raise ValueError(f"melnikov: no hyperbolic saddle for the {orbit} orbit {where}: the "
                         f"pitchfork's equilibrium is degenerate")
    sys = _system(p)
    with mpmath.workdps(DPS):
        V0, Vpi = sys.V(mpmath.mpf(0)), sys.V(mpmath.pi)
        th3 = mpmath.acos(evaluate_mp("cos_theta3", 0, p)) if reg.label == "IV" else None
        if reg.label == "IV" and V0 == Vpi:
            raise ValueError(f"melnikov: PEN(0) = PEN(pi) {where}: the saddles are joined "
                             f"directly (a heteroclinic cycle); no {orbit} orbit of one saddle")
        if orbit == "homoclinic":
            if reg.label != "IV":
                raise ValueError(f"melnikov: orbit = 'homoclinic' does not exist {where}: a "
                                 f"single well has only the heteroclinic connection of its "
                                 f"saddle(s); use orbit = 'heteroclinic'")
            low, high = (mpmath.mpf(0), mpmath.pi) if V0 < Vpi else (mpmath.pi, mpmath.mpf(0))
            # (mpmath.pi stays exact at every precision)
            turn = _turning(sys, min(V0, Vpi), th3, +high)
            theta_s, theta_a, breaks, turning = low, turn, [th3], True
        else:
            if reg.label == "I" or (reg.label == "IV" and V0 > Vpi):
                theta_s, theta_a = mpmath.mpf(0), mpmath.pi
            else:
                theta_s, theta_a = mpmath.pi, mpmath.mpf(0)
            breaks, turning = ([th3] if th3 is not None else []), False
        if theta_s is not mpmath.pi and p.alpha == p.beta:
            raise ValueError(f"melnikov: the {orbit} orbit {where} ends at the cusp theta = 0 "
                             f"(alpha = beta: the spring length vanishes; not a smooth saddle)")
        half = HalfOrbit(sys, theta_a, theta_s, turning, breaks)
        return Separatrix(orbit, float(+theta_s), float(half.theta_a), float(half.H), reg.label,
                          half)


def _turning(sys: System, H, lo, hi):
    """The root of V = H between the well lo (V < H) and the saddle hi (V > H), bisected and
    polished (V is monotone there)."""
    a, b = (lo, hi) if lo < hi else (hi, lo)
    f = lambda th: sys.V(th) - H
    return mpmath.findroot(f, (a, b), solver="illinois", tol=mpmath.mpf(10) ** (-DPS + 4))


@dataclass(frozen=True)
class Melnikov:
    """J_c = int c omega^2 dT, the signed forcing integral F(Omega) and R = J_c/|F| (arrays
    over Omega)."""

    Omega: np.ndarray
    J: float
    F: np.ndarray

    @property
    def ratio(self) -> np.ndarray:
        with np.errstate(divide="ignore"):
            return self.J / np.abs(self.F)


def melnikov(p: Params, Omega, orbit: str = "homoclinic", route: str = "theta") -> Melnikov:
    """The Melnikov integrals of separatrix `orbit` at p for each Omega (route 'theta': over
    the tabulated orbit in theta; 'time': over T with the table inverted)."""
    if route not in ROUTES:
        raise ValueError(f"melnikov: route = {route!r}: must be one of {list(ROUTES)}")
    Om = np.atleast_1d(np.asarray(Omega, dtype=float))
    if not np.all(np.isfinite(Om)) or np.any(Om <= 0):
        raise ValueError(f"melnikov: Omega = {Omega!r}: must be finite and > 0")
    sep = separatrix(p, orbit)
    return Melnikov(Om, sep.half.damping(route), sep.half.forcing(Om, TRIG[orbit], route))


def melnikov_threshold(p: Params, Omega: float, orbit: str = "homoclinic") -> float:
    """R(Omega) = M0_crit/xi, the first-order Melnikov threshold ratio of the full model (10)
    on its separatrix `orbit` ('homoclinic' | 'heteroclinic') at p: chaos (a transverse
    homoclinic/heteroclinic tangle) needs M0 > p.xi * R at small xi.  inf where the forcing
    integral vanishes; ValueError where the orbit does not exist at p."""
    return float(melnikov(p, float(Omega), orbit).ratio[0])
