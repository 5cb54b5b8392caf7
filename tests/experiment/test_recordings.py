"""Raw forced records against answers known in closed form or by an independent route: a
harmonic record (offset, drift, three harmonics) with noise, dropped samples and clipped peaks,
and the coverage of its 68 % intervals over 200 noise seeds, white and AR(1); a transient with
an exponential envelope (its settling time analytically); the steady response of a linear
oscillator (its transfer function); subharmonics and the Duffing oscillator's documented
period-1 / period-5 / chaotic responses (chaos confirmed by the divergence of two nearby
orbits); the H1 estimate of a swept linear oscillator (its analytic FRF)."""
import numpy as np
import pytest
from scipy import signal
from scipy.integrate import solve_ivp

from dipteran.experiment import processing, recordings as R

W = 1.3                                         # drive angular frequency of the harmonic record
OFFSET, DRIFT = 0.2, 1e-3
TRUTH = ((0.5, 0.7), (0.05, -1.0), (0.02, 2.0))  # (amplitude, phase) of harmonics 1..3
AMP = np.array([a for a, _ in TRUTH])
PHASE = np.array([p for _, p in TRUTH])


def _wrap(x):
    return np.angle(np.exp(1j * np.asarray(x)))


def _record(seed, noise=0.01, drop=0.03, rho=0.0, clip=None):
    """y = OFFSET + DRIFT t + sum_k A_k sin(k W t + phi_k) + noise (white or AR(1) with lag-1
    correlation rho), jittered start, 3 % of samples dropped, optionally clipped from above."""
    rng = np.random.default_rng(seed)
    t = np.arange(0, 200, 0.1) + rng.uniform(0, 0.1)
    t = t[rng.random(t.size) > drop]
    y = OFFSET + DRIFT * t + sum(a * np.sin(k * W * t + p) for k, (a, p) in enumerate(TRUTH, 1))
    e = rng.normal(0, 1, t.size + 200)
    e = signal.lfilter([np.sqrt(1 - rho**2)], [1, -rho], e)[200:]     # stationary after burn-in
    y = y + noise * e
    return t, (y if clip is None else np.minimum(y, clip))


# ---- sampling ------------------------------------------------------------------------------

def test_sampling_counts_samples_per_period_gaps_and_drops():
    rng = np.random.default_rng(0)
    t = np.arange(0, 20, 0.01)
    drop = rng.random(t.size) < 0.03
    drop[[0, -1]] = False
    s = R.sampling("s", t[~drop], 2 * np.pi * 5)
    # oracle: 100 samples per time unit, 5 cycles per time unit -> 20 per period
    assert s.rate == pytest.approx(100)
    assert s.samples_per_period == pytest.approx(20)
    assert s.nyquist == pytest.approx(np.pi * 100)
    runs = np.sum(np.diff(np.r_[0, drop.astype(int)]) == 1)     # runs of dropped samples
    assert s.gaps == runs
    assert s.dropped_fraction == pytest.approx(drop.mean(), abs=1e-3)


def test_a_drive_above_nyquist_is_refused_by_name():
    t = np.arange(0, 10, 0.01)                  # 100 samples per time unit
    with pytest.raises(ValueError, match=r"'fast-step'.*Nyquist.*sampling rate 100"):
        R.sampling("fast-step", t, 2 * np.pi * 0.6 * 100)   # drive at 0.6 x the sample rate
    with pytest.raises(ValueError, match=r"'coarse'.*3 samples per drive period"):
        R.sampling("coarse", t, 2 * np.pi * 100 / 3)
    assert R.sampling("ok", t, 2 * np.pi * 100 / 4).samples_per_period == pytest.approx(4)
    with pytest.raises(ValueError, match=r"'back'.*not strictly increasing"):
        R.sampling("back", np.r_[t[:50], t[48:]], 1.0)


# ---- harmonics -----------------------------------------------------------------------------

