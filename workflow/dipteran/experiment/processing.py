"""From raw bench records to the numbers that theory predicts, saying what was discarded.

Free releases (dimensionless T, theta): clipped samples are removed (runs at the record's
extreme value, except a run that starts or ends the record: the hold, the rest); the zero
drift is the slope of the angle while the wings rest stuck by
friction at the end of the record, and is subtracted; the noise sigma is that of the
first and last HOLD_MIN samples (held, at rest); the release is the last frame
of the hold; turning points are found with a prominence of 5 noise sigmas and refined by a
least-squares parabola through the samples around them (their own, uneven times); a cycle
with a turning point next to a gap (dropped frames, clipped samples) is discarded.  Consecutive
turning points give per-cycle amplitude (half peak-to-peak), center, frequency (2 pi over
the time between like extremes) and kind: cross-well when the cycle spans the saddle at 0,
in-well otherwise.  Interpolated crossings of the cycle's center give a second frequency,
and the FFT of the in-well segment (resampled uniformly) a third, as cross-checks.  The
decay envelope of the in-well cycles gives the log decrement (slope of log amplitude against
time, times one period: viscous) and the amplitude lost per cycle (Coulomb).

Forced steps: `steady_amplitude` discards forcing periods until `n_settled` consecutive
periods agree in half peak-to-peak amplitude within a relative `tol` plus 4 noise sigmas
(the single-sample noise: noise_sigma); a step that never
settles gives None (reported by the caller).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.signal import find_peaks

#: a turning point needs this many noise sigmas of prominence
PROMINENCE = 5.0
#: half-width (samples) of the parabola that refines a turning point
REFINE = 2
#: a gap is a time step this many times the median step
GAP = 1.5
#: the fewest samples of hold before the release, and of rest at the end to measure a drift
HOLD_MIN, TAIL_MIN = 10, 40


@dataclass
class Release:
    """A processed free release: the cleaned record (hold included, drift removed), the
    release time and the hold's mean angle, its cycles, and what was discarded (counts by
    reason)."""

    name: str
    t: np.ndarray
    theta: np.ndarray
    t_release: float
    theta_release: float
    noise: float
    drift: float
    cycles: pd.DataFrame
    checks: dict
    discarded: dict = field(default_factory=dict)


def noise_sigma(y) -> float:
    """The sample noise from second differences (MAD / sqrt(6): smooth motion cancels)."""
    d2 = np.diff(np.asarray(y, float), 2)
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / np.sqrt(6))


def clipped(y, resolution: float) -> np.ndarray:
    """Samples in runs (>= 2) at the record's maximum or minimum: a saturated tracker.  A run
    that starts the record (the hold) or ends it (stuck at rest) is motionless, not clipped."""
    y = np.asarray(y, float)
    bad = np.zeros(y.size, bool)
    for ext in (y.max(), y.min()):
        at = np.abs(y - ext) <= resolution / 2
        edges = np.diff(np.r_[0, at.astype(int), 0])
        for i, j in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]):
            if j - i >= 2 and i > 0 and j < y.size:
                bad[i:j] = True
    return bad


def _rest(y, noise, window):
    """Mask of samples where the record rests: the local range over `window` samples is
    within 8 noise sigmas."""
    s = pd.Series(y)
    rng = s.rolling(window, center=True, min_periods=3).max() - \
        s.rolling(window, center=True, min_periods=3).min()
    return (rng <= 8 * noise + 1e-15).to_numpy()


def _refine(t, y, i, sign):
    """Time and value of the extreme near sample i by a least-squares parabola."""
    lo, hi = max(0, i - REFINE), min(len(t), i + REFINE + 1)
    tt, yy = t[lo:hi] - t[i], y[lo:hi]
    c2, c1, c0 = np.polyfit(tt, yy, 2)
    if sign * c2 >= 0:          # not an extreme of this kind
        return t[i], y[i]
    tv = -c1 / (2 * c2)
    if not tt[0] <= tv <= tt[-1]:
        return t[i], y[i]
    return t[i] + tv, c0 - c1**2 / (4 * c2)


def turning_points(t, y, noise, dt_med):
    """(times, values, +1 max / -1 min, next to a gap) of the alternating turning points.
    One next to a gap keeps its place in the sequence (unrefined) but is flagged."""
    out = []
    prom = PROMINENCE * max(noise, 1e-12)
    for sign in (1, -1):
        idx, _ = find_peaks(sign * y, prominence=prom)
        for i in idx:
            lo, hi = max(0, i - REFINE), min(len(t) - 1, i + REFINE)
            gap = bool(np.max(np.diff(t[lo:hi + 1])) > GAP * dt_med)
            out.append((*((t[i], y[i]) if gap else _refine(t, y, i, sign)), sign, gap))
    out.sort()
    # alternate: of two like extremes in a row keep the more extreme one
    keep = []
    for tp in out:
        if keep and keep[-1][2] == tp[2]:
            if tp[2] * tp[1] > tp[2] * keep[-1][1]:
                keep[-1] = tp
            continue
        keep.append(tp)
    arr = np.array(keep, dtype=float).reshape(-1, 4)
    return arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3].astype(bool)


def _crossing_frequency(t, y, t0, t1, level):
    """2 pi / (twice the mean time between crossings of `level`), linearly interpolated."""
    m = (t >= t0) & (t <= t1)
    tt, yy = t[m], y[m] - level
    s = np.nonzero(np.sign(yy[1:]) * np.sign(yy[:-1]) < 0)[0]
    if s.size < 2:
        return np.nan
    tc = tt[s] - yy[s] * (tt[s + 1] - tt[s]) / (yy[s + 1] - yy[s])
    return float(2 * np.pi / (2 * np.mean(np.diff(tc))))     # crossings are half a period apart


def fourier_frequency(t, y):
    """Dominant angular frequency of a record (resampled uniformly, mean removed, Hann window,
    zero-padded FFT, parabolic peak interpolation)."""
    n = len(t)
    tu = np.linspace(t[0], t[-1], n)
    yu = np.interp(tu, t, y)
    yu = (yu - yu.mean()) * np.hanning(n)
    pad = 8 * n
    spec = np.abs(np.fft.rfft(yu, pad))
    k = int(np.argmax(spec[1:])) + 1
    if 1 <= k < len(spec) - 1:
        a, b_, c = np.log(spec[k - 1:k + 2] + 1e-300)
        k = k + 0.5 * (a - c) / (a - 2 * b_ + c)
    return float(2 * np.pi * k / (pad * (tu[1] - tu[0])))


def hold(name, theta, resolution):
    """(first sample after the hold, noise sigma, rest mask) of a release record: the noise
    from the first and last HOLD_MIN samples (the wings held, then at rest; a clipped, flat
    hold alone would say 0), the hold the rest segment at the start.  ValueError if the
    record starts moving (no hold of HOLD_MIN samples)."""
    theta = np.asarray(theta, float)
    noise = max(float(np.std(np.diff(theta[:HOLD_MIN], 2)) / np.sqrt(6)),
                float(np.std(np.diff(theta[-HOLD_MIN:], 2)) / np.sqrt(6)),
                resolution / np.sqrt(12))
    rest = _rest(theta, noise, 9)
    start = int(np.argmin(rest)) if not rest.all() else len(theta)
    if start < HOLD_MIN:
        raise ValueError(f"{name}: no hold before the release (the record moves from its "
                         f"first samples: {start} at rest)")
    return start, noise, rest


def release(name, T, theta, resolution, saddle=0.0) -> Release:
    """Process one free release (dimensionless time T, angle rad)."""
    T, theta = np.asarray(T, float), np.asarray(theta, float)
    disc = {}
    bad = clipped(theta, resolution)
    disc["clipped samples"] = int(bad.sum())
    T, theta = T[~bad], theta[~bad]
    dt_med = float(np.median(np.diff(T)))
    disc["gaps (dropped frames)"] = int(np.sum(np.diff(T) > GAP * dt_med))
    start, noise, rest = hold(name, theta, resolution)
    # drift: the slope of the angle while the wings are stuck at the end (>= TAIL_MIN
    # samples of rest); the hold is too short to tell a drift from the noise
    tail = np.nonzero(~rest)[0]
    drift = 0.0
    if tail.size and tail[-1] + TAIL_MIN < len(theta):
        s_ = np.arange(tail[-1] + 1, len(theta))
        drift = float(np.polyfit(T[s_], theta[s_], 1)[0])
    else:
        disc["drift not estimated (no rest at the end)"] = 1
    theta = theta - drift * T
    t_rel = float(T[start - 1])
    th_rel = float(np.mean(theta[:start]))
    keep = T >= t_rel              # turning points after the release; the record keeps the hold
    Tr, yr = T[keep], theta[keep]
    tp, yp, sg, near_gap = turning_points(Tr, yr, noise, dt_med)
    disc["cycles with a turning point next to a gap"] = 0
    rows = []
    for j in range(len(tp) - 2):
        if near_gap[j:j + 3].any():
            disc["cycles with a turning point next to a gap"] += 1
            continue
        lo, hi = min(yp[j:j + 3]), max(yp[j:j + 3])
        amp = (abs(yp[j + 1] - yp[j]) + abs(yp[j + 2] - yp[j + 1])) / 4
        if amp < PROMINENCE * noise:
            continue
        center = (yp[j] + 2 * yp[j + 1] + yp[j + 2]) / 4
        rows.append({"cycle": j, "T": (tp[j] + tp[j + 2]) / 2, "amplitude": amp,
                     "center": center, "frequency": 2 * np.pi / (tp[j + 2] - tp[j]),
                     "frequency_crossings": _crossing_frequency(Tr, yr, tp[j], tp[j + 2], center),
                     "kind": "cross-well" if lo < saddle < hi else "in-well"})
    cycles = pd.DataFrame(rows)
    checks = {}
    inwell = cycles[cycles["kind"] == "in-well"] if len(cycles) else cycles
    if len(inwell) >= 3:
        m = (Tr >= inwell["T"].iloc[0]) & (Tr <= inwell["T"].iloc[-1])
        checks["frequency_fourier"] = fourier_frequency(Tr[m], yr[m])
        checks["frequency_cycles"] = float(inwell["frequency"].median())
        A, Tc = inwell["amplitude"].to_numpy(), inwell["T"].to_numpy()
        per_cycle = 2 * np.pi / checks["frequency_cycles"]      # envelope slopes x one period
        checks["log_decrement"] = float(-np.polyfit(Tc, np.log(A), 1)[0] * per_cycle)
        checks["amplitude_loss_per_cycle"] = float(-np.polyfit(Tc, A, 1)[0] * per_cycle)
    return Release(name, T, theta, t_rel, th_rel, noise, drift, cycles, checks, disc)


@dataclass(frozen=True)
class Steady:
    amplitude: float
    uncertainty: float
    periods_discarded: int


def steady_amplitude(t, y, period: float, tol: float, n_settled: int = 4):
    """The steady amplitude of a forced record: half peak-to-peak per forcing period; the
    first periods are discarded until n_settled consecutive ones agree within relative tol
    (then the mean of all later periods and its standard error).  None if never settled."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    n = int(np.floor((t[-1] - t[0]) / period))
    amps = []
    for j in range(n):
        m = (t >= t[0] + j * period) & (t < t[0] + (j + 1) * period)
        amps.append((y[m].max() - y[m].min()) / 2 if m.sum() > 3 else np.nan)
    amps = np.array(amps)
    noise = noise_sigma(y)
    for j in range(n - n_settled + 1):
        w = amps[j:j + n_settled]
        if np.all(np.isfinite(w)) and np.ptp(w) <= tol * np.mean(w) + 4 * noise:
            rest = amps[j:][np.isfinite(amps[j:])]
            err = np.std(rest, ddof=1) / np.sqrt(rest.size) if rest.size > 1 else 0.0
            err = float(np.hypot(err, noise))     # the single-sample noise as a floor
            return Steady(float(np.mean(rest)), float(err), j)
    return None
