"""Raw forced bench records (one drive frequency, or a swept sine) reduced to what the forced
theory predicts: the steady harmonics, when the transient ended, the period of the strobed
response, the well it stays in, and a measured frequency response.  The bench camera drops
frames and its tracker saturates, so everything at one drive frequency is a linear least-squares
fit on the record's own, uneven sample times (no FFT, no resampling): a dropped sample is one
equation fewer and a clipped one is excluded by a mask (`processing.clipped` makes it).

Phase convention (all functions): the drive is sin(omega t) in the caller's time t, and harmonic
k of a response is y_k(t) = |z_k| sin(k omega t + arg z_k), i.e. z_k = a_k + i b_k for the fit
a_k sin(k omega t) + b_k cos(k omega t), y_k = Im(z_k exp(i k omega t)).  arg z_1 is the phase of
the response relative to the drive (a lag is negative).  `frf_h1`'s H has the same meaning:
H(omega) = z_y / z_x.

- `sampling`: median rate, samples per drive period, Nyquist, gaps (steps > processing.GAP
  median steps), dropped fraction; refuses an aliased drive and fewer than
  MIN_SAMPLES_PER_PERIOD samples per period.
- `harmonics`: offset [+ linear drift] + harmonics 1..n of omega; harmonics above
  NYQUIST_FRACTION of the Nyquist of the median step are not fitted (NaN).  Standard errors:
  the LS covariance scaled by the residual variance RSS / (n - p), each coefficient inflated
  by the AR(1) ratio of spectral densities (1 - rho^2) / (1 - 2 rho cos(nu dt) + rho^2) at its
  frequency nu (0 for offset and drift: there it is identify's factor (1 + rho) / (1 - rho)),
  rho the residuals' lag-1 autocorrelation in [0, RHO_MAX], never deflating; amplitude and
  phase errors by first-order propagation.  Why a fit: at 7-10 samples per period no sample
  need fall near a peak, so half the peak-to-peak of one period's samples is low by
  1 - cos(pi / s) at worst (s samples per period: 10 % at 7, 5 % at 10) and by
  1 - sin(pi/s)/(pi/s) on average (3 % at 7, 1.6 % at 10); the fit uses every sample and has
  no such bias.
- `settled`: the fundamental fitted window by window (one drive period, widened when the
  sampling needs it); the steady state starts after the last window whose fundamental z_1 is
  farther than tol |z_ref| + SETTLE_SIGMAS standard errors from the steady z_ref (the mean over
  the settled windows): a relative amplitude change tol or a phase change tol rad.  A record
  whose last n_settled windows disagree so (growing, beating) is refused, saying by how much.
  A transient at another frequency (the free oscillation) counts through what it leaks into
  the windows' fundamental; a change slower than the last n_settled windows is not seen.
- `strobe` / `periodicity`: the Poincare section at drive phase omega t = phase (mod 2 pi).  A
  strobe value is the record's period-1 part (offset and up to STROBE_GLOBAL_HARMONICS
  harmonics fitted to the whole record) at the strobe time plus the remainder there, from a
  local LS fit over the drive period centred on it (polynomial up to the 4th degree, then
  harmonics, as many as the typical period's samples afford, STROBE_TREND); the global fit is
  repeated on the record less the local fits (STROBE_PASSES); dy/dt from the same fits unless
  a velocity channel v is given; standard errors from the noise pooled over the windows.  So a
  period-1 response is strobed exactly at 4 or more samples per period, where linear
  interpolation between samples would cut the peaks by up to 1 - cos(pi / s), and a
  subharmonic is followed locally (a noise-free period-2 strobe value is exact to ~1e-7 of the
  subharmonic's amplitude at 40 samples per period, ~1e-3 at 7.3; with 3 % of the samples
  dropped, to ~4e-4 and ~7e-3).  Period-n: the smallest
  n <= max_n for which every strobe point agrees with the one n later, in y and in v, within
  STROBE_SIGMAS standard errors of the difference plus STROBE_RTOL of the channel's range;
  "non-periodic" covers chaos, quasi-periodic motion and periods beyond max_n.
- `wells`: intra-well (right / left of the saddle) or cross-well; a side counts only when the
  record stays on it for WELL_PERSIST consecutive samples, so single-sample spikes across the
  saddle do not make a cross-well motion.
- `frf_h1`: H1 = S_xy / S_xx and the magnitude-squared coherence |S_xy|^2 / (S_xx S_yy) by Welch
  averaging (scipy.signal.csd, welch; Hann, half overlap) of the record cubically resampled onto
  its median step; unbiased by noise on the response y (not on the drive x), biased low by about
  the system's memory over the segment length (1 / (zeta omega_n) over nperseg steps: choose
  segments long against it).  Refuses gaps of more than FRF_MAX_DROPPED missing samples and
  records shorter than FRF_MIN_SEGMENTS segments.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.signal import csd, welch

from dipteran.experiment.processing import GAP

#: fewest samples per drive period accepted: at 4 the second harmonic sits at the Nyquist
#: frequency (sin 2 omega t vanishes at every sample of a uniform grid), below 4 it aliases to
#: (s - 2) omega at s samples per period (onto the fundamental at 3), so the second harmonic of
#: an asymmetric, in-well response would be read as fundamental amplitude; and a one-period
#: window would hold fewer samples than offset, sine, cosine and one residual degree of freedom
MIN_SAMPLES_PER_PERIOD = 4.0
#: cap on the residuals' lag-1 autocorrelation (as identify): beyond it the fit misses structure
#: and the AR(1) factor (above 6 in standard error) would be a guess
RHO_MAX = 0.95
#: harmonics are fitted up to this fraction of the Nyquist frequency: on a uniform grid the sine
#: and cosine of a harmonic at the Nyquist are one alternating sequence (collinear), and within
#: a fraction f of it they separate only over ~1 / f samples -- longer than a window of a few
#: periods for f < 5 %
NYQUIST_FRACTION = 0.95
#: the normal equations are solved directly below this condition number of X^T X (columns of
#: order one: offsets, sines, the drift scaled to [-1, 1]; it is the square of X's, so 1e10
#: leaves ~6 digits), by the slower SVD above it
GRAM_COND_MAX = 1e10
#: harmonics fitted in each window of `settled` (fewer when the sampling cannot resolve them):
#: their sampled sums over a window of non-integer samples per period do not vanish, so an
#: unfitted second or third harmonic would leak into the fundamental differently window by window
SETTLE_HARMONICS = 3
#: a window of `settled` holds at least this many samples per parameter, so that its residual
#: variance (the noise floor of the test) rests on as many degrees of freedom as parameters
WINDOW_SAMPLES_PER_PARAMETER = 2
#: noise floor of `settled`: a window agrees when within tol |z_ref| + this many standard errors
#: sqrt(var a_1 + var b_1) of its fundamental (3: Gaussian noise alone exceeds it with probability
#: e^-9 ~ 1e-4 per window for a known error; ~1e-3 measured with the error estimated per window)
SETTLE_SIGMAS = 3.0
#: harmonics of the record's period-1 part at the strobe (all below the Nyquist up to this): a
#: nonlinear response's harmonics beyond the 20th are far below the noise
STROBE_GLOBAL_HARMONICS = 20
#: polynomial degrees of the local fit of the remainder at a strobe time, in the order they are
#: afforded: they follow what is not periodic over one drive period (half a cycle of a period-2
#: subharmonic: at 7.3 samples per period, where 6 or 7 samples afford no harmonic beside them,
#: the quartic meets it at the centre within 0.06 % of its amplitude, a line within 4 %)
STROBE_TREND = (0, 1, 2, 3, 4)
#: passes of the strobe's global fit: the second on the record less the local fits of the first
#: (with 3 % dropped samples a period-2 subharmonic leaked ~1 % of its amplitude into the first,
#: an error common to all strobe values; 0.03 % after the second)
STROBE_PASSES = 2
#: residual degrees of freedom left in each local fit at a strobe time: few, since the noise is
#: pooled over all the windows (a one-period window of 6 samples affords the quartic).  All
#: windows fit the model the typical window affords (a window with fewer samples gives no point):
#: models that vary with the dropped samples would scatter the strobe points by their bias
STROBE_MIN_DOF = 1
#: harmonics of the local fit of the remainder, when the period's samples afford them: they
#: follow the faster odd multiples of omega / 2 of a period-2 response
STROBE_HARMONICS = 5
#: strobe points n apart agree within this many standard errors of their difference: every pair
#: must agree, and 5 sigma keeps a period-n record of ~1000 pairs from being split by the noise
STROBE_SIGMAS = 5.0
#: ... plus this fraction of the channel's range: the fit error of a noise-free record (round-off,
#: unfitted harmonics); a splitting smaller than it is not resolved
STROBE_RTOL = 1e-3
#: period-n is claimed only when each of the n strobe points came back at least this many times,
#: so that one chance near-return of a chaotic orbit is not taken for a cycle
PERIOD_REPEATS = 3
#: a side of the saddle counts only when held for this many consecutive samples: a noise spike
#: lasts one sample, a crossing into the other well at >= 7 samples per period lasts >= 3
WELL_PERSIST = 3
#: frf_h1 bridges at most this many consecutive dropped samples (a step of 3 median steps); a
#: longer gap would be filled by a cubic the record does not contain
FRF_MAX_DROPPED = 2
#: fewest averaged Welch segments: the coherence of K segments is biased up by ~1/K (exactly 1 for
#: one segment), and H1's scatter falls as 1/sqrt(K)
FRF_MIN_SEGMENTS = 4


@dataclass(frozen=True)
class Sampling:
    """How a record was sampled against its drive: median rate (samples per time unit), samples
    per drive period, the Nyquist angular frequency (pi x rate), the count of gaps (steps over
    processing.GAP median steps) and the fraction of samples missing from the median grid."""

    rate: float
    samples_per_period: float
    nyquist: float
    gaps: int
    dropped_fraction: float


@dataclass(frozen=True)
class Harmonics:
    """A harmonic fit y ~ offset [+ drift (t - t_ref)] + sum_k Im(z[k-1] exp(i k omega t)):
    harmonic k is |z_k| sin(k omega t + arg z_k).  z, amplitude_err, phase_err have n_harmonics
    entries, NaN for harmonics above NYQUIST_FRACTION of the Nyquist (not fitted).  cov:
    covariance of the parameters in the order [offset], [drift], a_1, b_1, a_2, b_2, ...
    (z_k = a_k + i b_k; drift per time unit; AR(1)-inflated).  rho: the residuals' lag-1
    autocorrelation (capped).  n_used / n_excluded: samples fitted / masked or non-finite."""

    omega: float
    z: np.ndarray
    amplitude_err: np.ndarray
    phase_err: np.ndarray
    offset: float
    drift: float
    t_ref: float
    residual_rms: float
    fraction_explained: float
    n_used: int
    n_excluded: int
    rho: float
    cov: np.ndarray

    @property
    def amplitude(self) -> np.ndarray:
        """|z_k|, k = 1..n_harmonics."""
        return np.abs(self.z)

    @property
    def phase(self) -> np.ndarray:
        """arg z_k (rad, in (-pi, pi]): phase of harmonic k relative to sin(k omega t)."""
        return np.angle(self.z)

    def evaluate(self, t) -> np.ndarray:
        """The fitted curve at times t."""
        t = np.asarray(t, float)
        out = self.offset + self.drift * (t - self.t_ref)
        for k, zk in enumerate(self.z, 1):
            if np.isfinite(zk):
                out = out + np.imag(zk * np.exp(1j * k * self.omega * t))
        return out

    def derivative(self, t) -> np.ndarray:
        """d/dt of the fitted curve at times t."""
        t = np.asarray(t, float)
        out = np.full(t.shape, self.drift)
        for k, zk in enumerate(self.z, 1):
            if np.isfinite(zk):
                out = out + k * self.omega * np.real(zk * np.exp(1j * k * self.omega * t))
        return out


@dataclass(frozen=True)
class Settling:
    """Where the steady state of a forced record starts: t_start (the start of the first settled
    window), periods_discarded (drive periods before it), and per window (periods_per_window
    drive periods from t_windows) the fundamental's amplitude and phase with standard errors
    (NaN: too few samples); amplitude_steady / phase_steady: the settled windows' mean."""

    t_start: float
    periods_discarded: int
    periods_per_window: int
    t_windows: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    amplitude_err: np.ndarray
    phase_err: np.ndarray
    amplitude_steady: float
    phase_steady: float


