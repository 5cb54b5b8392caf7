"""The first homoclinic (heteroclinic) tangency of system (10) in M0, at fixed Omega0 and xi.

g(M0) = max over the phase of the manifold separation d (`chaos.manifolds.separation`) is
negative while the unstable manifold of the saddle orbit lies inside the stable one and
crosses zero where they first touch: the tangency, above which the manifolds intersect
transversally (a horseshoe: Smale-Birkhoff).  It is located by bracketing and bisection-safe
root finding (Brent) in M0.  Where the manifolds fold before their section (strong forcing,
`chaos.manifolds.ManifoldFold`) g is undefined: a bracket end there is moved towards the
other (so too where the saddle orbit is lost, `manifolds.SaddleLost`); if the manifolds
fold before they touch, the next section of `manifolds.SECTIONS`
(nearer the departing saddle) is tried, and if all fail the folds are raised, never a value.
The tangency is a property of the manifolds, not of the section: where two sections both
work they agree to ~1e-7 (tests/chaos/test_tangency.py).
Melnikov's first-order prediction of the same point is
p.xi * R(Omega0) (`chaos.melnikov.melnikov_threshold`); the ratio tends to 1 as xi -> 0.

The error estimate is the change of the located M0 when the manifolds are resolved twice as
coarsely (half the points per fundamental domain, a start 10x farther from the saddle), plus
the bracket tolerance.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from dipteran.chaos.manifolds import (ORBITS, SECTIONS, ManifoldFold, SaddleLost, geometry,
                                      separation)
from dipteran.core.params import Params

#: relative tolerance of the root in M0
XTOL = 1e-6
#: times a bracket end where the manifolds fold is moved halfway to the other end
FOLD_RETRIES = 6
#: where g is undefined: the manifolds fold before the section, or the saddle orbit is lost
UNDEFINED = (ManifoldFold, SaddleLost)


@dataclass(frozen=True)
class Tangency:
    """M0 of the first tangency at (p.xi, Omega0), its error estimate, the bracket used, the
    number of separation evaluations and the section it was found on (a fraction of
    `chaos.manifolds.SECTIONS`)."""

    M0: float
    error: float
    orbit: str
    Omega: float
    xi: float
    bracket: tuple[float, float]
    evaluations: int
    section: float = 1.0


def _g(p, orbit, s0, points, section):
    """g(M0) = max d, the saddle orbit continued from the nearest M0 already computed."""
    calls, known = [], {}

    def g(M0):
        calls.append(M0)
        near = min(known, key=lambda m: abs(m - M0)) if known else None
        sep = separation(p.replace(M0=float(M0)), orbit, s0=s0, points=points,
                         guess=None if near is None else known[near], section=section)
        known[M0] = sep.saddle
        return sep.max_d

    return g, calls


def _valid_upper(g, lo, hi):
    """(M0, g) at hi or, where g is undefined there (UNDEFINED: strong forcing), at the first
    of hi moved FOLD_RETRIES times halfway to lo where it is defined."""
    for _ in range(FOLD_RETRIES):
        try:
            return hi, g(hi)
        except UNDEFINED:
            hi = lo + 0.5 * (hi - lo)
    try:
        return hi, g(hi)
    except UNDEFINED as why:
        raise type(why)(f"tangency: no separation for every M0 tried in ({lo:.4g}, {hi:.4g}], "
                        f"above the last M0 = {lo:.4g} where the manifolds are measured (and "
                        f"do not yet touch): no tangency on the section. {why}") from None


def _locate(p, orbit, guess, s0, points, section):
    """The root of g by growing a bracket from guess (g is nearly linear in M0).  Both ends
    must be evaluated, so an end where g is undefined is moved towards the other one."""
    g, calls = _g(p, orbit, s0, points, section)
    lo, hi = 0.8 * guess, 1.25 * guess
    while True:                                       # step down until g(lo) < 0
        try:
            g_lo = g(lo)
        except UNDEFINED:
            if lo < 1e-3 * guess:
                raise
            g_lo = np.nan
        if g_lo < 0 or lo < 1e-6 * guess:
            break
        hi, lo = lo, 0.5 * lo
    hi, g_hi = _valid_upper(g, lo, hi) if g_lo < 0 else (hi, np.nan)
    for _ in range(30):
        if g_lo < 0 < g_hi:
            break
        lo, g_lo = hi, g_hi                           # step up, continuing the saddle orbit
        hi, g_hi = _valid_upper(g, lo, 1.25 * hi)
    else:
        raise RuntimeError(f"tangency: no sign change of the manifold separation for M0 in "
                           f"[{lo:.3g}, {hi:.3g}] at Omega0 = {p.Omega}, xi = {p.xi}")
    root = brentq(g, lo, hi, xtol=XTOL * lo, rtol=4 * np.finfo(float).eps)
    return root, (lo, hi), len(calls)


def tangency(p: Params, Omega: float, orbit: str = "homoclinic", guess: float | None = None,
             points: int = 64, s0: float = 1e-7) -> Tangency:
    """The critical M0 at p.xi (and p's alpha, beta, gamma, kappa) of the first `orbit`
    ('homoclinic' | 'heteroclinic') tangency at forcing frequency Omega.

    guess: a starting M0 (default 2 xi, then the bracket grows); points, s0: resolution of
    the manifolds.  ValueError where the orbit does not exist at p or xi = 0; ManifoldFold
    (a RuntimeError) where the manifolds fold before every section before they touch;
    SaddleLost (a RuntimeError) where the saddle orbit is lost (no saddle at that forcing)
    before the manifolds touch."""
    if not isinstance(p, Params):
        raise ValueError(f"p: must be a dipteran.Params, got {type(p).__name__}")
    if orbit not in ORBITS:
        raise ValueError(f"orbit = {orbit!r}: must be one of {ORBITS}")
    if p.xi <= 0:
        raise ValueError(f"p.xi = {p.xi}: must be > 0 (without damping the manifolds "
                         f"intersect at any M0 > 0)")
    if isinstance(Omega, bool) or not isinstance(Omega, (int, float)) or not Omega > 0:
        raise ValueError(f"Omega = {Omega!r}: must be a number > 0")
    geometry(p, orbit)
    q = p.replace(Omega=float(Omega))
    guess = 2.0 * p.xi if guess is None else float(guess)
    if not guess > 0:
        raise ValueError(f"guess = {guess!r}: must be > 0")
    folds = []
    for section in SECTIONS[orbit]:                 # the next where the manifolds fold
        try:
            fine, bracket, n = _locate(q, orbit, guess, s0, points, section)
            coarse, _, n2 = _locate(q, orbit, fine, 10 * s0, points // 2, section)
        except ManifoldFold as fold:
            folds.append(f"section {section:g}: {fold}")
            continue
        error = abs(fine - coarse) + XTOL * fine
        return Tangency(float(fine), float(error), orbit, float(Omega), p.xi, bracket, n + n2,
                        section)
    raise ManifoldFold(f"tangency at Omega0 = {Omega:g}, xi = {p.xi:g}: the manifolds fold "
                       f"before every section of SECTIONS['{orbit}'] = {SECTIONS[orbit]}: "
                       + " | ".join(folds))
