"""The audit evidence of Section 5.2: one row per printed part of (44)-(49) and the backbone,
and the simulation it rests on checked against the linear closed form."""
import numpy as np
import pytest

from dipteran.audit import engine as E
from dipteran.audit import forced as forced_audit
from dipteran.core import printed


def test_one_row_per_printed_part():
    rows = forced_audit.evidence()
    parts = [pt.name for n in ("44", "45", "46", "47", "48", "49", "backbone")
             for pt in printed.EQUATIONS[n].parts]
    assert sorted(r.equation for r in rows) == sorted(parts)
    assert all(isinstance(r, (E.Audited, E.Definition)) for r in rows)


def test_the_normalized_duffing_rhs_is_the_duffing_equation():
    """duffing.normalized_rhs against the hand-written oracle kappa x'' = B sin(s t) -
    2 (xi + eta x^2) x' - x - eps x^3."""
    from dipteran.forced import duffing
    k, xi, eps, B, s_, eta = 1.3, 0.1, 0.2, 0.4, 1.1, 0.05
    f = duffing.normalized_rhs(k, xi, eps, B, s_, eta)
    t, x, v = 0.7, 0.4, -0.3
    want = (B * np.sin(s_ * t) - 2 * (xi + eta * x**2) * v - x - eps * x**3) / k
    assert f(t, (x, v)) == pytest.approx((v, want), rel=1e-14)


@pytest.mark.parametrize("s_", [0.5, 1.0, 1.7])
def test_simulated_duffing_response_matches_the_linear_closed_form(s_):
    """epsilon = 0: A = B/sqrt((1 - kappa s^2)^2 + (2 xi s)^2), phi = atan2(2 xi s, 1 - kappa s^2)."""
    kap, xi, B = 1.2, 0.15, 0.4
    A, phi = forced_audit.simulate_duffing(kap, xi, 0.0, B, s_, periods=200)
    assert A == pytest.approx(B / np.hypot(1 - kap * s_**2, 2 * xi * s_), rel=1e-8)
    assert phi == pytest.approx(np.arctan2(2 * xi * s_, 1 - kap * s_**2), abs=1e-8)


def test_the_derived_relations_beat_the_printed_ones_at_the_test_point():
    from dipteran.forced import duffing
    P = forced_audit.POINT
    args = (P["s"], P["xi"], P["epsilon"], P["kappa"], P["B"])
    A_sim, _ = forced_audit.simulate_duffing(P["kappa"], P["xi"], P["epsilon"], P["B"], P["s"])
    err = lambda form: np.min(np.abs(duffing.amplitudes(*args, form) - A_sim)) / A_sim
    assert err("derived") < 1e-4
    assert err("printed47") > 50 * err("derived")
    assert err("printed48") > 0.3