def test_harmonics_recover_a_noisy_drifting_record_with_drops_and_clipped_peaks():
    t, y = _record(5, clip=0.8)
    mask = processing.clipped(y, 1e-9)          # the tracker saturated at 0.8
    assert mask.sum() > 50
    h = R.harmonics(t, y, W, 3, drift=True, mask=mask)
    assert h.n_excluded == mask.sum()
    # oracle: the synthetic truth, within 3 standard errors
    assert np.all(np.abs(h.amplitude - AMP) <= 3 * h.amplitude_err)
    assert np.all(np.abs(_wrap(h.phase - PHASE)) <= 3 * h.phase_err)
    assert abs(h.drift - DRIFT) <= 3 * np.sqrt(h.cov[1, 1])
    assert abs(h.offset - (OFFSET + DRIFT * h.t_ref)) <= 3 * np.sqrt(h.cov[0, 0])
    assert h.residual_rms == pytest.approx(0.01, rel=0.1)
    assert h.fraction_explained > 0.999
    # the mask matters: the clipped peaks left in bias the fundamental by many standard errors
    raw = R.harmonics(t, y, W, 3, drift=True)
    assert abs(raw.amplitude[0] - AMP[0]) > 5 * raw.amplitude_err[0]
    # the fitted curve is the truth within the noise
    truth = OFFSET + DRIFT * t + sum(a * np.sin(k * W * t + p) for k, (a, p) in enumerate(TRUTH, 1))
    assert np.max(np.abs(h.evaluate(t) - truth)) < 0.005


@pytest.mark.parametrize("rho", [0.0, 0.7])
def test_68_percent_intervals_cover_the_truth_68_percent_of_the_time(rho):
    """200 seeds; the fraction within one standard error is binomial(200, 0.68): 0.58-0.78 is
    +-3 sigma.  rho = 0.7 checks the AR(1) inflation: without it the fundamental's standard
    error is 2.2x too small and the coverage ~0.35."""
    hits = []
    for seed in range(200):
        t, y = _record(1000 + seed, rho=rho)
        h = R.harmonics(t, y, W, 3, drift=True)
        hits.append(np.r_[np.abs(h.amplitude[:2] - AMP[:2]) <= h.amplitude_err[:2],
                          np.abs(_wrap(h.phase[:2] - PHASE[:2])) <= h.phase_err[:2],
                          abs(h.drift - DRIFT) <= np.sqrt(h.cov[1, 1])])
    coverage = np.mean(hits, axis=0)
    assert np.all((coverage >= 0.58) & (coverage <= 0.78)), coverage


@pytest.mark.parametrize("spp", [7.3, 9.7])
def test_half_peak_to_peak_is_low_at_few_samples_per_period_the_fit_is_not(spp):
    """The module's claim: per period, half the samples' peak-to-peak is low by
    1 - sin(pi/s)/(pi/s) on average (3 % at 7.3, 1.7 % at 9.7 samples per period) and up to
    1 - cos(pi/s); harmonics() is unbiased within its standard error."""
    rng = np.random.default_rng(7)
    period = 2 * np.pi / W
    t = np.arange(0, 100 * period, period / spp)
    y = np.sin(W * t + 0.3) + rng.normal(0, 1e-3, t.size)
    half = np.array([np.ptp(y[(t >= j * period) & (t < (j + 1) * period)]) / 2
                     for j in range(99)])
    x = np.pi / spp
    assert np.mean(half) == pytest.approx(np.sin(x) / x, abs=0.005)      # oracle: the mean bias
    assert np.mean(half) < 0.985
    assert np.min(half) >= np.cos(x) - 0.005                            # the worst case
    h = R.harmonics(t, y, W)
    assert abs(h.amplitude[0] - 1) <= 3 * h.amplitude_err[0]
    assert abs(h.amplitude[0] - 1) < 2e-4
    assert abs(h.phase[0] - 0.3) <= 3 * h.phase_err[0]
    k_nyquist = R.NYQUIST_FRACTION * spp / 2    # harmonics at or near the Nyquist: not fitted
    assert np.all(np.isnan(h.z[np.arange(1, 6) >= k_nyquist]))
    assert np.all(np.isfinite(h.z[np.arange(1, 6) < k_nyquist]))