@dataclass(frozen=True)
class Strobe:
    """The Poincare section at drive phase omega t = phase (mod 2 pi): strobe times t, values y
    and v (dy/dt from the fits, or the given velocity channel); NaN where the strobe period holds
    too few samples (kept so that point j+n stays n periods on).  y_err, v_err: standard errors
    of what varies from point to point (the local fits; the period-1 part's error is common to
    all points and cancels between them)."""

    phase: float
    t: np.ndarray
    y: np.ndarray
    v: np.ndarray
    y_err: np.ndarray
    v_err: np.ndarray


@dataclass(frozen=True)
class Periodicity:
    """The period of the strobed response: n (None when non-periodic), label ("period-n" or
    "non-periodic"), the strobe points (t, y, v), and spread[n-1] for n = 1..max_n: the largest
    disagreement between strobe points n apart in units of its tolerance (<= 1: period-n)."""

    n: int | None
    label: str
    t: np.ndarray
    y: np.ndarray
    v: np.ndarray
    spread: np.ndarray


@dataclass(frozen=True)
class FRF:
    """A measured frequency response: angular frequencies omega (the record's time unit), H1
    (complex, y = |H| sin(omega t + arg H) for x = sin(omega t)) and the magnitude-squared
    coherence, from n_segments averaged Welch segments."""

    omega: np.ndarray
    H: np.ndarray
    coherence: np.ndarray
    n_segments: int


