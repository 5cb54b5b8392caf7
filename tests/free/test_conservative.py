"""Exact periods of the free conservative motion (dipteran.free.conservative) against independent
routes: event-located ODE integration (scipy, a right-hand side from the hand-typed geometry),
a second quadrature (Chebyshev substitution, the hand-typed potential), the small-amplitude limit
2 pi sqrt(kappa/K) and the logarithmic growth near a separatrix from the linearisation at the
saddle.  No expected value is taken from the library.

Oracle: PEN = 1/2 (sqrt(D) - 1)^2 + gamma (1 - cos theta), D = (alpha - beta)^2 + 4 alpha beta
sin^2(theta/2), kappa theta'' = -PEN'(theta) -- the mechanism of Fig. 1(c) with KE = kappa
omega^2/2 (README, "The physical reading"); typed by hand in tests/oracles.py.
"""
import math

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import dipteran
from dipteran.free import conservative as C
from oracles import M, PEN, theta3

# -- the oracle --------------------------------------------------------------------------------


def stiffness_oracle(th, p):
    """K = PEN'' by a central difference of the oracle PEN at 40 digits."""
    with mpmath.workdps(40):
        f = lambda x: PEN(x, mpmath.mpf(p.alpha), mpmath.mpf(p.beta), mpmath.mpf(p.gamma),
                          lib=mpmath)
        return float(mpmath.diff(f, mpmath.mpf(th), 2))


def ode_period(p, th0, w0, kind, t_max):
    """Period by event location: the first return to theta0 with the sign of omega0 (bounded
    orbits), or theta0 + 2 pi sign(omega0) (rotation); DOP853 at rtol 1e-12."""
    def rhs(T, y):
        return (y[1], -M(y[0], p.alpha, p.beta, p.gamma, lib=math) / p.kappa)

    if kind == "rotation":
        ev = lambda T, y: y[0] - (th0 + 2 * np.pi * np.sign(w0))
    elif w0 == 0.0:      # started at a turning point: the second turn of omega through 0
        ev = lambda T, y: y[1]
    else:
        ev = lambda T, y: y[0] - th0
        ev.direction = np.sign(w0)
    sol = solve_ivp(rhs, (0.0, t_max), (th0, w0), method="DOP853", rtol=1e-12, atol=1e-13,
                    events=ev)
    times = [t for t in sol.t_events[0] if t > 1e-6]
    if kind != "rotation" and w0 == 0.0:
        return times[1]
    return times[0]


# -- period: three kinds, kappa != 1, gamma != 0 ------------------------------------------------

CASES = [  # (alpha, beta, gamma, kappa), theta0, omega0, kind
    ((1.0, 1.5, 0.0, 1.0), 0.5, 0.0, "in-well"),
    ((1.0, 1.5, 0.0, 1.0), 0.0, 0.2, "cross-well"),
    ((1.0, 1.5, 0.0, 1.0), np.pi, 0.3, "rotation"),
    ((1.0, 1.5, 0.3, 2.0), 0.4, 0.1, "in-well"),
    ((1.0, 1.5, 0.3, 2.0), 0.0, -0.7, "cross-well"),
    ((1.0, 1.5, 0.3, 2.0), 2.0, -1.6, "rotation"),
    ((2.5, 1.0, 0.5, 0.6), 1.0, 0.0, "in-well"),
    ((0.3, 0.4, 0.02, 1.7), 2.5, 0.0, "in-well"),
    ((0.3, 0.4, 0.0, 1.0), 0.0, -1.2, "rotation"),
    ((0.5, 1.0, 0.0, 3.0), -1.0, 0.0, "in-well"),
]


@pytest.mark.parametrize("par, th0, w0, kind", CASES)
def test_period_quadrature_matches_event_located_ode(par, th0, w0, kind):
    p = dipteran.Params(*par)
    orb = dipteran.period(p, th0, w0)
    assert orb.kind == kind
    T_ode = ode_period(p, th0, w0, kind, 3 * orb.period)
    assert abs(orb.period - T_ode) / T_ode < 1e-9


