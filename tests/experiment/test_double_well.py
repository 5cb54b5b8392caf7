"""The cubic double-well (Duffing) bench model: oracles are closed forms typed here by hand
(wells, barrier, well frequency, the linear FRF, the energy), an integrator of the equation
typed here (solve_ivp on a hand-written right-hand side), Liouville's formula, the library's
one-harmonic balance (`dipteran.forced.duffing.amplitudes`) and its upper fold, and the
semigroup property of the strobe map."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from dipteran.experiment.double_well import (DoubleWell, Forcing, Orbit, periodic_orbit,
                                             response_curve, simulate)
from dipteran.forced.duffing import amplitudes, frequencies

# a magnetically bistable cantilever: wells at +-5 mm, in-well frequency 8 Hz, 2 % damping
X_STAR, W_WELL = 5e-3, 2 * np.pi * 8.0
K1 = -W_WELL**2 / 2
K3 = W_WELL**2 / (2 * X_STAR**2)
BISTABLE = DoubleWell(K1, K3, 2 * 0.02 * W_WELL)
INTRA = Forcing(0.5, 2 * np.pi * 6.0, phase=0.3)      # m/s^2: stays in the right-hand well


def _energy(dw, y):
    """By hand: v^2/2 + k1 x^2/2 + k3 x^4/4 (J/kg)."""
    return 0.5 * y[1]**2 + 0.5 * dw.k1 * y[0]**2 + 0.25 * dw.k3 * y[0]**4


@pytest.mark.parametrize("k1, k3", [(K1, K3), (-3.0, 0.7), (-1e4, 2.5e9)])
def test_wells_barrier_and_frequency_are_the_closed_forms(k1, k3):
    dw = DoubleWell(k1, k3, 0.1)
    xs = math.sqrt(-k1 / k3)
    assert dw.wells() == pytest.approx((-xs, xs), rel=1e-13)
    assert dw.barrier() == pytest.approx(k1**2 / (4 * k3), rel=1e-12)
    assert dw.well_frequency() == pytest.approx(math.sqrt(-2 * k1), rel=1e-12)
    x = np.linspace(-2 * xs, 2 * xs, 7)
    np.testing.assert_allclose(dw.restoring(x), k1 * x + k3 * x**3, rtol=1e-14,
                               atol=1e-14 * abs(k1) * xs)


def test_monostable_and_from_wells_by_hand():
    one = DoubleWell(40.0, 3.0, 0.1)
    assert one.wells() == (0.0,) and one.barrier() == 0.0
    assert one.well_frequency() == pytest.approx(math.sqrt(40.0), rel=1e-14)
    lin = DoubleWell(40.0, 0.0, 0.1)
    assert lin.wells() == (0.0,) and lin.barrier() == 0.0
    dw = DoubleWell.from_wells(X_STAR, W_WELL, 0.5)
    assert (dw.k1, dw.k3) == pytest.approx((K1, K3), rel=1e-14)


@pytest.mark.parametrize("kwargs, match", [
    (dict(k1=float("nan"), k3=1.0, c=0.1), "k1"),
    (dict(k1=-1.0, k3=float("inf"), c=0.1), "k3"),
    (dict(k1=-1.0, k3=-1.0, c=0.1), "k3"),
    (dict(k1=-1.0, k3=0.0, c=0.1), "k3 = 0"),
    (dict(k1=1.0, k3=1.0, c=-0.1), "c"),
])
def test_bad_parameters_are_refused(kwargs, match):
    with pytest.raises(ValueError, match=match):
        DoubleWell(**kwargs)


def test_bad_forcing_and_inputs_are_refused():
    with pytest.raises(ValueError, match="Forcing.amplitude"):
        Forcing(float("inf"), 1.0)
    with pytest.raises(ValueError, match="Forcing.omega"):
        Forcing(1.0, -1.0)
    with pytest.raises(ValueError, match="chirp"):
        periodic_orbit(BISTABLE, Forcing(0.5, 30.0, chirp=1.0), (X_STAR, 0.0))
    with pytest.raises(ValueError, match="omega"):
        periodic_orbit(BISTABLE, Forcing(0.5, 0.0), (X_STAR, 0.0))
    with pytest.raises(ValueError, match="guess"):
        periodic_orbit(BISTABLE, INTRA, (float("nan"), 0.0))
    with pytest.raises(ValueError, match="t_eval"):
        simulate(BISTABLE, (X_STAR, 0.0), [0.0, 1.0, 0.5])


@pytest.mark.parametrize("x0", [1.2 * X_STAR, 2.4 * X_STAR])     # in a well; across both
def test_energy_is_conserved_without_damping_and_forcing(x0):
    dw = DoubleWell(K1, K3, 0.0)
    T = 2 * np.pi / W_WELL
    y = simulate(dw, (x0, 0.0), np.linspace(0.0, 100 * T, 2001))
    E = _energy(dw, y)
    depth = E[0] + dw.k1**2 / (4 * dw.k3)          # above the wells' bottom, by hand
    assert np.max(np.abs(E - E[0])) / depth < 1e-8
    assert np.ptp(y[0]) > 0.1 * X_STAR              # it moved


def test_simulate_is_the_equation_with_absolute_time_and_chirp():
    """A hand-typed right-hand side with the chirped forcing, started at t0 != 0 (phi(t) is
    read at the absolute time), integrated independently."""
    f = Forcing(3.0, 2 * np.pi * 4.0, phase=0.4, chirp=2 * np.pi * 3.0)
    dw = BISTABLE

    def rhs(t, y):
        ph = f.omega * t + f.chirp * t**2 / 2 + f.phase
        return [y[1], f.amplitude * math.sin(ph) - dw.c * y[1] - dw.k1 * y[0] - dw.k3 * y[0]**3]

    t = np.linspace(0.37, 2.37, 401)
    ref = solve_ivp(rhs, (t[0], t[-1]), [-X_STAR, 0.01], method="LSODA", t_eval=t,
                    rtol=1e-12, atol=1e-15).y
    got = simulate(dw, (-X_STAR, 0.01), t, f)
    assert got.shape == (2, t.size)
    # rtol 1e-10 errors, amplified by the cross-well motion over 2 s: 1e-7 of the range
    np.testing.assert_allclose(got[0], ref[0], rtol=0, atol=1e-7 * np.ptp(ref[0]))
    np.testing.assert_allclose(got[1], ref[1], rtol=0, atol=1e-7 * np.ptp(ref[1]))
    assert np.ptp(got[0]) > X_STAR                      # it crossed between the wells


@pytest.mark.parametrize("F, ratio, phase", [(1.0, 0.9, 0.0), (-0.3, 1.0, 0.7),
                                             (2.0, 1.6, -2.0)])
def test_linear_limit_fundamental_is_the_exact_frf(F, ratio, phase):
    wn, zeta = 2 * np.pi * 10.0, 0.05
    dw = DoubleWell(wn**2, 0.0, 2 * zeta * wn)
    w = ratio * wn
    orb = periodic_orbit(dw, Forcing(F, w, phase), (0.0, 0.0))
    z = orb.harmonics(3)
    frf = F / (dw.k1 - w**2 + 1j * dw.c * w)            # x = |frf| sin(w t + phase + arg frf)
    assert abs(z[1] - frf) < 1e-8 * abs(frf)
    assert np.all(np.abs(z[[0, 2, 3]]) < 1e-10 * abs(frf))
    assert orb.half_p2p == pytest.approx(abs(frf), rel=1e-8)
    assert orb.stable and orb.iterations <= 3           # linear: Newton in one step (+ noise)


# -- single well, weakly hardening: against the library's one-harmonic balance ---------------
WN, XI, EPS, B = 2 * np.pi * 10.0, 0.01, 1e5, 2e-5     # eps A^2 <= 0.1 at the peak A ~ 1 mm
# k1 = Omega_n^2, k3 = eps k1, c = 2 xi Omega_n (test_hardening_... gives the map)
HARDENING = DoubleWell(WN**2, EPS * WN**2, 2 * XI * WN)
DS = 0.005


@pytest.fixture(scope="module")
def sweep_up():
    """Up-sweep in s = omega/Omega_n from 0.95 over the hardening resonance (a jump region)."""
    s = np.arange(0.95, 1.10, DS)
    return s, response_curve(HARDENING, B * WN**2, s * WN, (B, 0.0))


def test_hardening_amplitudes_match_one_harmonic_balance(sweep_up):
    """x'' + c x' + k1 x + k3 x^3 = F sin(w t) in time Omega_n t (Omega_n^2 = k1) is the
    normalized kappa x'' + 2 xi x' + x + eps x^3 = B sin(s t) with kappa = 1, xi = c/(2 Omega_n),
    eps = k3/k1, B = F/k1, s = w/Omega_n.  One-harmonic balance drops the third harmonic,
    A3/A ~ eps A^2/(4 |9 s^2 - 1|) (the eps A^3 sin(3 s t)/4 it generates, filtered by the
    linear response at 3 s), and half the peak-to-peak of x differs from the fundamental by up
    to A3; the fundamental itself is off by O((eps A^2)^2).  Tolerance: 2 A3/A."""
    s, curve = sweep_up
    assert len(curve) >= 10
    multivalued = 0
    for orb in curve:
        sk = orb.forcing.omega / WN
        roots = amplitudes(sk, XI, EPS, 1.0, B)
        A = roots.max()                                   # the upper branch, stepping up
        multivalued += roots.size == 3
        third = EPS * A**2 / (4 * abs(9 * sk**2 - 1))
        assert abs(orb.half_p2p - A) <= 2 * third * A, (sk, orb.half_p2p, A, third)
        assert orb.stable
    assert multivalued >= 1                               # followed the upper branch into it
    # the cubic term matters: at the last (largest) orbit the linear FRF is far off
    lin = B / abs(1 - sk**2 + 2j * XI * sk)
    assert abs(lin - orb.half_p2p) > 20 * 2 * third * A


def test_up_sweep_ends_at_the_upper_fold(sweep_up):
    """Natural-parameter stepping cannot turn round the fold: it must stop within two steps
    below it.  The fold from the one-harmonic balance: the largest amplitude with a real
    frequency (the two frequency roots merge there), accurate to ~eps A^2/32 ~ 3e-3."""
    s, curve = sweep_up
    A = np.linspace(5e-4, 1.5e-3, 200001)
    lo, hi = frequencies(A, XI, EPS, 1.0, B)
    i = np.nonzero(np.isfinite(hi))[0].max()
    s_fold = hi[i]
    s_last = curve.omegas[-1] / WN
    assert curve.stop.startswith("stopped at omega"), curve.stop
    assert len(curve) < s.size
    assert s_fold - 2 * DS <= s_last <= s_fold * (1 + 3e-3), (s_last, s_fold, curve.stop)
    np.testing.assert_array_equal(curve.omegas, [o.forcing.omega for o in curve])


def test_jump_criterion_stops_on_a_correction_larger_than_allowed():
    """On the smooth part of the branch the secant's error is ~0.2 of the step (the strobe
    point turns with the phase): max_jump = 0.05 must stop at the third frequency, keeping two
    orbits; the default (1) follows it."""
    w = np.arange(0.95, 0.97, DS) * WN
    short = response_curve(HARDENING, B * WN**2, w, (B, 0.0), max_jump=0.05)
    assert len(short) == 2 and "max_jump = 0.05" in short.stop, short.stop
    assert short.omegas.tolist() == w[:2].tolist()
    full = response_curve(HARDENING, B * WN**2, w, short[0])     # from an Orbit
    assert len(full) == w.size and full.stop == "completed"
    np.testing.assert_allclose(full[1].y0, short[1].y0, rtol=1e-9)


# -- the double well: an intra-well orbit ----------------------------------------------------
@pytest.fixture(scope="module")
def intra():
    return periodic_orbit(BISTABLE, INTRA, (X_STAR, 0.0))


def test_intra_well_orbit_liouville_and_periodic_under_simulate(intra):
    orb = intra
    T = 2 * np.pi / INTRA.omega
    assert isinstance(orb, Orbit) and orb.period == pytest.approx(T, rel=1e-15)
    assert abs(orb.y0[0] - X_STAR) < X_STAR and orb.half_p2p < 0.5 * X_STAR   # in its well
    # Liouville: det Phi = exp(trace J T) = exp(-c T), exactly
    assert np.prod(orb.multipliers).real == pytest.approx(math.exp(-BISTABLE.c * T), rel=1e-9)
    assert abs(np.prod(orb.multipliers).imag) < 1e-12
    assert orb.stable == (np.max(np.abs(orb.multipliers)) < 1) and orb.stable
    # the strobe point maps to itself under the plain integration (its own tolerances)
    back = simulate(BISTABLE, orb.y0, [0.0, T], INTRA)[:, -1]
    assert abs(back[0] - orb.y0[0]) < 1e-8 * X_STAR
    assert abs(back[1] - orb.y0[1]) < 1e-8 * X_STAR * INTRA.omega


def test_harmonics_convention_reconstructs_the_orbit(intra):
    """x(t) = z0 + sum |z_k| sin(k (omega t + phase) + arg z_k), t from the strobe time 0,
    against simulate() at times off the sampling grid."""
    z = intra.harmonics(12)
    assert z[0].imag == 0 and abs(z[0].real - X_STAR) < 0.2 * X_STAR   # mean near the well
    t = np.linspace(0.0, intra.period, 37)[1:] * (1 - 1e-3 / 7)
    x = simulate(BISTABLE, intra.y0, np.r_[0.0, t], INTRA)[0, 1:]
    k = np.arange(1, z.size)
    rec = z[0].real + (np.abs(z[1:]) * np.sin(np.outer(INTRA.omega * t + INTRA.phase, k)
                                              + np.angle(z[1:]))).sum(axis=1)
    np.testing.assert_allclose(rec, x, rtol=0, atol=1e-9 * X_STAR)


def test_period_two_shooting_of_a_period_one_orbit_squares_the_multipliers(intra):
    orb2 = periodic_orbit(BISTABLE, INTRA, intra, period_multiple=2)
    assert orb2.period == pytest.approx(2 * intra.period, rel=1e-15)
    np.testing.assert_allclose(orb2.y0, intra.y0, rtol=1e-8)
    np.testing.assert_allclose(np.sort_complex(orb2.multipliers),
                               np.sort_complex(intra.multipliers**2), rtol=1e-8, atol=1e-10)
    # the forcing frequency is harmonic 2 of omega/2: the same complex amplitude
    assert abs(orb2.harmonics(2)[2] - intra.harmonics(1)[1]) < 1e-8 * abs(intra.harmonics(1)[1])
    assert abs(orb2.harmonics(1)[1]) < 1e-9 * X_STAR     # no subharmonic


def test_newton_failure_raises_with_iterations_and_residual():
    far = (-3 * X_STAR, 2.0)
    with pytest.raises(ValueError, match=r"did not converge after 1 iterations: residual "
                                         r"\|P\(y0\) - y0\|_w = [0-9.e+-]+ m") as info:
        periodic_orbit(BISTABLE, INTRA, far, max_iter=1)
    assert "from guess" in str(info.value)
    # a tolerance below the integration's noise floor cannot be met either
    with pytest.raises(ValueError, match=r"did not converge after [1-3] iterations"):
        periodic_orbit(BISTABLE, INTRA, (X_STAR, 0.0), tol=1e-30, max_iter=3)