def _times(name, t) -> np.ndarray:
    """t as floats, refused unless finite and strictly increasing."""
    t = np.asarray(t, float)
    if t.ndim != 1 or t.size < 3:
        raise ValueError(f"record {name!r}: needs a 1-D time series of at least 3 samples, "
                         f"got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError(f"record {name!r}: non-finite sample times at indices "
                         f"{np.flatnonzero(~np.isfinite(t))[:5].tolist()}")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        raise ValueError(f"record {name!r}: sample times not strictly increasing at "
                         f"{bad.size} steps, first at index {bad[0]} (t = {t[bad[0]]:.6g} "
                         f"then {t[bad[0] + 1]:.6g})")
    return t


def sampling(name: str, t, omega: float) -> Sampling:
    """The sampling of a record driven at angular frequency omega; refused when the drive is at
    or above the Nyquist frequency, or resolved by fewer than MIN_SAMPLES_PER_PERIOD samples."""
    t = _times(name, t)
    if not omega > 0:
        raise ValueError(f"record {name!r}: the drive frequency must be positive, got {omega!r}")
    dt = np.diff(t)
    step = float(np.median(dt))
    rate = 1.0 / step
    spp = 2 * np.pi / (omega * step)
    expected = (t[-1] - t[0]) / step + 1
    s = Sampling(rate, float(spp), float(np.pi * rate), int(np.sum(dt > GAP * step)),
                 float(max(0.0, 1 - t.size / expected)))
    if spp <= 2:
        raise ValueError(f"record {name!r}: the drive frequency omega = {omega:.6g} is at or above "
                         f"the Nyquist frequency {s.nyquist:.6g} of its sampling rate {rate:.6g} "
                         f"samples per time unit ({spp:.3g} samples per drive period): the "
                         f"response is aliased; sample faster or drive slower")
    if spp < MIN_SAMPLES_PER_PERIOD:
        raise ValueError(f"record {name!r}: {spp:.3g} samples per drive period (omega = "
                         f"{omega:.6g}, sampling rate {rate:.6g}); at least "
                         f"{MIN_SAMPLES_PER_PERIOD:g} are needed, below that the second harmonic "
                         f"aliases onto the fundamental")
    return s


