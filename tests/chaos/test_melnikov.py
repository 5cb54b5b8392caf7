"""Melnikov thresholds: the corrected closed forms against textbook values and mpmath quadrature
(>= 12 digits), the tabulated-separatrix code against the closed forms, the full model's two
routes (>= 10 digits), DOP853 along the separatrix, and the
near-cubic limit at the pitchfork B1."""
import math

import mpmath
import numpy as np
import pytest

import dipteran as D
from dipteran.chaos import approximations as A
from dipteran.chaos import melnikov as M
from dipteran.chaos.melnikov_exact import melnikov, melnikov_threshold, separatrix
from dipteran.core.params import Params

OMEGAS = [0.3, 1.0, 2.2]


@pytest.mark.parametrize("w", OMEGAS)
def test_duffing_threshold_textbook_oracle(w):
    # x'' + delta x' - x + x^3 = gamma cos(w t): gamma/delta = 4 cosh(pi w/2)/(3 sqrt2 pi w);
    # (50) with kappa = theta_3 = k_3 = 1, delta = 2 xi_0, gamma = M0
    R = M.corrected_ratio("duffing", {A.theta_3: 1, A.k_3: 1, A.kappa: 1}, w)
    assert math.isclose(R / 2, 4 * math.cosh(math.pi * w / 2) / (3 * math.sqrt(2) * math.pi * w),
                        rel_tol=1e-14)
    if w == 1.0:
        assert f"{R / 2:.7f}" == "0.7530181"


@pytest.mark.parametrize("w", OMEGAS)
def test_pendulum_threshold_textbook_oracle(w):
    # x'' + delta x' + sin x = gamma cos(w t): gamma/delta = (4/pi) cosh(pi w/2)
    R = M.corrected_ratio("pendulum", {A.K_1: 1, A.theta_c: 0, A.kappa: 1}, w)
    assert math.isclose(R / 2, 4 / math.pi * math.cosh(math.pi * w / 2), rel_tol=1e-14)


@pytest.mark.parametrize("w", OMEGAS)
def test_soft_duffing_threshold_hand_derived_oracle(w):
    # x'' + delta x' + x - x^3 = gamma cos(w t), separatrix tanh(t/sqrt2) (derived by hand):
    # gamma/delta = 2 sinh(pi w/sqrt2)/(3 pi w); (60) with K = -1/pi^2, theta = pi x:
    # gamma = M0/pi, delta = 2 xi
    R = M.corrected_ratio("soft_duffing", {A.K: -1 / math.pi**2, A.kappa: 1}, w)
    assert math.isclose(R / (2 * math.pi), 2 * math.sinh(math.pi * w / math.sqrt(2))
                        / (3 * math.pi * w), rel_tol=1e-14)


CASES = [("duffing", {A.theta_3: 0.7227, A.k_3: 1.3, A.kappa: 1.7}),
         ("pendulum", {A.K_1: 0.8333, A.theta_c: 0.0, A.kappa: 1.3}),
         ("soft_duffing", {A.K: -0.0844, A.kappa: 0.9})]


@pytest.mark.parametrize("key,vals", CASES)
def test_closed_form_against_mpmath_quadrature_12_digits(key, vals):
    cf = M.closed_form(key)
    for w in (0.4, 1.3):
        q = M.quadrature(key, vals, w, dps=30)
        F = cf.F.subs(vals).subs(M.Omega, w)
        assert abs(q.F / mpmath.mpf(str(F.evalf(40))) - 1) < 1e-12
        assert abs(q.J / mpmath.mpf(str(cf.J.subs(vals).evalf(40))) - 1) < 1e-12
        assert math.isclose(float(q.ratio), M.corrected_ratio(key, vals, w), rel_tol=1e-12)


@pytest.mark.parametrize("key,vals", CASES)
def test_tabulated_separatrix_reproduces_the_closed_forms_12_digits(key, vals):
    cf = M.closed_form(key)
    half = M.separatrix_table(key, vals)
    trig = "sin" if key == "duffing" else "cos"
    for route in ("theta", "time"):
        F = half.forcing([0.4, 1.3], trig, route)
        want = [float(cf.F.subs(vals).subs(M.Omega, w)) for w in (0.4, 1.3)]
        assert np.allclose(F, want, rtol=1e-12, atol=0)
        assert math.isclose(half.damping(route), 2 * float(cf.J.subs(vals)), rel_tol=1e-12)


def test_printed_thresholds_evaluated_as_printed_hand_typed():
    th3 = 0.7227
    vals = {A.theta_3: th3, A.k_3: 1.0, A.kappa: 1.0}
    for w in (0.5, 2.0):
        want = 4 * th3**3 / (3 * math.sqrt(2) * math.pi * w) * math.cosh(math.pi * w / (2 * th3))
        assert math.isclose(M.printed_ratio("duffing", vals, w), want, rel_tol=1e-13)
        want = 2 * math.pi / (3 * math.pi) / math.tanh(math.pi * w / 2)          # theta_3 -> pi
        assert math.isclose(M.printed_ratio("pendulum", {}, w), want, rel_tol=1e-13)
        want = 2 * math.pi / (3 * math.pi) / math.sinh(math.pi * w / 2)          # theta_1 = pi
        assert math.isclose(M.printed_ratio("soft_duffing", {}, w), want, rel_tol=1e-13)


