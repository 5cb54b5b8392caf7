"""The integration kernels (dipteran.integrate.kernels, dipteran.integrate) against independent routes.

The oracle right-hand side below is built from the geometry of Fig. 1(c) typed by hand in
tests/oracles.py, not taken from the library:
kappa theta'' + 2 xi (alpha beta sin theta)^2 / D theta' + sin theta (alpha beta (1 - 1/sqrt D)
+ gamma) = M0 sin(Omega0 T + phi), with D = (alpha - beta)^2 + 4 alpha beta sin^2(theta/2).
It is integrated by scipy's solve_ivp.
"""
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import dipteran as D
from dipteran.core import codegen
from dipteran.integrate import kernels
from oracles import M, damping

REPO = pathlib.Path(__file__).resolve().parents[2]
TIGHT = dict(rtol=1e-12, atol=1e-12)

#: forced, damped points, including kappa != 1, gamma != 0 (both signs) and a phase
FORCED = [
    D.Params(alpha=1.0, beta=1.5, gamma=0.0, kappa=1.0, xi=0.05, M0=0.3, Omega=1.2),
    D.Params(alpha=0.7, beta=1.9, gamma=0.3, kappa=0.6, xi=0.1, M0=0.5, Omega=0.8, phi=0.4),
    D.Params(alpha=1.5, beta=1.0, gamma=-0.2, kappa=2.0, xi=0.02, M0=0.2, Omega=2.0, phi=-1.0),
]


def oracle_rhs(p):
    a, b = p.alpha, p.beta

    def f(t, y):
        th, om = y[0], y[1]
        drag = damping(th, a, b, p.xi, lib=math)
        moment = M(th, a, b, p.gamma, lib=math)
        return [om, (p.M0 * math.sin(p.Omega * t + p.phi) - drag * om - moment) / p.kappa]
    return f


def oracle_trace(theta, p):
    """trace J = d(omega')/d(omega) = -damping coefficient / kappa, from the oracle."""
    return -damping(theta, p.alpha, p.beta, p.xi) / p.kappa


def reference(p, y0, t_eval, **kw):
    """solve_ivp DOP853 on the oracle RHS."""
    s = solve_ivp(oracle_rhs(p), (0.0, t_eval[-1]), y0, method="DOP853", t_eval=t_eval,
                  **(TIGHT | kw))
    assert s.success
    return s


# -- the generated code ---------------------------------------------------------------------
def test_generated_region_is_up_to_date():
    """kernels.py holds exactly what codegen derives from the model now."""
    assert codegen.region(codegen.KERNELS.read_text()) == codegen.generate(), \
        "kernels.py is out of date: run `python -m dipteran.core.codegen`"


def test_generated_region_is_deterministic_across_hash_seeds():
    env = dict(os.environ, PYTHONHASHSEED="12345")
    out = subprocess.run([sys.executable, "-c", "import sys, dipteran.core.codegen as c; "
                          "sys.stdout.write(c.generate())"], env=env, capture_output=True,
                         text=True, check=True, cwd=REPO)
    assert out.stdout == codegen.generate()


def test_generated_rhs_matches_oracle_pointwise():
    rng = np.random.default_rng(7)
    for p in FORCED:
        f = oracle_rhs(p)
        for th, om, t in rng.uniform([-7, -3, 0], [7, 3, 50], size=(50, 3)):
            F = kernels.forcing(t, p.M0, p.Omega, p.phi)[0]
            got = kernels.rhs(th, om, F, p.alpha, p.beta, p.gamma, p.kappa, p.xi)
            np.testing.assert_allclose(got, f(t, [th, om]), rtol=1e-13, atol=1e-14)


