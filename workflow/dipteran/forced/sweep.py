"""Brute-force frequency sweeps of the forced full model (10): the numerical experiment of
Fig. 24 (Omega0 slowly varied up and down, the steady response recorded at each step).

Each step starts from the last stroboscopic state of the previous step.  Transients are
discarded by this criterion: the stroboscopic points y_k = y(k 2 pi/Omega0) are integrated
in chunks until |y_k - y_(k-m)| < tol and |y_(k-1) - y_(k-1-m)| < tol for the smallest m in
1..max_multiple whose proper divisors d have |y_k - y_(k-d)| > sqrt(tol) (the response is
then m T-periodic), or until max_periods (the step is then
marked unsettled: chaotic, quasi-periodic or slowly decaying).  The response is measured
over m periods by `forced.summarize`: half peak-to-peak of theta, the amplitude of the
component at the forcing frequency, the mean.  A jump is a step where the fundamental
amplitude or the mean changes by more than jump_threshold (rad).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dipteran.forced.shooting import summarize
from dipteran.integrate.simulate import simulate
from dipteran.core.params import Params

RTOL, ATOL = 1e-10, 1e-12


@dataclass(frozen=True)
class Jump:
    """A jump between steps i-1 and i of a sweep (Omega0 values, amplitudes, means)."""

    index: int
    Omega_before: float
    Omega_after: float
    fundamental_before: float
    fundamental_after: float
    mean_before: float
    mean_after: float


@dataclass(frozen=True)
class Sweep:
    """One sweep: per step Omega0, the settled stroboscopic state y0 (n, 2), the transient
    periods integrated, settled flags, the detected period multiple m (0: unsettled), the
    last stroboscopic change |y_k - y_(k-1)|, half peak-to-peak, fundamental amplitude, mean,
    min and max of theta; the jumps."""

    p: Params
    direction: str
    Omega: np.ndarray
    y0: np.ndarray
    periods: np.ndarray
    settled: np.ndarray
    period_multiple: np.ndarray
    strobe_change: np.ndarray
    half_p2p: np.ndarray
    fundamental: np.ndarray
    mean: np.ndarray
    theta_min: np.ndarray
    theta_max: np.ndarray
    jumps: tuple[Jump, ...]
    tol: float
    max_periods: int


def settle(p: Params, y0, tol: float, max_periods: int, max_multiple: int = 4,
           chunk: int = 20):
    """Integrate period by period from y0 until the stroboscopic points repeat (criterion in
    the module docstring).  Returns (state, periods integrated, m, |y_k - y_(k-1)| at the
    end); m = 0 if unsettled."""
    T = 2 * np.pi / p.Omega
    y, pts, n = np.asarray(y0, float), [np.asarray(y0, float)], 0
    while n < max_periods:
        k = min(chunk, max_periods - n)
        t = T * np.arange(1, k + 1)
        tr = simulate(p, y, t[-1], t_eval=t, rtol=RTOL, atol=ATOL)
        pts.extend(tr.y)
        y, n = tr.y[-1], n + k
        Y = np.array(pts[-(2 * max_multiple + 2):])
        gap = lambda j, m: np.max(np.abs(Y[-j] - Y[-j - m]))
        for m in range(1, max_multiple + 1):
            if len(Y) < m + 2 or gap(1, m) >= tol or gap(2, m) >= tol:
                continue
            # a genuine m T orbit: its points are apart (a transient that alternates in
            # sign would pass the m = 2 test before the m = 1 test)
            if all(gap(1, d) > np.sqrt(tol) for d in range(1, m) if m % d == 0):
                return y, n, m, gap(1, 1)
    return y, n, 0, gap(1, 1)


def frequency_sweep(p: Params, Omegas, y0, tol: float = 1e-8, max_periods: int = 1000,
                    jump_threshold: float = 0.05) -> Sweep:
    """Sweep Omega0 through the values Omegas (in the given order: increasing is an up sweep)
    at the other parameters of p, starting from the state y0 = (theta, omega) at T = 0."""
    if not isinstance(p, Params):
        raise ValueError(f"p: must be a dipteran.Params, got {type(p).__name__}")
    Om = np.asarray(Omegas, dtype=float)
    if Om.ndim != 1 or Om.size < 2 or not np.all(np.isfinite(Om)) or np.any(Om <= 0):
        raise ValueError("Omegas: must be a 1-D sequence of at least 2 finite values > 0")
    d = np.diff(Om)
    if not (np.all(d > 0) or np.all(d < 0)):
        raise ValueError("Omegas: must be strictly monotonic (increasing: up sweep, "
                         "decreasing: down sweep)")
    if not (0 < tol < 1e-3):
        raise ValueError(f"tol = {tol!r}: must be in (0, 1e-3)")
    if isinstance(max_periods, bool) or not isinstance(max_periods, int) or max_periods < 10:
        raise ValueError(f"max_periods = {max_periods!r}: must be an integer >= 10")
    if not jump_threshold > 0:
        raise ValueError(f"jump_threshold = {jump_threshold!r}: must be > 0 (rad)")
    y = np.asarray(y0, dtype=float)
    if y.shape != (2,) or not np.all(np.isfinite(y)):
        raise ValueError(f"y0: must be a finite (theta, omega) pair, got {y0!r}")
    rows = []
    for w in Om:
        q = p.replace(Omega=float(w))
        y, n, m, change = settle(q, y, tol, max_periods)
        s = summarize(q, y, max(m, 1))
        rows.append((y.copy(), n, m, change, s.half_p2p, s.fundamental, s.mean, s.theta_min,
                     s.theta_max))
    Y, n, m, change, hp, fu, mean, tmin, tmax = (np.array(c) for c in zip(*rows))
    jumps = tuple(Jump(int(i), float(Om[i - 1]), float(Om[i]), float(fu[i - 1]), float(fu[i]),
                       float(mean[i - 1]), float(mean[i]))
                  for i in range(1, len(Om))
                  if abs(fu[i] - fu[i - 1]) > jump_threshold
                  or abs(mean[i] - mean[i - 1]) > jump_threshold)
    return Sweep(p, "up" if d[0] > 0 else "down", Om, Y, n, m > 0, m, change, hp, fu, mean,
                 tmin, tmax, jumps, tol, max_periods)
