"""The audit engine: every printed part (dipteran.core.printed) gets one row, and the engine
alone decides its verdict from the evidence a section module computed.

How a section module contributes rows (the public API; keep it stable)
----------------------------------------------------------------------
A section module ``dipteran.audit.<name>`` defines ``evidence() -> list[Spec]``: one Spec per
printed part of its equations (in any order).  It is registered by adding its module name to
``SECTIONS`` below (one list).  `run()` collects every Spec, decides each verdict and refuses to
run while a printed part has no row or has two.  A section module never writes a verdict:
it states what was computed; the thresholds below decide.

A Spec is one of
  Audited(equation, checks, note="", shown=None)
      checks: one or more of the evidence types below (the first is the *primary* one, the one
      the mutation tests mutate); shown: the derived form for the "derived" column (a sympy
      expression, rendered by the engine; default: the corrected form, else the derived side,
      of the first Symbolic).
  Definition(equation, derived=None, note="")
      the part defines a symbol, a set or a model choice: nothing to check.
  Pending(equation, note)
      the evidence needs numerics not yet built (today only the chaos rows).

Evidence types, and the threshold that decides each
  Symbolic(printed, derived, via=None, mode="equal", up_to=(), holds_when=None, constraint=None,
           corrected=None)
      compares via(printed) with derived (via: e.g. a residual or dH/dT computed *from* the
      printed form; default identity; corrected: the derived form that belongs in the printed
      form's place, needed where via is set: the tests put it there and expect "agrees").
      sympy.simplify first (Settings.symbolic), then the maximum relative difference at
      Settings.points random points (DOMAIN) at Settings.dps digits against
      ``numeric_tolerance(dps) = 10**(DIGITS_LOST - dps)``.
      mode "proportional": equal up to one constant nonzero factor (an equation or a zero set).
      holds_when=UpTo(label, ...): the restriction under which the paper states the part
      applies; agreement there is "agrees" (the general difference goes in the note).
      up_to=(UpTo(label, printed=..., derived=..., both=...), ...): a named, harmless change
      (kappa = 1, an overall factor, a misprinted symbol), each a substitution mapping or a
      function: `printed` changes the printed form (before via), `derived` the derived side,
      `both` restricts both compared sides (after via, e.g. both={kappa: 1}, KAPPA_1); the
      engine applies it and verifies that the difference then vanishes: "agrees_up_to" + the
      label.  A change that does not make it vanish buys nothing: "disagrees".
  Numeric(printed, derived, tol, where, up_to=None)
      two computed values (or equal-length tuples) of one quantity, from the printed form
      and from the derivation (or an independent route: quadrature, simulation); "agrees"
      iff the largest |printed - derived| / max(1, |derived|) <= TOLERANCES[tol] (tol names
      the route: "quadrature", "integration", ...).  up_to: the values were computed where a
      named restriction holds (e.g. kappa = 1), so agreement is "agrees_up_to" + its label.

Combining: every check of a row gives one of agrees < agrees_up_to < disagrees; the row gets
the worst, except that "agrees" from one check and "disagrees" from another is a
contradiction and stops the run.  The counterexample is the deciding check's (a point and
the two values there).  Verdicts: VERDICTS; only this module spells them.
"""
from __future__ import annotations

import importlib
import random
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, Mapping, Union

import mpmath
import sympy as sp

from dipteran.core import model, printed
from dipteran.core.printed import part
from dipteran.core.symbols import (K, M0, Omega, T, a, alpha, b, beta, c, d, g, gamma, k,
                                   kappa, l, m, m0, omega, omega0, omega_n, phi, t, theta,
                                   xi, H, theta_3, xi0, A_p, B, epsilon, s, Omega_n, lam)

AGREES, AGREES_UP_TO, DISAGREES = "agrees", "agrees_up_to", "disagrees"
DEFINITION, PENDING = "definition", "pending"
VERDICTS = (AGREES, AGREES_UP_TO, DISAGREES, DEFINITION, PENDING)
COLUMNS = ["equation", "verdict", "printed", "derived", "counterexample", "note"]

#: section modules contributing rows (dipteran.audit.<name>.evidence()), in paper order
SECTIONS = ("dimensional", "statics", "free", "forced", "chaos")

