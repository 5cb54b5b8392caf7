"""Shooting, continuation and Floquet stability of the forced full model (10): periodicity by
an independent integration, Liouville's formula, monodromy against finite differences of
solve_ivp, folds and period doublings against the multipliers, M0- against Omega-continuation."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import dipteran as D
from dipteran.forced import shooting as forced
from dipteran.core.numeric import evaluate, numpy_fn

PROTO = D.Params(1.0, 1.5, 0.0, 1.0, xi=0.02, M0=0.015, Omega=0.8)
ESCAPE = PROTO.replace(M0=0.02, Omega=1.2)


@pytest.fixture(scope="module")
def branch():
    """The prototype's resonance in one well: two folds."""
    return D.continue_orbits(PROTO, "Omega", (0.8, 1.0), [0.72, 0.0])


@pytest.fixture(scope="module")
def escape_branch():
    """The resonant branch of the stronger forcing, from Omega0 = 1.2 down: a period doubling."""
    return D.continue_orbits(ESCAPE, "Omega", (0.6, 1.2), [0.72, 0.0], direction=-1)


def _rhs_scipy(p):
    """System (10) from the derived expressions (numpy), for solve_ivp: an independent
    integrator of the same equations."""
    f = numpy_fn("rhs_omega")
    return lambda t, y: [y[1], f(y[0], y[1], t, *p.values())]


def test_every_continued_orbit_is_periodic_by_an_independent_integration(branch):
    """Each orbit, integrated from its initial point by the adaptive kernel (and a few by
    scipy's DOP853), returns to it after one period to 1e-9."""
    assert len(branch.values) > 30
    for i in range(len(branch.values)):
        q = branch.params_at(i)
        T = 2 * np.pi / q.Omega
        tr = D.simulate(q, branch.y0[i], T, rtol=1e-12, atol=1e-13)
        assert np.max(np.abs(tr.y[-1] - branch.y0[i])) < 1e-9
    for i in range(0, len(branch.values), 17):
        q = branch.params_at(i)
        sol = solve_ivp(_rhs_scipy(q), (0, 2 * np.pi / q.Omega), branch.y0[i], method="DOP853",
                        rtol=1e-12, atol=1e-13)
        assert np.max(np.abs(sol.y[:, -1] - branch.y0[i])) < 1e-9


def test_floquet_product_is_liouville(branch, escape_branch):
    """mu_1 mu_2 = det Phi = exp(-int_0^T C(theta(t))/kappa dt) along the orbit."""
    for br in (branch, escape_branch):
        for i in range(0, len(br.values), 9):
            q = br.params_at(i)
            T = 2 * np.pi / q.Omega
            n = 2048
            t = T * np.arange(n + 1) / n
            th = D.simulate(q, br.y0[i], T, t_eval=t, rtol=1e-12, atol=1e-13).theta[:-1]
            integral = np.mean(evaluate("damping_coefficient", th, q)) * T / q.kappa
            assert np.prod(br.multipliers[i]).real == pytest.approx(np.exp(-integral), rel=1e-9)


def test_monodromy_matches_finite_differences_of_solve_ivp():
    q = PROTO.replace(Omega=0.9)
    orb = D.periodic_orbit(q, [0.72, 0.0])
    T = 2 * np.pi / q.Omega
    flow = lambda y: solve_ivp(_rhs_scipy(q), (0, T), y, method="DOP853", rtol=1e-12,
                               atol=1e-13).y[:, -1]
    h = 1e-6
    fd = np.column_stack([(flow(orb.y0 + h * e) - flow(orb.y0 - h * e)) / (2 * h)
                          for e in np.eye(2)])
    assert np.allclose(orb.monodromy, fd, atol=1e-7)


def test_folds_have_a_multiplier_one_and_bound_the_unstable_part(branch):
    assert len(branch.folds) == 2
    for f in branch.folds:
        assert np.min(np.abs(f.multipliers - 1)) < 1e-7
    lo, hi = sorted(f.value for f in branch.folds)
    # unstable orbits exist only between the folds (in Omega0)
    assert np.all((branch.values[~branch.stable] > lo - 1e-9)
                  & (branch.values[~branch.stable] < hi + 1e-9))
    assert np.any(~branch.stable)