def test_harmonics_refuses_a_bad_mask_and_too_few_samples_by_name():
    t, y = _record(1)
    with pytest.raises(ValueError, match="'short'"):
        R.harmonics(t[:6], y[:6], W, 3, drift=True, name="short")
    with pytest.raises(ValueError, match="'m'.*mask"):
        R.harmonics(t, y, W, mask=np.zeros(3, bool), name="m")


# ---- settled -------------------------------------------------------------------------------

def _enveloped(seed, spp=50.0, w=0.9, a=0.3, b=0.2, tau=15.0, periods=40):
    rng = np.random.default_rng(seed)
    period = 2 * np.pi / w
    t = np.arange(0, periods * period, period / spp)
    t = t[rng.random(t.size) > 0.03]
    return t, (a + b * np.exp(-t / tau)) * np.sin(w * t + 0.4) + rng.normal(0, 1e-3, t.size)


def test_settled_finds_the_end_of_a_decaying_transient():
    """Oracle: with the response (A + B e^{-t/tau}) sin(w t + phi) a window's fundamental exceeds
    A by B e^{-t_mid/tau}, so the first settled window has its middle at tau ln(B / (tol A))."""
    w, a, b, tau, tol = 0.9, 0.3, 0.2, 15.0, 0.02
    period = 2 * np.pi / w
    t, y = _enveloped(4)
    s = R.settled("step-4", t, y, w, tol=tol)
    t_mid = tau * np.log(b / (tol * a))
    assert abs(s.t_start + period / 2 - t_mid) <= period
    assert s.periods_discarded == round(s.t_start / period)
    assert s.amplitude_steady == pytest.approx(a, rel=tol)
    assert s.phase_steady == pytest.approx(0.4, abs=tol)
    # at 7.3 samples per period the windows widen (3 periods) but the start is the same
    t, y = _enveloped(5, spp=7.3)
    s = R.settled("step-5", t, y, w, tol=tol)
    assert s.periods_per_window == 3
    assert abs(s.t_start + 1.5 * period - t_mid) <= 1.5 * period


def test_steady_response_of_a_linear_oscillator_is_its_transfer_function():
    """Oracle: x'' + 2 zeta wn x' + wn^2 x = sin(w t) from rest settles to Im(H e^{i w t}),
    H = 1 / (wn^2 - w^2 + 2 i zeta wn w) (simulated exactly for piecewise-linear input: FOH)."""
    wn, zeta, w = 2 * np.pi, 0.1, 0.8 * 2 * np.pi
    fine = 1e-3
    tf = np.arange(0, 40.0, fine)
    num, den, _ = signal.cont2discrete(([1.0], [1.0, 2 * zeta * wn, wn**2]), fine, method="foh")
    y = signal.lfilter(np.ravel(num), np.ravel(den), np.sin(w * tf))[::25]
    t = tf[::25]
    y = y + np.random.default_rng(3).normal(0, 1e-4, t.size)
    s = R.settled("linear", t, y, w)
    # the transient e^{-zeta wn t} falls below 2 % of the steady amplitude by ~ln(50)/(zeta wn)
    assert 0.5 * np.log(50) / (zeta * wn) < s.t_start < 1.5 * np.log(50) / (zeta * wn)
    steady = t >= s.t_start
    h = R.harmonics(t[steady], y[steady], w, 3)
    H = 1 / (wn**2 - w**2 + 2j * zeta * wn * w)
    assert abs(h.z[0] - H) < 3 * np.hypot(h.amplitude_err[0], abs(H) * h.phase_err[0]) \
        + 2e-3 * abs(H)


