"""Audit evidence of Sections 3-4: potential (12)-(14), equilibria (15)-(17), stiffness and
bifurcation sets (18)-(24), the linearisation (25)-(31), each printed part against
model.derived(), and where a figure shows the result, that figure (FIGURE_EVIDENCE, whose
numbers tests/test_captions.py checks against the figure CSVs)."""
from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from dipteran.audit.engine import (KAPPA_1, Audited, Definition, Symbolic, UpTo, plain, rhs)
from dipteran.core import model, printed
from dipteran.core.printed import part
from dipteran.core.symbols import K, alpha, beta, gamma, lam, theta, theta_i

#: where a figure shows the verdict (Sections 3-4); appended to the row's note; every number in
#: it is configured or checked against the figure's results (tests/test_captions.py)
FIGURE_EVIDENCE = {
    "13a.PEN1": "fig03: PEN1 surface and curves",
    "13a.PEN2": "fig03",
    "15": "fig06: every theta_3 branch point has |M_s| < 1e-12",
    "16": "fig06, fig11 place S_i",
    "17.theta1": "fig06: the theta_1, theta_2 branches exist for every alpha",
    "17.theta2": "fig06: the theta_1, theta_2 branches exist for every alpha",
    "17.theta3": "fig06(b) at beta = 2, gamma = 0.5: printed theta_3 exists for alpha in "
                 "[1.338, 2.666], derived in [1.175, 2.921], max difference 0.271 rad; "
                 "fig06(d): equal at gamma = 0",
    "17.theta4": "fig06(b), as theta_3 (mirror image)",
    "18": "fig07: K curves and surfaces",
    "19": "fig08: every branch of B0 traced, |K| <= 3.4e-13 at every stored point",
    "20": "fig07 markers; fig09",
    "21.K1": "fig06: the pitchforks sit where K1 vanishes; fig10 B1",
    "21.K2": "fig09(a, b)",
    "22": "fig09(c, d): printed/derived is the reciprocal of alpha beta at gamma = 0 (dashed, "
          "as printed)",
    "23.F_s": "bifurcation.pitchforks: M_s and K vanish together only at theta_1, theta_2, "
              "so B = B1 u B2",
    "24.B1": "fig10(a, c, d), ext_region_map; pitchforks located numerically lie on B1 "
             "(tests/bifurcation/test_sets.py)",
    "24.B2": "fig10(b, d): derived B2 exists only for gamma <= 1/16 (a small loop at gamma = "
             "0.05); the printed curve runs through regions where nothing bifurcates; "
             "fig06(b): printed B2 predicts a pitchfork at (pi, 0.4254) that does not occur",
    "25.a21": "fig11: printed markers for kappa = 2 sit at q = K instead of K/kappa",
    "27.sqrt": "fig11(b, e): eigenvalues equal numpy eigvals of a finite-difference Jacobian",
    "28": "fig11(b)",
    "29": "fig11(b): separatrices follow the eigenvectors",
    "30": "fig11(e)",
    "31": "fig11(e): a centre's eigenvectors carry +-j sqrt(K/kappa)",
}

#: random points closer than this to |cos theta_3| = 1 are skipped (K_3 is singular there)
EDGE = 1e-3


def _note(name, text):
    return "; ".join(b for b in (text, FIGURE_EVIDENCE.get(name, "")) if b)


def _theta3_exists(p) -> bool:
    """theta_3,4 exist at the point p (model.derived()'s condition, EDGE from its edge)."""
    args = (p[alpha], p[beta], p.get(gamma, 0.0))
    cond, c3 = _existence()
    return bool(cond(*args)) and abs(c3(*args)) < 1 - EDGE


@lru_cache(maxsize=1)
def _existence():
    dv = model.derived()
    return tuple(sp.lambdify((alpha, beta, gamma), dv[key], "math")
                 for key in ("theta3_exists", "cos_theta3"))


