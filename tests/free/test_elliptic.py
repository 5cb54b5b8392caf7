"""Jacobi-elliptic solutions (dipteran.free.elliptic) against their differential equations.

Each solution is differentiated numerically by mpmath at 50 digits and put into its ODE, typed
here: kappa theta'' = a theta - b theta^3 (Duffing forms, Eqs. 50 and 60) or kappa theta'' =
-K1 sin(theta - theta_c) (pendulum, Eq. 55).  The residual must be <= 1e-12, the initial
condition must be reproduced, and the reported period must return the state; a DOP853
integration of the same ODE is a second route.  The coefficients that the approximations take
from the model are checked against the oracle potential typed by hand in tests/oracles.py.
"""
import math

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import dipteran
from dipteran.free import elliptic as E
from oracles import PEN, theta3

DPS = 50


def cubic_rhs(sys, th):
    return (sys.a * th - sys.b * th**3) / sys.kappa


def pendulum_rhs(sys, th):
    return -sys.K1 * mpmath.sin(th - sys.center) / sys.kappa


DUFFING = E.Cubic(kappa=1.7, a=0.6, b=1.3)            # double well, saddle 0
SOFT = E.Cubic(kappa=0.8, a=-0.9, b=-0.9 / math.pi**2)  # soft, saddles +-pi
PEND = E.Pendulum(kappa=1.3, K1=0.7, center=math.pi)

E_SEP = -DUFFING.a**2 / (4 * DUFFING.b)                # bottom of the double well
CASES = [  # system, rhs, theta0, omega0, kind
    (DUFFING, cubic_rhs, 0.55, 0.0, "dn"),
    (DUFFING, cubic_rhs, -0.9, 0.12, "dn"),
    (DUFFING, cubic_rhs, 0.8, -0.05, "dn"),
    (DUFFING, cubic_rhs, 0.0, 0.3, "cn"),
    (DUFFING, cubic_rhs, 1.2, 0.4, "cn"),
    (DUFFING, cubic_rhs, math.sqrt(2 * 0.6 / 1.3), 0.0, "sech"),
    (DUFFING, cubic_rhs, 0.0, 1e-7, "cn"),                # m -> 1 from above the saddle
    (SOFT, cubic_rhs, 1.0, 0.0, "sn"),
    (SOFT, cubic_rhs, -0.4, -0.7, "sn"),
    (SOFT, cubic_rhs, 3.1, 0.0, "sn"),                   # m -> 1 inside the well
    (SOFT, cubic_rhs, 0.0, math.sqrt(2 * (0.9 * math.pi**2 / 4) / 0.8), "tanh"),
    (PEND, pendulum_rhs, math.pi + 1.0, 0.0, "libration"),
    (PEND, pendulum_rhs, math.pi, -math.sqrt(4 * 0.7 / 1.3), "gd"),
    (PEND, pendulum_rhs, 2.0, -0.4, "libration"),
    (PEND, pendulum_rhs, 0.5, 1.5, "rotation"),
    (PEND, pendulum_rhs, 0.5, -1.5, "rotation"),
]


def energy(sys, th, om):
    if isinstance(sys, E.Cubic):
        return sys.kappa * om**2 / 2 - sys.a * th**2 / 2 + sys.b * th**4 / 4
    return sys.kappa * om**2 / 2 + sys.K1 * (1 - mpmath.cos(th - sys.center))


@pytest.mark.parametrize("sys, rhs, th0, w0, kind", CASES)
def test_solution_satisfies_its_ode_at_high_precision(sys, rhs, th0, w0, kind):
    sol = sys.solution(th0, w0)
    assert sol.kind == kind
    with mpmath.workdps(DPS):
        # parameters are set at 30 digits; a separatrix start is moved onto the exact level
        tol0 = 1e-15 if kind in ("sech", "tanh", "gd") else 1e-20
        assert abs(sol.theta(0) - th0) < tol0
        assert abs(sol.omega(0) - w0) < tol0
        for T in ("0.3", "1.7", "4.9", "11.3"):
            T = mpmath.mpf(T)
            th = sol.theta(T)
            d1 = mpmath.diff(sol.theta, T)
            d2 = mpmath.diff(sol.theta, T, 2)
            assert abs(d1 - sol.omega(T)) < 1e-12
            assert abs(d2 - rhs(sys, th)) < 1e-12
            assert abs(energy(sys, th, sol.omega(T)) - energy(sys, mpmath.mpf(th0), mpmath.mpf(w0))) < 1e-12


@pytest.mark.parametrize("sys, rhs, th0, w0, kind", [c for c in CASES if c[4] not in ("sech", "tanh", "gd")])
def test_period_returns_the_state(sys, rhs, th0, w0, kind):
    sol = sys.solution(th0, w0)
    with mpmath.workdps(DPS):
        for T in ("0", "2.3"):
            T = mpmath.mpf(T)
            shift = 2 * mpmath.pi * sol.sign if kind == "rotation" else 0
            assert abs(sol.theta(T + sol.period) - sol.theta(T) - shift) < 1e-10
            assert abs(sol.omega(T + sol.period) - sol.omega(T)) < 1e-10