def test_generated_tangent_matches_finite_difference_of_rhs():
    p, h = FORCED[1], 1e-6
    f = oracle_rhs(p)
    for th, om in [(0.4, 0.2), (-2.5, 1.1), (3.0, -0.7)]:
        out = kernels.rhs_tangent(th, om, 0.0, p.alpha, p.beta, p.gamma, p.kappa, p.xi,
                                  1.0, 0.0, 0.0, 1.0)            # Phi = I: dPhi = J
        J = np.array(out[2:]).reshape(2, 2)
        fd = np.column_stack([(np.array(f(0.0, [th + h * e0, om + h * e1]))
                               - np.array(f(0.0, [th - h * e0, om - h * e1]))) / (2 * h)
                              for e0, e1 in [(1, 0), (0, 1)]])
        np.testing.assert_allclose(J, fd, rtol=1e-7, atol=1e-8)


# -- agreement with solve_ivp -----------------------------------------------------------------
@pytest.mark.parametrize("p", FORCED, ids=["prototype", "kappa0.6_gamma0.3", "kappa2_gamma-0.2"])
@pytest.mark.parametrize("y0", [(0.5, 0.1), (2.5, -0.5)])
def test_dop853_matches_solve_ivp(p, y0):
    t_eval = np.linspace(0.0, 50.0, 26)
    ours = D.simulate(p, y0, 50.0, t_eval=t_eval, **TIGHT)
    ref = reference(p, y0, t_eval)
    np.testing.assert_array_equal(ours.t, t_eval)
    np.testing.assert_allclose(ours.y, ref.y.T, rtol=0, atol=1e-9)


def test_dop853_every_step_output_ends_at_t_end():
    p = FORCED[0]
    tr = D.simulate(p, (0.5, 0.1), 30.0, **TIGHT)
    assert tr.t[0] == 0.0 and tr.t[-1] == 30.0 and np.all(np.diff(tr.t) > 0)
    assert tr.nfev >= 12 * tr.nsteps
    np.testing.assert_allclose(tr.y[-1], reference(p, (0.5, 0.1), [30.0]).y[:, -1], atol=1e-9)


def test_backward_integration_retraces_the_forward_one():
    p = FORCED[1]
    fwd = D.simulate(p, (0.5, 0.1), 20.0, t_eval=[20.0], **TIGHT)
    back = D.simulate(p, fwd.y[-1], 0.0, t0=20.0, t_eval=[0.0], **TIGHT)
    np.testing.assert_allclose(back.y[-1], (0.5, 0.1), atol=1e-9)


def test_rk4_converges_at_fourth_order():
    """Halving dt divides the error by 2^4 (at steps where the error is asymptotic)."""
    p, y0, T = FORCED[2], (0.5, 0.1), 20.0
    exact = reference(p, y0, [T], rtol=1e-13, atol=1e-14).y[:, -1]
    errors = [np.abs(D.simulate(p, y0, T, t_eval=[T], method="rk4", dt=dt).y[-1] - exact).max()
              for dt in (0.1, 0.05, 0.025)]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 15) & (ratios < 17)), (errors, ratios)


def test_rk4_hits_every_t_eval_exactly():
    p = FORCED[0]
    t_eval = [0.3, 1.0, 1.05, 7.7]
    tr = D.simulate(p, (0.5, 0.1), 7.7, t_eval=t_eval, method="rk4", dt=0.01)
    np.testing.assert_array_equal(tr.t, t_eval)
    np.testing.assert_allclose(tr.y, reference(p, (0.5, 0.1), t_eval).y.T, atol=1e-8)


# -- conservation and the variational system ----------------------------------------------------
def _period(p, y0):
    """Time between two falling omega = 0 crossings (rotations: theta advanced by 2 pi)."""
    if y0[1] == 0.0:
        ev = D.Event("omega", 0.0, direction=-1, terminal=2)
        t = D.simulate(p, y0, 1e3, events=[ev], rtol=1e-13, atol=1e-13).events[0].t
        return t[1] - t[0]
    ev = D.Event("theta", y0[0] + 2 * np.pi, direction=1, terminal=1)
    return D.simulate(p, y0, 1e3, events=[ev], rtol=1e-13, atol=1e-13).events[0].t[0]


