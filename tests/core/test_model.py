"""The derived model against independent oracles.

* Newton: the moment balance about O, computed with plain numpy vectors from the geometry
  of Fig. 1(c), must make the Lagrangian-derived residual `eom_dimensional` vanish.
* Scaling: theta'' (dimensional, from Newton) / omega_n^2 must equal rhs_omega of system (10).
* Calculus: moment = dPEN/dtheta (finite difference), stiffness = dM/dtheta against the
  moment typed by hand in tests/oracles.py, evaluated in mpmath.
* Conservation: H is constant along a DOP853 trajectory of the unforced, undamped system.
"""
import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import dipteran
from dipteran.core import model
from dipteran.core.numeric import numpy_fn
from dipteran.core.symbols import a, b, c, d, g, k, l, m, m0, omega0, phi, t
from oracles import M, PEN

# --- the Newtonian oracle --------------------------------------------------------------------


def cross_z(r, f):
    """z-component of r x f (counter-clockwise moment about O) for 2-vectors."""
    return r[0] * f[1] - r[1] * f[0]


def newton_thetaddot(theta, thetadot, time, P):
    """theta'' from the moment balance about O of both wings (one wing, doubled by symmetry).

    O = (0, 0), C = (0, -b) on the symmetry line below O; theta measured from OC, positive
    counter-clockwise, so A = a (sin, -cos) and the mass m sits at d (sin, -cos).
    Returns (theta'', scale) with scale a sum of the magnitudes of the moments (for rel. tol).
    """
    e = np.array([math.sin(theta), -math.cos(theta)])        # unit vector O -> wing
    e_dot = np.array([math.cos(theta), math.sin(theta)])     # d e / d theta
    A = P["a"] * e
    A_vel = P["a"] * thetadot * e_dot
    C = np.array([0.0, -P["b"]])
    AC = C - A
    L = np.linalg.norm(AC)
    u = AC / L                                                # unit vector A -> C
    L_dot = -np.dot(u, A_vel)                                 # d|C - A|/dt, C fixed
    F_spring = P["k"] * (L - P["l"]) * u                      # stretched spring pulls A to C
    F_damper = P["c"] * L_dot * u                             # damper resists extension
    mass_pos = P["d"] * e
    F_grav = np.array([0.0, -P["m"] * P["g"]])
    tau_spring = cross_z(A, F_spring)
    tau_damper = cross_z(A, F_damper)
    tau_grav = cross_z(mass_pos, F_grav)
    tau_drive = P["m0"] * math.sin(P["omega0"] * time + P["phi"])
    tau_one = tau_spring + tau_damper + tau_grav + tau_drive
    inertia = 2 * P["m"] * P["d"] ** 2
    scale = 2 * (abs(tau_spring) + abs(tau_damper) + abs(tau_grav) + abs(tau_drive))
    return 2 * tau_one / inertia, scale


def random_physical(rng):
    return {
        "m": rng.uniform(0.01, 2.0), "d": rng.uniform(0.05, 1.0), "k": rng.uniform(1.0, 500.0),
        "l": rng.uniform(0.05, 1.0), "a": rng.uniform(0.02, 1.5), "b": rng.uniform(0.02, 1.5),
        "c": rng.uniform(0.0, 5.0), "g": rng.uniform(0.0, 20.0), "m0": rng.uniform(0.0, 3.0),
        "omega0": rng.uniform(0.1, 50.0), "phi": rng.uniform(-math.pi, math.pi),
    }


SYM = {"m": m, "d": d, "k": k, "l": l, "a": a, "b": b, "c": c, "g": g, "m0": m0,
       "omega0": omega0, "phi": phi}


def _residual_fn():
    """eom_dimensional with theta'', theta', theta replaced by plain symbols, lambdified."""
    x2, x1, x0 = sp.symbols("x2 x1 x0", real=True)
    th = model.th
    expr = model.eom_dimensional.subs(th.diff(t, 2), x2).subs(th.diff(t), x1).subs(th, x0)
    assert not expr.has(sp.Derivative) and not expr.has(th)
    args = (x0, x1, x2, t) + tuple(SYM.values())
    return sp.lambdify(args, expr, modules="math")