def test_a_transient_at_the_natural_frequency_is_discarded():
    rng = np.random.default_rng(4)
    period = 2 * np.pi / 0.9
    t = np.linspace(0, 60 * period, 6000)
    t = t[rng.random(t.size) > 0.03]
    y = 0.3 * np.sin(0.9 * t) + 0.2 * np.exp(-t / 15) * np.sin(1.7 * t)
    y = y + rng.normal(0, 1e-3, t.size)
    s = R.settled("natural", t, y, 0.9)
    assert s.periods_discarded >= 3
    assert s.amplitude_steady == pytest.approx(0.3, rel=0.005)
    assert np.all(np.abs(s.amplitude[s.t_windows >= s.t_start] - 0.3) < 0.02 * 0.3 + 1e-3)


def test_noise_alone_is_not_a_transient():
    """A steady record with noise 10 % of its amplitude: the windows' fundamentals scatter by
    ~2.5 % (more than tol), within the noise floor of SETTLE_SIGMAS standard errors."""
    rng = np.random.default_rng(6)
    w = 0.9
    t = np.linspace(0, 40 * 2 * np.pi / w, 2000)
    y = 0.3 * np.sin(w * t + 0.4) + rng.normal(0, 0.03, t.size)
    s = R.settled("noisy", t, y, w)
    assert np.std(s.amplitude) > 0.02 * 0.3          # the scatter exceeds tol ...
    assert s.periods_discarded <= 1                  # ... and is not taken for a transient
    assert s.amplitude_steady == pytest.approx(0.3, abs=3 * np.mean(s.amplitude_err) / np.sqrt(40))


def test_beating_growing_and_short_records_are_refused_by_name():
    w = 0.9
    t = np.linspace(0, 40 * 2 * np.pi / w, 4000)
    with pytest.raises(ValueError, match=r"record 'beat' does not settle.*amplitude still "
                                         r"changes by \d+ %.*last 4 drive periods"):
        R.settled("beat", t, 0.3 * np.sin(w * t) + 0.1 * np.sin(1.1 * w * t), w)
    with pytest.raises(ValueError, match=r"'grow' does not settle.* 6 %"):
        R.settled("grow", t, (1 + t / 100) * np.sin(w * t), w)
    short = np.linspace(0, 3 * 2 * np.pi / w, 300)
    with pytest.raises(ValueError, match=r"'short' holds 3.0 drive periods"):
        R.settled("short", short, np.sin(w * short), w)


# ---- strobe and periodicity ----------------------------------------------------------------

@pytest.mark.parametrize("phase", [np.pi / 2, 1.0])
def test_strobe_values_are_exact_where_linear_interpolation_cuts_the_peak(phase):
    """Oracle: y = 0.7 sin(w t) + 0.1 sin(2 w t + 0.5) at w t = phase, and its derivative, at
    7.3 samples per period; at pi/2 (the peak) linear interpolation is ~3 % low."""
    rng = np.random.default_rng(8)
    w = 1.2
    period = 2 * np.pi / w
    t = np.arange(0, 30 * period, period / 7.3) + 0.01
    y = 0.7 * np.sin(w * t) + 0.1 * np.sin(2 * w * t + 0.5) + rng.normal(0, 1e-4, t.size)
    s = R.strobe(t, y, w, phase=phase, name="peaks")
    np.testing.assert_allclose(np.mod(w * s.t, 2 * np.pi), phase, atol=1e-9)
    assert s.t.size == 29
    y_true = 0.7 * np.sin(phase) + 0.1 * np.sin(2 * phase + 0.5)
    v_true = 0.7 * w * np.cos(phase) + 0.2 * w * np.cos(2 * phase + 0.5)
    # within the noise (1e-4 a sample)
    assert np.all(np.abs(s.y - y_true) <= 5 * s.y_err) and np.all(s.y_err < 1e-4)
    assert abs(np.mean(s.y) - y_true) < 3e-5
    assert np.all(np.abs(s.v - v_true) <= 5 * s.v_err) and np.all(s.v_err < 1e-3)
    if phase == np.pi / 2:
        linear = np.interp(s.t, t, y)
        assert np.mean(y_true - linear) > 0.01                  # linear interpolation: ~3 % low