@pytest.mark.parametrize("p, y0, rtol, bound", [
    (D.Params(alpha=1.0, beta=1.5), (0.3, 0.0), 1e-12, 1e-10),                # inside one well
    (D.Params(alpha=0.8, beta=1.7, gamma=0.3, kappa=0.6), (2.0, 0.0), 1e-12, 1e-10),  # across
    # rotation: theta grows to 2 pi 1000, so rtol acts on a large angle; tighter tolerance
    (D.Params(alpha=1.0, beta=1.5), (1e-4, 1.5), 1e-13, 5e-10),
], ids=["in-well", "cross-well_kappa_gamma", "rotation"])
def test_dop853_energy_drift_over_1000_periods(p, y0, rtol, bound):
    T = 1000 * _period(p, y0)
    tr = D.simulate(p, y0, T, rtol=rtol, atol=rtol)
    H = D.hamiltonian(tr.theta, tr.omega, p)
    assert np.abs(H - H[0]).max() <= bound


@pytest.mark.parametrize("method, kw", [("dop853", dict(rtol=1e-12, atol=1e-12)),
                                        ("rk4", dict(dt=1e-3))])
def test_tangent_matches_finite_differences_of_the_flow(method, kw):
    p, y0, T, h = FORCED[1], np.array([0.5, 0.1]), 10.0, 1e-6
    tr = D.simulate(p, y0, T, t_eval=[T], method=method, tangent=True, **kw)
    flow = lambda y: D.simulate(p, y, T, t_eval=[T], rtol=1e-13, atol=1e-14).y[-1]
    fd = np.column_stack([(flow(y0 + h * e) - flow(y0 - h * e)) / (2 * h) for e in np.eye(2)])
    np.testing.assert_allclose(tr.Phi[-1], fd, rtol=1e-6, atol=1e-7)
    # the state itself is unchanged by carrying the tangent system
    np.testing.assert_allclose(tr.y[-1], flow(y0), atol=1e-9)


def test_liouville_det_phi_is_exp_of_integrated_trace():
    """det Phi(T) = exp(int_0^T trace J dT), trace J = -damping/kappa, on a damped forced run."""
    p, y0, T = FORCED[1], (0.5, 0.1), 30.0
    tr = D.simulate(p, y0, T, t_eval=[T], tangent=True, **TIGHT)
    f = oracle_rhs(p)
    aug = solve_ivp(lambda t, y: [*f(t, y[:2]), oracle_trace(y[0], p)], (0, T), [*y0, 0.0],
                    method="DOP853", rtol=1e-12, atol=1e-13)
    log_det = aug.y[2, -1]
    assert log_det < -1.0                      # the test is not vacuous: volume really shrinks
    np.testing.assert_allclose(np.linalg.det(tr.Phi[-1]), np.exp(log_det), rtol=1e-8)


# -- events -------------------------------------------------------------------------------------
def test_omega_zero_crossings_match_solve_ivp_events():
    p, y0, T = FORCED[0], (0.5, 0.1), 60.0
    tr = D.simulate(p, y0, T, events=[D.Event("omega", 0.0)], **TIGHT)
    g = lambda t, y: y[1]
    ref = solve_ivp(oracle_rhs(p), (0, T), y0, method="DOP853", events=g, **TIGHT)
    hits = tr.events[0]
    assert len(hits.t) == len(ref.t_events[0]) > 10
    np.testing.assert_allclose(hits.t, ref.t_events[0], rtol=0, atol=1e-10)
    np.testing.assert_allclose(hits.y[:, 1], 0.0, atol=1e-12)
    np.testing.assert_allclose(hits.y, ref.y_events[0], atol=1e-10)