@pytest.mark.parametrize("sys, rhs, th0, w0, kind", CASES)
def test_solution_matches_integration(sys, rhs, th0, w0, kind):
    f = (lambda th: cubic_rhs(sys, th)) if isinstance(sys, E.Cubic) else \
        (lambda th: -sys.K1 * math.sin(th - sys.center) / sys.kappa)
    times = np.linspace(0, 12, 25)
    ode = solve_ivp(lambda T, y: (y[1], f(y[0])), (0, 12), (th0, w0), method="DOP853",
                    rtol=1e-12, atol=1e-14, t_eval=times)
    th, om = sys.solution(th0, w0).values(times)
    # near a separatrix the ODE's own error grows like the inverse Lyapunov time: loose there
    tol = 1e-6 if kind in ("sech", "tanh", "gd") or abs(w0) == 1e-7 else 1e-9
    assert np.max(np.abs(th - ode.y[0])) < tol
    assert np.max(np.abs(om - ode.y[1])) < tol


def test_near_separatrix_modulus_is_accurate():
    """1e-7 inside the soft well's saddle (energy 1e-14 below it), 1 - m = O(1e-7): the
    solution still solves its ODE and reproduces its start (mpmath; scipy.special.ellipj
    loses digits as m -> 1)."""
    th0 = math.pi - 1e-7
    sol = SOFT.solution(th0, 0.0)
    assert 0 < 1 - sol.m < 1e-6
    with mpmath.workdps(DPS):
        assert abs(sol.theta(0) - th0) < 1e-20
        for T in (mpmath.mpf(7), sol.period / 3):
            assert abs(mpmath.diff(sol.theta, T, 2) - cubic_rhs(SOFT, sol.theta(T))) < 1e-12


def test_invalid_inputs_raise():
    with pytest.raises(ValueError, match="one sign"):
        E.Cubic(1.0, 1.0, -1.0)
    with pytest.raises(ValueError, match="unbounded"):
        SOFT.solution(3.5, 0.0)
    with pytest.raises(ValueError, match="equilibrium"):
        DUFFING.solution(0.0, 0.0)
    with pytest.raises(ValueError, match="must be one of"):
        E.printed_solution("36", dipteran.Params(1.0, 1.5), 0.5)


# -- the approximations take their coefficients from the model ---------------------------------

def K_oracle(th, p):
    with mpmath.workdps(40):
        al, be, ga = (mpmath.mpf(v) for v in (p.alpha, p.beta, p.gamma))
        return float(mpmath.diff(lambda x: PEN(x, al, be, ga, lib=mpmath), mpmath.mpf(th), 2))


def test_double_well_duffing_uses_theta3():
    p = dipteran.Params(1.0, 1.5, 0.0, 1.4)
    th3 = theta3(1.0, 1.5)                              # gamma = 0: sqrt(D) = 1
    sys = E.double_well_duffing(p)
    assert (sys.kappa, sys.b) == (1.4, 1.0)
    assert sys.a == pytest.approx(th3**2, rel=1e-14)


def test_soft_duffing_matches_the_center_and_saddles():
    p = dipteran.Params(2.5, 1.0, 0.2, 0.9)
    sys = E.soft_duffing(p)
    assert -sys.a == pytest.approx(K_oracle(0.0, p), rel=1e-9)
    assert sys.saddles[1] == pytest.approx(math.pi, rel=1e-15)


def test_pendulum_centred_on_the_model_center():
    p = dipteran.Params(0.3, 0.4, 0.0, 1.0)              # center at pi
    sys = E.pendulum(p)
    assert sys.center == pytest.approx(math.pi)
    assert sys.K1 == pytest.approx(K_oracle(math.pi, p), rel=1e-9)
    with pytest.raises(ValueError, match="center"):
        E.pendulum(dipteran.Params(1.0, 1.5))


def test_printed_forms_use_the_printed_modulus():
    """(35) as printed: theta_0 dn(T, k), k = (1 - |alpha - beta|)^2/(2H), H the model energy;
    k > 1 here, where the real transformation must equal mpmath's complex continuation."""
    p = dipteran.Params(1.0, 1.5)
    th0 = 0.5
    H = PEN(th0, 1.0, 1.5, 0.0, lib=math)
    form = E.printed_solution("35", p, th0)
    assert form.k == pytest.approx(0.25 / (2 * H), rel=1e-13)
    assert form.k > 1
    with mpmath.workdps(30):
        ref = th0 * float(mpmath.ellipfun("dn", 1.3, m=form.k**2).real)
    assert form.theta([1.3])[0] == pytest.approx(ref, rel=1e-12)


@pytest.mark.parametrize("number, par, th0, w0", [
    ("33", (0.3, 0.4), 2.8, 0.0),          # k < 1 (region I)
    ("33", (2.5, 1.0), 0.5, 0.0),          # k > 1
    ("34", (1.0, 1.5), 0.9, 0.1),
    ("35", (1.0, 1.5), 0.5, 0.0),          # k > 1
    ("35", (1.0, 1.5), 1.2, 0.5),          # k < 1
])
def test_printed_form_period(number, par, th0, w0):
    form = E.printed_solution(number, dipteran.Params(*par), th0, w0)
    T = np.array([0.37, 1.9])
    assert np.allclose(form.theta(T + form.period), form.theta(T), atol=1e-12)
    assert not np.allclose(form.theta(T + form.period / 2), form.theta(T), atol=1e-6)