def _off_set_point(printed_set, derived_set, fixed, free, bracket) -> str:
    """A point on the derived zero set (root in `free` by bisection at mpmath precision, the
    other parameters `fixed`) and the printed set's expression there."""
    f = sp.lambdify(free, plain(derived_set).subs(fixed), "mpmath")
    grid = [bracket[0] + (bracket[1] - bracket[0]) * i / 200 for i in range(201)]
    lo, hi = next((x, y) for x, y in zip(grid, grid[1:]) if f(x) * f(y) < 0)
    with mpmath.workdps(30):
        root = mpmath.findroot(f, (lo, hi), solver="bisect")
        value = plain(printed_set).subs(fixed).subs(free, root)
    point = ", ".join(f"{s}={v:g}" for s, v in fixed.items())
    return (f"on the derived set at {point}, {free}={mpmath.nstr(root, 10)} the printed "
            f"expression is {mpmath.nstr(sp.N(value, 20), 10)}, not 0")


def _row(name, derived, note="", **kw):
    printed_expr = kw.pop("printed_expr", None)
    shown = kw.pop("shown", None)
    pr = rhs(name) if printed_expr is None else printed_expr
    return Audited(name, (Symbolic(pr, derived, **kw),), _note(name, note), shown)


@lru_cache(maxsize=1)
def evidence() -> list:
    dv = model.derived()
    n0 = {printed.n: 1}
    rows = [
        _row("12", dv["potential"], "PE/(2 k l^2)"),
        _row("13a.PEN1", dv["PEN1"], "PEN(0)"),
        _row("13a.PEN2", dv["PEN2"], "PEN(pi) = (alpha + beta - 1)^2/2 + 2 gamma",
             holds_when=UpTo("gamma = 0", {gamma: 0}, {gamma: 0})),
        _row("13b", dv["moment"], "dPEN/dtheta"),
        _row("14", dv["hamiltonian"], "kappa omega^2/2 + PEN"),
        Definition("15", dv["moment"], _note("15", "E: zeros of the moment (13b)")),
        Definition("16", None, _note("16", "S_i = (theta_i, 0)")),
    ]
    for name in ("17.theta1", "17.theta2"):
        rows.append(_row(name, sp.Integer(0), "sin(theta) = 0 is a factor of M_s; at alpha = "
                         "beta, theta = 0 is a cusp of PEN (the spring length vanishes), not a "
                         "zero of M_s; compared: M_s at the printed angle (n = 1) against 0",
                         via=lambda v: dv["moment"].subs(theta, v.subs(n0)),
                         shown=rhs(name).subs(n0)))
    for name in ("17.theta3", "17.theta4"):
        rows.append(_row(name, dv["cos_theta3"], "cos(theta_3,4) = (alpha^2 + beta^2 - (alpha "
                         "beta/(alpha beta + gamma))^2)/(2 alpha beta): printed 1/(1 + gamma) "
                         "where alpha beta/(alpha beta + gamma) belongs; equal only for gamma = "
                         "0 or alpha beta = 1; compared: cos of the printed angle (n = 1)",
                         via=lambda v: sp.cos(v.subs(n0)),
                         corrected=(1 if name.endswith("3") else -1) * sp.acos(dv["cos_theta3"])))
    rows += [
        _row("18", dv["stiffness"], "dM_s/dtheta"),
        Definition("19", dv["stiffness"], _note("19", "B0: zeros of K (the text cites Eq. "
                                                      "(17) for the stiffness: it is Eq. (18))")),
        _row("20", dv["stiffness"], "K of (18) at theta_i",
             printed_expr=rhs("20").subs(theta_i, theta)),
        _row("21.K1", dv["K1"], "K(0)", constraint=lambda p: abs(p[alpha] - p[beta]) > EDGE),
        _row("21.K2", dv["K2"], "K(pi)"),
        _row("22", dv["K3"], "K at theta_3,4 = (alpha beta + gamma)^3 (1 - c3^2)/(alpha beta); "
             "for gamma = 0 printed alpha beta (1 - c3^2) lacks a factor alpha beta",
             constraint=_theta3_exists,
             up_to=(UpTo("gamma = 0", {gamma: 0}, {gamma: 0}),)),
        Definition("23.F_s", dv["moment"], _note("23.F_s", "F_s is not defined in the paper; "
                                                           "read as M_s")),
        Definition("23.K", dv["stiffness"], "K of (18)"),
        _row("24.B1", dv["K1"], "B1: K(0) = 0, zero sets compared", mode="proportional",
             constraint=lambda p: abs(p[alpha] - p[beta]) > EDGE),
        _row("24.B2", dv["K2"], "B2: K(pi) = 0 <=> alpha beta - alpha beta/(alpha + beta) + "
             "gamma = 0; printed -gamma flips the gravity term; " + _off_set_point(
                 rhs("24.B2"), dv["K2"], {alpha: 0.25, gamma: 0.05}, beta, (0.01, 0.75)),
             mode="proportional"),
    ]
    jk = dv["jacobian_K"]
    rows.append(Definition("25", jk, "J_i at S_i; entries below"))
    for name, (i, j) in [("25.a11", (0, 0)), ("25.a12", (0, 1)), ("25.a22", (1, 1))]:
        rows.append(_row(name, jk[i, j], "conservative Jacobian"))
    rows.append(_row("25.a21", jk[1, 0], "a21 = -K/kappa",
                     printed_expr=rhs("25.a21").subs(printed.Kf(theta_i), K), up_to=(KAPPA_1,)))
    return rows + _linear_algebra(dv)