@pytest.mark.parametrize("par, th0, w0, kind", CASES[:6])
def test_period_quadrature_matches_second_quadrature(par, th0, w0, kind):
    """Chebyshev substitution theta = c + r sin(phi) (bounded) or a plain integral over 2 pi
    (rotation), at 40 digits, with the oracle PEN: agreement to 1e-12."""
    p = dipteran.Params(*par)
    orb = dipteran.period(p, th0, w0)
    with mpmath.workdps(40):
        al, be, ga, ka = (mpmath.mpf(v) for v in (p.alpha, p.beta, p.gamma, p.kappa))
        P = lambda x: PEN(x, al, be, ga, lib=mpmath)
        H = ka * mpmath.mpf(w0) ** 2 / 2 + P(mpmath.mpf(th0))
        if kind == "rotation":
            T = mpmath.quad(lambda x: mpmath.sqrt(ka / (2 * (H - P(x)))),
                            mpmath.linspace(-mpmath.pi, mpmath.pi, 5))
        else:
            f = lambda x: P(x) - H
            lo, hi = (mpmath.findroot(f, mpmath.mpf(x)) for x in orb.turning_points)
            c, r = (lo + hi) / 2, (hi - lo) / 2
            g = lambda ph: r * mpmath.cos(ph) * mpmath.sqrt(ka / (2 * (H - P(c + r * mpmath.sin(ph)))))
            T = 2 * mpmath.quad(g, mpmath.linspace(-mpmath.pi / 2, mpmath.pi / 2, 7),
                                method="gauss-legendre")
        assert abs(orb.period - float(T)) / float(T) < 1e-12


@pytest.mark.parametrize("par, th_c", [((1.0, 1.5, 0.0, 1.0), theta3(1.0, 1.5)),
                                       ((2.5, 1.0, 0.5, 0.6), 0.0),
                                       ((0.3, 0.4, 0.02, 1.7), math.pi)])
def test_small_amplitude_limit(par, th_c):
    """T(A) = T0 (1 + c A^2 + ...): Richardson from two amplitudes gives T0 = 2 pi sqrt(kappa/K)
    with K = PEN''(theta_c) by finite differences of the oracle."""
    p = dipteran.Params(*par)
    T0 = 2 * math.pi * math.sqrt(p.kappa / stiffness_oracle(th_c, p))
    a1, a2 = 2e-3, 1e-3
    T1, T2 = (dipteran.period(p, th_c + a, 0.0).period for a in (a1, a2))
    assert abs((4 * T2 - T1) / 3 - T0) / T0 < 1e-8
    assert abs(C.small_amplitude_period(p, th_c) - T0) / T0 < 1e-10
    assert dipteran.period(p, th_c, 0.0).period == pytest.approx(T0, rel=1e-10)


def test_period_scales_with_sqrt_kappa():
    """Time scales as sqrt(kappa) at fixed potential (same orbit in the theta-PEN plane)."""
    base = dipteran.Params(1.0, 1.5, 0.3, 1.0)
    for kind_th0, w0 in [(0.5, 0.0), (0.0, 0.4), (np.pi, 1.5)]:
        T1 = dipteran.period(base, kind_th0, w0)
        T3 = dipteran.period(base.replace(kappa=3.0), kind_th0, w0 / math.sqrt(3.0))
        assert T3.kind == T1.kind
        assert T3.period / T1.period == pytest.approx(math.sqrt(3.0), rel=1e-13)


def test_turning_points_are_roots_of_the_oracle():
    p = dipteran.Params(1.0, 1.5, 0.3, 2.0)
    orb = dipteran.period(p, 0.0, -0.7)
    for th in orb.turning_points:
        assert PEN(th, p.alpha, p.beta, p.gamma, lib=math) == pytest.approx(orb.energy, abs=1e-15)
    assert orb.turning_points[0] == pytest.approx(-orb.turning_points[1], abs=1e-14)
    assert orb.amplitude == pytest.approx(orb.turning_points[1], abs=1e-14)


# -- separatrices ---------------------------------------------------------------------------------

def test_separatrix_energies_are_the_saddle_values():
    p = dipteran.Params(1.0, 1.5, 0.0, 1.0)   # saddles at 0 and pi
    assert C.separatrix_energies(p) == pytest.approx(
        [PEN(0, 1, 1.5, 0, lib=math), PEN(math.pi, 1, 1.5, 0, lib=math)], abs=1e-15)
    q = dipteran.Params(0.5, 1.0)             # both saddles at the same level 1/8
    assert C.separatrix_energies(q) == pytest.approx([0.125], abs=1e-15)


@pytest.mark.parametrize("th0, w0", [(0.0, 0.0), (math.pi, 0.0)])
def test_separatrix_raises(th0, w0):
    p = dipteran.Params(1.0, 1.5, 0.0, 1.0)
    with pytest.raises(ValueError, match="separatrix"):
        dipteran.period(p, th0, w0)


