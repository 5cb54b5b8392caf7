"""Stable and unstable manifolds of the saddle orbit of system (10), and their separation.

The saddle equilibrium of (11) (theta = 0 for the homoclinic loops of region IV, theta = pi for
the heteroclinic connections of the saddles +-pi) becomes, under small forcing, a saddle
periodic orbit: a fixed point y* of the stroboscopic map (`forced.shooting.periodic_orbit`),
with Floquet multipliers mu_u > 1 > mu_s > 0 and eigenvectors v_u, v_s of its monodromy.  Its
unstable manifold is grown from the fundamental domain y* + s v_u, s in [s0, s0 mu_u), forward
in time; the stable one from y* + s v_s, s in [s0, s0/mu_s), backward.  Each such start point
reaches a section line L across the unperturbed separatrix once; as s sweeps the fundamental
domain, its crossing time covers exactly one forcing period.  So the crossing coordinate
x_u(tau) (x_s(tau)) as a function of the crossing phase tau in [0, 2 pi/Omega0) is the
manifold W^u (W^s) of the section map at phase tau, met on L, and

    d(tau) = x_u(tau) - x_s(tau)

is the separation of the manifolds on L: to first order in (xi, M0) a positive multiple of the
Melnikov function M(tau) (Guckenheimer & Holmes 1983, Sec. 4.5).  Damping alone gives d < 0
(W^u inside W^s); the manifolds touch where max_tau d = 0 and intersect transversally above.

Sections, both crossed where |omega| is large (so the forcing's wiggles cannot fake a crossing):
homoclinic (right loop, theta > 0): L = {theta = theta_3, omega > 0}, the top of the loop
(W^u: first rising crossing forward; W^s: first falling crossing backward, past the turning
point).  Heteroclinic (upper connection -pi -> pi, omega > 0): L = {theta = 0}.  x = omega.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from dipteran.core.params import Params
from dipteran.forced.shooting import PeriodicOrbit, periodic_orbit
from dipteran.integrate.simulate import Event, simulate
from dipteran.statics.landscape import equilibria, stiffness

ORBITS = ("homoclinic", "heteroclinic")
#: adaptive integration of the manifold points (they leave the saddle by a factor 1/s0)
RTOL, ATOL = 1e-12, 1e-14
#: longest time a manifold point may take to reach its section
T_MAX = 400.0
#: Newton tolerance |P(y*) - y*| of the saddle orbit, relative to mu_u ~ exp(lambda T): the map
#: stretches integration errors by mu_u; an error of y* along v_u (v_s) only shifts s on W^u
#: (W^s), so this floor does not move the manifolds
SADDLE_TOL = 1e-12
#: the saddle orbit is continued from M0 = M0_START (where the linearisation is accurate) in
#: steps of M0_STEP x
M0_START, M0_STEP = 2e-3, 1.25


@dataclass(frozen=True)
class Geometry:
    """Where an orbit type lives at p: the saddle angle, the section, what is measured."""

    orbit: str
    saddle: float          # theta of the saddle equilibrium of (11)
    center: float          # theta_3 (homoclinic) or 0 (heteroclinic): the first section
    shift: float           # W^u starts at the saddle shifted by this (-2 pi: from -pi)


def geometry(p: Params, orbit: str) -> Geometry:
    """The saddle and section of `orbit` at p; ValueError where that orbit does not exist."""
    if orbit not in ORBITS:
        raise ValueError(f"orbit = {orbit!r}: must be one of {ORBITS}")
    eq = {e.label: e for e in equilibria(p.replace(xi=0.0, M0=0.0))}
    if orbit == "homoclinic":
        if "theta3" not in eq or eq["theta1"].kind != "saddle":
            raise ValueError(f"orbit = 'homoclinic': needs the saddle theta = 0 and the wells "
                             f"theta_3,4 (region IV); at alpha = {p.alpha}, beta = {p.beta}, "
                             f"gamma = {p.gamma} the equilibria are "
                             f"{[(e.label, e.kind) for e in eq.values()]}")
        return Geometry(orbit, 0.0, eq["theta3"].theta, 0.0)
    if eq["theta2"].kind != "saddle":
        raise ValueError(f"orbit = 'heteroclinic': needs the saddles theta = +-pi; at alpha = "
                         f"{p.alpha}, beta = {p.beta}, gamma = {p.gamma} theta = pi is a "
                         f"{eq['theta2'].kind}")
    return Geometry(orbit, np.pi, 0.0, -2 * np.pi)


@dataclass(frozen=True)
class Separation:
    """The manifolds of one saddle orbit met on the section: crossing phases tau and
    coordinates x of W^u and W^s (sorted by phase), the saddle orbit, and d on a fine grid."""

    saddle: PeriodicOrbit
    tau_u: np.ndarray
    x_u: np.ndarray
    tau_s: np.ndarray
    x_s: np.ndarray
    tau: np.ndarray
    d: np.ndarray

    @property
    def max_d(self) -> float:
        return float(self.d.max())


def _linear_guess(p: Params, geo: Geometry):
    """The saddle orbit at T = 0 of the linearisation kappa theta'' + K theta = M0 sin(Omega T
    + phi) about the saddle (K < 0): theta = M0 sin(Omega T + phi)/(K - kappa Omega^2)."""
    K = float(stiffness(geo.saddle, p))
    amp = p.M0 / (K - p.kappa * p.Omega**2)
    return geo.saddle + amp * np.sin(p.phi), amp * p.Omega * np.cos(p.phi)


def _shoot(p: Params, geo: Geometry, guess) -> PeriodicOrbit:
    lam = np.sqrt(-float(stiffness(geo.saddle, p)) / p.kappa)
    tol = float(min(1e-4, max(1e-10, SADDLE_TOL * np.exp(lam * 2 * np.pi / p.Omega))))
    return periodic_orbit(p, guess, tol=tol)


def saddle_orbit(p: Params, geo: Geometry) -> PeriodicOrbit:
    """The saddle orbit at p, continued in M0 from M0_START (linear guess) in steps of M0_STEP,
    each start the last orbit's offset from the saddle scaled with M0."""
    base = np.array([geo.saddle, 0.0])
    m = min(p.M0, M0_START)
    orb = _shoot(p.replace(M0=m), geo, _linear_guess(p.replace(M0=m), geo))
    while m < p.M0:
        m_next = min(p.M0, m * M0_STEP)
        orb = _shoot(p.replace(M0=m_next), geo, base + (orb.y0 - base) * (m_next / m))
        m = m_next
    return orb


