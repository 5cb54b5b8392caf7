"""Equilibria, stiffness, kinds, degenerate and cusp cases against a brute-force mpmath oracle.

The oracle is the geometry typed by hand in tests/oracles.py, PEN = 1/2 (sqrt(D) - 1)^2
+ gamma (1 - cos theta) with D = (alpha - beta)^2 + 4 alpha beta sin^2(theta/2), evaluated in
mpmath; its roots are found by sign changes on a grid in (-pi, pi] and polished with
mpmath.findroot -- no value is taken from the library.
"""
import itertools
import math

import mpmath
import numpy as np
import pytest

import dipteran
from dipteran.statics.landscape import cusp_limits
from oracles import K0, Kpi, M, PEN

DPS = 30


def stiffness_mp(th, al, be, ga):
    with mpmath.workdps(40):
        return mpmath.diff(lambda x: M(x, al, be, ga, lib=mpmath), mpmath.mpf(th),
                           h=mpmath.mpf("1e-12"))


def brute_force_roots(al, be, ga, n=1600):
    """Every root of the oracle moment in (-pi, pi], dps 30."""
    with mpmath.workdps(DPS):
        al, be, ga = mpmath.mpf(al), mpmath.mpf(be), mpmath.mpf(ga)
        pi = mpmath.pi
        # grid -pi + 2 pi j / n, j = 1..n: j = n/2 is 0 and j = n is pi, both exact roots
        grid = [-pi + 2 * pi * j / n for j in range(1, n + 1)]
        vals = [M(x, al, be, ga, lib=mpmath) for x in grid]
        zero_idx = {n // 2 - 1, n - 1}
        for i in zero_idx:
            vals[i] = mpmath.mpf(0)                  # sin(theta) = 0 exactly there
        roots = [mpmath.mpf(0), pi]
        # guard: right of 0 and left of pi the moment must have the sign of K there,
        # else a root hides between the exact root and the first grid point
        k0, kpi = K0(al, be, ga, lib=mpmath), Kpi(al, be, ga)
        assert mpmath.sign(vals[n // 2]) == mpmath.sign(k0), "grid too coarse near 0"
        assert mpmath.sign(vals[n - 2]) == -mpmath.sign(kpi), "grid too coarse near pi"
        for i in range(n - 1):
            if i in zero_idx or i + 1 in zero_idx:
                continue
            if vals[i] * vals[i + 1] < 0:
                r = mpmath.findroot(lambda x: M(x, al, be, ga, lib=mpmath),
                                    (grid[i], grid[i + 1]), solver="anderson")
                assert grid[i] <= r <= grid[i + 1]
                roots.append(r)
        return sorted(roots)


ALPHAS = [0.2, 0.45, 0.8, 1.3, 1.9, 2.4, 3.0]
BETAS = [0.25, 1.0, 1.7, 2.6]
GAMMAS = [0.0, 0.3, 1.0]


def parameter_grid():
    out = []
    for al, be, ga in itertools.product(ALPHAS, BETAS, GAMMAS):
        if abs(al - be) < 1e-3:
            continue
        # pitchfork: double roots on the bifurcation sets K(0) = 0, K(pi) = 0
        if abs(K0(al, be, ga)) < 1e-3 or abs(Kpi(al, be, ga)) < 1e-3:
            continue
        out.append((al, be, ga))
    return out


GRID = parameter_grid()


def test_grid_is_large_and_has_four_equilibria_cases():
    assert len(GRID) >= 30
    n_four = sum(len(brute_force_roots(*q, n=400)) == 4 for q in GRID[::3])
    assert n_four >= 2      # the grid covers double-well cases, not only theta = 0, pi


@pytest.mark.parametrize("q", GRID, ids=lambda q: "a{}-b{}-g{}".format(*q))
def test_equilibria_match_brute_force_roots(q):
    al, be, ga = q
    p = dipteran.Params(al, be, gamma=ga)
    eqs = dipteran.equilibria(p)
    want = [float(r) for r in brute_force_roots(al, be, ga)]
    got = [e.theta for e in eqs]
    assert got == sorted(got)
    assert len(got) == len(want), (got, want)
    for g_, w_ in zip(got, want):
        assert abs(g_ - w_) <= 1e-10, (got, want)
    for e in eqs:
        assert -math.pi < e.theta <= math.pi
        assert not e.cusp and not e.degenerate


@pytest.mark.parametrize("q", GRID[::2], ids=lambda q: "a{}-b{}-g{}".format(*q))
def test_stiffness_and_kind_at_equilibria(q):
    al, be, ga = q
    p = dipteran.Params(al, be, gamma=ga)
    for e in dipteran.equilibria(p):
        with mpmath.workdps(40):
            th = mpmath.mpf(e.theta) if e.label != "theta2" else mpmath.pi
            K = stiffness_mp(th, al, be, ga)
            assert e.stiffness == pytest.approx(float(K), rel=1e-8, abs=1e-10), e
            h = mpmath.mpf("1e-4")
            pen0, right, left = (PEN(x, al, be, ga, lib=mpmath) for x in (th, th + h, th - h))
            is_min = right > pen0 and left > pen0
            is_max = right < pen0 and left < pen0
        assert is_min or is_max, e              # away from bifurcations: strict extremum
        assert (e.kind == "center") == is_min, e
        assert e.kind in {"center", "saddle"}
        # also the library's own stiffness function at that angle
        assert float(dipteran.stiffness(e.theta, p)) == pytest.approx(e.stiffness, rel=1e-8,
                                                                     abs=1e-10)


def _quartic_kind(th0, al, be, ga, h="0.05"):
    with mpmath.workdps(DPS):
        th0 = mpmath.mpf(th0) if th0 != "pi" else mpmath.pi
        h = mpmath.mpf(h)
        up = PEN(th0 + h, al, be, ga, lib=mpmath) - PEN(th0, al, be, ga, lib=mpmath)
        dn = PEN(th0 - h, al, be, ga, lib=mpmath) - PEN(th0, al, be, ga, lib=mpmath)
    assert up * dn > 0, "not an extremum"
    return "center" if up > 0 else "saddle"


def test_degenerate_B1_alpha2_beta1():
    al, be, ga = 2.0, 1.0, 0.0          # |alpha - beta| = 1: K(0) = 0 exactly
    assert K0(al, be, ga) == 0.0
    p = dipteran.Params(al, be, gamma=ga)
    eqs = dipteran.equilibria(p)
    e0 = [e for e in eqs if e.theta == 0.0]
    assert len(e0) == 1
    e0 = e0[0]
    assert e0.degenerate is True and e0.stiffness == 0.0 and not e0.cusp
    assert e0.kind == _quartic_kind(0, al, be, ga)
    # the oracle confirms the stiffness is flat there
    assert abs(stiffness_mp(0, al, be, ga)) < 1e-15
    # no other roots: the oracle's bracket M/sin(theta) is > 0 on (-pi, pi) minus {0}
    with mpmath.workdps(DPS):
        for x in np.linspace(-3.1, 3.1, 400):
            if x != 0.0:
                assert M(mpmath.mpf(x), al, be, ga, lib=mpmath) / mpmath.sin(x) > 0
    thetas = sorted(e.theta for e in eqs)
    assert thetas == pytest.approx([0.0, math.pi], abs=1e-12)


def test_degenerate_B2_on_theta_pi():
    al, be, ga = 0.25, 0.75, 0.0        # alpha + beta = 1 exactly: K(pi) = 0
    assert Kpi(al, be, ga) == 0.0
    p = dipteran.Params(al, be, gamma=ga)
    eqs = dipteran.equilibria(p)
    epi = [e for e in eqs if abs(e.theta - math.pi) < 1e-12]
    assert len(epi) == 1
    epi = epi[0]
    assert epi.degenerate is True and epi.stiffness == 0.0
    assert epi.kind == _quartic_kind("pi", al, be, ga)
    assert abs(stiffness_mp(mpmath.pi, al, be, ga)) < 1e-15
    # theta = 0 is ordinary there
    e0 = [e for e in eqs if e.theta == 0.0][0]
    assert not e0.degenerate
    assert (e0.kind == "center") == (K0(al, be, ga) > 0)


@pytest.mark.parametrize("beta_, gamma_", [(1.0, 0.0), (1.5, 0.3), (0.4, 1.0), (2.0, -0.5)])
def test_cusp_alpha_equals_beta(beta_, gamma_):
    p = dipteran.Params(beta_, beta_, gamma=gamma_)
    eqs = dipteran.equilibria(p)
    e0 = [e for e in eqs if e.theta == 0.0]
    assert len(e0) == 1
    assert e0[0].cusp is True and e0[0].kind == "saddle"
    with pytest.raises(ValueError, match="alpha = beta"):
        dipteran.moment(0.0, p)
    with pytest.raises(ValueError, match="alpha = beta"):
        dipteran.moment(np.array([0.5, 0.0, -0.5]), p)
    with pytest.raises(ValueError, match="alpha = beta"):
        dipteran.stiffness(0.0, p)
    lo, hi = cusp_limits(p)
    with mpmath.workdps(DPS):
        eps = mpmath.mpf("1e-12")
        left = M(-eps, beta_, beta_, gamma_, lib=mpmath)
        right = M(eps, beta_, beta_, gamma_, lib=mpmath)
    # the oracle's one-sided values: +beta from the left, -beta from the right
    assert float(left) == pytest.approx(beta_, abs=1e-9)
    assert float(right) == pytest.approx(-beta_, abs=1e-9)
    assert lo == pytest.approx(float(left), abs=1e-9)
    assert hi == pytest.approx(float(right), abs=1e-9)
    # moment on either side of the cusp agrees with the oracle
    assert float(dipteran.moment(1e-6, p)) == pytest.approx(float(M(mpmath.mpf("1e-6"), beta_, beta_, gamma_, lib=mpmath)), rel=1e-6)


def test_cusp_limits_refuses_smooth_case():
    with pytest.raises(ValueError):
        cusp_limits(dipteran.Params(1.0, 2.0))


INVALID = [
    (dict(alpha=0.0, beta=1.0), "alpha"),
    (dict(alpha=-1.0, beta=1.0), "alpha"),
    (dict(alpha=1.0, beta=0.0), "beta"),
    (dict(alpha=1.0, beta=-0.5), "beta"),
    (dict(alpha=1.0, beta=1.0, kappa=0.0), "kappa"),
    (dict(alpha=1.0, beta=1.0, kappa=-2.0), "kappa"),
    (dict(alpha=1.0, beta=1.0, xi=-0.1), "xi"),
    (dict(alpha=float("nan"), beta=1.0), "alpha"),
    (dict(alpha=1.0, beta=float("nan")), "beta"),
    (dict(alpha=1.0, beta=1.0, gamma=float("nan")), "gamma"),
    (dict(alpha=float("inf"), beta=1.0), "alpha"),
    (dict(alpha=1.0, beta=1.0, gamma=float("-inf")), "gamma"),
    (dict(alpha=1.0, beta=1.0, kappa=float("inf")), "kappa"),
    (dict(alpha="1.0", beta=1.0), "alpha"),
    (dict(alpha=1.0, beta="x"), "beta"),
    (dict(alpha=1.0, beta=1.0, xi="0"), "xi"),
    (dict(alpha=1.0, beta=1.0, M0=-1.0), "M0"),
    (dict(alpha=1.0, beta=1.0, Omega=0.0), "Omega"),
]


@pytest.mark.parametrize("kwargs, name", INVALID, ids=lambda v: repr(v))
def test_invalid_params_raise_naming_parameter(kwargs, name):
    with pytest.raises(ValueError, match=name):
        dipteran.Params(**kwargs)


def test_valid_params_accepted():
    p = dipteran.Params(1, 2, gamma=-0.3, kappa=0.5, xi=0, M0=0, Omega=2, phi=-1)
    assert p.alpha == 1.0 and isinstance(p.alpha, float)