# -- thresholds (stated once) ----------------------------------------------------------------
#: a Symbolic check at dps digits may lose this many digits to cancellation and still agree
DIGITS_LOST = 5
#: a Numeric check agrees iff its largest relative difference is at most TOLERANCES[route]
TOLERANCES = {
    "exact": 1e-12,        # two closed forms / sympy values evaluated in floating point
    "quadrature": 1e-9,    # mpmath quadrature (periods) against quadrature or a closed form
    "integration": 1e-7,   # DOP853 at rtol 1e-11..1e-12 against a closed form or quadrature
    "one_harmonic": 1e-3,  # a one-harmonic balance against simulation (O(epsilon^2 A^4) error)
}
#: a proportional check ignores points where the derived side is below this (relative to 1)
ZERO = 10 ** -DIGITS_LOST


def numeric_tolerance(dps: int):
    """The largest relative difference at which a Symbolic check at dps digits agrees."""
    return mpmath.mpf(10) ** (DIGITS_LOST - dps)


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
    printed.omega_print: (0.5, 50.0), A_p: (0.05, 1.5), epsilon: (-1.0, 1.0), s: (0.2, 3.0),
    Omega_n: (0.5, 3.0), printed.K_1: (0.1, 3.0), B: (0.05, 2.0), lam: (-3.0, 3.0),
    printed.a11: (-3.0, 3.0), printed.a12: (-3.0, 3.0), printed.a21: (-3.0, 3.0),
    printed.a22: (-3.0, 3.0), printed.p: (-3.0, 3.0), printed.q: (-3.0, 3.0),
}
#: a readable first counterexample: the paper's prototype (alpha = 1, beta = 1.5), gravity on
SHOWCASE = {alpha: 1.0, beta: 1.5, gamma: 0.5, kappa: 2.0, xi: 0.1, M0: 0.3, Omega: 1.2,
            phi: 0.3, theta: 0.7, omega: 0.4, T: 1.3, theta_T: 0.4, theta_TT: -0.5,
            omega_T: -0.5, H: 0.05, K: -0.8, m: 0.02, d: 0.1, k: 50.0, l: 0.05, a: 0.05,
            b: 0.075, c: 0.3, g: 9.81, m0: 0.01, omega0: 20.0, t: 0.3, thd: 1.5, thdd: -2.0,
            theta_3: 0.7, xi0: 0.1, printed.omega_print: 25.0, A_p: 0.5, epsilon: 0.3,
            s: 1.3, Omega_n: 2.0, printed.K_1: 0.8, B: 0.5, lam: 0.7, printed.a11: 0.3,
            printed.a12: 1.1, printed.a21: -0.8, printed.a22: 0.2, printed.p: 0.5,
            printed.q: -0.4}

Transform = Union[Mapping, Callable, None]


# -- the evidence types (what section modules build) -----------------------------------------
@dataclass(frozen=True)
class UpTo:
    """A named change under which printed and derived are compared again: a substitution
    (mapping) or a function applied to the printed form (before `via`), to the derived side,
    and/or to both compared sides (after `via`: a restriction such as kappa = 1)."""
    label: str
    printed: Transform = None
    derived: Transform = None
    both: Transform = None

    def compared(self, ev, pr_via, dv):
        """The two sides of Symbolic `ev` under this change (pr_via: via of the printed form)."""
        pr = pr_via if self.printed is None else plain(_via(ev)(_apply(self.printed, ev.printed)))
        return _apply(self.both, pr), _apply(self.both, _apply(self.derived, dv))


@dataclass(frozen=True)
class Symbolic:
    """Printed expression against derived expression (see the module docstring)."""
    printed: object
    derived: object
    via: Callable | None = None
    mode: str = "equal"
    up_to: tuple = ()
    holds_when: UpTo | None = None
    constraint: Callable | None = None
    corrected: object = None     # the derived form in the printed form's place (default:
                                 # derived; needed where via is set)

    def __post_init__(self):
        if self.mode not in ("equal", "proportional"):
            raise ValueError(f"Symbolic.mode = {self.mode!r}: must be 'equal' or 'proportional'")


@dataclass(frozen=True)
class Numeric:
    """One computed quantity from the printed form and from the derivation."""
    printed: object
    derived: object
    tol: str
    where: str
    up_to: UpTo | None = None

    def __post_init__(self):
        if self.tol not in TOLERANCES:
            raise ValueError(f"Numeric.tol = {self.tol!r}: must be one of {sorted(TOLERANCES)}")


@dataclass(frozen=True)
class Audited:
    equation: str
    checks: tuple
    note: str = ""
    shown: object = None


@dataclass(frozen=True)
class Definition:
    equation: str
    derived: object = None
    note: str = ""


