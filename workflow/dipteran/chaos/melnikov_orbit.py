"""A separatrix of kappa theta'' = -V'(theta), tabulated from its energy, and its Melnikov
integrals by two routes.

On the separatrix of a saddle theta_s, |omega(theta)| = sqrt(2 (H_s - V(theta))/kappa) with
H_s = V(theta_s): the orbit is known in theta without integrating in time through the saddle.
Half the orbit runs from its symmetric point theta_a (T = 0: the turning point of a homoclinic
loop, the midpoint of a heteroclinic connection) to theta_s (T -> oo).  It is cut into pieces:

  * at a turning point theta = theta_a + sigma v^2 (removes the 1/sqrt singularity of dT/dtheta),
  * plain theta between the critical points of V (breaks),
  * near the saddle theta = theta_s - sigma d_j e^(-u), u in [0, ln(d_j/D_END)]: there
    dT/du -> 1/lambda (the logarithmic divergence of T(theta) removed) and the integrands are
    smooth in u,

each cut adaptively into panels on which theta, |d theta/ds|, |omega| and dT/ds are Chebyshev
series (N first-kind points, tail below TOL), evaluated by mpmath at enough digits that
H_s - V(theta) = O(K_s d^2) keeps 30 (the only place where precision is needed).  T(s) is the
Chebyshev integral of dT/ds (t(theta) tabulated), continued across panels.

Melnikov integrals (T = 0 at the symmetric point, half-orbit values doubled):
  J_c = int c(theta) omega^2 dT = 2 int c |omega| |dtheta/ds| ds     (damping, c = C/xi)
  F(Omega) = 2 int_0^oo |omega| trig(Omega T) dT                      (trig = sin | cos)
by route "theta": over s with Gauss-Legendre per panel, F = 2 int trig(Omega T(s)) |dtheta/ds| ds;
and route "time": over T on its own Gauss-Legendre grid, with theta(T), omega(T) from the
table inverted (Newton on T(s)).  The part beyond D_END (|theta - theta_s| < 1e-17) is dropped.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Callable

import mpmath
import numpy as np
from numpy.polynomial import chebyshev as C

#: Chebyshev points per panel, relative tail of a converged panel, distance to the saddle
#: where the table stops, working digits of H_s - V at O(1) distance
N = 24
TOL = 1e-14
D_END = 1e-17
DPS = 30
_X = C.chebpts1(N)
#: digits that keep H_s - V = O(K d^2) at DPS digits down to d = D_END
HIGH = DPS + 10 + 2 * int(-np.log10(D_END))


@dataclass(frozen=True)
class System:
    """kappa theta'' + xi c(theta) theta' + V'(theta) = M0 sin(Omega T): V, dV (mpmath, at the
    current precision), kappa, c (numpy: the damping coefficient over xi)."""

    V: Callable
    dV: Callable
    kappa: float
    damping: Callable


def _cheb_rows(x, coef):
    """sum_k coef[i, k] T_k(x[i]) for each row i (Clenshaw)."""
    b1 = np.zeros_like(x)
    b2 = np.zeros_like(x)
    for k in range(coef.shape[1] - 1, 0, -1):
        b1, b2 = coef[:, k] + 2 * x * b1 - b2, b1
    return coef[:, 0] + x * b1 - b2


class HalfOrbit:
    """The half separatrix from theta_a (T = 0) to the saddle theta_s; see the module docstring.

    turning: theta_a is a turning point (omega = 0); breaks: critical points of V strictly
    between theta_a and theta_s."""

    def __init__(self, system: System, theta_a, theta_s, turning: bool, breaks=()):
        self.system = system
        self._saddle = theta_s          # an mpf, or mpmath.pi (exact at every precision)
        with mpmath.workdps(HIGH):
            self.theta_a, self.theta_s = mpmath.mpf(theta_a), +theta_s
            self.H = system.V(+theta_s)
            self.kappa = mpmath.mpf(system.kappa)
        with mpmath.workdps(DPS):
            if turning:            # polish the turning point V(theta_a) = H_s at DPS digits
                self.theta_a = mpmath.findroot(lambda th: system.V(th) - self.H, self.theta_a,
                                               df=system.dV, tol=mpmath.mpf(10) ** (4 - 2 * DPS))
        self.sigma = 1 if self.theta_s > self.theta_a else -1
        inner = sorted((mpmath.mpf(b) for b in breaks), key=lambda b: self.sigma * b)
        last = inner[-1] if inner else self.theta_a
        self.theta_j = last + (self.theta_s - last) / 2
        ends = [self.theta_a, *inner, self.theta_j]
        self.pieces = []
        for i, (a, b) in enumerate(zip(ends[:-1], ends[1:])):
            kind = "turn" if i == 0 and turning else "line"
            self.pieces.append((kind, a, b))
        self.pieces.append(("log", self.theta_j, self.theta_s))
        self._build()

    # -- parametrisation -------------------------------------------------------------------------
    def _map(self, kind, a, b, s):
        """theta(s) and |dtheta/ds| on a piece (mpmath)."""
        if kind == "turn":
            return a + self.sigma * s * s, 2 * s
        if kind == "line":
            return a + self.sigma * s, mpmath.mpf(1)
        d = abs(+self._saddle - a) * mpmath.exp(-s)
        return +self._saddle - self.sigma * d, d

    def _range(self, kind, a, b):
        length = abs(b - a)
        if kind == "turn":
            return mpmath.mpf(0), mpmath.sqrt(length)
        if kind == "line":
            return mpmath.mpf(0), length
        return mpmath.mpf(0), mpmath.log(length / D_END)

    def _values(self, kind, a, b, s_nodes):
        """[theta, |dtheta/ds|, |omega|, dT/ds] at the nodes, as floats."""
        out = np.empty((4, len(s_nodes)))
        for i, s in enumerate(s_nodes):
            with mpmath.workdps(DPS + 10):
                s = mpmath.mpf(s)
                th, g = self._map(kind, a, b, s)
                dist = abs(+self._saddle - th)
                with mpmath.workdps(DPS + 2 * max(0, int(-mpmath.log10(dist)))):
                    w = mpmath.sqrt(2 * (self.H - self.system.V(th)) / self.kappa)
                out[:, i] = [float(th), float(g), float(w), float(g / w)]
        return out

    def _build(self):
        panels = []
        for kind, a, b in self.pieces:
            s0, s1 = (float(v) for v in self._range(kind, a, b))
            first = max(1, int(np.ceil((s1 - s0) / 2.0))) if kind == "log" else 2
            stack = list(zip(np.linspace(s0, s1, first + 1)[:-1], np.linspace(s0, s1, first + 1)[1:]))
            done = []
            while stack:
                lo, hi = stack.pop()
                s_nodes = lo + (hi - lo) * (_X + 1) / 2
                vals = self._values(kind, a, b, s_nodes)
                coef = np.array([C.chebfit(_X, v, N - 1) for v in vals])
                tail = np.max(np.abs(coef[1:, -4:]), axis=1) / np.max(np.abs(coef[1:]), axis=1)
                if np.all(tail <= TOL) or hi - lo < 1e-6 * (s1 - s0):
                    done.append((lo, hi, coef, vals))
                else:
                    mid = (lo + hi) / 2
                    stack += [(mid, hi), (lo, mid)]
            panels += sorted(done, key=lambda d: d[0])
        self.panels = panels
        T0, cT, starts, stops = 0.0, [], [], []
        for lo, hi, coef, _ in panels:
            ci = C.chebint(coef[3]) * (hi - lo) / 2      # T(x) on the panel, continued
            ci[0] += T0 - C.chebval(-1.0, ci)
            starts.append(T0)
            T0 = float(C.chebval(1.0, ci))
            stops.append(T0)
            cT.append(ci)
        self._cT = np.array(cT)
        self._dcT = np.array([C.chebder(c) for c in cT])
        self.T_start, self.T_stop = np.array(starts), np.array(stops)
        self._coef = np.array([p[2] for p in panels])   # (panel, quantity, N)

    @property
    def T_end(self) -> float:
        """The time at which the table stops (|theta - theta_s| = D_END)."""
        return float(self.T_stop[-1])

    # -- damping ---------------------------------------------------------------------------------
    def damping(self, route: str = "theta", c: Callable | None = None) -> float:
        """J_c = int c(theta) omega^2 dT over the whole orbit (c = C/xi of the system unless
        another c is given)."""
        c = c or self.system.damping
        if route == "theta":
            total = 0.0
            for n, (lo, hi, _, _) in enumerate(self.panels):
                x, w = _gauss(N + 8)
                th, g, om = (C.chebval(x, self._coef[n, q]) for q in range(3))
                total += (hi - lo) / 2 * np.sum(w * c(th) * om * g)
            return 2 * total
        th, om, w = self._time_grid(None)
        return 2 * float(np.sum(w * c(th) * om**2))

    # -- forcing ---------------------------------------------------------------------------------
    def forcing(self, Omega, trig: str, route: str = "theta") -> np.ndarray:
        """F(Omega) = 2 int_0^oo |omega| trig(Omega T) dT for each Omega (trig 'sin' | 'cos')."""
        Om = np.atleast_1d(np.asarray(Omega, dtype=float))
        f = {"sin": np.sin, "cos": np.cos}[trig]
        out = np.empty(Om.shape)
        for i, W in enumerate(Om):
            if route == "theta":
                total = 0.0
                for n, (lo, hi, _, _) in enumerate(self.panels):
                    phase = W * (self.T_stop[n] - self.T_start[n])
                    x, w = _gauss(N + 8 + int(0.7 * phase))
                    T = C.chebval(x, self._cT[n])
                    g = C.chebval(x, self._coef[n, 1])
                    total += (hi - lo) / 2 * np.sum(w * g * f(W * T))
                out[i] = 2 * total
            else:
                T, om, w = self._time_grid(W, want_T=True)
                out[i] = 2 * float(np.sum(w * om * f(W * T)))
        return out

    # -- the time-domain route -------------------------------------------------------------------
    def _time_grid(self, W, want_T: bool = False):
        """Gauss-Legendre nodes in T on [0, T_end] (24 per panel; panels of at most T_end/64
        and a quarter forcing period, split at the table's panel ends) with theta(T),
        |omega(T)| from the inverted table:
        returns (theta, |omega|, weights), or (T, |omega|, weights) if want_T."""
        T_end = self.T_end
        h = min(T_end / 64, np.pi / (2 * W) if W else np.inf)
        m = int(np.ceil(T_end / h))
        x, w = _gauss(24)
        # uniform edges, plus the table's panel ends (where the orbit has fast features)
        edges = np.unique(np.concatenate([np.linspace(0.0, T_end, m + 1), self.T_start]))
        T = ((edges[:-1, None] + edges[1:, None]) / 2 + (edges[1:, None] - edges[:-1, None]) / 2
             * x[None, :]).ravel()
        wt = ((edges[1:, None] - edges[:-1, None]) / 2 * w[None, :]).ravel()
        th, om = self.at(T)
        return (T if want_T else th), om, wt

    def at(self, T):
        """theta(T) and |omega(T)| on the half orbit (0 <= T <= T_end) from the inverted table
        (Newton on the Chebyshev series of T(s))."""
        T = np.asarray(T, dtype=float)
        k = np.clip(np.searchsorted(self.T_start, T, side="right") - 1, 0, len(self.panels) - 1)
        cT, dcT = self._cT[k], self._dcT[k]
        xs = np.clip(-1 + 2 * (T - self.T_start[k]) / (self.T_stop[k] - self.T_start[k]), -1, 1)
        for _ in range(50):
            step = (_cheb_rows(xs, cT) - T) / _cheb_rows(xs, dcT)
            xs = np.clip(xs - step, -1, 1)
            if np.max(np.abs(step)) < 1e-15:
                break
        return _cheb_rows(xs, self._coef[k, 0]), _cheb_rows(xs, self._coef[k, 2])


_GAUSS: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _gauss(n: int):
    if n not in _GAUSS:
        _GAUSS[n] = np.polynomial.legendre.leggauss(n)
    return _GAUSS[n]
