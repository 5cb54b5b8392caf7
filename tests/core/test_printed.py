"""The printed view: completeness, structure, and typos the paper verifiably has."""
from pathlib import Path

import pytest
import sympy as sp

from dipteran.core import printed as P
from dipteran.core.symbols import (
    A_p, B, H, I, K, M0, Omega, a, alpha, b, beta, d, epsilon, g, gamma, k, kappa, l, m, m0,
    omega, omega0, phi, s, t, theta, theta_1, theta_3, xi, xi0,
)

PAPER = Path(__file__).resolve().parents[3] / "shared" / "paper" / "han-zhang-dipteran-flight-robot.md"
NUMBERS = [str(i) for i in range(1, 13)] + ["13a", "13b"] + [str(i) for i in range(14, 50)] \
    + ["backbone"] + [str(i) for i in range(50, 65)]
ALL_PARTS = [pt for eq in P.EQUATIONS.values() for pt in eq.parts]


def test_every_equation_present_in_paper_order():
    assert list(P.EQUATIONS) == NUMBERS
    assert all(eq.number == key for key, eq in P.EQUATIONS.items())


@pytest.mark.parametrize("eq", P.EQUATIONS.values(), ids=lambda e: e.number)
def test_equation_fields(eq):
    assert eq.latex.strip() and eq.context.strip() and eq.parts
    assert eq.kind in {"relation", "definition", "set", "solution", "integral"}


@pytest.mark.skipif(not PAPER.exists(), reason="paper not available")
def test_latex_is_verbatim():
    text = PAPER.read_text()
    assert [n for n, eq in P.EQUATIONS.items() if eq.latex not in text] == []


@pytest.mark.parametrize("pt", ALL_PARTS, ids=lambda p: p.name)
def test_part_expr_is_sympy(pt):
    assert isinstance(pt.expr, (sp.Basic, sp.MatrixBase))
    assert not isinstance(pt.expr, sp.logic.boolalg.BooleanAtom)  # nothing collapsed to True/False


def test_part_names_unique_and_prefixed():
    names = [pt.name for pt in ALL_PARTS]
    assert len(names) == len(set(names))
    for eq in P.EQUATIONS.values():
        assert all(pt.name == eq.number or pt.name.startswith(eq.number + ".") for pt in eq.parts)
    assert P.part("24.B2") is P.EQUATIONS["24"].parts[1]


def test_unknown_part_raises_keyerror_with_name():
    with pytest.raises(KeyError, match="no-such.part"):
        P.part("no-such.part")


th = sp.Function("theta")(t)
D = alpha**2 + beta**2 - 2*alpha*beta*sp.cos(theta)


def test_typo_2_a_plus_b_under_root():
    assert P.part("2").expr.has(sp.sqrt(a + b - 2*a*b*sp.cos(th)))
    assert P.part("2").expr.rhs == k*(sp.sqrt(a + b - 2*a*b*sp.cos(th)) - l)**2 + 2*m*g*d


def test_typo_1_no_half_and_4_bare_omega_with_factor_2():
    assert P.part("1").expr.rhs == I*th.diff(t)**2
    assert P.part("4").expr.rhs == 2*m0*sp.sin(P.omega_print*t + phi)
    assert P.part("6").expr.rhs == m0*sp.sin(omega0*t + phi)


def test_typo_5_psi_by_theta():
    assert P.part("5").expr.has(sp.Symbol("dPsi/dtheta"))


def test_typo_8_theta_on_both_sides():
    assert P.part("8.theta").expr == sp.Eq(theta, theta*k*l/(m*g))


def test_typo_24_b2_minus_gamma():
    assert sp.simplify(P.part("24.B2").expr - (alpha*beta - alpha*beta/sp.Abs(alpha + beta) - gamma)) == 0
    assert P.part("24.B1").expr == alpha*beta - alpha*beta/sp.Abs(alpha - beta) + gamma


def test_typo_31_minus_k_under_root():
    assert P.part("31").expr[1, 0] == sp.I*sp.sqrt(-sp.Function("K")(theta_1))


def test_typo_35_modulus_inverted():
    assert P.part("35.k").expr.rhs == 1/P.part("33.k").expr.rhs
    assert P.part("33.k").expr.rhs == 2*H/(1 - sp.Abs(alpha - beta))**2


def test_typo_37_gamma_kept():
    assert P.part("37").expr.rhs.has(gamma)


def test_typo_43_af3_upper_bound_h2():
    assert P.part("43.AF3").expr == sp.And(H > 0, H < sp.Symbol("H_2"))


def test_typo_44_damping_on_omega():
    lhs = P.part("44").expr.lhs
    assert sp.expand(lhs - kappa*P.thpp - P.Omega_n**2*(theta + epsilon*theta**3)) == 2*xi*omega


def test_typo_47_cubic_and_48_b_squared():
    assert P.part("47").expr.has(A_p**3)
    assert P.part("47").expr == sp.Eq(
        ((1 - kappa*s**2 + sp.Rational(3, 4)*epsilon*A_p**3)**2 + (2*xi*s)**2)*A_p**2, B**2)
    assert P.part("48").expr.rhs == B**2/sp.sqrt(
        (1 - kappa*s**2 + sp.Rational(3, 4)*epsilon*A_p**2)**2 + (2*xi*s)**2)


def test_typo_melnikov_functions():
    T0 = sp.Symbol("T_0", real=True)
    mel = sp.Function("M")(T0)
    assert P.part("53.plus").expr.has(theta_1) and not P.part("53.plus").expr.has(theta_3)
    assert P.part("58.minus").expr == sp.Eq(
        mel, -xi0*4*sp.pi**3/3 - 2*sp.pi*sp.tanh(sp.pi*Omega/2)*sp.sin(Omega*T0))
    assert P.part("63.plus").expr.has(sp.sinh) and not P.part("63.plus").expr.has(M0)
    assert P.part("64.R3").expr.rhs == 2*theta_1*xi0/(3*sp.pi)*sp.csch(sp.pi*Omega/2)


def test_dimensionless_pieces_as_printed():
    assert P.part("13b").expr.rhs == alpha*beta*sp.sin(theta)*(1 - 1/sp.sqrt(D)) + gamma*sp.sin(theta)
    assert P.part("12").expr.rhs == sp.Rational(1, 2)*(sp.sqrt(D) - 1)**2 + gamma*(1 - sp.cos(theta))
    assert P.part("44.epsilon").expr == sp.Eq(epsilon, -K/sp.pi)