@dataclass(frozen=True)
class Pending:
    equation: str
    note: str


Spec = Union[Audited, Definition, Pending]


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
    symbolic: bool = True        # try sympy.simplify before the random points


# -- evaluation ------------------------------------------------------------------------------
def plain(expr, keep_omega_n=False):
    """Replace theta(t) and its time derivatives by plain symbols (theta, thetadot, ...), and
    omega_n by sqrt(k/m) unless asked to keep it (for display)."""
    th = model.th
    expr = sp.sympify(expr).subs({th.diff(t, 2): thdd}).subs({th.diff(t): thd}).subs(th, theta)
    return expr if keep_omega_n else expr.subs(omega_n, model.OMEGA_N)


@lru_cache(maxsize=None)
def _compiled(expr, free):
    return sp.lambdify(free, expr, modules="mpmath")


def _value(expr, point):
    free = tuple(sorted(expr.free_symbols, key=str))
    missing = [s_ for s_ in free if s_ not in point]
    if missing:
        raise KeyError(f"no DOMAIN entry for symbols {missing} in {expr}")
    return _compiled(expr, free)(*[mpmath.mpf(point[s_]) for s_ in free])


def _meets(constraint, point) -> bool:
    """constraint(point); a constraint on a symbol that a substitution removed holds."""
    try:
        return constraint is None or bool(constraint(point))
    except KeyError:
        return True


def _points(symbols, settings: Settings, constraint=None):
    """settings.points reproducible random points over DOMAIN (those meeting `constraint`)."""
    rng = random.Random(settings.seed)
    out, tries = [], 0
    while len(out) < settings.points:
        tries += 1
        if tries > 100 * settings.points:
            raise RuntimeError(f"cannot draw {settings.points} points for {symbols}")
        pt = {s_: rng.uniform(*DOMAIN[s_]) for s_ in symbols}
        if _meets(constraint, pt):
            out.append(pt)
    return out


def fmt(x, digits=10) -> str:
    """A number for a note or counterexample (mpmath, sympy or float), `digits` significant."""
    if isinstance(x, (tuple, list)):
        return "(" + ", ".join(fmt(v, digits) for v in x) + ")"
    x = mpmath.mpmathify(complex(x) if isinstance(x, sp.Basic) and not x.is_real else
                         (float(x) if isinstance(x, sp.Basic) else x))
    if isinstance(x, mpmath.mpc) and abs(x.imag) > 0:
        return (f"{mpmath.nstr(x.real, digits)}{'+' if x.imag >= 0 else '-'}"
                f"{mpmath.nstr(abs(x.imag), digits)}j")
    return mpmath.nstr(mpmath.re(x) if isinstance(x, mpmath.mpc) else x, digits)


def at(p, *extra: str) -> str:
    """A parameter point (dipteran.Params) as the notes write it: alpha, beta and `extra`."""
    return ", ".join(f"{n}={getattr(p, n):g}" for n in ("alpha", "beta", *extra))


def _show(point) -> str:
    return ", ".join(f"{s_}={point[s_]:.6g}" for s_ in sorted(point, key=str))


@dataclass
class Outcome:
    equal: bool
    how: str                  # "symbolic" or "numeric at N points (max rel. diff ...)"
    counterexample: str = ""