def _eigen(orb: PeriodicOrbit):
    """(mu_u, v_u, mu_s, v_s) of the saddle orbit's monodromy, eigenvectors with theta > 0."""
    mu, V = np.linalg.eig(orb.monodromy)
    if np.iscomplexobj(mu) and np.any(np.abs(mu.imag) > 0):
        raise RuntimeError(f"saddle orbit: complex multipliers {mu}: not a saddle")
    mu, V = mu.real, V.real
    iu, is_ = int(np.argmax(np.abs(mu))), int(np.argmin(np.abs(mu)))
    if not (abs(mu[iu]) > 1 > abs(mu[is_])) or mu[iu] < 0 or mu[is_] < 0:
        raise RuntimeError(f"saddle orbit: multipliers {mu}: need mu_u > 1 > mu_s > 0")
    vu, vs = V[:, iu] * np.sign(V[0, iu]), V[:, is_] * np.sign(V[0, is_])
    return mu[iu], vu, mu[is_], vs


def _cross(q: Params, y, t0, geo: Geometry, forward: bool):
    """(crossing time, omega) of the orbit from (t0, y) on the section L."""
    t_end = t0 + (1.0 if forward else -1.0) * T_MAX
    # theta rises through the section forward in time (on W^u) and so falls in the order of
    # a backward integration (on W^s)
    direction = 1 if forward else -1
    tr = simulate(q, y, t_end, t_eval=[t_end], rtol=RTOL, atol=ATOL, t0=t0,
                  events=[Event("theta", geo.center, direction=direction, terminal=1)])
    hit = tr.events[0]
    if len(hit.t) == 0:
        raise RuntimeError(f"manifold point never reached the {geo.orbit} section")
    return hit.t[0], hit.y[0][1]


def _branch(q, y_start, v, mu, geo, forward, s0, points):
    """Crossing phases and coordinates of manifold points of one fundamental domain: `points`
    geometric in s, refined (log-s midpoints) until no two neighbours are more than 1.5
    T/points apart in phase, at most 4 * points in all."""
    T = 2 * np.pi / q.Omega
    u = list(np.arange(points + 1) / points)        # s = s0 mu^u; u = 1 is u = 0's image
    hits = {}

    def at(ui):
        if ui not in hits:
            t_c, x = _cross(q, y_start + s0 * mu**ui * v, 0.0, geo, forward)
            hits[ui] = (t_c, x)
        return hits[ui]

    while True:
        tc = np.array([at(ui)[0] for ui in u])
        gaps = np.abs(np.diff(tc))                   # crossing times fall by T over the domain
        wide = np.nonzero(gaps > 1.5 * T / points)[0]
        finer = sorted(set(u) | {0.5 * (u[i] + u[i + 1]) for i in wide})
        if len(wide) == 0 or len(u) > 4 * points or len(finer) == len(u):
            break
        u = finer
    if gaps.max() > 0.25 * T:
        raise RuntimeError(f"{geo.orbit} manifold: crossing phases do not cover the period "
                           f"(largest gap {gaps.max() / T:.2f} T)")
    tau = np.mod(tc[:-1], T)
    x = np.array([at(ui)[1] for ui in u[:-1]])
    tau, first = np.unique(tau, return_index=True)     # sorted; a repeated phase once
    return tau, x[first]


def _periodic_spline(tau, x, T):
    return CubicSpline(np.concatenate([tau, [tau[0] + T]]), np.concatenate([x, [x[0]]]),
                       bc_type="periodic")


def separation(p: Params, orbit: str = "homoclinic", s0: float = 1e-7, points: int = 64,
               fine: int = 4096, guess=None) -> Separation:
    """The manifolds of the saddle orbit at p (its M0, Omega, xi) on the section of `orbit`,
    and d(tau) = x_u - x_s on `fine` phases (periodic cubic splines through each).
    guess: the saddle orbit's (theta, omega) at T = 0 (default: from the linearisation)."""
    geo = geometry(p, orbit)
    if p.M0 <= 0:
        raise ValueError(f"p.M0 = {p.M0}: must be > 0 (the saddle orbit needs forcing)")
    orb = saddle_orbit(p, geo) if guess is None else _shoot(p, geo, guess)
    mu_u, vu, mu_s, vs = _eigen(orb)
    T = orb.period
    start_u = orb.y0 + np.array([geo.shift, 0.0])
    if orbit == "heteroclinic":
        vs = -vs                                  # arrive at +pi from the left (theta < pi)
    tu, xu = _branch(p, start_u, vu, mu_u, geo, True, s0, points)
    ts, xs = _branch(p, orb.y0, vs, 1.0 / mu_s, geo, False, s0, points)
    tau = np.linspace(0.0, T, fine, endpoint=False)
    d = _periodic_spline(tu, xu, T)(tau) - _periodic_spline(ts, xs, T)(tau)
    return Separation(orb, tu, xu, ts, xs, tau, d)
