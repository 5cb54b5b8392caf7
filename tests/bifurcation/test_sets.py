"""Pitchforks, the bifurcation sets B1, B2 and the zero-stiffness set B0 against oracles.

The oracle is the geometry typed by hand in tests/oracles.py: D = (alpha - beta)^2
+ 4 alpha beta sin^2(theta/2) is the squared spring length, M = sin(theta) (alpha beta
(1 - 1/sqrt(D)) + gamma) the moment (dPEN/dtheta by hand), K its theta-derivative by hand,
checked once here against mpmath.diff; K0, Kpi are K(0), K(pi) in closed form. The
closed-form pitchfork parameters are the roots of the quadratics that K(0) = 0 and K(pi) = 0
become after multiplying by |alpha - beta| and alpha + beta (solved by hand below).
"""
import math

import mpmath
import numpy as np
import pytest

import dipteran as D
from dipteran.bifurcation.sets import bifurcation_sets, pitchforks, zero_set, zero_stiffness_curves
from dipteran.core.numeric import evaluate_grid
from oracles import K, K0, Kpi, M, PEN

DPS = 40


def mpf(*v):
    return [mpmath.mpf(x) for x in v]


def test_hand_stiffness_oracle_is_the_derivative_of_the_moment():
    with mpmath.workdps(50):
        for th, al, be, ga in [(0.3, 1.0, 1.5, 0.0), (2.0, 0.4, 2.2, 0.7), (-1.1, 2.5, 1.0, -0.3)]:
            th, al, be, ga = mpf(th, al, be, ga)
            fd = mpmath.diff(lambda x: M(x, al, be, ga, lib=mpmath), th)
            assert abs(fd - K(th, al, be, ga, lib=mpmath)) < mpmath.mpf(10) ** -35


def quadratic_roots(a, b, c):
    """Real roots of a x^2 + b x + c (a != 0), by the quadratic formula."""
    disc = b * b - 4 * a * c
    if disc < 0:
        return []
    return [(-b - mpmath.sqrt(disc)) / (2 * a), (-b + mpmath.sqrt(disc)) / (2 * a)]


def closed_form_alphas(be, ga):
    """alpha > 0 on B1 (K(0) = 0, both sheets) and on B2 (K(pi) = 0), from the quadratics:
    B1, alpha > beta:  beta a^2 - (beta^2 + beta - gamma) a - gamma beta = 0
    B1, alpha < beta:  beta a^2 - (beta^2 - beta - gamma) a - gamma beta = 0
    B2:                beta a^2 + (beta^2 - beta + gamma) a + gamma beta = 0"""
    out = []
    with mpmath.workdps(DPS):
        be, ga = mpf(be, ga)
        for name, coeffs, keep in [
                ("B1", [be, -(be ** 2 + be - ga), -ga * be], lambda a: a > be),
                ("B1", [be, -(be ** 2 - be - ga), -ga * be], lambda a: 0 < a < be),
                ("B2", [be, be ** 2 - be + ga, ga * be], lambda a: a > 0)]:
            for r in quadratic_roots(*coeffs):
                if keep(r):
                    out.append((name, float(r)))
    return sorted(out, key=lambda t: t[1])


LINES = [(1.0, 0.0), (1.0, 0.5), (2.0, 0.0), (2.0, 0.5), (1.5, 0.3), (0.25, 0.03),
         (0.3, 0.05), (0.2, 0.0), (0.6, -0.2), (2.6, 1.2)]
A_LO, A_HI = 0.02, 4.0


@pytest.mark.parametrize("be, ga", LINES)
def test_pitchforks_match_closed_form_sets_to_1e10(be, ga):
    want = [(n, a) for n, a in closed_form_alphas(be, ga) if A_LO < a < A_HI]
    got = pitchforks(D.Params(1.0, be, ga), "alpha", A_LO, A_HI)
    assert [(f.set, f.vary) for f in got] == [(n, "alpha") for n, _ in want]
    for f, (_, a) in zip(got, want):
        assert abs(f.value - a) <= 1e-10, (f, a)
        assert f.params.alpha == f.value and f.params.beta == be and f.params.gamma == ga
        # and on the derived closed-form surfaces gamma_B1, gamma_B2 of model.derived()
        g_set = evaluate_grid(f"gamma_{f.set}", 0.0, alpha=f.value, beta=be)
        assert abs(float(g_set) - ga) <= 1e-10


@pytest.mark.parametrize("be, ga", LINES)
def test_pitchfork_is_a_simultaneous_zero_of_moment_and_stiffness(be, ga):
    for f in pitchforks(D.Params(1.0, be, ga), "alpha", A_LO, A_HI):
        with mpmath.workdps(DPS):
            th = mpmath.mpf(0) if f.set == "B1" else mpmath.pi
            al, b_, g_ = mpf(f.value, be, ga)
            assert abs(M(th, al, b_, g_, lib=mpmath)) < 1e-12
            assert abs(K(th, al, b_, g_, lib=mpmath)) < 1e-12
            # K crosses zero there (a bifurcation, not a touch)
            h = mpmath.mpf("1e-6")
            assert K(th, al - h, b_, g_, lib=mpmath) * K(th, al + h, b_, g_, lib=mpmath) < 0


