"""Linearisation of the damped system (10) at its equilibria, and the p-q classification.

Oracles: the right-hand side of (10) from the hand-typed geometry of tests/oracles.py (damping
2 xi (alpha beta sin)^2 / D, moment M), differentiated by central differences at 40 digits;
and the kind of a singular point read from the eigenvalues of a matrix (numpy), not from p, q.
"""
import cmath
import math

import mpmath
import numpy as np
import pytest

import dipteran as D
from dipteran.bifurcation.stability import KINDS, classify, linearize
from oracles import M, damping

DPS = 40


def rhs_mp(th, om, al, be, ga, ka, xi):
    return om, (-damping(th, al, be, xi, mpmath) * om - M(th, al, be, ga, mpmath)) / ka


def jacobian_fd(th, al, be, ga, ka, xi):
    with mpmath.workdps(DPS):
        args = [mpmath.mpf(v) for v in (al, be, ga, ka, xi)]
        th = mpmath.mpf(th) if not isinstance(th, mpmath.mpf) else th
        h = mpmath.mpf("1e-15")
        cols = []
        for dth, dom in ((h, 0), (0, h)):
            plus = rhs_mp(th + dth, dom, *args)
            minus = rhs_mp(th - dth, -dom, *args)
            cols.append([(p - m) / (2 * h) for p, m in zip(plus, minus)])
        return [[float(cols[0][0]), float(cols[1][0])], [float(cols[0][1]), float(cols[1][1])]]


def kind_from_eigenvalues(J):
    """The kind from the eigenvalues of J (numpy), the textbook way. A repeated eigenvalue
    comes back split by ~sqrt(rounding): |l1 - l2| < 1e-6 counts as repeated."""
    l1, l2 = np.linalg.eigvals(np.array(J, float))
    if abs(l1 - l2) < 1e-6:
        l1 = l2 = complex((l1 + l2).real / 2)
    if abs(l1.imag) > 1e-12:
        if abs(l1.real) < 1e-12:
            return "center"
        return ("stable" if l1.real < 0 else "unstable") + " focus"
    r1, r2 = sorted([complex(l1).real, complex(l2).real])
    if abs(r1) < 1e-12 or abs(r2) < 1e-12:
        return "non-hyperbolic (q = 0)"
    if r1 < 0 < r2:
        return "saddle"
    side = "stable" if r2 < 0 else "unstable"
    return side + (" degenerate node" if r1 == r2 else " node")


SETS = [(1.0, 1.5, 0.0, 1.0, 0.0), (1.0, 1.5, 0.0, 1.0, 0.1), (1.0, 1.5, 0.0, 1.0, 2.0),
        (1.0, 1.5, 0.5, 2.0, 0.0), (0.3, 0.4, 0.0, 1.0, 0.5), (2.4, 0.7, 0.2, 0.5, 0.3),
        (0.8, 2.1, 1.0, 3.0, 1.5)]


@pytest.mark.parametrize("s", SETS, ids=str)
def test_trace_and_determinant_match_finite_difference_jacobian(s):
    al, be, ga, ka, xi = s
    for lin in linearize(D.Params(al, be, ga, ka, xi)):
        th = lin.equilibrium.theta
        J = jacobian_fd(mpmath.pi if lin.equilibrium.label == "theta2" else th, *s)
        assert lin.trace == pytest.approx(J[0][0] + J[1][1], abs=1e-10)
        assert lin.det == pytest.approx(J[0][0] * J[1][1] - J[0][1] * J[1][0], abs=1e-10)
        assert lin.kind == kind_from_eigenvalues(J)
        assert sorted(lin.eigenvalues, key=lambda z: (z.real, z.imag)) == pytest.approx(
            sorted(np.linalg.eigvals(np.array(J)), key=lambda z: (z.real, z.imag)), abs=1e-8)
        # q = K / kappa: the printed a21 = -K of Eq. (25) holds for kappa = 1 only
        assert lin.det * ka == pytest.approx(lin.equilibrium.stiffness, rel=1e-12, abs=1e-14)


@pytest.mark.parametrize("s", SETS, ids=str)
def test_trace_vanishes_exactly_at_zero_and_pi(s):
    """The spring length rate ~ sin(theta) vanishes there, so damping drops out of J."""
    for lin in linearize(D.Params(*s)):
        if lin.equilibrium.label in ("theta1", "theta2"):
            assert lin.trace == 0.0
            assert lin.kind in ("saddle", "center")


MATRICES = [[[0, 1], [-1, 0]], [[1, 0], [0, -1]], [[-1, 0], [0, -2]], [[1, 0], [0, 2]],
            [[-1, -2], [2, -1]], [[1, -2], [2, 1]], [[-1, 1], [0, -1]], [[2, 1], [0, 2]],
            [[0, 1], [0, 0]], [[0, 1], [2, 0]]]


@pytest.mark.parametrize("J", MATRICES, ids=str)
def test_classify_textbook_matrices(J):
    J = np.array(J, float)
    assert classify(np.trace(J), np.linalg.det(J)) == kind_from_eigenvalues(J)


def test_classify_random_matrices_agrees_with_eigenvalues():
    rng = np.random.default_rng(11)
    seen = set()
    for J in rng.integers(-4, 5, size=(400, 2, 2)).astype(float):
        p, q = np.trace(J), round(np.linalg.det(J))       # integer matrices: exact p, q
        kind = classify(p, q)
        assert kind == kind_from_eigenvalues(J), J
        seen.add(kind)
    assert seen <= set(KINDS) and len(seen) >= 7


def test_cusp_and_forcing():
    lins = linearize(D.Params(1.0, 1.0, 0.0, 1.0, 0.1))
    cusp = [l for l in lins if l.equilibrium.cusp]
    assert len(cusp) == 1 and cusp[0].kind == "cusp (no linearization)"
    assert math.isnan(cusp[0].trace) and math.isnan(cusp[0].det)
    with pytest.raises(ValueError, match="M0"):
        linearize(D.Params(1.0, 1.5, M0=0.1))


@pytest.mark.parametrize("s", SETS, ids=str)
def test_eigenvalues_are_the_roots_of_the_finite_difference_characteristic_polynomial(s):
    """Each eigenvalue solves lambda^2 - p lambda + q = 0 with p, q of the finite-difference
    Jacobian (an independent route, not the library's own trace and determinant); their sum
    is p and their product q."""
    for lin in linearize(D.Params(*s)):
        if lin.equilibrium.cusp:
            continue
        th = mpmath.pi if lin.equilibrium.label == "theta2" else lin.equilibrium.theta
        J = jacobian_fd(th, *s)
        p, q = J[0][0] + J[1][1], J[0][0] * J[1][1] - J[0][1] * J[1][0]
        scale = 1 + abs(p) + abs(q)
        for lam in lin.eigenvalues:
            assert abs(lam * lam - p * lam + q) < 1e-9 * scale, (lin, p, q)
        l1, l2 = lin.eigenvalues
        assert cmath.isclose(l1 + l2, p, abs_tol=1e-9 * scale)
        assert cmath.isclose(l1 * l2, q, abs_tol=1e-9 * scale)
