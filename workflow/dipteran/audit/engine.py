"""The audit: every printed equation (dipteran.core.printed) against the derivation (dipteran.core.model).

Each check compares one printed part with its derived counterpart, symbolically first and,
where sympy cannot decide, at random parameter points in high precision.  A verdict is
  agrees        the printed form equals the derived one (where the paper says it applies);
  agrees_up_to  it does after a named, harmless change (kappa = 1, an overall factor, a
                misprinted symbol) -- the note says which;
  disagrees     it does not: the row gives the corrected (derived) form and a counterexample;
  definition    it defines a symbol or a set, nothing to check;
  pending       it needs numerics that later work builds (the note says which).
"""
from __future__ import annotations

import dataclasses
import random
from dataclasses import dataclass
from functools import lru_cache

import mpmath
import sympy as sp

from dipteran.core import model

from dipteran.core import printed
from dipteran.core.printed import part
from dipteran.core.symbols import (K, M0, Omega, T, a, alpha, b, beta, c, d, g, gamma, k, kappa, l, m,
                      m0, omega, omega0, omega_n, phi, t, theta, theta_i, xi, H, theta_3, xi0)

VERDICTS = ("agrees", "agrees_up_to", "disagrees", "definition", "pending")
COLUMNS = ["equation", "verdict", "printed", "derived", "counterexample", "note"]

thd, thdd = sp.symbols("thetadot thetaddot", real=True)
theta_T, theta_TT, omega_T = model.theta_T, model.theta_TT, model.omega_T

#: where the random points are drawn (all physically meaningful, gamma >= 0 as in the paper)
DOMAIN = {
    alpha: (0.2, 3.0), beta: (0.2, 3.0), gamma: (0.0, 1.5), kappa: (0.3, 3.0),
    xi: (0.0, 0.5), M0: (0.0, 1.0), Omega: (0.2, 3.0), phi: (-3.1, 3.1),
    theta: (-3.1, 3.1), omega: (-2.0, 2.0), T: (0.0, 10.0), theta_T: (-2.0, 2.0),
    theta_TT: (-2.0, 2.0), omega_T: (-2.0, 2.0), H: (0.001, 1.0), K: (-3.0, 3.0),
    m: (0.01, 1.0), d: (0.01, 0.5), k: (1.0, 100.0), l: (0.01, 0.5), a: (0.01, 1.0),
    b: (0.01, 1.0), c: (0.0, 2.0), g: (1.0, 10.0), m0: (0.0, 1.0), omega0: (0.5, 50.0),
    t: (0.0, 5.0), thd: (-5.0, 5.0), thdd: (-5.0, 5.0), theta_3: (0.1, 2.0), xi0: (0.0, 0.5),
    printed.omega_print: (0.5, 50.0),
}
#: a readable first counterexample: the paper's prototype (alpha = 1, beta = 1.5), gravity on
SHOWCASE = {alpha: 1.0, beta: 1.5, gamma: 0.5, kappa: 2.0, xi: 0.1, M0: 0.3, Omega: 1.2,
            phi: 0.3, theta: 0.7, omega: 0.4, T: 1.3, theta_T: 0.4, theta_TT: -0.5,
            omega_T: -0.5, H: 0.05, K: -0.8, m: 0.02, d: 0.1, k: 50.0, l: 0.05, a: 0.05,
            b: 0.075, c: 0.3, g: 9.81, m0: 0.01, omega0: 20.0, t: 0.3, thd: 1.5, thdd: -2.0,
            theta_3: 0.7, xi0: 0.1, printed.omega_print: 25.0}