def _periodic(kind, seed=1):
    rng = np.random.default_rng(seed)
    w = 1.2
    period = 2 * np.pi / w
    t = np.arange(0, 60 * period, period / 40) + 0.013
    t = t[rng.random(t.size) > 0.03]
    noise = rng.normal(0, 1e-3, t.size)
    y = {"period-1": 0.5 + 0.4 * np.sin(w * t + 0.3) + 0.05 * np.sin(2 * w * t),
         "period-2": 0.4 * np.sin(w * t + 0.3) + 0.1 * np.sin(w * t / 2 + 1.0),
         "period-2 (in v only)": 0.4 * np.sin(w * t + 0.3) + 0.1 * np.sin(w * t / 2),
         "period-3": 0.4 * np.sin(w * t + 0.3) + 0.1 * np.sin(w * t / 3 + 1.0)}[kind]
    return t, y + noise, w


@pytest.mark.parametrize("kind", ["period-1", "period-2", "period-2 (in v only)", "period-3"])
def test_periodicity_of_subharmonic_records(kind):
    t, y, w = _periodic(kind)
    p = R.periodicity(t, y, w, name=kind)
    assert p.label == kind.split(" ")[0]
    assert p.n == int(kind[7])
    assert p.spread[p.n - 1] <= 1 and np.all(p.spread[:p.n - 1] > 2)


@pytest.mark.parametrize("spp, phase", [(40, 0.0), (7.3, 1.0)])
def test_period_2_strobe_values_are_the_subharmonic_closed_form(spp, phase):
    """Oracle: 0.4 sin(w t + 0.3) + 0.1 sin(w t / 2 + 1) at w t_j = phase + 2 pi j, and its
    derivative, point by point within 5 standard errors; the mean over even and over odd j
    (where a bias of the local fit would alternate in sign) within the noise."""
    rng = np.random.default_rng(1)
    w = 1.2
    period = 2 * np.pi / w
    t = np.arange(0, 60 * period, period / spp) + 0.013
    t = t[rng.random(t.size) > 0.03]
    y = 0.4 * np.sin(w * t + 0.3) + 0.1 * np.sin(w * t / 2 + 1.0) + rng.normal(0, 1e-3, t.size)
    s = R.strobe(t, y, w, phase=phase)
    j = np.round((w * s.t - phase) / (2 * np.pi))
    y_true = 0.4 * np.sin(phase + 0.3) + 0.1 * np.sin(np.pi * j + phase / 2 + 1.0)
    v_true = 0.4 * w * np.cos(phase + 0.3) + 0.05 * w * np.cos(np.pi * j + phase / 2 + 1.0)
    ok = np.isfinite(s.y)
    assert ok.mean() > 0.95
    assert np.all(np.abs(s.y - y_true)[ok] <= 5 * s.y_err[ok])
    assert np.all(np.abs(s.v - v_true)[ok] <= 5 * s.v_err[ok])
    for parity in (0, 1):
        e = (s.y - y_true)[ok & (j % 2 == parity)]
        assert abs(np.mean(e)) < 4e-4                    # a line instead of the quartic: 1.5e-3
    assert R.periodicity(t, y, w, phase=phase).label == "period-2"


W_DUFFING = 1.2
#: x'' + 0.3 x' - x + x^3 = gamma cos(1.2 t), the textbook sequence (e.g. Jordan & Smith; the
#: Duffing-equation article of Wikipedia): gamma 0.2 period-1 in one well, 0.37 period-5, 0.5 chaos
#: (sin instead of cos: a quarter-period time shift, the same attractors)
GAMMAS = (0.2, 0.37, 0.5)


@pytest.fixture(scope="module")
def duffing():
    """x'' + 0.3 x' - x + x^3 = gamma sin(1.2 t) for each gamma, and a copy of the gamma = 0.5
    orbit started 1e-9 away; 40 periods of transient discarded, 80 kept at 30 samples/period."""
    period = 2 * np.pi / W_DUFFING
    g = np.array(GAMMAS + (0.5,))
    x0 = np.array([1.0, 0.0] * len(GAMMAS) + [1.0 + 1e-9, 0.0])

    def rhs(t, s):
        x, v = s[0::2], s[1::2]
        out = np.empty_like(s)
        out[0::2], out[1::2] = v, -0.3 * v + x - x**3 + g * np.sin(W_DUFFING * t)
        return out

    t = np.arange(0, 120 * period, period / 30)
    sol = solve_ivp(rhs, (0, t[-1]), x0, t_eval=t, rtol=1e-8, atol=1e-10, method="DOP853")
    keep = t >= 40 * period
    return t[keep], sol.y[:, keep]