def test_eom_matches_newtonian_moment_balance():
    res = _residual_fn()
    rng = np.random.default_rng(12345)
    n = 0
    while n < 60:
        P = random_physical(rng)
        if abs(P["a"] - P["b"]) < 1e-3:
            continue
        theta = rng.uniform(-math.pi, math.pi)
        thetadot = rng.uniform(-20, 20)
        time = rng.uniform(0, 10)
        thdd, scale = newton_thetaddot(theta, thetadot, time, P)
        r = res(theta, thetadot, thdd, time, *[P[key] for key in SYM])
        inertia_term = 2 * P["m"] * P["d"] ** 2 * abs(thdd)
        assert abs(r) <= 1e-10 * (scale + inertia_term + 1e-300), (P, theta, thetadot, r)
        # the balance is not trivially satisfied: a wrong theta'' leaves a residual
        wrong = res(theta, thetadot, thdd * 1.01 + 1e-3, time, *[P[key] for key in SYM])
        assert abs(wrong) > 1e-6 * (scale + inertia_term)
        n += 1


def test_eom_residual_via_ordered_subs_matches_newton():
    """The same check by sympy subs in the order theta'', theta', theta, t (a few points)."""
    rng = np.random.default_rng(7)
    th = model.th
    for _ in range(5):
        P = random_physical(rng)
        theta, thetadot, time = rng.uniform(-3, 3), rng.uniform(-5, 5), rng.uniform(0, 5)
        thdd, scale = newton_thetaddot(theta, thetadot, time, P)
        expr = model.eom_dimensional.subs({SYM[key]: P[key] for key in SYM})
        expr = expr.subs(th.diff(t, 2), thdd).subs(th.diff(t), thetadot).subs(th, theta)
        r = float(expr.subs(t, time))
        assert abs(r) <= 1e-10 * (scale + 2 * P["m"] * P["d"] ** 2 * abs(thdd))


def test_dimensionless_rhs_matches_scaled_dimensional():
    rhs = numpy_fn("rhs_omega")
    rng = np.random.default_rng(2024)
    for _ in range(60):
        P = random_physical(rng)
        if abs(P["a"] - P["b"]) < 1e-3:
            continue
        wn = math.sqrt(P["k"] / P["m"])
        groups = dict(
            alpha=P["a"] / P["l"], beta=P["b"] / P["l"],
            gamma=P["m"] * P["g"] * P["d"] / (P["k"] * P["l"] ** 2),
            kappa=P["d"] ** 2 / P["l"] ** 2,
            xi=P["c"] / (2 * math.sqrt(P["m"] * P["k"])),
            M0=P["m0"] / (P["k"] * P["l"] ** 2),
            Omega=P["omega0"] / wn, phi=P["phi"],
        )
        theta = rng.uniform(-math.pi, math.pi)
        thetadot = rng.uniform(-20, 20)
        time = rng.uniform(0, 10)
        thdd, scale = newton_thetaddot(theta, thetadot, time, P)
        expected = thdd / wn**2
        got = rhs(theta, thetadot / wn, wn * time, groups["alpha"], groups["beta"],
                  groups["gamma"], groups["kappa"], groups["xi"], groups["M0"],
                  groups["Omega"], groups["phi"])
        # tolerance relative to the size of the individual (scaled) terms
        tol = 1e-10 * (scale / (2 * P["m"] * P["d"] ** 2 * wn**2) + abs(expected))
        assert abs(got - expected) <= tol, (P, theta, got, expected)


# --- PEN / moment / stiffness against the oracles of tests/oracles.py (mpmath) ------------


def random_statics(rng, n):
    out = []
    while len(out) < n:
        al, be = rng.uniform(0.1, 3.0, 2)
        if abs(al - be) <= 0.05:
            continue
        out.append((al, be, rng.uniform(-1.0, 2.0), rng.uniform(-math.pi, math.pi)))
    return out


@pytest.mark.parametrize("name, oracle, seed, n, tol", [
    ("potential", PEN, 11, 100, dict(rel=1e-12, abs=1e-13)),
    ("moment", M, 5, 200, dict(rel=1e-11, abs=1e-12)),
])
def test_potential_and_moment_match_the_mpmath_oracle(name, oracle, seed, n, tol):
    rng = np.random.default_rng(seed)
    for al, be, ga, th in random_statics(rng, n):
        p = dipteran.Params(al, be, gamma=ga)
        with mpmath.workdps(30):
            want = float(oracle(mpmath.mpf(th), al, be, ga, lib=mpmath))
        assert float(getattr(dipteran, name)(th, p)) == pytest.approx(want, **tol)


def test_potential_derivative_is_moment():
    rng = np.random.default_rng(3)
    h = 1e-5
    for al, be, ga, th in random_statics(rng, 200):
        p = dipteran.Params(al, be, gamma=ga)
        fd = (float(dipteran.potential(th + h, p)) - float(dipteran.potential(th - h, p))) / (2 * h)
        got = float(dipteran.moment(th, p))
        assert got == pytest.approx(fd, rel=1e-6, abs=1e-8), (al, be, ga, th)


