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


def _renormalise(Phi, Q):
    """Gram-Schmidt of the columns of Phi @ Q for every row: new Q (N, 2, 2), ln|R_ii| (N, 2).

    Elementwise arithmetic only (no LAPACK), so a row's bits do not depend on its neighbours."""
    A = np.einsum("nij,njk->nik", Phi, Q)
    a0, a1 = A[:, :, 0], A[:, :, 1]
    r00 = np.sqrt(a0[:, 0] ** 2 + a0[:, 1] ** 2)
    q0 = a0 / r00[:, None]
    r01 = q0[:, 0] * a1[:, 0] + q0[:, 1] * a1[:, 1]
    b = a1 - r01[:, None] * q0
    r11 = np.sqrt(b[:, 0] ** 2 + b[:, 1] ** 2)
    q1 = b / r11[:, None]
    return np.stack([q0, q1], axis=2), np.log(np.column_stack([r00, r11]))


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
    period = 2 * np.pi / pars[0, 6]
    grid = np.array([0.0, period])
    out = np.empty((n, 2, 6))
    Q = np.broadcast_to(np.eye(2), (n, 2, 2)).copy()
    inc = np.empty((periods, n, 2))
    strobe = np.empty((periods + 1, n, 2)) if strobe_every else None
    for k in range(transient + periods):
        if k == transient and strobe is not None:
            strobe[0] = y[:, :2]
        y[:, 2:] = (1.0, 0.0, 0.0, 1.0)
        kernels.rk4_ensemble(y, pars, grid, dt, out)
        y[:] = out[:, 1]
        Q, logs = _renormalise(y[:, 2:].reshape(n, 2, 2), Q)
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
        Q = np.eye(2)[None]
        inc, strobe, nfev = np.empty((periods, 2)), np.empty((periods + 1, 2)), 0
        for k in range(transient + periods):
            if k == transient:
                strobe[0] = y
            tr = simulate(p, y, T, t_eval=[T], rtol=rtol, atol=atol, tangent=True)
            y, nfev = tr.y[-1], nfev + tr.nfev
            Q, logs = _renormalise(tr.Phi[-1][None], Q)
            if k >= transient:
                inc[k - transient], strobe[k - transient + 1] = logs[0], y
    lam, err = batch_means(inc, T, segments)
    return Exponents(lam, err, inc, strobe, T, method, int(nfev))