#: where a figure shows the verdict (Sections 3-4); appended to the row's note
FIGURE_EVIDENCE = {
    "13a.PEN1": "fig03: PEN1 surface and curves; equal to PEN2 for alpha < 1 at beta = 1",
    "13a.PEN2": "fig03",
    "15": "fig06: every theta_3 branch point has |M_s| < 1e-12",
    "16": "fig06, fig11 place S_i",
    "17.theta1": "fig06: the theta = 0, +-pi branches exist for every alpha",
    "17.theta2": "fig06: the theta = 0, +-pi branches exist for every alpha",
    "17.theta3": "fig06(b) at beta = 2, gamma = 0.5: printed theta_3 exists for alpha in "
                 "[1.338, 2.666], derived in [1.175, 2.921], max difference 0.271 rad; "
                 "fig06(d): equal at gamma = 0",
    "17.theta4": "fig06(b), as theta_3 (mirror image)",
    "18": "fig07: K curves and surfaces",
    "19": "fig08: every branch of B0 traced, |K| <= 3.4e-13 at every stored point",
    "20": "fig07 markers; fig09",
    "21.K1": "fig06: the pitchforks sit where K1 = 0; fig10 B1",
    "21.K2": "fig09(a, b)",
    "22": "fig09(c, d): printed/derived = 1/(alpha beta) at gamma = 0 (dashed, as printed)",
    "23.F_s": "bifurcation.pitchforks: M_s and K vanish together only at theta = 0, pi, "
              "so B = B1 u B2",
    "24.B1": "fig10(a, c, d), ext_region_map; pitchforks located numerically agree with B1 "
             "to 1e-10 (tests/test_bifurcation.py)",
    "24.B2": "fig10(b, d): derived B2 exists only for gamma <= 1/16 (a small loop at gamma = "
             "0.05); the printed curve runs through regions where nothing bifurcates; "
             "fig06(b): printed B2 predicts a pitchfork at (pi, 0.4254) that does not occur",
    "25.a21": "fig11: printed markers for kappa = 2 sit at q = K instead of K/kappa",
    "27.sqrt": "fig11(b, e): eigenvalues equal numpy eigvals of a finite-difference Jacobian",
    "28": "fig11(b)",
    "29": "fig11(b): separatrices follow (1, lambda)",
    "30": "fig11(e)",
    "31": "fig11(e): a centre's eigenvectors are (1, +-j sqrt(K/kappa))",
}


@dataclass(frozen=True)
class Row:
    equation: str
    verdict: str
    printed: str
    derived: str
    counterexample: str
    note: str

    def as_dict(self):
        return {col: getattr(self, col) for col in COLUMNS}


@dataclass(frozen=True)
class Settings:
    points: int = 200
    dps: int = 30
    seed: int = 0


# -- evaluation ------------------------------------------------------------------------------
def plain(expr, keep_omega_n=False):
    """Replace theta(t) and its time derivatives by plain symbols (theta, thetadot, ...), and
    omega_n by sqrt(k/m) unless asked to keep it (for display)."""
    th = model.th
    expr = sp.sympify(expr).subs({th.diff(t, 2): thdd}).subs({th.diff(t): thd}).subs(th, theta)
    return expr if keep_omega_n else expr.subs(omega_n, model.OMEGA_N)


def _value(expr, point):
    free = sorted(expr.free_symbols, key=str)
    missing = [s for s in free if s not in point]
    if missing:
        raise KeyError(f"no domain for symbols {missing} in {expr}")
    f = sp.lambdify(free, expr, modules="mpmath")
    return f(*[mpmath.mpf(point[s]) for s in free])


def _points(symbols, settings: Settings, constraint=None):
    """settings.points reproducible random points over DOMAIN (those meeting `constraint`)."""
    rng = random.Random(settings.seed)
    out, tries = [], 0
    while len(out) < settings.points:
        tries += 1
        if tries > 100 * settings.points:
            raise RuntimeError(f"cannot draw {settings.points} points for {symbols}")
        pt = {s: rng.uniform(*DOMAIN[s]) for s in symbols}
        if constraint is None or constraint(pt):
            out.append(pt)
    return out


def _fmt(x) -> str:
    if isinstance(x, mpmath.mpc) and abs(x.imag) > 0:
        return f"{mpmath.nstr(x.real, 10)}{'+' if x.imag >= 0 else '-'}{mpmath.nstr(abs(x.imag), 10)}j"
    return mpmath.nstr(mpmath.re(x) if isinstance(x, mpmath.mpc) else x, 10)


def _show(point) -> str:
    return ", ".join(f"{s}={point[s]:.6g}" for s in sorted(point, key=str))


@dataclass
class Outcome:
    equal: bool
    how: str                  # "symbolic" or "numeric at N points (max rel. diff ...)"
    counterexample: str = ""