def test_stiffness_matches_high_precision_finite_difference():
    rng = np.random.default_rng(4)
    for al, be, ga, th in random_statics(rng, 150):
        p = dipteran.Params(al, be, gamma=ga)
        with mpmath.workdps(40):
            thm = mpmath.mpf(th)
            moment = lambda x: M(x, al, be, ga, lib=mpmath)
            want = mpmath.diff(moment, thm, h=mpmath.mpf("1e-12"))
            # the oracle's own finite difference is itself converged
            check = (moment(thm + mpmath.mpf("1e-12"))
                     - moment(thm - mpmath.mpf("1e-12"))) / mpmath.mpf("2e-12")
            assert abs(want - check) < mpmath.mpf("1e-18")
            want = float(want)
        got = float(dipteran.stiffness(th, p))
        assert got == pytest.approx(want, rel=1e-10, abs=1e-11), (al, be, ga, th)


# --- conservation -----------------------------------------------------------------------------

CONSERVATIVE = [
    dict(alpha=0.5, beta=1.0, gamma=0.0, kappa=1.0, theta0=0.3, omega0=0.0),
    dict(alpha=0.5, beta=1.0, gamma=0.5, kappa=2.5, theta0=2.0, omega0=0.4),
    dict(alpha=1.5, beta=1.0, gamma=0.3, kappa=0.4, theta0=-1.0, omega0=1.2),   # rotation
    dict(alpha=2.5, beta=1.0, gamma=0.0, kappa=3.0, theta0=1.0, omega0=-0.5),
    dict(alpha=0.8, beta=2.0, gamma=1.0, kappa=0.7, theta0=0.1, omega0=2.0),
    dict(alpha=1.2, beta=0.6, gamma=-0.2, kappa=1.7, theta0=2.9, omega0=0.0),
]


@pytest.mark.parametrize("case", CONSERVATIVE, ids=lambda c: f"a{c['alpha']}-g{c['gamma']}-k{c['kappa']}")
def test_hamiltonian_conserved_along_solve_ivp(case):
    p = dipteran.Params(case["alpha"], case["beta"], gamma=case["gamma"], kappa=case["kappa"])
    rhs = numpy_fn("rhs_omega")
    vals = p.values()

    def f(T, y):
        return [y[1], rhs(y[0], y[1], T, *vals)]

    sol = solve_ivp(f, (0.0, 50.0), [case["theta0"], case["omega0"]], method="DOP853",
                    rtol=1e-12, atol=1e-12, dense_output=False, t_eval=np.linspace(0, 50, 501))
    assert sol.success
    # the trajectory actually moves (not sitting at an equilibrium)
    assert np.ptp(sol.y[0]) > 1e-2
    H = np.asarray(dipteran.hamiltonian(sol.y[0], sol.y[1], p), dtype=float)
    # independent H oracle at the initial point
    with mpmath.workdps(30):
        H0 = float(case["kappa"] * mpmath.mpf(case["omega0"]) ** 2 / 2
                   + PEN(mpmath.mpf(case["theta0"]), case["alpha"], case["beta"], case["gamma"],
                         lib=mpmath))
    assert H[0] == pytest.approx(H0, rel=1e-12, abs=1e-14)
    drift = np.max(np.abs(H - H[0])) / abs(H[0])
    assert drift <= 1e-9, drift


def test_theta3_exists_where_the_bracket_has_a_zero_brute_force():
    """model.derived()['theta3_exists'] against a brute-force oracle: theta_3 exists iff
    b(theta) = alpha beta (1 - 1/sqrt(D)) + gamma changes sign on (0, pi)."""
    import numpy as np

    from dipteran.core.numeric import evaluate_grid
    rng = np.random.default_rng(3)
    A, B, G = rng.uniform(0.1, 3, 400), rng.uniform(0.1, 3, 400), rng.uniform(0, 1.5, 400)
    th = np.linspace(1e-6, np.pi - 1e-6, 4001)[:, None]
    b = M(th, A, B, G) / np.sin(th)                 # the bracket of the oracle moment
    oracle = (np.sign(b[:-1]) != np.sign(b[1:])).any(axis=0)
    got = np.array([evaluate_grid("theta3_exists", 0.0, alpha=a, beta=bb, gamma=g) > 0
                    for a, bb, g in zip(A, B, G)]).ravel()
    assert (got == oracle).all()
