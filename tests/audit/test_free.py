"""The evidence of dipteran.audit.free against independent routes: the printed recipe (37)-(41)
against an event-located period, the claims about the printed elliptic forms (33)-(35) by
numerical differentiation of mpmath's Jacobi functions, and each "holds only if" condition of
the conservative approximations by integrating the printed ODE with and without it."""
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import dipteran
from dipteran.audit import engine as E
from dipteran.audit import free as free_audit
from dipteran.core import printed
from dipteran.free.printed_recipe import printed_recipe
from dipteran.core.symbols import K, M0, T, omega, theta, theta_3, theta_4, xi, xi0
from oracles import M as M_oracle, PEN as PEN_oracle


def test_printed_recipe_gives_half_the_period():
    """gamma = 0, kappa = 1: T_fin - T_ini of (37) between (38) is half the period found by
    event location (the second return of omega to 0, oracle right-hand side)."""
    p = dipteran.Params(1.0, 1.5)
    th0 = 0.5
    rec = printed_recipe(p, PEN_oracle(th0, 1.0, 1.5, 0.0, lib=math))
    sol = solve_ivp(lambda t, y: (y[1], -M_oracle(y[0], 1.0, 1.5, 0.0, lib=math)), (0, 20),
                    (th0, 0.0), method="DOP853", rtol=1e-12, atol=1e-13, events=lambda t, y: y[1])
    T_ode = [t for t in sol.t_events[0] if t > 1e-9][1]
    assert rec["T"] == pytest.approx(T_ode / 2, rel=1e-10)
    assert rec["Omega"] == pytest.approx(2 * (2 * math.pi / T_ode), rel=1e-10)
    assert min(rec["theta_ini"], rec["theta_fin"]) == pytest.approx(th0, abs=1e-12)


def test_printed_recipe_refuses_where_38_is_not_real():
    with pytest.raises(ValueError, match=r"38\.(ini|fin)"):
        printed_recipe(dipteran.Params(2.5, 1.0), 0.5)


@pytest.mark.parametrize("kind, lin, cub", [
    ("sn", lambda m: -(1 + m), lambda m, A: 2 * m / A**2),
    ("cn", lambda m: 2 * m - 1, lambda m, A: -2 * m / A**2),
    ("dn", lambda m: 2 - m, lambda m, A: -2 / A**2),
])
def test_printed_forms_solve_unit_time_cubics(kind, lin, cub):
    """The claim of rows 33-35: theta_0 f(T, k) solves theta'' = c1 theta + c3 theta^3 with the
    coefficients stated, m = k^2 (mpmath.diff of mpmath.ellipfun at 40 digits)."""
    with mpmath.workdps(40):
        A, k = mpmath.mpf("0.7"), mpmath.mpf("0.6")
        m = k**2
        f = lambda t: A * mpmath.ellipfun(kind, t, k=k)
        for t in (mpmath.mpf("0.4"), mpmath.mpf("2.3")):
            th = f(t)
            assert abs(mpmath.diff(f, t, 2) - (lin(m) * th + cub(m, A) * th**3)) < 1e-25


def _integrate(force, kap, y0, t_end=20.0):
    sol = solve_ivp(lambda t, y: (y[1], force(y[0]) / kap), (0, t_end), y0, method="DOP853",
                    rtol=1e-12, atol=1e-14, dense_output=True)
    return sol.sol


def _printed_force(number, subs):
    """kappa omega' of the printed approximation without damping and forcing."""
    e = printed.part(f"{number}.omega").expr.rhs.subs({M0: 0, xi0: 0, xi: 0})
    return sp.lambdify(theta, e.subs(subs), "numpy")


def _duffing_force(th3):
    """(50) with theta_4 = -theta_3 = -th3."""
    e = printed.part("50.omega").expr.rhs.subs({M0: 0, xi0: 0})
    return sp.lambdify(theta, e.subs(theta_4, -theta_3).subs(theta_3, th3), "numpy")


@pytest.mark.parametrize("kap, conserved", [(1.0, True), (2.0, False)])
def test_51_is_a_first_integral_only_for_kappa_1(kap, conserved):
    th3 = 0.72
    F = _duffing_force(th3)
    H3 = sp.lambdify((theta, omega), printed.part("51").expr.rhs.subs(theta_4, -theta_3)
                     .subs(theta_3, th3), "numpy")
    s = _integrate(F, kap, (0.3, 0.4))
    th, om = s(np.linspace(0, 20, 200))
    drift = np.ptp(H3(th, om))
    assert (drift < 1e-10) if conserved else (drift > 1e-3)


@pytest.mark.parametrize("th3, kap, solves", [(1.0, 1.0, True), (0.8, 0.64, True),
                                              (0.72, 1.0, False)])
def test_52_solves_50_only_for_theta3_squared_equal_kappa(th3, kap, solves):
    F = _duffing_force(th3)
    hom = sp.lambdify(T, printed.part("52.theta").expr.rhs.subs(theta_3, th3), "numpy")
    dhom = sp.lambdify(T, printed.part("52.omega").expr.rhs.subs(theta_3, th3), "numpy")
    s = _integrate(F, kap, (hom(1.0), dhom(1.0)), t_end=3.0)
    err = abs(s(3.0)[0] - hom(4.0))
    assert (err < 1e-9) if solves else (err > 1e-3)


