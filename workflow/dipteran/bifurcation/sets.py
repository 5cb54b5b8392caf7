"""Bifurcations of the equilibria of the conservative system (11), Section 4.

* `pitchforks(p, vary, lo, hi)`: the pitchfork points on a line through parameter space,
  located where the moment and the stiffness vanish together and classified (super- or
  subcritical) from the cubic Taylor coefficient of the moment there.
* `bifurcation_sets(gamma, alpha, beta)`: the sets B1 = {K(0) = 0} and B2 = {K(pi) = 0} of
  Eq. (24), derived, as curves in the alpha-beta plane (the printed B2 has -gamma where the
  derivation gives +gamma).
* `zero_stiffness_curves(beta, gamma, theta, alpha)`: the zero-stiffness set B0 of Eq. (19),
  every branch in the theta-alpha plane.
* `zero_set(f, x, y)`: the tracer behind the last two, every branch of {f = 0} polished onto it.

Why only pitchforks: M_s = sin(theta) b(theta) with b = "moment_bracket", and K = dM_s/dtheta.
M_s = K = 0 needs sin(theta) = 0 (then K = +-b) or b = b' = 0, and b' is a multiple of
sin(theta); so every bifurcation of an equilibrium sits at theta = 0 or pi, where M_s is odd
about the point and the generic bifurcation is a pitchfork.
"""
from __future__ import annotations

from dataclasses import dataclass

import mpmath
import numpy as np
from contourpy import contour_generator

from dipteran.core.numeric import evaluate_grid, mpmath_fn
from dipteran.core.params import NAMES, Params

#: working precision (decimal digits) for locating and classifying a pitchfork
DPS = 50
#: the trivial equilibria at which every bifurcation happens: (set name, theta, label)
TRIVIAL = (("B1", 0, "theta1"), ("B2", 1, "theta2"))      # theta = 0 and theta = 1 * pi
VARY = ("alpha", "beta", "gamma")


@dataclass(frozen=True)
class Pitchfork:
    """One pitchfork of the equilibria, Eq. (24) (B1 at theta = 0, B2 at theta = pi).

    Near theta*, M_s = K (theta - theta*) + C (theta - theta*)^3 + ...; K vanishes at the point
    and C = cubic. The pair theta_3,4 exists where K / C < 0, with stiffness -2 K there: it is
    a pair of centers (stable) exactly when C > 0 -- "supercritical" -- and of saddles when
    C < 0 -- "subcritical". pair_side: the pair exists for `vary` "above" or "below" `value`.
    """

    set: str
    theta: float
    vary: str
    value: float
    params: Params
    cubic: float
    criticality: str
    pair_side: str


def pitchforks(p: Params, vary: str, lo: float, hi: float, n: int = 2001) -> list[Pitchfork]:
    """Every pitchfork for `vary` (alpha, beta or gamma) in [lo, hi], other parameters from p.

    Located on an n-point grid where K(0) or K(pi) changes sign, polished with mpmath to DPS
    digits, and kept only where both |M_s| and |K| are below 10^(-DPS/2) (they vanish together).
    """
    if vary not in VARY:
        raise ValueError(f"pitchforks: vary = {vary!r}; allowed: {list(VARY)}")
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise ValueError(f"pitchforks: lo = {lo!r}, hi = {hi!r}: need finite lo < hi")
    if isinstance(n, bool) or not isinstance(n, int) or n < 3:
        raise ValueError(f"pitchforks: n = {n!r}: must be an integer >= 3")
    p.replace(**{vary: lo}), p.replace(**{vary: hi})      # the range is allowed (ValueError)
    grid = np.linspace(lo, hi, n)
    values = {**p.as_dict(), vary: grid}
    out = []
    for name, turns, _ in TRIVIAL:
        with np.errstate(divide="ignore", invalid="ignore"):
            k = evaluate_grid("stiffness", turns * np.pi, **values)
        for i in _sign_changes(k):
            out.append(_polish(p, vary, name, turns, grid[i], grid[i + 1]))
    return sorted(out, key=lambda f: f.value)


def _sign_changes(v: np.ndarray) -> list[int]:
    """Indices i where v changes sign between i and i + 1 (a grid zero counted once)."""
    s = np.sign(v)
    s[~np.isfinite(v)] = np.nan
    idx = []
    for i in range(len(v) - 1):
        if s[i] * s[i + 1] < 0 or (s[i + 1] == 0 and i + 2 < len(v) and s[i] * s[i + 2] < 0):
            idx.append(i)
    return idx