def compare(pr, dv, settings: Settings, mode="equal", constraint=None) -> Outcome:
    """Is printed `pr` equal to derived `dv`?  mode 'proportional': equal up to a constant
    nonzero factor (the same equation, or the same zero set).

    Symbolic first; else at settings.points random points (plus the SHOWCASE point, which
    is preferred as the counterexample when it shows the difference)."""
    pr, dv = plain(pr), plain(dv)
    if mode == "equal" and sp.simplify(pr - dv) == 0:
        return Outcome(True, "symbolic")
    if mode == "proportional":
        ratio = sp.simplify(pr / dv)
        if ratio.is_number and ratio != 0:
            return Outcome(True, f"symbolic (printed = {ratio} x derived)")
    symbols = sorted((pr.free_symbols | dv.free_symbols), key=str)
    with mpmath.workdps(settings.dps):
        tol = mpmath.mpf(10) ** (5 - settings.dps)
        pts = _points(symbols, settings, constraint)
        show = {s: SHOWCASE[s] for s in symbols}
        if constraint is None or constraint(show):
            pts = [show] + pts
        evals = [(pt, _value(pr, pt), _value(dv, pt)) for pt in pts]
        if mode == "proportional":
            evals = [e for e in evals if abs(e[2]) > tol]
            r0 = evals[-1][1] / evals[-1][2]
            spread = [abs(p / d - r0) / max(1, abs(r0)) for _, p, d in evals]
            if max(spread) < tol and abs(r0) > tol:
                return Outcome(True, f"numeric at {len(evals)} points at {settings.dps} "
                                     f"digits (constant ratio {_fmt(r0)})")
            i = max(range(len(evals)), key=spread.__getitem__)
            pt, p_val, d_val = evals[i]
            return Outcome(False, "", f"{_show(pt)}: printed/derived = {_fmt(p_val / d_val)} "
                                      f"here but {_fmt(r0)} elsewhere (not one equation)")
        errs = [abs(p - d) / max(1, abs(d)) for _, p, d in evals]
        if max(errs) < tol:
            return Outcome(True, f"numeric at {len(evals)} points at {settings.dps} digits "
                                 f"(max rel. diff {mpmath.nstr(max(errs), 3)})")
        i = 0 if errs[0] > tol else max(range(len(errs)), key=errs.__getitem__)
        pt, p_val, d_val = evals[i]
    return Outcome(False, "", f"{_show(pt)}: printed {_fmt(p_val)}, derived {_fmt(d_val)}")


# -- the checks ------------------------------------------------------------------------------
def _rhs(name):
    e = part(name).expr
    return e.rhs if isinstance(e, sp.Equality) else e


def _residual(name):
    e = part(name).expr
    return e.lhs - e.rhs


def _text(expr) -> str:
    """Readable one-line form (theta(t) shown as theta; integrals kept as printed)."""
    if not isinstance(expr, sp.Basic):
        return str(expr)
    return sp.sstr(expr if expr.has(sp.Integral) else plain(expr, keep_omega_n=True))


class Audit:
    """Collects one Row per printed part, in paper order."""

    def __init__(self, settings: Settings):
        self.s = settings
        self.rows: dict[str, Row] = {}

    def add(self, name, verdict, derived, note, counterexample="", printed_text=None):
        if verdict not in VERDICTS:
            raise ValueError(f"{name}: unknown verdict {verdict!r}")
        if verdict in ("agrees_up_to", "disagrees") and not counterexample:
            raise ValueError(f"{name}: a {verdict} verdict needs a counterexample")
        pt = printed_text if printed_text is not None else _text(part(name).expr)
        note = _join(note, FIGURE_EVIDENCE.get(name, ""))
        self.rows[name] = Row(name, verdict, pt, _text(derived) if derived is not None else "",
                              counterexample, note)

    def check(self, name, derived, note="", printed_expr=None, mode="equal", up_to=(),
              constraint=None, holds_when=None, shown=None):
        """Compare; try each (label, printed transform, derived transform) of `up_to` in turn.

        holds_when: (label, substitution) under which the paper states the equation applies;
        agreement there gives 'agrees' with the general difference in the note.
        shown: the derived form to print, where `derived` is a transform of it."""
        pr = _rhs(name) if printed_expr is None else printed_expr
        add = lambda verdict, text, ce="": self.add(name, verdict, derived if shown is None
                                                    else shown, text, ce)
        out = compare(pr, derived, self.s, mode, constraint)
        if out.equal:
            return add("agrees", _join(note, out.how))
        if holds_when is not None:
            label, subs = holds_when
            sub = compare(plain(pr).subs(subs), plain(derived).subs(subs), self.s, mode, constraint)
            if sub.equal:
                return add("agrees", _join(
                    note, f"holds for {label}, as the paper states ({sub.how}); in general "
                          f"it does not: {out.counterexample}"), out.counterexample)
        for label, fp, fd in up_to:
            sub = compare(fp(plain(pr)), fd(plain(derived)), self.s, mode, constraint)
            if sub.equal:
                return add("agrees_up_to", _join(label, note, sub.how), out.counterexample)
        return add("disagrees", note, out.counterexample)