def nontrivial_roots(al, be, ga, n=4000):
    """Roots of the oracle moment in (0, pi) by sign changes, polished at DPS digits; the grid
    is geometric near 0 and pi, where a pitchfork puts its small roots."""
    ends = np.geomspace(1e-9, 0.05, 400)
    th = np.unique(np.concatenate([ends, np.linspace(0.05, np.pi - 0.05, n), np.pi - ends]))
    m = M(th, al, be, ga)
    out = []
    with mpmath.workdps(DPS):
        for i in np.flatnonzero(m[:-1] * m[1:] < 0):
            out.append(mpmath.findroot(lambda x: M(x, *mpf(al, be, ga), lib=mpmath),
                                       (mpmath.mpf(th[i]), mpmath.mpf(th[i + 1])),
                                       solver="anderson"))
    return out


@pytest.mark.parametrize("be, ga", LINES)
def test_pitchfork_alpha_from_the_vanishing_branch(be, ga):
    """Second route: theta_3 found by brute force shrinks onto theta* as alpha -> alpha*.
    alpha is a smooth function of s = (theta_3 - theta*)^2; the cubic through four
    (s, alpha) points, evaluated at s = 0 (Lagrange), extrapolates to alpha*."""
    for f in pitchforks(D.Params(1.0, be, ga), "alpha", A_LO, A_HI):
        sgn = 1 if f.pair_side == "above" else -1
        pts = []
        for k in (1, 2, 3, 4):
            a = f.value * (1 + sgn * k * 1e-4)
            roots = nontrivial_roots(a, be, ga)
            assert len(roots) == 1, (f, a, roots)
            with mpmath.workdps(DPS):
                pts.append(((roots[0] - (0 if f.set == "B1" else mpmath.pi)) ** 2,
                            mpmath.mpf(a)))
        with mpmath.workdps(DPS):
            est = sum(a_i * mpmath.fprod(s_j / (s_j - s_i) for j, (s_j, _) in enumerate(pts)
                                         if j != i)
                      for i, (s_i, a_i) in enumerate(pts))
        assert abs(float(est) - f.value) <= 1e-10, (f, float(est))


def kinds_by_brute_force(al, be, ga):
    """{theta: kind} of every equilibrium in [0, pi] from the oracle: PEN min -> center."""
    out = {}
    with mpmath.workdps(DPS):
        al_, be_, ga_ = mpf(al, be, ga)
        for th in [mpmath.mpf(0), mpmath.pi] + nontrivial_roots(al, be, ga):
            h = mpmath.mpf("1e-5")
            p0 = PEN(th, al_, be_, ga_, lib=mpmath)
            up = PEN(th + h, al_, be_, ga_, lib=mpmath) - p0
            dn = PEN(th - h, al_, be_, ga_, lib=mpmath) - p0
            assert up * dn > 0
            out[float(th)] = "center" if up > 0 else "saddle"
    return out


@pytest.mark.parametrize("be, ga", LINES)
def test_pitchfork_criticality_matches_brute_force_counting(be, ga):
    """Either side of alpha*: the side with the extra pair must be the reported pair_side, and
    the pair are centers (with theta* a saddle) exactly when the pitchfork is supercritical."""
    for f in pitchforks(D.Params(1.0, be, ga), "alpha", A_LO, A_HI):
        eps = 1e-3
        above = kinds_by_brute_force(f.value + eps, be, ga)
        below = kinds_by_brute_force(f.value - eps, be, ga)
        with_pair, without = (above, below) if len(above) == 3 else (below, above)
        assert (len(with_pair), len(without)) == (3, 2), (f, above, below)
        assert f.pair_side == ("above" if with_pair is above else "below")
        trivial = [th for th in with_pair if abs(th - f.theta) < 1e-9][0]
        pair = [th for th in with_pair if th not in (0.0, math.pi)][0]
        pair_stable = with_pair[pair] == "center"
        assert pair_stable == (f.criticality == "supercritical")
        assert with_pair[trivial] == ("saddle" if pair_stable else "center")
        assert without[[th for th in without if abs(th - f.theta) < 1e-9][0]] == \
            ("center" if pair_stable else "saddle")
        assert f.cubic > 0 if pair_stable else f.cubic < 0