def _polish(p: Params, vary: str, name: str, turns: int, a: float, b: float) -> Pitchfork:
    pos = NAMES.index(vary)
    base = [mpmath.mpf(v) for v in p.values()]

    def at(fn, s):
        args = list(base)
        args[pos] = s
        return mpmath_fn(fn)(turns * mpmath.pi, 0, 0, *args)

    with mpmath.workdps(DPS):
        k = lambda s: at("stiffness", s)
        if k(mpmath.mpf(b)) == 0:
            s = mpmath.mpf(b)
        else:
            s = mpmath.findroot(k, (mpmath.mpf(a), mpmath.mpf(b)), solver="anderson")
        tiny = mpmath.mpf(10) ** (-DPS // 2)
        m, kk = at("moment", s), k(s)
        if not (a <= s <= b and abs(m) < tiny and abs(kk) < tiny):
            raise ValueError(f"pitchforks: no simultaneous zero of M_s and K at theta = "
                             f"{turns} pi in {vary} in [{a}, {b}] (M_s = {m}, K = {kk})")
        cubic = at("moment@3", s) / 6
        slope = mpmath.diff(k, s)                      # dK/d(vary) at the point
    kind = "supercritical" if cubic > 0 else "subcritical" if cubic < 0 else "degenerate"
    # the pair lives where K / C < 0: K = slope (v - s) near s
    side = "above" if (slope > 0) != (cubic > 0) else "below"
    value = float(s)
    return Pitchfork(name, float(turns * mpmath.pi), vary, value, p.replace(**{vary: value}),
                     float(cubic), kind, side)


def bifurcation_sets(gamma: float, alpha: np.ndarray, beta: np.ndarray) -> dict:
    """B1 (K(0) = 0) and B2 (K(pi) = 0) of Eq. (24), derived, at one gamma: {"B1": [curves],
    "B2": [curves]}, each curve an (n, 2) array of (alpha, beta) points on the set."""
    out = {}
    for name, turns, _ in TRIVIAL:
        f = lambda A, B, t=turns: evaluate_grid("stiffness", t * np.pi, alpha=A, beta=B,
                                                gamma=gamma)
        out[name] = zero_set(f, alpha, beta)
    return out


def zero_stiffness_curves(beta: float, gamma: float, theta: np.ndarray,
                          alpha: np.ndarray) -> list[np.ndarray]:
    """B0 of Eq. (19) at one (beta, gamma): every branch of K(theta, alpha) = 0, as (n, 2)
    arrays of (theta, alpha); multi-valued in both theta and alpha."""
    f = lambda TH, A: evaluate_grid("stiffness", TH, alpha=A, beta=beta, gamma=gamma)
    return zero_set(f, theta, alpha)


def zero_set(f, x: np.ndarray, y: np.ndarray, tol: float = 1e-12) -> list[np.ndarray]:
    """Every branch of {f(x, y) = 0} over the grid x * y, each point polished onto the set.

    The contour f = 0 of the grid values (contourpy; non-finite values masked) gives the
    branches; each vertex is then moved along x or along y -- the direction in which f changes
    faster -- by bisection to adjacent floats inside a bracket of one or two grid steps. A
    vertex that no bracket catches, or whose |f| stays above tol, splits its branch and is
    dropped; nothing stored has |f| > tol. f must accept broadcast arrays.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    X, Y = np.meshgrid(x, y)
    with np.errstate(divide="ignore", invalid="ignore"):
        Z = f(X, Y)
    Z = np.ma.masked_invalid(Z)
    lines = contour_generator(x, y, Z).lines(0.0)
    dx, dy = np.diff(x).max(), np.diff(y).max()
    out = []
    for line in lines:
        pts, ok = _polish_points(f, line, dx, dy, tol, (x[0], x[-1]), (y[0], y[-1]))
        # split at dropped points, keep runs of at least two points
        cuts = np.flatnonzero(~ok)
        for run in np.split(np.arange(len(pts)), cuts):
            run = run[ok[run]]
            if len(run) >= 2:
                out.append(pts[run])
    return out


def _polish_points(f, pts, dx, dy, tol, xlim, ylim):
    """Move each (x, y) of pts onto f = 0 along one axis; ok marks the points that made it."""
    pts = np.array(pts, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        fx = (f(pts[:, 0] + dx / 8, pts[:, 1]) - f(pts[:, 0] - dx / 8, pts[:, 1])) * 4
        fy = (f(pts[:, 0], pts[:, 1] + dy / 8) - f(pts[:, 0], pts[:, 1] - dy / 8)) * 4
    along_x = np.abs(fx) >= np.abs(fy)
    done = np.zeros(len(pts), bool)
    out = pts.copy()
    # the steeper axis first, then the other; one grid step, then two
    for width, steeper in ((1.0, True), (1.0, False), (2.0, True), (2.0, False)):
        use_x = along_x if steeper else ~along_x
        for axis_x in (True, False):
            sel = ~done & (use_x == axis_x)
            if not sel.any():
                continue
            ax, step, lim = (0, dx, xlim) if axis_x else (1, dy, ylim)
            new, got = _bisect(f, pts[sel], ax, width * step, lim, tol)
            idx = np.flatnonzero(sel)
            out[idx[got]] = new[got]
            done[idx[got]] = True
    return out, done


def _bisect(f, pts, ax, half, lim, tol):
    """Bisection along coordinate ax in [v - half, v + half] (clipped to lim) to adjacent
    floats; returns the new points and which had a bracket and end with |f| <= tol."""
    lo = np.clip(pts[:, ax] - half, *lim)
    hi = np.clip(pts[:, ax] + half, *lim)

    def g(v):
        q = pts.copy()
        q[:, ax] = v
        with np.errstate(divide="ignore", invalid="ignore"):
            return f(q[:, 0], q[:, 1])

    flo, fhi = g(lo), g(hi)
    ok = np.isfinite(flo) & np.isfinite(fhi) & (np.sign(flo) * np.sign(fhi) <= 0)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        active = ok & (mid > lo) & (mid < hi)
        if not active.any():
            break
        fm = g(mid)
        left = active & (np.sign(fm) * np.sign(flo) <= 0)
        right = active & ~left
        hi = np.where(left, mid, hi)
        fhi = np.where(left, fm, fhi)
        lo = np.where(right, mid, lo)
        flo = np.where(right, fm, flo)
    best = np.where(np.abs(flo) <= np.abs(fhi), lo, hi)
    res = np.minimum(np.abs(flo), np.abs(fhi))
    new = pts.copy()
    new[:, ax] = best
    return new, ok & (res <= tol)
