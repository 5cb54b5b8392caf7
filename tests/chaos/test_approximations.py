"""The approximations (50), (55), (60) as sympy systems: their separatrices solve them (sympy),
their potentials and coefficients match hand-typed oracles at the model points of Figs. 16-20."""
import math

import numpy as np
import pytest
import sympy as sp

from oracles import K, theta3
from dipteran.chaos import approximations as A
from dipteran.core.params import Params
from dipteran.core.symbols import M0, Omega, T, kappa, omega, theta, xi, xi0


@pytest.mark.parametrize("key", A.KEYS)
def test_separatrix_solves_the_ode_on_the_saddle_level_sympy(key):
    ode, energy = A.separatrix_residual(A.approximation(key))
    assert ode == 0 and energy == 0


@pytest.mark.parametrize("key", A.KEYS)
def test_separatrix_ends_at_the_saddles_limit_oracle(key):
    ap = A.approximation(key)
    vals = {A.theta_3: 0.7, A.k_3: 1.3, A.K_1: 0.8, A.theta_c: 0.0, A.K: -0.2, kappa: 1.7}
    sep = sp.lambdify(T, ap.separatrix.subs(vals), "mpmath")
    ends = [float(ap.saddle.subs(vals)), float(ap.end_saddle.subs(vals))]
    assert math.isclose(float(sep(-60)), ends[0], abs_tol=1e-12)
    assert math.isclose(float(sep(60)), ends[1], abs_tol=1e-12)


def test_potentials_against_hand_typed_oracles():
    th, t3, k3, K1, Ks, tc = 0.37, 0.7, 1.3, 0.8, -0.2, 0.4
    cases = {"duffing": ({A.theta_3: t3, A.k_3: k3}, k3 * (th**2 - t3**2) ** 2 / 4 - k3 * t3**4 / 4),
             "pendulum": ({A.K_1: K1, A.theta_c: tc}, -K1 * (1 + math.cos(th - tc))),
             "soft_duffing": ({A.K: Ks}, Ks * (th**2 - math.pi**2) ** 2 / 4)}
    for key, (vals, want) in cases.items():
        got = float(A.approximation(key).potential.subs(vals).subs(theta, th))
        assert math.isclose(got, want, rel_tol=1e-13), key


def test_first_order_system_is_the_printed_ode_with_damping_and_forcing():
    th, om, t, W, m0, z = 0.3, -0.2, 1.7, 0.9, 0.05, 0.03
    vals = {A.theta_3: 0.7, A.k_3: 1.0, kappa: 1.3, xi0: z, M0: m0, Omega: W, theta: th,
            omega: om, T: t}
    _, domega = A.approximation("duffing").first_order()
    want = (-2 * z * om - th * (th - 0.7) * (th + 0.7) + m0 * math.sin(W * t)) / 1.3
    assert math.isclose(float(domega.subs(vals)), want, rel_tol=1e-13)
    _, domega = A.approximation("soft_duffing").first_order()
    vals = {A.K: -0.2, kappa: 1.3, xi: z, M0: m0, Omega: W, theta: th, omega: om, T: t}
    want = (-2 * z * om + 0.2 * th * (th**2 - math.pi**2) + m0 * math.sin(W * t)) / 1.3
    assert math.isclose(float(domega.subs(vals)), want, rel_tol=1e-13)


def test_coefficients_at_the_model_points_oracle():
    dw = A.coefficients("duffing", Params(1.0, 1.5))
    assert math.isclose(dw[A.theta_3], theta3(1.0, 1.5), rel_tol=1e-12) and dw[A.k_3] == 1.0
    fit = A.coefficients("duffing", Params(1.0, 1.5), fit=True)
    assert math.isclose(fit[A.k_3] * fit[A.theta_3] ** 2, -K(0.0, 1.0, 1.5, 0.0), rel_tol=1e-12)
    pend = A.coefficients("pendulum", Params(2.5, 1.0))
    assert math.isclose(pend[A.K_1], K(0.0, 2.5, 1.0, 0.0), rel_tol=1e-12)
    assert pend[A.theta_c] == 0.0
    printed = A.coefficients("pendulum", Params(2.5, 1.0), "printed")
    assert math.isclose(printed[A.K_1], K(np.pi, 2.5, 1.0, 0.0), rel_tol=1e-12)
    soft = A.coefficients("soft_duffing", Params(2.5, 1.0))
    assert math.isclose(soft[A.K], -K(0.0, 2.5, 1.0, 0.0) / np.pi**2, rel_tol=1e-12)


def test_bad_key_and_variant_are_named():
    with pytest.raises(ValueError, match="key = 'cubic'"):
        A.approximation("cubic")
    with pytest.raises(ValueError, match="variant = 'exact'"):
        A.coefficients("duffing", Params(1.0, 1.5), "exact")