def _join(*bits):
    return "; ".join(b for b in bits if b)


KAPPA_1 = ("kappa dropped (holds for kappa = 1)", lambda e: e, lambda e: e.subs(kappa, 1))


def run(settings: Settings = Settings()) -> list[Row]:
    """Every row of the audit."""
    A = Audit(settings)
    dv = model.derived()
    th = model.th
    _section2(A, dv, th)
    _section3_4(A, dv)
    _section5(A, dv)
    _numeric_evidence(A)
    missing = [p.name for e in printed.EQUATIONS.values() for p in e.parts if p.name not in A.rows]
    if missing:
        raise AssertionError(f"audit rows missing for printed parts {missing}")
    return [A.rows[p.name] for e in printed.EQUATIONS.values() for p in e.parts]


def _section2(A: Audit, dv, th):
    I_sym = sp.Symbol("I", positive=True)
    inertia = model.inertia
    A.check("1", model.kinetic, "KE of both wings",
            printed_expr=_rhs("1").subs(I_sym, inertia),
            up_to=[("factor 2: KE = (1/2) I thetadot^2 with I = 2 m d^2",
                    lambda e: e / 2, lambda e: e)])
    A.check("1.I", inertia, "I = 2 m d^2: two wings, mass m at radius d")
    pe = model.potential_elastic + model.potential_gravity
    A.check("2", sp.diff(plain(pe), theta), "compared through d/dtheta (a potential is fixed "
            "up to a constant): the gravity term 2 m g d is printed without (1 - cos theta), "
            "so it exerts no moment, and a + b stands for a^2 + b^2",
            printed_expr=sp.diff(plain(_rhs("2")), theta), shown=pe)
    A.check("3", model.rayleigh, "Psi of one damper; the mechanism has one damper per wing",
            up_to=[("factor 1/2: Psi of a single damper (the derivation has two, one per "
                    "wing)", lambda e: 2 * e, lambda e: e)])
    A.check("4", model.generalized_force, "moment m0 on each wing",
            up_to=[("typo: omega printed for omega_0",
                    lambda e: e.subs(printed.omega_print, omega0), lambda e: e)])
    # (5): the printed operator applied to the model's energies
    Pi = model.lagrangian
    Psi, Q = model.rayleigh, model.generalized_force
    lhs5 = part("5").expr.lhs
    fill = {printed.dPi_dthd: Pi.diff(th.diff(t)), printed.dPi_dth: Pi.diff(th)}
    as_printed = (lhs5.subs({**fill, printed.dPsi_dth: Psi.diff(th)}).doit() - Q)
    corrected = (lhs5.subs({**fill, printed.dPsi_dth: Psi.diff(th.diff(t))}).doit() - Q)
    A.check("5", model.eom_dimensional, "the printed operator applied to the model's KE, PE, "
            "Psi, Q; with dPsi/dtheta the damping term would be quadratic in thetadot",
            printed_expr=as_printed,
            up_to=[("typo: dPsi/dthetadot, not dPsi/dtheta", lambda e: plain(corrected),
                    lambda e: e)])
    A.add("5.Pi", "definition", model.lagrangian, "Lagrange function Pi = KE - PE")
    per_wing = sp.expand(model.eom_dimensional / model.N_WINGS)
    A.check("6", per_wing, "derived equation divided by 2 (one wing): m d^2 thetaddot + "
            "c(ab sin)^2/L^2 thetadot + (k a b (1 - l/L) + m g d) sin = m0 sin(omega0 t + phi); "
            "the printed inertia I = 2 m d^2 is twice that, and 2 m g (no length) is not a moment",
            printed_expr=_residual("6").subs(I_sym, inertia), mode="proportional")
    groups = model.GROUPS
    for key, sym in [("alpha", alpha), ("beta", beta), ("xi", xi), ("M0", M0),
                     ("Omega0", Omega)]:
        A.check(f"7.{key}", groups[sym], "dimensionless group")
    A.check("7.omega_n", model.OMEGA_N, "the time unit")
    A.check("7.gamma", groups[gamma], "printed 2 m g/(k l^2) has units 1/m: a length (the "
            "radius d of the masses) is missing, and the factor 2 cancels against the two "
            "springs", printed_expr=_rhs("7.gamma"))
    A.check("7.kappa", groups[kappa].subs(sp.Symbol("I", positive=True), model.inertia),
            "kappa = I/(2 m l^2) = d^2/l^2: the equation is divided by 2 k l^2 (two springs)",
            printed_expr=_rhs("7.kappa").subs(I_sym, inertia),
            up_to=[("factor 2: kappa = I/(2 m l^2)", lambda e: e / 2, lambda e: e)])
    A.check("8.theta", theta, "the angle is not rescaled (it is already dimensionless); "
            "the printed map would change every trigonometric term of (9)")
    A.check("8.T", model.OMEGA_N * t, "T = omega_n t")
    eom9 = model._dimensionless_eom()
    A.check("9", eom9, "the dimensionless equation, derived by substituting (7), (8) into the "
            "derived (6) and dividing by 2 k l^2", printed_expr=_residual("9"), mode="proportional")
    A.check("10.theta", omega, "definition of omega", printed_expr=part("10.theta").expr.rhs)
    A.check("10.omega", kappa * (omega_T - dv["rhs_omega"]), "first-order form of (9)",
            printed_expr=_residual("10.omega"), mode="proportional")
    A.check("11.theta", omega, "definition of omega", printed_expr=part("11.theta").expr.rhs)
    A.check("11.omega", kappa * (omega_T - dv["rhs_omega"]).subs({xi: 0, M0: 0}),
            "system (10) with xi = M0 = 0", printed_expr=_residual("11.omega"),
            mode="proportional")