@pytest.mark.parametrize("gamma, label, well", [(0.2, "period-1", "intra-well (right)"),
                                                (0.37, "period-5", "cross-well"),
                                                (0.5, "non-periodic", "cross-well")])
def test_duffing_responses_are_classified_as_documented(duffing, gamma, label, well):
    t, s = duffing
    i = GAMMAS.index(gamma)
    x, v = s[2 * i], s[2 * i + 1]
    xn = x + np.random.default_rng(i).normal(0, 1e-3, x.size)
    assert R.periodicity(t, xn, W_DUFFING, name=f"duffing {gamma}").label == label
    assert R.periodicity(t, xn, W_DUFFING, v=v).label == label      # the velocity channel
    assert R.wells(xn) == well


def test_the_chaotic_duffing_orbit_is_truly_non_periodic(duffing):
    """Independent route: two orbits started 1e-9 apart separate to the attractor's size
    (a periodic orbit, however long its period, would keep them together)."""
    _, s = duffing
    assert np.max(np.abs(s[4] - s[6])) > 0.5


def test_periodicity_needs_enough_strobe_points():
    t, y, w = _periodic("period-1")
    with pytest.raises(ValueError, match=r"'few'.*needs 32"):
        R.periodicity(t[t < 20 * 2 * np.pi / w], y[t < 20 * 2 * np.pi / w], w, name="few")


# ---- wells ---------------------------------------------------------------------------------

def test_wells_sides_and_spikes():
    rng = np.random.default_rng(9)
    t = np.arange(0, 100, 0.1)
    s = np.sin(1.3 * t)
    assert R.wells(0.5 + 0.3 * s) == "intra-well (right)"
    assert R.wells(-0.5 + 0.3 * s) == "intra-well (left)"
    assert R.wells(0.8 * s) == "cross-well"
    assert R.wells(1.5 + 0.3 * s, saddle=1.0) == "intra-well (right)"
    # near the saddle (0.05 above it at the bottom), noisy, with single-sample spikes across
    y = 0.25 + 0.2 * s + rng.normal(0, 0.005, t.size)
    spikes = rng.choice(np.arange(1, t.size - 1, 3), 20, replace=False)   # isolated
    y[spikes] = -0.3
    assert np.sum(y < 0) == 20
    assert R.wells(y) == "intra-well (right)"
    held = y.copy()
    held[500:503] = -0.3                        # three samples in a row: a visit to the left well
    assert R.wells(held) == "cross-well"
    with pytest.raises(ValueError, match="'empty'"):
        R.wells(np.full(5, np.nan), name="empty")


# ---- frf_h1 --------------------------------------------------------------------------------

WN, ZETA = 2 * np.pi, 0.1                      # 1 Hz, 10 % damping


def _sweep():
    """A linear chirp 0.1 -> 3 Hz over 2400 s through x'' + 2 zeta wn x' + wn^2 x = u, simulated
    at 200 Hz (FOH: exact for piecewise-linear input), recorded at 20 Hz with 3 % of samples
    dropped (never more than two in a row) and noise 5e-4 on the response."""
    rng = np.random.default_rng(2)
    fine, T = 0.005, 2400.0
    tf = np.arange(0, T, fine)
    u = signal.chirp(tf, f0=0.1, t1=T, f1=3.0, method="linear")
    num, den, _ = signal.cont2discrete(([1.0], [1.0, 2 * ZETA * WN, WN**2]), fine, method="foh")
    yf = signal.lfilter(np.ravel(num), np.ravel(den), u)
    t, x, y = tf[::10], u[::10], yf[::10]
    keep = rng.random(t.size) > 0.03
    keep[[0, -1]] = True
    for i in np.flatnonzero(~keep):             # at most two dropped in a row
        if not keep[i - 2:i].any() and i >= 2:
            keep[i] = True
    return t[keep], x[keep], y[keep] + rng.normal(0, 5e-4, keep.sum())