def test_pitchforks_along_gamma_and_beta():
    al, be = 0.3, 0.25
    got = pitchforks(D.Params(al, be, 0.0), "gamma", -2.0, 0.5)
    # K(0) = 0 at gamma = -alpha beta (1 - 1/|alpha - beta|); K(pi) = 0 at
    # gamma = -alpha beta (1 - 1/(alpha + beta)): linear in gamma, by hand
    want = sorted([("B1", -K0(al, be, 0.0)), ("B2", Kpi(al, be, 0.0))], key=lambda t: t[1])
    want = [(n, g) for n, g in want if -2.0 < g < 0.5]
    assert [f.set for f in got] == [n for n, _ in want]
    for f, (_, g) in zip(got, want):
        assert abs(f.value - g) <= 1e-12
    got_b = pitchforks(D.Params(2.0, 1.0, 0.0), "beta", 0.05, 3.5)
    # |alpha - beta| = 1 at gamma = 0: beta = 1 and beta = 3
    assert [round(f.value, 12) for f in got_b] == [1.0, 3.0]
    assert {f.set for f in got_b} == {"B1"}


@pytest.mark.parametrize("kwargs, match", [
    (dict(vary="kappa", lo=0.1, hi=1.0), "vary"),
    (dict(vary="alpha", lo=1.0, hi=1.0), "lo < hi"),
    (dict(vary="alpha", lo=-1.0, hi=1.0), "alpha"),
    (dict(vary="alpha", lo=0.1, hi=float("nan")), "lo < hi"),
    (dict(vary="alpha", lo=0.1, hi=1.0, n=2), "n = 2"),
])
def test_pitchforks_rejects_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        pitchforks(D.Params(1.0, 1.5), **kwargs)


def test_an_exact_grid_zero_is_found_once():
    # alpha = 2, beta = 1, gamma = 0 is exactly on B1 and exactly a grid point
    got = pitchforks(D.Params(1.0, 1.0, 0.0), "alpha", 1.5, 2.5, n=11)
    assert [(f.set, f.value) for f in got] == [("B1", 2.0)]


@pytest.mark.parametrize("ga", [0.0, 0.05, 0.5, -0.2])
def test_bifurcation_sets_lie_on_the_sets_and_miss_no_crossing(ga):
    a = np.linspace(0.02, 3.0, 150)
    sets = bifurcation_sets(ga, a, a)
    with mpmath.workdps(DPS):
        for name, curves in sets.items():
            th = mpmath.mpf(0) if name == "B1" else mpmath.pi
            for c in curves:
                for al, be in c:
                    assert abs(K(th, *mpf(al, be, ga), lib=mpmath)) <= 1e-12, (name, al, be)
    step = a[1] - a[0]
    for be in [0.13, 0.5, 1.1, 2.3]:
        for name, al in closed_form_alphas(be, ga):
            if not a[0] + 2 * step < al < a[-1] - 2 * step:
                continue
            dist = min(np.min(np.hypot(c[:, 0] - al, c[:, 1] - be)) for c in sets[name])
            assert dist < 2 * step, (name, al, be)


B0_THETA = np.linspace(-np.pi, np.pi, 721)
B0_ALPHA = np.linspace(0.02, 2.5, 497)


@pytest.mark.parametrize("ga", [0.0, 0.5, 1.0, 1.5])
def test_zero_stiffness_curves_satisfy_K_zero_to_1e12(ga):
    curves = zero_stiffness_curves(1.0, ga, B0_THETA, B0_ALPHA)
    assert sum(len(c) for c in curves) > 1000
    worst = 0
    with mpmath.workdps(DPS):
        for c in curves:
            for th, al in c:
                worst = max(worst, abs(K(*mpf(th, al, 1.0, ga), lib=mpmath)))
    assert worst <= 1e-12


@pytest.mark.parametrize("ga", [0.0, 0.5, 1.5])
def test_zero_stiffness_curves_hold_every_root(ga):
    """Every sign change of the oracle K(theta) along rows of alpha (away from the singular
    point (0, beta)) has a traced point nearby: every branch is traced."""
    curves = np.concatenate(zero_stiffness_curves(1.0, ga, B0_THETA, B0_ALPHA))
    th = np.linspace(-np.pi, np.pi, 20001)
    step = np.hypot(B0_THETA[1] - B0_THETA[0], B0_ALPHA[1] - B0_ALPHA[0])
    for al in [0.11, 0.47, 0.83, 0.97, 1.21, 1.77, 2.33]:
        k = K(th, al, 1.0, ga)
        for i in np.flatnonzero(k[:-1] * k[1:] < 0):
            root = th[i]
            if abs(root) < 0.05 and abs(al - 1.0) < 0.05:
                continue
            dist = np.min(np.hypot(curves[:, 0] - root, curves[:, 1] - al))
            assert dist < 2 * step, (ga, al, root)


def test_zero_set_traces_a_circle_and_splits_at_a_pole():
    x = np.linspace(-2, 2, 81)
    (circle,) = zero_set(lambda X, Y: X ** 2 + Y ** 2 - 1, x, x)
    assert np.max(np.abs(np.hypot(circle[:, 0], circle[:, 1]) - 1)) <= 1e-15
    assert len(circle) > 100
    # f = 1/(x - 0.3) changes sign across a pole but has no zero there: nothing is kept
    assert zero_set(lambda X, Y: 1 / (X - 0.3) + 0 * Y, x, x) == []