def _section3_4(A: Audit, dv):
    A.check("12", dv["potential"], "PE/(2 k l^2)")
    A.check("13a.PEN1", dv["PEN1"], "PEN(0)")
    A.check("13a.PEN2", dv["PEN2"], "PEN(pi) = (alpha + beta - 1)^2/2 + 2 gamma",
            holds_when=("gamma = 0", {gamma: 0}))
    A.check("13b", dv["moment"], "dPEN/dtheta")
    A.check("14", dv["hamiltonian"], "kappa omega^2/2 + PEN")
    A.add("15", "definition", dv["moment"], "E: zeros of the moment (13b)")
    A.add("16", "definition", None, "S_i = (theta_i, 0)")
    for name, value in [("17.theta1", 0), ("17.theta2", sp.pi)]:
        ok = sp.simplify(dv["moment"].subs(theta, value)) == 0
        A.add(name, "agrees" if ok else "disagrees", value,
              "sin(theta) = 0 is a factor of M_s (symbolic); at alpha = beta, theta = 0 is a "
              "cusp of PEN (the spring length vanishes), not a zero of M_s")
    for name in ("17.theta3", "17.theta4"):
        A.check(name, dv["cos_theta3"], "cos(theta_3,4) = (alpha^2 + beta^2 - (alpha beta/"
                "(alpha beta + gamma))^2)/(2 alpha beta): printed 1/(1 + gamma) where "
                "alpha beta/(alpha beta + gamma) belongs; equal only for gamma = 0 or "
                "alpha beta = 1", printed_expr=sp.cos(_rhs(name).subs(printed.n, 0)))
    A.check("18", dv["stiffness"], "dM_s/dtheta")
    A.add("19", "definition", dv["stiffness"], "B0: zeros of K (the text cites Eq. (17) for "
          "the stiffness: it is Eq. (18))")
    A.check("20", dv["stiffness"], "K of (18) at theta_i",
            printed_expr=_rhs("20").subs(theta_i, theta))
    A.check("21.K1", dv["K1"], "K(0)", constraint=lambda p: abs(p[alpha] - p[beta]) > 1e-3)
    A.check("21.K2", dv["K2"], "K(pi)")
    A.check("22", dv["K3"], "K at theta_3,4 = (alpha beta + gamma)^3 (1 - c3^2)/(alpha beta); "
            "for gamma = 0 printed alpha beta (1 - c3^2) lacks a factor alpha beta",
            constraint=_theta3_exists,
            up_to=[("gamma = 0", lambda e: e.subs(gamma, 0), lambda e: e.subs(gamma, 0))])
    A.add("23.F_s", "definition", dv["moment"], "F_s is not defined in the paper; read as M_s")
    A.add("23.K", "definition", dv["stiffness"], "K of (18)")
    A.check("24.B1", dv["K1"], "B1: K(0) = 0, zero sets compared", mode="proportional",
            constraint=lambda p: abs(p[alpha] - p[beta]) > 1e-3)
    A.check("24.B2", dv["K2"], "B2: K(pi) = 0 <=> alpha beta - alpha beta/(alpha + beta) + "
            "gamma = 0; printed -gamma flips the gravity term; " + _off_set_point(
                _rhs("24.B2"), dv["K2"], {alpha: 0.25, gamma: 0.05}, beta, (0.01, 0.75)),
            mode="proportional")
    jk = dv["jacobian_K"]
    Kf = printed.Kf
    A.add("25", "definition", jk, "J_i at S_i; entries below")
    for name, (i, j) in [("25.a11", (0, 0)), ("25.a12", (0, 1)), ("25.a22", (1, 1))]:
        A.check(name, jk[i, j], "conservative Jacobian")
    A.check("25.a21", jk[1, 0], "a21 = -K/kappa", printed_expr=_rhs("25.a21").subs(Kf(theta_i), K),
            up_to=[KAPPA_1])
    _linear_algebra(A, dv)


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