@pytest.mark.parametrize("K1, kap, conserved", [(0.8, 0.8, True), (0.8333, 1.0, False)])
def test_56_is_conserved_only_for_K1_equal_kappa(K1, kap, conserved):
    F = _printed_force("55", {printed.K_1: K1})
    H4 = sp.lambdify((theta, omega), printed.part("56").expr.rhs, "numpy")
    th, om = _integrate(F, kap, (1.0, 0.0))(np.linspace(0, 20, 200))
    assert (np.ptp(H4(th, om)) < 1e-10) if conserved else (np.ptp(H4(th, om)) > 1e-3)


@pytest.mark.parametrize("Kv, kap, conserved", [(-1.3, 1.3, True), (-0.0844, 1.0, False),
                                                (1.0, 1.0, False)])
def test_61_is_conserved_only_for_K_equal_minus_kappa(Kv, kap, conserved):
    F = _printed_force("60", {K: Kv})
    H5 = sp.lambdify((theta, omega), printed.part("61").expr.rhs, "numpy")
    th, om = _integrate(F, kap, (1.0, 0.0), t_end=5.0)(np.linspace(0, 5, 100))
    assert (np.ptp(H5(th, om)) < 1e-9) if conserved else (np.ptp(H5(th, om)) > 1e-3)


def test_62_is_no_orbit_of_60_even_where_61_holds():
    """K = -kappa: the printed 2 tanh T does not follow (60); pi tanh(pi T/sqrt 2) does."""
    F = _printed_force("60", {K: -1.0})
    het = sp.lambdify(T, printed.part("62.theta.plus").expr.rhs, "numpy")
    dhet = sp.lambdify(T, printed.part("62.omega.plus").expr.rhs, "numpy")
    s = _integrate(F, 1.0, (het(0.5), dhet(0.5)), t_end=1.0)
    assert abs(s(1.0)[0] - het(1.5)) > 1e-2
    lam = math.pi / math.sqrt(2)
    right = lambda t: math.pi * math.tanh(lam * t)
    s = _integrate(F, 1.0, (right(0.5), math.pi * lam / math.cosh(lam * 0.5) ** 2), t_end=1.0)
    assert abs(s(1.0)[0] - right(1.5)) < 1e-8


def test_evidence_rows_cover_the_free_vibration_parts():
    rows = {r.equation: r for r in free_audit.evidence()}
    wanted = [pt.name for n in ("32", "33", "34", "35", "36", "37", "38", "39", "40", "41", "42",
                                "43", "50", "51", "52", "55", "56", "57", "60", "61", "62")
              for pt in printed.EQUATIONS[n].parts]
    assert sorted(rows) == sorted(wanted)
    assert all(isinstance(r, (E.Audited, E.Definition)) for r in rows.values())


def test_the_pen_of_the_32_constraint_is_the_derived_one():
    """_below uses model.derived()'s PEN: oracle PEN_oracle at a point just above/below."""
    from dipteran.core.symbols import H, alpha, beta, gamma, theta
    pt = {alpha: 1.0, beta: 1.5, gamma: 0.3, theta: 0.8}
    e0 = PEN_oracle(0.8, 1.0, 1.5, 0.3, lib=math)
    assert free_audit._below({**pt, H: e0 + 2 * free_audit.EDGE})
    assert not free_audit._below({**pt, H: e0 + free_audit.EDGE / 2})


def test_moduli_from_energy_stated_in_rows_33_to_35():
    """Rows 33-35 state the exact moduli by energy: (50) in-well m = 2r/(1 + r), r = sqrt(E/E_b),
    across m = (1 + sqrt(E_b/E))/2 (E above the well bottom, E_b = theta_3^4/4); (60)
    m = A^2/(2 pi^2 - A^2).  The solutions of dipteran.free.elliptic must carry these."""
    from dipteran.free import elliptic
    duff = elliptic.Cubic(1.3, 0.5, 1.0)
    Eb = 0.5**2 / 4
    for th0, w0 in [(0.45, 0.0), (0.9, 0.05), (0.0, 0.4), (1.1, -0.2)]:
        E = 1.3 * w0**2 / 2 - 0.5 * th0**2 / 2 + th0**4 / 4 + Eb
        m = 2 * math.sqrt(E / Eb) / (1 + math.sqrt(E / Eb)) if E < Eb else \
            (1 + math.sqrt(Eb / E)) / 2
        assert float(duff.solution(th0, w0).m) == pytest.approx(m, rel=1e-13)
    soft = elliptic.Cubic(0.8, -0.9, -0.9 / math.pi**2)
    for A in (0.5, 2.0, 3.0):
        assert float(soft.solution(A, 0.0).m) == pytest.approx(A**2 / (2 * math.pi**2 - A**2),
                                                               rel=1e-13)