def _linear_algebra(dv) -> list:
    a11, a12, a21, a22 = printed.a11, printed.a12, printed.a21, printed.a22
    J = sp.Matrix([[a11, a12], [a21, a22]])
    poly = sp.expand((lam * sp.eye(2) - J).det())
    p_, q_ = printed.p, printed.q
    tr, det = J.trace(), J.det()
    rows = [
        _row("26", poly, "characteristic polynomial of a general 2x2 J",
             printed_expr=part("26").expr.lhs.subs({p_: tr, q_: det})),
        _row("26.det", poly, "det(lambda I - J)",
             printed_expr=part("26.det").expr.rhs.subs({p_: tr, q_: det})),
        _row("26.p", tr, "trace"),
        _row("26.q", det, "determinant"),
    ]
    # (27): the quadratic formula at p = 0, q = -a21 (J of (25)), both signs
    roots = sp.solve(poly.subs({a11: 0, a12: 1, a22: 0}), lam)
    upper = [r for r in roots if not r.could_extract_minus_sign()][0]
    quad = part("27.quadratic").expr.rhs.subs(printed.Delta, p_**2 - 4 * q_).subs(
        {p_: 0, q_: -a21})
    rows.append(Audited("27.quadratic", (Symbolic(quad[0], upper), Symbolic(quad[1], -upper)),
                        "quadratic formula with Delta = p^2 - 4q, at p = 0, q = -a21 (both "
                        "signs)", sp.Matrix(roots)))
    rows.append(_row("27.Delta", p_**2 - 4 * q_, "discriminant"))
    ev = dv["eigenvalues"]
    up_ev = [e for e in ev if not sp.sympify(e).could_extract_minus_sign()][0]
    saddle = lambda p: p[K] < -EDGE
    center = lambda p: p[K] > EDGE
    Ks = {printed.Kf(theta_i): K, printed.Kf(printed.theta_1): K}
    for name, constraint in [("27.sqrt", saddle), ("28", saddle), ("30", center)]:
        rows.append(_row(name, up_ev, "eigenvalues +-sqrt(-K/kappa) (upper sign compared; the "
                         "lower is its negative)", printed_expr=part(name).expr.rhs.subs(Ks)[0],
                         constraint=constraint, up_to=(KAPPA_1,)))
    vecs = dv["eigenvectors"]
    up_vec = [v for v in vecs if not sp.sympify(v[1]).could_extract_minus_sign()][0]
    for name, constraint in [("29", saddle), ("31", center)]:
        rows.append(_row(name, up_vec[1], "eigenvector (1, lambda) of the upper-sign "
                         "eigenvalue; second component compared",
                         printed_expr=part(name).expr.subs(Ks)[1, 0], constraint=constraint,
                         up_to=(KAPPA_1,)))
    return rows