def compare(pr, dv, settings: Settings, mode="equal", constraint=None) -> Outcome:
    """Is `pr` equal to `dv` (mode 'proportional': up to a constant nonzero factor)?

    Symbolic first (settings.symbolic); else at settings.points random points (plus the
    SHOWCASE point, preferred as the counterexample when it shows the difference)."""
    pr, dv = plain(pr), plain(dv)
    if settings.symbolic and mode == "equal" and sp.simplify(pr - dv) == 0:
        return Outcome(True, "symbolic")
    if settings.symbolic and mode == "proportional":
        ratio = sp.simplify(pr / dv)
        if ratio.is_number and ratio != 0:
            return Outcome(True, f"symbolic (printed = {ratio} x derived)")
    symbols = sorted((pr.free_symbols | dv.free_symbols), key=str)
    with mpmath.workdps(settings.dps):
        tol = numeric_tolerance(settings.dps)
        pts = _points(symbols, settings, constraint)
        show = {s_: SHOWCASE[s_] for s_ in symbols}
        if _meets(constraint, show):
            pts = [show] + pts
        evals = [(pt, _value(pr, pt), _value(dv, pt)) for pt in pts]
        if mode == "proportional":
            evals = [e for e in evals if abs(e[2]) > ZERO]
            r0 = evals[-1][1] / evals[-1][2]
            spread = [abs(p_ / d_ - r0) / max(1, abs(r0)) for _, p_, d_ in evals]
            if max(spread) < tol and abs(r0) > tol:
                return Outcome(True, f"numeric at {len(evals)} points at {settings.dps} "
                                     f"digits (constant ratio {fmt(r0)})")
            i = max(range(len(evals)), key=spread.__getitem__)
            pt, p_val, d_val = evals[i]
            return Outcome(False, "", f"{_show(pt)}: printed/derived = {fmt(p_val / d_val)} "
                                      f"here but {fmt(r0)} elsewhere (not one equation)")
        errs = [abs(p_ - d_) / max(1, abs(d_)) for _, p_, d_ in evals]
        if max(errs) < tol:
            return Outcome(True, f"numeric at {len(evals)} points at {settings.dps} digits "
                                 f"(max rel. diff {mpmath.nstr(max(errs), 3)})")
        i = 0 if errs[0] > tol else max(range(len(errs)), key=errs.__getitem__)
        pt, p_val, d_val = evals[i]
    return Outcome(False, "", f"{_show(pt)}: printed {fmt(p_val)}, derived {fmt(d_val)}")


def _apply(transform: Transform, expr):
    if transform is None:
        return expr
    if callable(transform):
        return transform(expr)
    return expr.subs(dict(transform))


def relative_difference(printed_value, derived_value) -> float:
    """max |p - d| / max(1, |d|) over paired values (the measure of a Numeric check)."""
    ps = printed_value if isinstance(printed_value, (tuple, list)) else (printed_value,)
    ds = derived_value if isinstance(derived_value, (tuple, list)) else (derived_value,)
    if len(ps) != len(ds):
        raise ValueError(f"Numeric: {len(ps)} printed values against {len(ds)} derived")
    return max(abs(complex(p_) - complex(d_)) / max(1.0, abs(complex(d_)))
               for p_, d_ in zip(ps, ds))


# -- deciding ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Decision:
    verdict: str
    how: str
    counterexample: str = ""


def _via(ev: Symbolic):
    return ev.via or (lambda e: e)


def _decide_symbolic(ev: Symbolic, s: Settings) -> Decision:
    pr = plain(_via(ev)(ev.printed))
    dv = plain(ev.derived)
    out = compare(pr, dv, s, ev.mode, ev.constraint)
    if out.equal:
        return Decision(AGREES, out.how)
    if ev.holds_when is not None:
        w = ev.holds_when
        sub = compare(*w.compared(ev, pr, dv), s, ev.mode, ev.constraint)
        if sub.equal:
            return Decision(AGREES, f"holds for {w.label}, as the paper states ({sub.how}); "
                                    f"in general it does not: {out.counterexample}",
                            out.counterexample)
    for u in ev.up_to:
        sub = compare(*u.compared(ev, pr, dv), s, ev.mode, ev.constraint)
        if sub.equal:
            return Decision(AGREES_UP_TO, f"{u.label} ({sub.how})", out.counterexample)
    tried = "; ".join(f"not up to {u.label}" for u in ev.up_to)
    return Decision(DISAGREES, tried, out.counterexample)


def _decide_numeric(ev: Numeric) -> Decision:
    diff = relative_difference(ev.printed, ev.derived)
    tol = TOLERANCES[ev.tol]
    values = f"{ev.where}: printed {fmt(ev.printed)}, derived {fmt(ev.derived)}"
    if diff <= tol:
        how = f"{values} (rel. diff {diff:.2g} <= {ev.tol} tolerance {tol:g})"
        if ev.up_to is not None:
            return Decision(AGREES_UP_TO, f"{ev.up_to.label}; {how}")
        return Decision(AGREES, how)
    return Decision(DISAGREES, f"rel. diff {diff:.2g} > {ev.tol} tolerance {tol:g}", values)


def decide_check(ev, settings: Settings) -> Decision:
    """The verdict of one piece of evidence."""
    if isinstance(ev, Symbolic):
        return _decide_symbolic(ev, settings)
    if isinstance(ev, Numeric):
        return _decide_numeric(ev)
    raise TypeError(f"unknown evidence {type(ev).__name__}: use Symbolic or Numeric")


_RANK = {AGREES: 0, AGREES_UP_TO: 1, DISAGREES: 2}