def _theta3_exists(p) -> bool:
    ab, gm = p[alpha] * p[beta], p.get(gamma, 0.0)
    c3 = (p[alpha] ** 2 + p[beta] ** 2 - (ab / (ab + gm)) ** 2) / (2 * ab)
    return ab + gm > 0 and -0.999 < c3 < 0.999


def _linear_algebra(A: Audit, dv):
    a11, a12, a21, a22, lam = (printed.a11, printed.a12, printed.a21, printed.a22, sp.Symbol("lambda"))
    J = sp.Matrix([[a11, a12], [a21, a22]])
    poly = sp.expand((lam * sp.eye(2) - J).det())
    p_, q_ = printed.p, printed.q
    tr, det = J.trace(), J.det()
    A.check("26", poly, "characteristic polynomial of a general 2x2 J",
            printed_expr=part("26").expr.lhs.subs({p_: tr, q_: det}))
    A.check("26.det", poly, "det(lambda I - J)", printed_expr=part("26.det").expr.rhs.subs(
        {p_: tr, q_: det}))
    A.check("26.p", tr, "trace")
    A.check("26.q", det, "determinant")
    roots = sp.solve(poly.subs({a11: 0, a12: 1, a22: 0}), lam)
    pq = {p_: 0, q_: -a21}
    quad = part("27.quadratic").expr.rhs.subs(printed.Delta, p_**2 - 4 * q_).subs(pq)
    ok = set(sp.simplify(x) for x in quad) == set(sp.simplify(x) for x in roots)
    A.add("27.quadratic", "agrees" if ok else "disagrees", sp.Matrix(roots),
          "quadratic formula (symbolic, with Delta = p^2 - 4q)")
    A.check("27.Delta", p_**2 - 4 * q_, "discriminant")
    ev = dv["eigenvalues"]
    saddle = lambda p: p[K] < -1e-3
    center = lambda p: p[K] > 1e-3
    for name, constraint, sign in [("27.sqrt", saddle, 1), ("28", saddle, 1), ("30", center, 1)]:
        pr = part(name).expr.rhs
        pr = pr.subs({printed.Kf(theta_i): K, printed.Kf(printed.theta_1): K})
        A.check(name, _upper(ev), "eigenvalues +-sqrt(-K/kappa) (upper sign compared; the "
                "lower is its negative)", printed_expr=pr[0], constraint=constraint,
                up_to=[KAPPA_1])
    vecs = dv["eigenvectors"]
    for name, constraint in [("29", saddle), ("31", center)]:
        pr = part(name).expr.subs({printed.Kf(printed.theta_1): K})
        A.check(name, _upper_vec(vecs)[1], "eigenvector (1, lambda) of the upper-sign "
                "eigenvalue; second component compared", printed_expr=pr[1, 0],
                constraint=constraint, up_to=[KAPPA_1])