@dataclass(frozen=True)
class _LS:
    """An internal least-squares fit: polynomial columns ((t - t_ref) / scale)^d for d in
    `degrees`, then sine and cosine of each harmonic in ks."""

    beta: np.ndarray
    cov: np.ndarray
    gram_inv: np.ndarray
    ks: np.ndarray
    degrees: tuple
    omega: float
    t_ref: float
    scale: float
    resid: np.ndarray
    y: np.ndarray
    rho: float
    n_excluded: int


def _design(t, omega, ks, degrees, t_ref, scale, derivative=False):
    """Design matrix (or its time derivative) of the polynomial `degrees` and harmonics ks."""
    t = np.atleast_1d(np.asarray(t, float))
    u = (t - t_ref) / scale
    d = np.asarray(degrees, float)
    X = np.empty((t.size, d.size + 2 * len(ks)))
    if derivative:
        X[:, :d.size] = d * u[:, None] ** np.maximum(d - 1, 0) / scale
    else:
        X[:, :d.size] = u[:, None] ** d
    w = np.asarray(ks, float) * omega
    s, c = np.sin(t[:, None] * w), np.cos(t[:, None] * w)
    X[:, d.size::2], X[:, d.size + 1::2] = (w * c, -w * s) if derivative else (s, c)
    return X


def _ar1_factors(rho, nu, step):
    """Standard-error factors sqrt((1 - rho^2) / (1 - 2 rho cos(nu step) + rho^2)), >= 1."""
    ratio = (1 - rho**2) / (1 - 2 * rho * np.cos(np.asarray(nu) * step) + rho**2)
    return np.sqrt(np.maximum(ratio, 1.0))