@pytest.fixture(scope="module")
def sweep():
    return _sweep()


def test_frf_h1_matches_the_analytic_transfer_function(sweep):
    t, x, y = sweep
    fr = R.frf_h1(t, x, y, nperseg=4000, name="sweep")
    H = 1 / (WN**2 - fr.omega**2 + 2j * ZETA * WN * fr.omega)
    good = fr.coherence > 0.9
    f = fr.omega / (2 * np.pi)
    assert f[good].min() < 0.2 and f[good].max() > 2.8          # the swept band
    # tolerance: 5 % in magnitude, 0.05 rad in phase where the coherence exceeds 0.9
    err_mag = np.abs(np.abs(fr.H[good]) / np.abs(H[good]) - 1)
    err_phase = np.abs(np.angle(fr.H[good] / H[good]))
    assert err_mag.max() < 0.05 and err_phase.max() < 0.05
    # and unbiased: the errors are of the size of H1's random error sqrt((1 - g2) / (2 K g2))
    # (Bendat & Piersol; the median of |N(0, 1)| is 0.67)
    g2 = fr.coherence[good]
    random = np.sqrt((1 - g2) / (2 * fr.n_segments * g2))
    assert np.median(err_mag / random) < 1.5 and np.median(err_phase / random) < 1.5
    # the resonance: |H| = 1 / (2 zeta wn^2) and a lag of pi/2 at 1 Hz
    k = np.argmin(np.abs(f - 1.0))
    assert abs(fr.H[k]) == pytest.approx(1 / (2 * ZETA * WN**2), rel=0.02)
    assert np.angle(fr.H[k]) == pytest.approx(-np.pi / 2, abs=0.03)


def test_frf_coherence_drops_where_noise_dominates(sweep):
    t, x, y = sweep
    fr = R.frf_h1(t, x, y, nperseg=4000)
    f = fr.omega / (2 * np.pi)
    assert np.median(fr.coherence[(f > 0.3) & (f < 2.7)]) > 0.99
    assert np.median(fr.coherence[(f > 5) & (f < 9)]) < 0.2    # no drive above 3 Hz: noise
    # oracle: with noise of density S_nn = 2 sigma^2 / fs on y only, 1 - coherence is the noise
    # fraction S_nn / (|H|^2 S_xx + S_nn) (S_xx of the undropped input); the measured over the
    # expected, median over the band, near 1 (the sweep's non-stationarity adds a little)
    T = 2400.0
    u = signal.chirp(np.arange(0, T, 0.05), f0=0.1, t1=T, f1=3.0, method="linear")
    fu, sxx = signal.welch(u, 20.0, nperseg=4000)
    np.testing.assert_allclose(fu, f, atol=1e-9)
    H2 = np.abs(1 / (WN**2 - fr.omega**2 + 2j * ZETA * WN * fr.omega))**2
    snn = 2 * 5e-4**2 / 20.0
    band = (f > 0.3) & (f < 2.7)
    ratio = (1 - fr.coherence[band]) / (snn / (H2[band] * sxx[band] + snn))
    assert 0.8 < np.median(ratio) < 1.6


def test_frf_refuses_long_gaps_and_short_records_by_name(sweep):
    t, x, y = sweep
    cut = np.r_[0:5000, 5010:t.size]
    with pytest.raises(ValueError, match=r"'gappy'.*invent \d+ samples in a row"):
        R.frf_h1(t[cut], x[cut], y[cut], name="gappy")
    with pytest.raises(ValueError, match=r"'brief'.*segments"):
        R.frf_h1(t[:5000], x[:5000], y[:5000], nperseg=4000, name="brief")