def test_orbit_on_separatrix_through_a_turning_point_raises():
    """The outer turning point of the homoclinic loop, PEN(theta) = PEN(0), to double
    precision: the level is within the resolution of the inputs."""
    p = dipteran.Params(1.0, 1.5, 0.0, 1.0)
    th = float(mpmath.findroot(lambda x: PEN(x, 1, 1.5, 0, lib=mpmath) - 0.125, 1.3))
    with pytest.raises(ValueError, match="separatrix"):
        dipteran.period(p, th, 0.0)


def test_trajectory_started_on_separatrix_approaches_the_saddle():
    """From the outer turning point of the homoclinic loop of theta = 0, the distance to the
    saddle shrinks like exp(-lambda T), lambda = sqrt(|K(0)|/kappa) (linearisation)."""
    p = dipteran.Params(1.0, 1.5, 0.0, 2.0)
    th = float(mpmath.findroot(lambda x: PEN(x, 1, 1.5, 0, lib=mpmath) - 0.125, 1.3))
    lam = math.sqrt(abs(stiffness_oracle(0.0, p)) / p.kappa)
    times = np.linspace(0.0, 16.0, 801)
    theta, omega = C.trajectory(p, th, 0.0, times)
    dist = np.hypot(theta, omega)
    assert dist[-1] < 1e-4 * dist[0]
    late = (times > 8) & (times < 16)
    slope = np.polyfit(times[late], np.log(dist[late]), 1)[0]
    assert slope == pytest.approx(-lam, rel=2e-3)


@pytest.mark.parametrize("par, th0_of_delta, passes", [
    # in-well just below the barrier at 0 (alpha = 1, beta = 1.5: H_s = PEN(0) = 1/8)
    ((1.0, 1.5, 0.0, 1.0), lambda d: (0.0, "below"), 1),
    # cross-well just above the barrier at 0: the orbit crosses it twice per period
    ((1.0, 1.5, 0.0, 2.0), lambda d: (0.0, "above"), 2),
    # single well at 0, libration just below the level of pi (reached at +-pi: two passes)
    ((2.5, 1.0, 0.3, 1.0), lambda d: (math.pi, "below"), 2),
    # rotation just above the level of pi: one pass per revolution
    ((2.5, 1.0, 0.3, 1.0), lambda d: (math.pi, "above"), 1),
])
def test_log_growth_of_the_period_near_a_separatrix(par, th0_of_delta, passes):
    """T = -c log|H - H_s| + const + o(1), with c = passes * sqrt(kappa/|K_s|) derived here
    from the linearisation kappa x'' = |K_s| x at the saddle (the time to cross |x| < a at
    energy offset d is sqrt(kappa/|K_s|) log(1/|d|) + O(1))."""
    p = dipteran.Params(*par)
    th_s, side = th0_of_delta(0)
    Ks = stiffness_oracle(th_s, p)
    c = passes * math.sqrt(p.kappa / abs(Ks))
    H_s = PEN(th_s, p.alpha, p.beta, p.gamma, lib=math)
    periods = []
    deltas = [1e-6, 1e-8]
    for d in deltas:
        if side == "above":   # start at the saddle with the kinetic energy d
            orb = dipteran.period(p, th_s, math.sqrt(2 * d / p.kappa))
        else:                 # start at rest on the well side where PEN = H_s - d
            g = lambda x: PEN(x, p.alpha, p.beta, p.gamma, lib=mpmath) - (H_s - d)
            start = th_s - 0.3 if th_s > 0 else th_s + 0.3
            orb = dipteran.period(p, float(mpmath.findroot(g, start)), 0.0)
        periods.append(orb.period)
    slope = (periods[1] - periods[0]) / math.log(deltas[0] / deltas[1])
    assert slope == pytest.approx(c, rel=1e-4)
    H_lib, c_lib = C.separatrix_log_slope(p, orb)
    assert H_lib == pytest.approx(H_s, abs=1e-14)
    assert c_lib == pytest.approx(c, rel=1e-9)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "0.5", None])
def test_bad_initial_condition_raises(bad):
    with pytest.raises(ValueError, match="finite real number"):
        dipteran.period(dipteran.Params(1.0, 1.5), bad)


def test_orbit_kinds_cover_each_energy_band():
    """Region IV with PEN(0) < PEN(pi): in-well below PEN(0), cross-well between, rotation above."""
    p = dipteran.Params(1.0, 1.5)
    lo, hi = C.separatrix_energies(p)
    kinds = [dipteran.period(p, 0.0, math.sqrt(2 * (H - lo))).kind for H in (lo + 0.1, hi + 0.1)]
    assert kinds == ["cross-well", "rotation"]
    assert dipteran.period(p, 0.6, 0.0).kind == "in-well"