def _fit(name, t, y, omega, n_harmonics, degrees, mask, t_ref=None) -> _LS:
    """Least-squares fit of a polynomial (`degrees`) and harmonics 1..n_harmonics below the
    Nyquist."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if t.shape != y.shape or t.ndim != 1:
        raise ValueError(f"record {name!r}: times {t.shape} and values {y.shape} differ in shape")
    keep = np.isfinite(t) & np.isfinite(y)
    if mask is not None:
        mask = np.asarray(mask, bool)
        if mask.shape != t.shape:
            raise ValueError(f"record {name!r}: mask {mask.shape} and record {t.shape} differ")
        keep &= ~mask
    order = np.argsort(t[keep], kind="stable")
    tt, yy = t[keep][order], y[keep][order]
    if tt.size < 3:
        raise ValueError(f"record {name!r}: {tt.size} usable samples")
    step = float(np.median(np.diff(tt)))
    ks = np.arange(1, min(n_harmonics, _below_nyquist(2 * np.pi / (omega * step))) + 1)
    if ks.size == 0 and n_harmonics > 0:
        raise ValueError(f"record {name!r}: the drive frequency omega = {omega:.6g} is at or above "
                         f"the Nyquist frequency {np.pi / step:.6g} of its samples")
    p = len(degrees) + 2 * ks.size
    if p == 0 or tt.size <= p:
        raise ValueError(f"record {name!r}: {tt.size} usable samples for {p} parameters")
    t_ref = float((tt[0] + tt[-1]) / 2) if t_ref is None else float(t_ref)
    scale = float(max(np.max(np.abs(tt - t_ref)), step))
    X = _design(tt, omega, ks, degrees, t_ref, scale)
    gram = X.T @ X
    if np.linalg.cond(gram) < GRAM_COND_MAX:
        gram_inv = np.linalg.inv(gram)
        beta = gram_inv @ (X.T @ yy)
    else:                               # nearly collinear columns: the truncated SVD route
        beta, *_ = np.linalg.lstsq(X, yy, rcond=1 / np.sqrt(GRAM_COND_MAX))
        gram_inv = np.linalg.pinv(gram, rcond=1 / GRAM_COND_MAX)
    resid = yy - X @ beta
    s2 = float(resid @ resid) / (tt.size - p)
    den = float(resid @ resid)
    rho = float(np.clip(resid[1:] @ resid[:-1] / den, 0.0, RHO_MAX)) if den > 0 else 0.0
    nu = np.r_[np.zeros(len(degrees)), np.repeat(ks * omega, 2)]
    f = _ar1_factors(rho, nu, step)
    cov = s2 * gram_inv * np.outer(f, f)
    return _LS(beta, cov, gram_inv, ks, tuple(degrees), float(omega), t_ref, scale, resid, yy, rho,
               int(t.size - tt.size))


def harmonics(t, y, omega: float, n_harmonics: int = 5, *, offset: bool = True,
              drift: bool = False, mask=None, name: str = "record") -> Harmonics:
    """Least-squares harmonics of the drive in y(t) (uneven times, gaps allowed); `mask` marks
    samples to exclude (True: e.g. processing.clipped), NaN values are excluded too."""
    ls = _fit(name, t, y, omega, n_harmonics, (0,) * offset + (1,) * drift, mask)
    j = int(offset) + int(drift)
    a, b = ls.beta[j::2], ls.beta[j + 1::2]
    va, vb = np.diag(ls.cov)[j::2], np.diag(ls.cov)[j + 1::2]
    cab = np.array([ls.cov[j + 2 * i, j + 2 * i + 1] for i in range(ls.ks.size)])
    amp2 = a**2 + b**2
    with np.errstate(divide="ignore", invalid="ignore"):
        amp_err = np.sqrt((a**2 * va + b**2 * vb + 2 * a * b * cab) / amp2)
        ph_err = np.sqrt((b**2 * va + a**2 * vb - 2 * a * b * cab) / amp2**2)
    z = np.full(n_harmonics, np.nan + 0j)
    ae, pe = np.full(n_harmonics, np.nan), np.full(n_harmonics, np.nan)
    z[ls.ks - 1], ae[ls.ks - 1], pe[ls.ks - 1] = a + 1j * b, amp_err, ph_err
    scale = np.ones(ls.beta.size)
    if drift:
        scale[int(offset)] = 1 / ls.scale          # the drift per time unit
    var_y = float(np.var(ls.y))
    return Harmonics(
        omega=float(omega), z=z, amplitude_err=ae, phase_err=pe,
        offset=float(ls.beta[0]) if offset else 0.0,
        drift=float(ls.beta[int(offset)] / ls.scale) if drift else 0.0,
        t_ref=ls.t_ref, residual_rms=float(np.sqrt(np.mean(ls.resid**2))),
        fraction_explained=float(1 - np.var(ls.resid) / var_y) if var_y > 0 else float("nan"),
        n_used=int(ls.y.size), n_excluded=ls.n_excluded, rho=ls.rho,
        cov=ls.cov * np.outer(scale, scale))


def _below_nyquist(spp: float) -> int:
    """How many harmonics lie below NYQUIST_FRACTION of the Nyquist at spp samples per period."""
    return int(np.ceil(NYQUIST_FRACTION * spp / 2) - 1)


def _settle_harmonics(spp: float) -> int:
    """Harmonics of a window fit: SETTLE_HARMONICS, or as many as lie below the Nyquist."""
    return min(SETTLE_HARMONICS, _below_nyquist(spp))


def settled(name: str, t, y, omega: float, *, n_settled: int = 4, tol: float = 0.02,
            window: int = 1, mask=None) -> Settling:
    """Where the transient of a forced record ends (see the module); refused when the record
    is too short for n_settled windows or its last n_settled windows still disagree."""
    s = sampling(name, t, omega)
    t, y = np.asarray(t, float), np.asarray(y, float)
    keep = np.isfinite(y) if mask is None else np.isfinite(y) & ~np.asarray(mask, bool)
    period = 2 * np.pi / omega
    nh = _settle_harmonics(s.samples_per_period)
    p = 2 + 2 * nh
    w = int(max(window, np.ceil(WINDOW_SAMPLES_PER_PARAMETER * p / s.samples_per_period)))
    span = w * period
    n_w = int(np.floor((t[-1] - t[0]) / span + 1e-9))
    if n_w < n_settled:
        raise ValueError(f"record {name!r} holds {(t[-1] - t[0]) / period:.1f} drive periods, "
                         f"{n_w} windows of {w}; telling a steady state needs {n_settled} "
                         f"windows: record longer")
    starts = t[0] + span * np.arange(n_w)
    z = np.full(n_w, np.nan + 0j)
    se = np.full(n_w, np.nan)
    amp_err, ph_err = np.full(n_w, np.nan), np.full(n_w, np.nan)
    for j, t0 in enumerate(starts):
        sel = keep & (t >= t0) & (t < t0 + span)
        if sel.sum() < WINDOW_SAMPLES_PER_PARAMETER * p:
            continue                    # too many dropped or masked samples: no information
        h = harmonics(t[sel], y[sel], omega, nh, drift=True, name=name)
        z[j], amp_err[j], ph_err[j] = h.z[0], h.amplitude_err[0], h.phase_err[0]
        j0 = 2                          # a_1, b_1 follow offset and drift in cov
        se[j] = np.sqrt(h.cov[j0, j0] + h.cov[j0 + 1, j0 + 1])
    idx = np.flatnonzero(np.isfinite(z))
    if idx.size < n_settled:
        raise ValueError(f"record {name!r}: {idx.size} of its {n_w} windows hold enough samples; "
                         f"telling a steady state needs {n_settled}")

    tail = idx[-n_settled:]
    se_steady = float(np.median(se[tail]))

    def agree(ref):
        # a window fitted much worse than the record's last ones (a transient that the
        # harmonics do not follow inflates its residuals, hence its error) does not count
        return (np.abs(z - ref) <= tol * np.abs(ref) + SETTLE_SIGMAS * se) & \
            (se <= SETTLE_SE_RATIO * se_steady)

    ref = np.mean(z[tail])
    if not agree(ref)[tail].all():
        amp = np.abs(z[tail])
        dphi = np.angle(z[tail] / ref)
        raise ValueError(f"record {name!r} does not settle: the fundamental amplitude still "
                         f"changes by {100 * np.ptp(amp) / np.mean(amp):.0f} % and its phase "
                         f"by {np.ptp(dphi):.3f} rad over its last {n_settled * w} drive periods "
                         f"(tolerance {100 * tol:g} % plus {SETTLE_SIGMAS:g} standard errors); "
                         f"record longer or discard it")
    start = 0
    for _ in range(5):                  # the reference: the mean of the settled windows
        ok = agree(ref)
        bad = idx[~ok[idx]]
        start = int(bad[-1] + 1) if bad.size else 0
        if start > idx[-n_settled]:     # the settled reference leaves the tail unsettled
            raise ValueError(f"record {name!r} does not settle: its last {n_settled * w} drive "
                             "periods disagree with the mean of its settled windows (tolerance "
                             f"{100 * tol:g} % plus {SETTLE_SIGMAS:g} standard errors); record "
                             "longer or discard it")
        new = np.mean(z[idx[idx >= start]])
        if new == ref:
            break
        ref = new
    return Settling(float(starts[start]), start * w, w, starts, np.abs(z), np.angle(z),
                    amp_err, ph_err, float(np.abs(ref)), float(np.angle(ref)))


#: a window whose fundamental's standard error exceeds this many times the median of the last
#: n_settled windows' is fitted too poorly to count as settled (set above the scatter of
#: noise-only errors between windows, ~1.5x at 16 samples, far below a transient's ~10-100x)
SETTLE_SE_RATIO = 3.0
#: window lengths (drive periods) tried in turn by `steady_start`: a period-n response has a
#: fundamental that repeats every n periods, so it settles in windows of n periods
SETTLE_WINDOWS = (1, 2, 3, 4, 6, 8)


def steady_start(name: str, t, y, omega: float, *, mask=None) -> Settling:
    """`settled` with the shortest window of SETTLE_WINDOWS over which the record settles (a
    subharmonic response settles over its own period); the first (one-period) refusal if
    none does."""
    errors = []
    for w in SETTLE_WINDOWS:
        try:
            return settled(name, t, y, omega, window=w, mask=mask)
        except ValueError as e:
            errors.append(e)
    raise errors[0]


def _strobe_channel(name, t, y, omega, times, keep):
    """Value and dy/dt at each strobe time with their standard errors: the record's period-1
    part (global fit) plus a local fit of the remainder over the drive period centred there;
    NaN where that period holds too few samples.  The global fit is repeated once on the record
    less the local fits, so that what is not period-1 (a subharmonic) does not leak into it
    through the dropped samples.  Standard errors: of the local fits, the noise pooled over all
    windows (the global part's error is common to all strobe points)."""
    half = np.pi / omega
    near = np.full(t.size, -1)                  # the strobe window of each sample
    for j, tc in enumerate(times):
        near[keep & (np.abs(t - tc) <= half)] = j
    counts = np.bincount(near[near >= 0], minlength=times.size)
    room = int(np.median(counts[counts > 0])) - STROBE_MIN_DOF if counts.any() else 0
    degrees = STROBE_TREND[:max(room, 0)]       # one model for all windows: the typical one's
    nh = min(STROBE_HARMONICS, (room - len(degrees)) // 2) if room > len(degrees) else 0
    need = len(degrees) + 2 * nh + STROBE_MIN_DOF
    local = np.zeros(t.size)                    # the local fits' remainder at each sample
    for _ in range(STROBE_PASSES):
        use = keep & (near >= 0) if np.any(local) else keep
        glob = _fit(name, t[use], y[use] - local[use], omega, STROBE_GLOBAL_HARMONICS, (0,), None)
        rest = y - _design(t, omega, glob.ks, (0,), glob.t_ref, glob.scale) @ glob.beta
        out = np.full((4, times.size), np.nan)  # value, d/dt, and their leverages
        rss = dof = lag = 0.0
        for j, tc in enumerate(times):
            sel = near == j
            if counts[j] < need or len(degrees) < 2:
                continue                        # a window short of samples: no strobe point
            ls = _fit(name, t[sel], rest[sel], omega, nh, degrees, None, t_ref=tc)
            local[sel] = _design(t[sel], omega, ls.ks, ls.degrees, tc, ls.scale) @ ls.beta
            for row, deriv in ((0, False), (1, True)):
                g = _design(tc, omega, ls.ks, ls.degrees, tc, ls.scale, deriv)[0]
                g0 = _design(tc, omega, glob.ks, (0,), glob.t_ref, glob.scale, deriv)[0]
                out[row, j], out[row + 2, j] = g0 @ glob.beta + g @ ls.beta, g @ ls.gram_inv @ g
            rss += float(ls.resid @ ls.resid)
            lag += float(ls.resid[1:] @ ls.resid[:-1])
            dof += ls.resid.size - ls.beta.size
    # the noise pooled over the windows (a few degrees of freedom each would make a noisy
    # tolerance), AR(1)-inflated at zero frequency as in identify
    rho = float(np.clip(lag / rss, 0.0, RHO_MAX)) if rss > 0 else 0.0
    s2 = (rss / dof if dof > 0 else np.nan) * (1 + rho) / (1 - rho)
    return out[0], np.sqrt(s2 * out[2]), out[1], np.sqrt(s2 * out[3])


def strobe(t, y, omega: float, phase: float = 0.0, v=None, *, mask=None,
           name: str = "record") -> Strobe:
    """The strobe points (Poincare section) at drive phase omega t = phase (mod 2 pi), one per
    drive period whose centred window lies inside the record (see the module)."""
    sampling(name, t, omega)
    t, y = np.asarray(t, float), np.asarray(y, float)
    keep = np.isfinite(y) if mask is None else np.isfinite(y) & ~np.asarray(mask, bool)
    half = np.pi / omega
    m = np.arange(np.ceil((omega * (t[0] + half) - phase) / (2 * np.pi) - 1e-9),
                  np.floor((omega * (t[-1] - half) - phase) / (2 * np.pi) + 1e-9) + 1)
    times = (phase + 2 * np.pi * m) / omega
    ys, ye, vs, ve = _strobe_channel(name, t, y, omega, times, keep)
    if v is not None:
        v = np.asarray(v, float)
        vs, ve, _, _ = _strobe_channel(name, t, v, omega, times, keep & np.isfinite(v))
    return Strobe(float(phase), times, ys, vs, ye, ve)


def periodicity(t, y, omega: float, *, max_n: int = 8, v=None, phase: float = 0.0, mask=None,
                rtol: float = STROBE_RTOL, name: str = "record") -> Periodicity:
    """Period-n of the strobed response (pass the steady window, e.g. t >= Settling.t_start):
    the smallest n <= max_n whose strobe points n apart all agree (see the module)."""
    s = strobe(t, y, omega, phase, v, mask=mask, name=name)
    need = (PERIOD_REPEATS + 1) * max_n
    if s.t.size < need:
        raise ValueError(f"record {name!r}: {s.t.size} strobe points; telling period-1 to "
                         f"period-{max_n} needs {need} ({PERIOD_REPEATS} returns each): record "
                         f"longer or lower max_n")
    yr = np.asarray(y, float)
    y_range = float(np.nanmax(yr) - np.nanmin(yr))
    v_range = float(np.nanmax(v) - np.nanmin(v)) if v is not None else omega * y_range
    spread = np.full(max_n, np.nan)
    for n in range(1, max_n + 1):
        dy = np.abs(s.y[n:] - s.y[:-n])
        dv = np.abs(s.v[n:] - s.v[:-n])
        ty = STROBE_SIGMAS * np.hypot(s.y_err[n:], s.y_err[:-n]) + rtol * y_range
        tv = STROBE_SIGMAS * np.hypot(s.v_err[n:], s.v_err[:-n]) + rtol * v_range
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.fmax(dy / ty, dv / tv)
        if np.isfinite(r).sum() >= PERIOD_REPEATS * n:
            spread[n - 1] = np.nanmax(r)
    hit = np.flatnonzero(spread <= 1)
    n = int(hit[0] + 1) if hit.size else None
    return Periodicity(n, f"period-{n}" if n else "non-periodic", s.t, s.y, s.v, spread)


def wells(y, saddle: float = 0.0, *, persist: int = WELL_PERSIST, name: str = "record") -> str:
    """"intra-well (right)" (above the saddle), "intra-well (left)" or "cross-well": the sides
    the record holds for at least `persist` consecutive samples (NaN and on-saddle samples
    skipped), so that isolated spikes across the saddle do not count."""
    y = np.asarray(y, float)
    side = np.sign(y[np.isfinite(y)] - saddle)
    side = side[side != 0]
    if side.size == 0:
        raise ValueError(f"record {name!r}: no finite sample off the saddle {saddle:g}")
    cut = np.r_[0, np.flatnonzero(np.diff(side)) + 1, side.size]
    held = {float(side[i]) for i, j in zip(cut[:-1], cut[1:]) if j - i >= persist}
    if not held:
        raise ValueError(f"record {name!r}: it never stays {persist} consecutive samples on one "
                         f"side of the saddle {saddle:g}")
    if held == {1.0}:
        return "intra-well (right)"
    if held == {-1.0}:
        return "intra-well (left)"
    return "cross-well"


def frf_h1(t, x, y, *, nperseg: int | None = None, name: str = "record") -> FRF:
    """H1 frequency response (and coherence) of response y to drive x from a swept-sine or
    broadband record (see the module); refused across long gaps or when too short."""
    t = _times(name, t)
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.shape != t.shape or y.shape != t.shape:
        raise ValueError(f"record {name!r}: times {t.shape}, drive {x.shape} and response "
                         f"{y.shape} differ in shape")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError(f"record {name!r}: non-finite drive or response samples (drop them: "
                         f"the record is resampled)")
    dt = np.diff(t)
    step = float(np.median(dt))
    worst = int(np.argmax(dt))
    missing = int(round(dt[worst] / step)) - 1
    if missing > FRF_MAX_DROPPED:
        raise ValueError(f"record {name!r}: a gap of {dt[worst] / step:.1f} median steps at t = "
                         f"{t[worst]:.6g}; resampling would invent {missing} samples in a row "
                         f"(at most {FRF_MAX_DROPPED} are bridged): split the record there")
    n = int(np.floor((t[-1] - t[0]) / step + 1e-9)) + 1
    if n == t.size and np.allclose(dt, step, rtol=1e-9, atol=0):
        xu, yu = x, y                   # already on its median grid
    else:
        tu = t[0] + step * np.arange(n)
        xu, yu = CubicSpline(t, x)(tu), CubicSpline(t, y)(tu)
    nperseg = int(n // 8 if nperseg is None else nperseg)
    hop = nperseg - nperseg // 2
    segments = 1 + (n - nperseg) // hop if n >= nperseg and nperseg > 1 else 0
    if segments < FRF_MIN_SEGMENTS:
        raise ValueError(f"record {name!r}: {n} samples make {segments} half-overlapping "
                         f"segments of {nperseg}; the coherence needs at least "
                         f"{FRF_MIN_SEGMENTS}: record longer or shorter segments")
    fs = 1.0 / step
    f, pxx = welch(xu, fs, nperseg=nperseg)
    _, pyy = welch(yu, fs, nperseg=nperseg)
    _, pxy = csd(xu, yu, fs, nperseg=nperseg)
    with np.errstate(divide="ignore", invalid="ignore"):
        H = np.where(pxx > 0, pxy / pxx, np.nan)
        coh = np.where((pxx > 0) & (pyy > 0), np.abs(pxy)**2 / (pxx * pyy), np.nan)
    return FRF(2 * np.pi * f, H, coh, int(segments))