def test_period_doubling_has_a_multiplier_minus_one_and_a_2T_orbit(escape_branch):
    pds = [d for d in escape_branch.period_doublings if np.min(np.abs(d.multipliers)) < 1]
    assert len(pds) == 1
    d = pds[0]
    assert np.min(np.abs(d.multipliers + 1)) < 1e-7
    # the 2T orbit born there (supercritical: on the side where the 1T orbit is unstable)
    q = ESCAPE.replace(Omega=d.value - 2e-3)
    w, v = np.linalg.eig(forced.strobe(ESCAPE.replace(Omega=d.value), d.y0)[1])
    orb2 = D.periodic_orbit(q, d.y0 + 0.05 * v[:, np.argmin(w.real)].real, period_multiple=2)
    once = forced.strobe(q, orb2.y0, 1, tangent=False)[0]
    twice = forced.strobe(q, orb2.y0, 2, tangent=False)[0]
    assert np.max(np.abs(twice - orb2.y0)) < 1e-9
    assert np.max(np.abs(once - orb2.y0)) > 1e-3
    assert orb2.stable
    one = D.periodic_orbit(q, d.y0)
    assert not one.stable


def test_a_3T_subharmonic_orbit_and_its_branch():
    """The single well (alpha = 2.5, beta = 1) driven near three times its natural frequency:
    a stable 1/3 subharmonic, periodic after 3T (checked by solve_ivp) but not after T; the
    continued 3T branch keeps Liouville's product and ends at a fold (multiplier +1)."""
    p = D.Params(2.5, 1.0, 0.0, 1.0, xi=0.02, M0=0.6, Omega=3.0)
    orb = D.periodic_orbit(p, [-0.63, -0.015], period_multiple=3)
    T = 2 * np.pi / p.Omega
    sol = solve_ivp(_rhs_scipy(p), (0, 3 * T), orb.y0, method="DOP853", rtol=1e-12, atol=1e-13,
                    t_eval=[T, 3 * T])
    assert np.max(np.abs(sol.y[:, -1] - orb.y0)) < 1e-9
    assert np.max(np.abs(sol.y[:, 0] - orb.y0)) > 0.1
    assert orb.stable
    br = D.continue_orbits(p, "Omega", (2.9, 3.1), orb, period_multiple=3)
    assert br.period_multiple == 3 and len(br.values) > 10
    for i in range(0, len(br.values), 7):
        q = br.params_at(i)
        t = np.linspace(0, 3 * T * p.Omega / q.Omega, 3 * 1024 + 1)
        th = D.simulate(q, br.y0[i], t[-1], t_eval=t, rtol=1e-12, atol=1e-13).theta[:-1]
        integral = np.mean(evaluate("damping_coefficient", th, q)) * t[-1] / q.kappa
        assert np.prod(br.multipliers[i]).real == pytest.approx(np.exp(-integral), rel=1e-8)
    assert br.folds and all(np.min(np.abs(f.multipliers - 1)) < 1e-7 for f in br.folds)


def test_M0_continuation_folds_where_the_Omega_continuation_folds(branch):
    """At Omega0 fixed at a fold frequency of the M0 = 0.015 branch, continuing in M0 gives a
    fold at M0 = 0.015."""
    f = max(branch.folds, key=lambda f: f.value)        # the jump-up fold (lower branch end)
    q = PROTO.replace(Omega=f.value, M0=0.012)
    br = D.continue_orbits(q, "M0", (0.005, 0.03), [0.72, 0.0])
    vals = [g.value for g in br.folds]
    assert min(abs(v - 0.015) for v in vals) < 1e-7


def test_periodic_orbit_from_a_harmonic_balance_guess():
    from dipteran.forced import harmonic_balance as HB
    q = PROTO.replace(Omega=0.85)
    sol = HB.solve(q, 6, [0.72, 0.0, 0.01])
    orb = D.periodic_orbit(q, sol)
    assert orb.residual < 1e-11
    assert orb.fundamental == pytest.approx(sol.fundamental, rel=1e-4)


@pytest.mark.parametrize("call,match", [
    (lambda: D.periodic_orbit(PROTO, [0.7]), "guess"),
    (lambda: D.periodic_orbit(PROTO, [0.7, 0.0], period_multiple=0), "period_multiple"),
    (lambda: D.periodic_orbit(PROTO.replace(M0=0.0), [0.7, 0.0]), "M0"),
    (lambda: D.periodic_orbit("p", [0.7, 0.0]), "Params"),
    (lambda: D.continue_orbits(PROTO, "xi", (0.1, 1), [0.7, 0.0]), "parameter"),
    (lambda: D.continue_orbits(PROTO, "Omega", (1.0, 0.5), [0.7, 0.0]), "range"),
    (lambda: D.continue_orbits(PROTO, "Omega", (0.9, 1.0), [0.7, 0.0]), "contain"),
    (lambda: D.continue_orbits(PROTO, "Omega", (0.5, 1.0), [0.7, 0.0], direction=0), "direction"),
])
def test_bad_input_is_refused(call, match):
    with pytest.raises(ValueError, match=match):
        call()
