"""Lyapunov exponents of the forced full model (10), per unit dimensionless time T.

The tangent-linear system dPhi/dT = J Phi (generated with the right-hand side in
`dipteran.integrate.kernels`) is carried over one forcing period 2 pi/Omega0 at a time, from
Phi = I; the tangent frame Q is renormalised after every period by Gram-Schmidt (QR of Phi Q),
and ln|R_ii| is that period's growth of the i-th direction (Benettin et al. 1980).  The first
`transient` periods move both the state and the frame onto the attractor and are discarded;
the exponents are the means of the next `periods` increments divided by the period, with an
error bar from batch means over `segments` equal segments (the standard error of the segment
means).  By Liouville, lambda_1 + lambda_2 is the time average of the trace of J, -C(theta)/kappa.

`lyapunov` treats one orbit (RK4 or adaptive DOP853); `spectrum_rows` many orbits at once with
the RK4 ensemble kernel (one call per period, rows independent of each other, so a row's result
does not depend on which rows share its call: the basis of chunked maps).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dipteran.core.params import NAMES, Params
from dipteran.integrate import kernels
from dipteran.integrate.simulate import METHODS, simulate

#: default RK4 steps per forcing period, and largest RK4 step (slow forcing: the free motion
#: still needs resolving)
STEPS_PER_PERIOD, DT_MAX = 96, 0.08
#: DOP853 tolerances of the adaptive route
RTOL, ATOL = 1e-11, 1e-12


@dataclass(frozen=True)
class Exponents:
    """Both Lyapunov exponents (lambda_1 >= lambda_2, per unit T) and their error bars.

    increments (periods, 2): ln|R_ii| of each measured period; strobe (periods + 1, 2): the
    state at the start of each measured period (T = 0 mod 2 pi/Omega0) and after the last;
    period: 2 pi/Omega0; method: 'rk4' or 'dop853'; nfev: RHS evaluations (all periods)."""

    exponents: np.ndarray
    errors: np.ndarray
    increments: np.ndarray
    strobe: np.ndarray
    period: float
    method: str
    nfev: int

    @property
    def sum(self) -> float:
        """lambda_1 + lambda_2 (= mean of -C(theta)/kappa along the orbit)."""
        return float(self.increments.sum() / (len(self.increments) * self.period))


def _count(name, value, minimum):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} = {value!r}: must be an integer >= {minimum}")
    return int(value)


def rk4_step(period: float, steps_per_period: int = STEPS_PER_PERIOD, dt_max: float = DT_MAX):
    """The RK4 step: period/steps_per_period, refined to at most dt_max (an equal split)."""
    n = max(_count("steps_per_period", steps_per_period, 8), int(np.ceil(period / dt_max)))
    return period / n


def _renormalise(P, Q):
    """Gram-Schmidt of the columns of Phi @ Q for every row, both as (N, 4) row-major 2 x 2
    blocks (p00, p01, p10, p11): the new Q (N, 4) and ln|R_ii| (N, 2).

    Elementwise arithmetic only (+, *, /, sqrt correctly rounded; no LAPACK), so a row's bits
    do not depend on the other rows of its call: the basis of chunk-size-independent maps."""
    a00 = P[:, 0] * Q[:, 0] + P[:, 1] * Q[:, 2]
    a10 = P[:, 2] * Q[:, 0] + P[:, 3] * Q[:, 2]
    a01 = P[:, 0] * Q[:, 1] + P[:, 1] * Q[:, 3]
    a11 = P[:, 2] * Q[:, 1] + P[:, 3] * Q[:, 3]
    r00 = np.sqrt(a00 * a00 + a10 * a10)
    q00, q10 = a00 / r00, a10 / r00
    r01 = q00 * a01 + q10 * a11
    b0, b1 = a01 - r01 * q00, a11 - r01 * q10
    r11 = np.sqrt(b0 * b0 + b1 * b1)
    return (np.column_stack([q00, b0 / r11, q10, b1 / r11]),
            np.log(np.column_stack([r00, r11])))


def batch_means(increments, period, segments):
    """Exponents and batch-means error bars from per-period increments (n, ..., 2)."""
    n = increments.shape[0]
    segments = _count("segments", segments, 2)
    if n < segments:
        raise ValueError(f"periods = {n}: must be >= segments = {segments}")
    lam = increments.mean(axis=0) / period
    cut = n - n % segments
    means = increments[:cut].reshape((segments, cut // segments) + increments.shape[1:])
    means = means.mean(axis=1) / period
    return lam, means.std(axis=0, ddof=1) / np.sqrt(segments)


def spectrum_rows(pars: np.ndarray, y0s: np.ndarray, periods: int, transient: int,
                  dt: float, strobe_every: int = 0):
    """Lyapunov increments of N orbits sharing one forcing period (RK4 ensemble kernel).

    pars (N, 8) rows of Params.values() with equal Omega; y0s (N, 2) states at T = 0.
    Returns increments (periods, N, 2), the final states (N, 2) and, if strobe_every > 0, the
    stroboscopic states of every measured period (periods + 1, N, 2); else None."""
    pars = np.ascontiguousarray(pars, dtype=float)
    if pars.ndim != 2 or pars.shape[1] != len(NAMES) or len(np.unique(pars[:, 6])) != 1:
        raise ValueError(f"pars: must be (N, {len(NAMES)}) rows with one Omega; got shape "
                         f"{pars.shape}")
    n = len(pars)
    y = np.empty((n, 6))
    y[:, :2] = y0s
    grid = np.array([0.0, 2 * np.pi / pars[0, 6]])
    out = np.empty((n, 2, 6))
    Q = np.tile([1.0, 0.0, 0.0, 1.0], (n, 1))
    inc = np.empty((periods, n, 2))
    strobe = np.empty((periods + 1, n, 2)) if strobe_every else None
    for k in range(transient + periods):
        if k == transient and strobe is not None:
            strobe[0] = y[:, :2]
        y[:, 2:] = (1.0, 0.0, 0.0, 1.0)
        kernels.rk4_ensemble(y, pars, grid, dt, out)
        y[:] = out[:, 1]
        Q, logs = _renormalise(y[:, 2:], Q)
        if k >= transient:
            inc[k - transient] = logs
            if strobe is not None:
                strobe[k - transient + 1] = y[:, :2]
    return inc, y[:, :2].copy(), strobe


def lyapunov(p: Params, y0, periods: int, transient: int = 200, method: str = "rk4",
             segments: int = 10, steps_per_period: int = STEPS_PER_PERIOD,
             rtol: float = RTOL, atol: float = ATOL) -> Exponents:
    """Both Lyapunov exponents of the orbit of system (10) from y0 = (theta, omega) at T = 0.

    periods: forcing periods measured after `transient` discarded ones (state and tangent
    frame); method 'rk4' (fixed step rk4_step(period, steps_per_period)) or 'dop853'
    (adaptive, rtol/atol); error bars by batch means over `segments` segments."""
    if not isinstance(p, Params):
        raise ValueError(f"p: must be a dipteran.Params, got {type(p).__name__}")
    if method not in METHODS:
        raise ValueError(f"method = {method!r}: must be one of {METHODS}")
    periods, transient = _count("periods", periods, 2), _count("transient", transient, 0)
    y = np.asarray(y0, dtype=float)
    if y.shape != (2,) or not np.all(np.isfinite(y)):
        raise ValueError(f"y0: must be a finite (theta, omega) pair, got {y0!r}")
    T = 2 * np.pi / p.Omega
    if method == "rk4":
        dt = rk4_step(T, steps_per_period)
        inc, _, strobe = spectrum_rows(np.array([p.values()]), y[None], periods, transient, dt,
                                       strobe_every=1)
        inc, strobe = inc[:, 0], strobe[:, 0]
        nfev = 4 * round(T / dt) * (periods + transient)
        if not np.all(np.isfinite(inc)):
            raise RuntimeError(f"lyapunov: {kernels.STATUS[kernels.NOT_FINITE]}")
    else:
        Q = np.array([[1.0, 0.0, 0.0, 1.0]])
        inc, strobe, nfev = np.empty((periods, 2)), np.empty((periods + 1, 2)), 0
        for k in range(transient + periods):
            if k == transient:
                strobe[0] = y
            tr = simulate(p, y, T, t_eval=[T], rtol=rtol, atol=atol, tangent=True)
            y, nfev = tr.y[-1], nfev + tr.nfev
            Q, logs = _renormalise(tr.Phi[-1].reshape(1, 4), Q)
            if k >= transient:
                inc[k - transient], strobe[k - transient + 1] = logs[0], y
    lam, err = batch_means(inc, T, segments)
    return Exponents(lam, err, inc, strobe, T, method, int(nfev))