def test_theta_crossing_direction_and_terminal_stop():
    p, y0 = FORCED[0], (0.5, 0.1)
    up = D.Event("theta", 0.6, direction=+1)
    stop = D.Event("omega", 0.0, direction=-1, terminal=3)
    tr = D.simulate(p, y0, 200.0, events=[up, stop], **TIGHT)
    rising, falling = tr.events
    assert len(falling.t) == 3 and tr.t[-1] == falling.t[-1] < 200.0
    np.testing.assert_allclose(tr.y[-1], falling.y[-1], atol=0)
    assert np.all(rising.t < tr.t[-1])
    # slopes: theta rises through 0.6 (omega > 0); omega falls through 0 (omega' < 0)
    assert np.all(rising.y[:, 1] > 0)
    np.testing.assert_allclose(rising.y[:, 0], 0.6, atol=1e-12)
    ref = solve_ivp(oracle_rhs(p), (0, tr.t[-1]), y0, method="DOP853", **TIGHT,
                    events=lambda t, y: y[0] - 0.6)
    np.testing.assert_allclose(rising.t, ref.t_events[0][ref.y_events[0][:, 1] > 0], atol=1e-10)


def test_start_on_the_event_surface_is_not_a_crossing():
    p = D.Params(alpha=1.0, beta=1.5)
    tr = D.simulate(p, (0.3, 0.0), 20.0, events=[D.Event("omega", 0.0, terminal=1)], **TIGHT)
    assert tr.events[0].t[0] > 1.0


def test_events_with_t_eval_leave_later_samples_out():
    p = FORCED[0]
    tr = D.simulate(p, (0.5, 0.1), 50.0, t_eval=np.linspace(0, 50, 51),
                    events=[D.Event("omega", 0.0, terminal=1)], **TIGHT)
    assert tr.t[-1] <= tr.events[0].t[0] and len(tr.t) == np.sum(np.linspace(0, 50, 51)
                                                                  <= tr.events[0].t[0])


# -- ensembles ------------------------------------------------------------------------------------
def test_rk4_ensemble_equals_single_runs():
    ps = FORCED
    y0s = np.array([[0.5, 0.1], [2.5, -0.5], [-1.0, 0.3]])
    t_eval = np.linspace(0, 20, 11)
    for tangent in (False, True):
        ens = D.simulate_ensemble(ps, y0s, 20.0, t_eval=t_eval, dt=0.01, tangent=tangent)
        for i, (p, y0) in enumerate(zip(ps, y0s)):
            one = D.simulate(p, y0, 20.0, t_eval=t_eval, method="rk4", dt=0.01, tangent=tangent)
            np.testing.assert_array_equal(ens.y[i], one.y)
            np.testing.assert_array_equal(ens.y_final[i], one.y[-1])
            if tangent:
                np.testing.assert_array_equal(ens.Phi[i], one.Phi)
        assert np.all(ens.status == 0)


def test_dop853_ensemble_equals_single_runs_with_events():
    p, y0s = FORCED[2], np.array([[0.5, 0.1], [2.5, -0.5], [-1.0, 0.3], [3.0, 0.0]])
    ev = [D.Event("omega", 0.0), D.Event("theta", 0.0, terminal=2)]
    t_eval = np.linspace(0, 40, 9)
    ens = D.simulate_ensemble(p, y0s, 40.0, t_eval=t_eval, method="dop853", events=ev,
                              max_events=200, **TIGHT)
    for i, y0 in enumerate(y0s):
        one = D.simulate(p, y0, 40.0, t_eval=t_eval, events=ev, **TIGHT)
        np.testing.assert_array_equal(ens.y[i, :len(one.t)], one.y)
        assert np.all(np.isnan(ens.y[i, len(one.t):]))
        assert ens.t_final[i] == one.t[-1] or ens.t_final[i] == one.events[1].t[-1]
        for e in range(2):
            k = ens.events[e].count[i]
            assert k == len(one.events[e].t)
            np.testing.assert_array_equal(ens.events[e].t[i, :k], one.events[e].t)
            np.testing.assert_array_equal(ens.events[e].y[i, :k], one.events[e].y)