def decide(spec: Spec, settings: Settings) -> Row:
    """The row of one Spec: its verdict from its evidence."""
    if isinstance(spec, Pending):
        return Row(spec.equation, PENDING, _printed_text(spec.equation), "", "", spec.note)
    if isinstance(spec, Definition):
        return Row(spec.equation, DEFINITION, _printed_text(spec.equation),
                   _text(spec.derived), "", spec.note)
    if not spec.checks:
        raise ValueError(f"{spec.equation}: an Audited row needs at least one check")
    try:
        decisions = [decide_check(ev, settings) for ev in spec.checks]
    except (KeyError, RuntimeError, TypeError, ValueError) as err:
        raise type(err)(f"audit row {spec.equation}: {err}") from err
    verdicts = {dec.verdict for dec in decisions}
    if AGREES in verdicts and DISAGREES in verdicts:
        raise AssertionError(f"{spec.equation}: contradictory evidence: "
                             + " | ".join(f"{x.verdict}: {x.how} {x.counterexample}"
                                          for x in decisions))
    worst = max(decisions, key=lambda x: _RANK[x.verdict])
    ce = worst.counterexample or next((x.counterexample for x in decisions
                                       if x.counterexample), "")
    shown = spec.shown if spec.shown is not None else next(
        (ev.derived if ev.corrected is None else ev.corrected
         for ev in spec.checks if isinstance(ev, Symbolic)), None)
    note = _join(spec.note, *(x.how for x in decisions))
    return Row(spec.equation, worst.verdict, _printed_text(spec.equation), _text(shown), ce,
               note)


def _printed_text(name) -> str:
    return _text(part(name).expr)


def _text(expr) -> str:
    """Readable one-line form (theta(t) shown as theta; integrals kept as printed)."""
    if expr is None:
        return ""
    if isinstance(expr, str):
        raise TypeError(f"the derived column is rendered from a sympy expression, not {expr!r}")
    expr = sp.sympify(expr)
    return sp.sstr(expr if expr.has(sp.Integral) else plain(expr, keep_omega_n=True))


def _join(*bits):
    return "; ".join(b_ for b_ in bits if b_)


# -- the audit ----------------------------------------------------------------------------------
def specs() -> list[Spec]:
    """Every Spec from every registered section module, in paper order; refuses missing or
    duplicate parts."""
    got: dict[str, Spec] = {}
    for name in SECTIONS:
        for spec in importlib.import_module(f"dipteran.audit.{name}").evidence():
            if spec.equation in got:
                raise AssertionError(f"audit: two rows for printed part {spec.equation!r} "
                                     f"(second from dipteran.audit.{name})")
            part(spec.equation)                      # KeyError if no such printed part
            got[spec.equation] = spec
    order = [p_.name for e in printed.EQUATIONS.values() for p_ in e.parts]
    missing = [n for n in order if n not in got]
    if missing:
        raise AssertionError(f"audit rows missing for printed parts {missing}")
    return [got[n] for n in order]


def section_rows(name: str, settings: Settings = Settings(points=40)) -> list[Row]:
    """The decided rows of one section module (e.g. "free"), for notebooks and checks."""
    if name not in SECTIONS:
        raise ValueError(f"section_rows: name = {name!r}: must be one of {SECTIONS}")
    return [decide(spec, settings)
            for spec in importlib.import_module(f"dipteran.audit.{name}").evidence()]


def run(settings: Settings = Settings()) -> list[Row]:
    """Every row of the audit, decided."""
    return [decide(spec, settings) for spec in specs()]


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
    esc = lambda s_: s_.replace("|", "\\|").replace("\n", " ")
    lines = ["# Audit of the printed equations", "", f"{len(rows)} rows: {counts}.", "",
             "| eq. | verdict | printed | derived | counterexample | note |",
             "|---|---|---|---|---|---|"]
    lines += [f"| {r.equation} | **{r.verdict}** | `{esc(r.printed)}` | `{esc(r.derived)}` | "
              f"{esc(r.counterexample)} | {esc(r.note)} |" for r in rows]
    return "\n".join(lines) + "\n"


# -- helpers shared by section modules ----------------------------------------------------------
def rhs(name):
    """The right-hand side of a printed part (the part itself if it is no equation)."""
    e = part(name).expr
    return e.rhs if isinstance(e, sp.Equality) else e


def residual(name):
    """lhs - rhs of a printed equation."""
    e = part(name).expr
    return e.lhs - e.rhs


KAPPA_1 = UpTo("kappa dropped (holds for kappa = 1)", both={kappa: 1})
