"""Pseudo-arclength continuation of the zeros of G(y) = 0, y = (x, lambda) in R^(n+1).

Shared by the harmonic balance (x = Fourier coefficients) and the shooting (x = the orbit's
initial point) of Section 5.2; lambda is the continuation parameter (Omega0 or M0).
Predictor: the unit tangent t (null vector of dG/dy, oriented along the previous one);
corrector: Newton on [G(y); t.(y - y_pred)] = 0 (Keller's pseudo-arclength condition).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

Residual = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]   # y -> (G, dG/dy)


@dataclass
class Path:
    """The continued points y[i] = (x, lambda), their unit tangents, Newton iterations."""

    y: list[np.ndarray] = field(default_factory=list)
    t: list[np.ndarray] = field(default_factory=list)
    iterations: list[int] = field(default_factory=list)
    stop: str = ""


def tangent(jac: np.ndarray, previous: np.ndarray | None) -> np.ndarray:
    """Unit null vector of the n x (n+1) Jacobian, oriented along `previous` (or with
    increasing lambda if previous is None): the bordered system [J; previous] t = [0; 1],
    or the last right singular vector where that is singular (and at the start)."""
    t = None
    if previous is not None:
        try:
            t = np.linalg.solve(np.vstack([jac, previous]), np.eye(len(previous))[-1])
        except np.linalg.LinAlgError:
            t = None
    if t is None or not np.all(np.isfinite(t)):
        t = np.linalg.svd(jac)[2][-1]
    t = t / np.linalg.norm(t)
    ref = previous if previous is not None else np.eye(len(t))[-1]
    return t if t @ ref >= 0 else -t


def correct(residual: Residual, y_pred: np.ndarray, t: np.ndarray, tol: float,
            max_iter: int = 12) -> tuple[np.ndarray, bool, int]:
    """Newton on [G(y); t.(y - y_pred)] = 0; converged when |dy| and |G| are below tol."""
    y = y_pred.copy()
    for it in range(1, max_iter + 1):
        G, J = residual(y)
        if not np.all(np.isfinite(G)):
            return y, False, it
        A = np.vstack([J, t])
        rhs = -np.concatenate([G, [t @ (y - y_pred)]])
        try:
            dy = np.linalg.solve(A, rhs)
        except np.linalg.LinAlgError:
            return y, False, it
        y = y + dy
        if np.max(np.abs(dy)) < tol and np.max(np.abs(G)) < 1e3 * tol:
            G, _ = residual(y)
            if np.max(np.abs(G)) < tol:
                return y, True, it
    return y, False, max_iter


def continue_path(residual: Residual, y0: np.ndarray, direction: float, bounds: tuple,
                  ds: float, ds_min: float, ds_max: float, max_points: int, tol: float) -> Path:
    """Continue from the converged point y0 while lambda = y[-1] stays within bounds.

    direction: +1 / -1 for the initial sense of lambda.  The step grows (x1.5) after fast
    corrections and halves after failures (a residual that is not finite is a failure); it
    stops below ds_min, after max_points, or when lambda leaves bounds (the last point is then
    placed on the bound).
    """
    lo, hi = bounds
    path = Path()
    G, J = residual(y0)
    t = tangent(J, None) * np.sign(direction)
    path.y.append(y0.copy()), path.t.append(t), path.iterations.append(0)
    y = y0
    while len(path.y) < max_points:
        y_new, ok, its = correct(residual, y + ds * t, t, tol)
        if not ok:
            ds *= 0.5
            if ds < ds_min:
                path.stop = f"step below ds_min = {ds_min:g} at lambda = {y[-1]:.10g}"
                return path
            continue
        if not lo <= y_new[-1] <= hi:
            y_new = _land_on_bound(residual, y, t, lo if y_new[-1] < lo else hi, tol)
            if y_new is not None:
                _, J = residual(y_new)
                path.y.append(y_new), path.t.append(tangent(J, t)), path.iterations.append(its)
            path.stop = "parameter bound"
            return path
        _, J = residual(y_new)
        t = tangent(J, t)
        path.y.append(y_new), path.t.append(t), path.iterations.append(its)
        y = y_new
        ds = min(ds * 1.5, ds_max) if its <= 3 else (ds * 0.7 if its >= 7 else ds)
    path.stop = "max_points"
    return path


def _land_on_bound(residual, y, t, lam, tol):
    """The point with lambda = lam near y (Newton with lambda fixed)."""
    if abs(t[-1]) < 1e-12:
        return None
    y_pred = y + (lam - y[-1]) / t[-1] * t
    e = np.zeros_like(t)
    e[-1] = 1.0
    y_new, ok, _ = correct(residual, y_pred, e, tol)
    return y_new if ok else None


def locate(residual: Residual, y: np.ndarray, t: np.ndarray, ds: float,
           test: Callable[[np.ndarray, np.ndarray], float], tol: float,
           max_iter: int = 60) -> tuple[np.ndarray, np.ndarray]:
    """A zero of test(y, t) on the step of arclength ds from the branch point y (tangent t),
    where test changes sign between 0 and ds: secant-bisection (Illinois) on the step length.
    Returns the point and its tangent."""
    def at(sigma):
        if sigma == 0.0:
            return y, t
        ys, ok, _ = correct(residual, y + sigma * t, t, tol)
        if not ok:
            raise RuntimeError(f"locate: corrector failed at step {sigma:g}")
        return ys, tangent(residual(ys)[1], t)

    a, b = 0.0, ds
    fa, fb = test(*at(a)), test(*at(b))
    if np.sign(fa) == np.sign(fb):
        raise ValueError("locate: test does not change sign on the step")
    side = 0
    for _ in range(max_iter):
        c = b - fb * (b - a) / (fb - fa)
        if not (min(a, b) < c < max(a, b)):
            c = 0.5 * (a + b)
        yc, tc = at(c)
        fc = test(yc, tc)
        if fc == 0 or abs(b - a) < 1e-12 * max(1.0, abs(ds)):
            return yc, tc
        if np.sign(fc) == np.sign(fb):
            b, fb = c, fc
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            a, fa = c, fc
            if side == +1:
                fb *= 0.5
            side = +1
        if abs(b - a) < 1e-11 * max(1.0, abs(ds)):
            return yc, tc
    return yc, tc