def _upper(ev):
    """The eigenvalue +sqrt(-K/kappa) (the printed upper sign)."""
    return [e for e in ev if not sp.sympify(e).could_extract_minus_sign()][0]


def _upper_vec(vecs):
    return [v for v in vecs if not sp.sympify(v[1]).could_extract_minus_sign()][0]


PENDING_FREE = "pending: needs the exact periods and elliptic solutions of the free-vibration work"
PENDING_FORCED = "pending: needs harmonic balance against simulation (forced-response work)"
PENDING_CHAOS = "pending: needs the Melnikov integrals and simulation (chaos work)"


def _section5(A: Audit, dv):
    pen, kap = dv["potential"], kappa
    # (32): dT/dtheta along H = kappa omega^2/2 + PEN
    dTdth = sp.sqrt(kap) / sp.sqrt(2 * H - 2 * pen)
    integrand = lambda name: part(name).expr.rhs.function if name == "32" else \
        part(name).expr.rhs.function
    below = lambda p: _pen_below(p)
    A.check("32", dTdth, "dT/dtheta = sqrt(kappa/(2(H - PEN))); the gravity term is "
            "2 gamma (1 - cos theta) and sqrt(kappa) is missing; the integral from theta_0 "
            "to theta is the travel time, a period is twice the integral between turning "
            "points", printed_expr=integrand("32"), constraint=below, up_to=[KAPPA_1])
    for name in ("33.theta", "33.k", "34.theta", "34.k", "35.theta", "35.k"):
        A.add(name, "pending", None, PENDING_FREE)
    A.check("36", sp.sqrt(K / kappa), "linear frequency = Im of the eigenvalue at a center",
            printed_expr=_rhs("36"), constraint=lambda p: p[K] > 1e-3)
    A.check("37", dTdth, "the text states gamma = 0", printed_expr=integrand("37"),
            constraint=below, up_to=[("kappa dropped (holds for kappa = 1); gamma = 0 as "
                                      "stated", lambda e: e.subs(gamma, 0),
                                      lambda e: e.subs({kappa: 1, gamma: 0}))])
    _turning_points(A, dv)
    A.add("39", "definition", None, "half the peak-to-peak amplitude")
    A.add("40", "pending", None, PENDING_FREE + " (T_fin - T_ini between turning points is "
          "half a period for a symmetric orbit: checked there)")
    A.add("41", "pending", None, PENDING_FREE + " (depends on (40))")
    for name in ("42.AF1", "42.AF2", "43.AF3", "43.AF4", "43.AF5"):
        A.add(name, "pending", None, PENDING_FREE + " (energy ranges of the backbone branches)")
    A.check("42.H2", dv["PEN2"], "H2 = PEN(pi)", holds_when=("gamma = 0", {gamma: 0}))
    A.check("43.H1", dv["PEN1"], "H1 = PEN(0)")
    for name in ("44", "44.omega0", "44.epsilon", "45", "46.cos", "46.sin", "46.Omega_n",
                 "46.s", "47", "47.B", "48", "49", "backbone"):
        A.add(name, "pending", None, PENDING_FORCED)
    for e in ("50", "51", "52", "53", "54", "55", "56", "57", "58", "59", "60", "61", "62",
              "63", "64"):
        for p in printed.EQUATIONS[e].parts:
            A.add(p.name, "pending", None, PENDING_CHAOS)


#: verdicts the lead sets differently from the evidence module, with the reason
OVERRIDES = {
    "52.theta": ("disagrees", "the time scale is missing: the homoclinic orbit of (50) is "
                 "sqrt(2) theta_3 sech(theta_3 T/sqrt(kappa)); the printed form holds only for "
                 "theta_3^2 = kappa, i.e. theta_3 = 1 at the paper's kappa = 1, which no "
                 "parameter point of the paper has (theta_3 = 0.7227 for alpha = 1, beta = 1.5)"),
    "52.omega": ("disagrees", "as 52.theta"),
}


