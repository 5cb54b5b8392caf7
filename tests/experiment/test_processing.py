"""Processing against signals whose answers are known in closed form: a decaying cosine
(frequency, log decrement), sampled unevenly with gaps, noise, a zero drift and clipped peaks;
and a forced record with a decaying transient (its steady amplitude)."""
import numpy as np
import pytest

from dipteran.experiment import processing

W, ZETA, A0, CENTER = 1.3, 0.01, 0.4, 0.7     # angular frequency, decay per radian, amplitude


def _record(seed, drift=2e-4, clip=None, noise=1e-3, drop=0.03):
    rng = np.random.default_rng(seed)
    t = np.arange(0, 150, 0.05) + rng.uniform(0, 0.05)
    t = t[(rng.random(t.size) > drop) | (t < 2)]
    t_rel = 3.0
    y = np.where(t < t_rel, CENTER + A0,
                 CENTER + A0 * np.exp(-ZETA * W * (t - t_rel)) * np.cos(W * (t - t_rel)))
    stuck = t > 140                                             # rest at the end
    y = np.where(stuck, y[np.argmax(stuck) - 1], y)
    y = y + drift * t + rng.normal(0, noise, t.size)
    if clip is not None:
        y = np.minimum(y, clip)
    return t, y


def test_cycle_frequency_and_decrement_match_the_closed_form():
    t, y = _record(1)
    r = processing.release("r", t, y, 1e-4)
    c = r.cycles
    # oracle: the damped frequency W sqrt(1 - ZETA^2) and log decrement 2 pi ZETA / sqrt(1 - ZETA^2)
    wd = W * np.sqrt(1 - ZETA**2)
    np.testing.assert_allclose(c["frequency"].median(), wd, rtol=2e-3)
    np.testing.assert_allclose(r.checks["frequency_fourier"], wd, rtol=1e-2)
    np.testing.assert_allclose(r.checks["log_decrement"], 2 * np.pi * ZETA / np.sqrt(1 - ZETA**2),
                               rtol=0.05)
    assert (c["kind"] == "in-well").all()
    assert r.drift == pytest.approx(2e-4, rel=0.1)
    assert r.t_release == pytest.approx(3.0, abs=0.3)
    assert r.discarded["gaps (dropped frames)"] > 0


def test_clipped_peaks_are_removed_and_counted():
    t, y = _record(2, clip=CENTER + 0.35 + 2e-4 * 20)
    r = processing.release("r", t, y, 1e-4)
    assert r.discarded["clipped samples"] > 0
    c = r.cycles
    wd = W * np.sqrt(1 - ZETA**2)
    np.testing.assert_allclose(c["frequency"].median(), wd, rtol=5e-3)


def test_a_record_without_a_hold_is_refused():
    t, y = _record(3)
    with pytest.raises(ValueError, match="no hold"):
        processing.release("r", t[t > 3.2], y[t > 3.2], 1e-4)


def test_steady_amplitude_discards_the_transient():
    rng = np.random.default_rng(4)
    period = 2 * np.pi / 0.9
    t = np.linspace(0, 60 * period, 6000)
    t = t[rng.random(t.size) > 0.03]                          # a few dropped samples
    y = 0.3 * np.sin(0.9 * t) + 0.2 * np.exp(-t / 15) * np.sin(1.7 * t) + rng.normal(0, 1e-3, t.size)
    s = processing.steady_amplitude(t, y, period, 0.01)
    assert s is not None and s.periods_discarded > 3
    assert s.amplitude == pytest.approx(0.3, rel=0.01)      # oracle: the forced sine's amplitude


def test_a_record_that_never_settles_gives_none():
    period = 2 * np.pi
    t = np.linspace(0, 30 * period, 3000)
    y = (1 + t / 10) * np.sin(t)          # growing: no steady state
    assert processing.steady_amplitude(t, y, period, 0.01) is None