# -- the full model -----------------------------------------------------------------------------
FULL = [(Params(1.0, 1.5), "homoclinic"), (Params(1.0, 1.5), "heteroclinic"),
        (Params(2.5, 1.0), "heteroclinic"), (Params(0.3, 0.5), "heteroclinic"),
        (Params(1.0, 1.5, 0.3, 2.0), "homoclinic"),
        # near the cusp alpha = beta: a sharp saddle at 0 passed by the outer separatrix
        (Params(2.5946, 2.6116, 1.2778, 1.5742), "heteroclinic"),
        (Params(1.2535, 1.3786, 0.897, 1.531), "heteroclinic")]


@pytest.mark.parametrize("p,orbit", FULL, ids=lambda v: str(v) if isinstance(v, str) else
                         f"{v.alpha},{v.beta},{v.gamma},{v.kappa}")
def test_full_model_time_and_theta_routes_agree_10_digits(p, orbit):
    Om = np.array([0.25, 0.7, 1.3])
    a, b = melnikov(p, Om, orbit, "theta"), melnikov(p, Om, orbit, "time")
    assert math.isclose(a.J, b.J, rel_tol=1e-10)
    assert np.allclose(a.F, b.F, rtol=1e-10, atol=0)


def test_tabulated_orbit_follows_dop853_from_the_turning_point():
    p = Params(1.0, 1.5)
    sep = separatrix(p, "homoclinic")
    T = np.linspace(0.5, 8.0, 16)
    tr = D.simulate(p, (sep.theta_a, 0.0), 8.0, t_eval=T, rtol=1e-13, atol=1e-15)
    th, om = sep.half.at(T)
    assert np.max(np.abs(th - tr.theta)) < 1e-9
    assert np.max(np.abs(om - np.abs(tr.omega))) < 1e-9


def test_near_the_pitchfork_B1_the_well_is_cubic_and_the_threshold_tends_to_duffing():
    # alpha -> 1/2 at beta = 3/2: K(0) -> 0, theta_3 -> 0; Duffing fitted with k_3 = -K(0)/theta_3^2
    # and constant damping 2 xi_0: relative error O(theta_3^2)
    cf = M.closed_form("duffing")
    errs = []
    for eps in (1e-2, 1e-3):
        p = Params(0.5 + eps, 1.5)
        v = A.coefficients("duffing", p, fit=True)
        w = 0.5 * float(cf.rate.subs(v))                   # the same Omega/lambda
        half = separatrix(p, "homoclinic").half
        R = half.damping(c=lambda th: 2.0 + 0.0 * th) / abs(half.forcing(w, "sin")[0])
        errs.append(abs(R / M.corrected_ratio("duffing", v, w) - 1))
    assert errs[1] < 2e-3 and errs[0] / errs[1] > 7


def test_missing_orbits_raise_naming_orbit_and_region():
    with pytest.raises(ValueError, match=r"'homoclinic' does not exist .*region II"):
        melnikov_threshold(Params(2.5, 1.0), 1.0, "homoclinic")
    with pytest.raises(ValueError, match=r"region B1"):
        melnikov_threshold(Params(0.5, 1.5), 1.0, "heteroclinic")
    with pytest.raises(ValueError, match="orbit = 'loop'"):
        melnikov_threshold(Params(1.0, 1.5), 1.0, "loop")
    with pytest.raises(ValueError, match="Omega"):
        melnikov(Params(1.0, 1.5), [0.0])


def test_audit_verdict_of_54_flips_when_the_printed_threshold_is_corrected(monkeypatch):
    # the engine decides; the printed R_1 replaced by the corrected form (theta_1 for theta_3)
    # must turn "disagrees" into "agrees"
    import sympy as sp

    from dipteran.audit import chaos as audit_chaos
    from dipteran.audit import engine
    from dipteran.core import printed
    from dipteran.core.symbols import Omega, kappa, theta_1, xi0

    def verdict():
        spec = next(s for s in audit_chaos._threshold_rows("duffing") if s.equation == "54.R1")
        return engine.decide(spec, engine.Settings(points=20)).verdict

    assert verdict() == engine.DISAGREES
    old = printed.part("54.R1")
    fixed = (4 * sp.sqrt(2) * theta_1**3 * xi0 * sp.cosh(sp.pi * Omega * sp.sqrt(kappa)
                                                         / (2 * theta_1)) / (3 * sp.pi * kappa * Omega))
    monkeypatch.setitem(printed._PARTS, "54.R1",
                        printed.Part(old.name, sp.Eq(old.expr.lhs, fixed), old.note))
    assert verdict() == engine.AGREES