def _numeric_evidence(A: Audit):
    """Rows of Sections 5.1-5.3 from the numerics (free_audit, forced_audit): where the
    symbolic pass above already gave a verdict, the two must agree."""
    from dipteran.audit import forced as forced_audit
    from dipteran.audit import free as free_audit
    for ev in free_audit.audit_evidence() + forced_audit.audit_evidence():
        verdict, note = ev.verdict, ev.note
        if ev.equation in OVERRIDES:
            verdict, why = OVERRIDES[ev.equation]
            note = _join(f"evidence module said {ev.verdict}; set to {verdict}: {why}", note)
        old = A.rows.get(ev.equation)
        if old is not None and old.verdict not in ("pending", verdict):
            raise AssertionError(f"{ev.equation}: symbolic audit says {old.verdict}, "
                                 f"numeric evidence says {verdict}")
        symbolic = old.note if old is not None and old.verdict != "pending" else ""
        A.add(ev.equation, verdict, None, _join(symbolic, note),
              ev.counterexample or (old.counterexample if old else ""))
        A.rows[ev.equation] = dataclasses.replace(A.rows[ev.equation], derived=ev.derived)


def _pen_below(p) -> bool:
    """Points where H > PEN(theta) (the integrand of (32) is real)."""
    from dipteran.core.symbols import alpha as al, beta as be
    D = p[al] ** 2 + p[be] ** 2 - 2 * p[al] * p[be] * mpmath.cos(p[theta])
    pen = 0.5 * (mpmath.sqrt(D) - 1) ** 2 + p.get(gamma, 0) * (1 - mpmath.cos(p[theta]))
    return p[H] > pen + 1e-3 and p[H] - p.get(gamma, 0) * (1 - mpmath.cos(p[theta])) > \
        0.5 * (mpmath.sqrt(D) - 1) ** 2 + 1e-3


def _turning_points(A: Audit, dv):
    """(38): the roots of PEN(theta) = H at gamma = 0, solved for cos(theta) by sympy."""
    x = sp.Symbol("x", real=True)
    pen0 = dv["potential"].subs(gamma, 0).subs(sp.cos(theta), x)
    roots = sp.solve(sp.Eq(pen0, H), x)
    for name in ("38.ini", "38.fin"):
        arg = sp.cos(_rhs(name))
        hits = [r for r in roots if compare(arg, r, A.s,
                                            constraint=lambda p: p[H] < 0.5).equal]
        A.add(name, "agrees" if hits else "disagrees", hits[0] if hits else sp.Matrix(roots),
              "cos of a turning point of PEN(theta) = H at gamma = 0, solved by sympy; note "
              "theta_ini > theta_fin (acos decreases), contrary to (37)'s 0 < theta_ini < "
              "theta_fin" if hits else "no derived turning point matches",
              "" if hits else "see derived")
    A.check("38.H1", dv["PEN1"], "H1 = PEN(0)")


def write(rows: list[Row], csv_path, md_path):
    """The audit table as CSV (one row per printed part) and as a Markdown page."""
    import pandas as pd

    from dipteran.pipeline.io import write_text
    table = pd.DataFrame([r.as_dict() for r in rows], columns=COLUMNS)
    write_text(csv_path, table.to_csv(index=False))
    write_text(md_path, markdown(rows))
    return table


def summary(rows: list[Row]) -> dict[str, int]:
    """How many rows have each verdict."""
    return {v: sum(r.verdict == v for r in rows) for v in VERDICTS}


def markdown(rows: list[Row]) -> str:
    """The audit as a Markdown table, verdict counts first."""
    counts = ", ".join(f"{n} {v}" for v, n in summary(rows).items())
    esc = lambda s: s.replace("|", "\\|").replace("\n", " ")
    lines = ["# Audit of the printed equations", "", f"{len(rows)} rows: {counts}.", "",
             "| eq. | verdict | printed | derived | counterexample | note |",
             "|---|---|---|---|---|---|"]
    lines += [f"| {r.equation} | **{r.verdict}** | `{esc(r.printed)}` | `{esc(r.derived)}` | "
              f"{esc(r.counterexample)} | {esc(r.note)} |" for r in rows]
    return "\n".join(lines) + "\n"