def test_ensemble_parameter_array_rows_equal_params():
    rows = np.array([q.values() for q in FORCED])
    a = D.simulate_ensemble(rows, (0.5, 0.1), 10.0, dt=0.01)
    b = D.simulate_ensemble(list(FORCED), (0.5, 0.1), 10.0, dt=0.01)
    np.testing.assert_array_equal(a.y_final, b.y_final)
    assert a.y.shape == (3, 1, 2) and a.t.tolist() == [10.0]


# -- bad input --------------------------------------------------------------------------------------
P = FORCED[0]


@pytest.mark.parametrize("call, match", [
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, method="euler"), "^method"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, method="rk4"), "^dt"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, dt=0.1), "^dt"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, method="rk4", dt=-1.0), "^dt"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, rtol=0.0), "^rtol"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, rtol=1e-17), "^rtol"),
    (lambda: D.simulate(P, (0.5, 0.1), 0.0), "^t_end"),
    (lambda: D.simulate(P, (0.5, 0.1), float("nan")), "^t_end"),
    (lambda: D.simulate(P, (0.5, 0.1, 3.0), 1.0), "^y0"),
    (lambda: D.simulate(P, (0.5, float("inf")), 1.0), "^y0"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, t_eval=[0.5, 0.2]), "^t_eval"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, t_eval=[0.5, 2.0]), "^t_eval"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, t_eval=[]), "^t_eval"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, method="rk4", dt=0.1, events=[D.Event()]), "^events"),
    (lambda: D.simulate(P, (0.5, 0.1), 1.0, events=["omega"]), "^events"),
    (lambda: D.simulate({"alpha": 1}, (0.5, 0.1), 1.0), "^p:"),
    (lambda: D.simulate(D.Params(alpha=1.2, beta=1.2), (0.0, 0.1), 1.0), "^y0"),
    (lambda: D.Event("phi"), "^Event.variable"),
    (lambda: D.Event("omega", "zero"), "^Event.value"),
    (lambda: D.Event("omega", direction=2), "^Event.direction"),
    (lambda: D.Event("omega", terminal=-1), "^Event.terminal"),
    (lambda: D.simulate_ensemble(np.ones((3, 7)), (0.5, 0.1), 1.0, dt=0.1), "^params"),
    (lambda: D.simulate_ensemble(np.ones((2, 8)) * [1, 1, 0, -1, 0, 0, 1, 0], (0.5, 0.1), 1.0,
                                 dt=0.1), "kappa"),
    (lambda: D.simulate_ensemble([P, P], np.zeros((3, 2)), 1.0, dt=0.1), "rows"),
    (lambda: D.simulate_ensemble([], (0.5, 0.1), 1.0, dt=0.1), "^params"),
])
def test_bad_input_raises_value_error_naming_the_argument(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_failed_run_raises_with_the_reason():
    with pytest.raises(RuntimeError, match="max_steps"):
        D.simulate(P, (0.5, 0.1), 100.0, max_steps=5)


# -- compile caching ------------------------------------------------------------------------------
@pytest.mark.slow
def test_compiled_kernels_load_from_the_on_disk_cache():
    """A fresh process finds the kernels compiled by an earlier one (cache dir writable)."""
    code = ("import dipteran as D, dipteran.integrate.kernels as k; "
            "D.simulate(D.Params(alpha=1, beta=1.5), (0.5, 0.0), 1.0); "
            "print(sum(k.dop853.stats.cache_hits.values()), k.dop853._cache._cache_path)")
    run = lambda: subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                 check=True, cwd=REPO).stdout.split()
    run()                                      # compiles (or loads) and writes the cache
    hits, path = run()
    assert int(hits) >= 1, "the second process compiled dop853 again"
    assert os.access(path, os.W_OK)
