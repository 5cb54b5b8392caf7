"""The audit engine decides every verdict from evidence.

Oracles: mutation (a printed form with one factor, sign or exponent changed must leave
"agrees"; the derived form put in the printed one's place must give "agrees"), the definition
of each threshold (values just inside / outside), and a source scan for verdict literals.
The fast route (sympy simplification off, few random points) keeps this under a minute; the
verdicts it gives are compared with the full route, the session rebuild's audit table, in
test_fast_route_gives_the_verdicts_of_the_full_route."""
import ast
from dataclasses import replace
from functools import lru_cache
from pathlib import Path

import pandas as pd
import pytest
import sympy as sp

from dipteran.audit import engine as E
from dipteran.core import printed
from dipteran.core.symbols import T, kappa, theta_3

FAST = E.Settings(points=12, dps=20, symbolic=False)
LIB = Path(__file__).resolve().parents[2] / "workflow" / "dipteran"


@lru_cache(maxsize=1)
def specs():
    return {s.equation: s for s in E.specs()}


@lru_cache(maxsize=1)
def verdicts():
    return {name: E.decide(s, FAST).verdict for name, s in specs().items()}


def audited(*wanted):
    return [n for n, v in verdicts().items() if v in wanted]


# -- mutations of a printed form ---------------------------------------------------------------
def _first_power(e):
    for sub in sp.preorder_traversal(e):
        if isinstance(sub, sp.Pow) and sub.exp.is_number:
            return sub
    return None


def mutations(expr):
    """One changed factor, one changed sign, one changed exponent (of the first term); a
    printed 0 becomes 1 (the only change a zero allows)."""
    expr = sp.sympify(expr)
    if expr == 0:
        return {"constant": sp.Integer(1)}
    head, rest = (expr.args[0], expr.args[1:]) if isinstance(expr, sp.Add) else (expr, ())
    factor = sp.Add(sp.Rational(3, 2) * head, *rest)
    sign = sp.Add(-head, *rest)
    pw = _first_power(expr)
    exponent = expr.xreplace({pw: pw.base ** (pw.exp + 1)}) if pw is not None else expr**2
    return {"factor": factor, "sign": sign, "exponent": exponent}


def numeric_mutations(value):
    vals = value if isinstance(value, (tuple, list)) else (value,)
    bump = lambda f: tuple(f(float(v)) if v != 0 else 1.0 for v in vals)
    return {"factor": bump(lambda v: 1.5 * v), "sign": bump(lambda v: -v),
            "exponent": bump(lambda v: v**2 if abs(abs(v) - 1) > 0.1 else 3 * v)}


def test_mutations_catch_a_factor_a_sign_and_an_exponent():
    x, y = sp.symbols("x y")
    m = mutations(2 * x**2 + y)          # sympy orders the terms y, 2 x^2
    assert m == {"factor": 2 * x**2 + sp.Rational(3, 2) * y, "sign": 2 * x**2 - y,
                 "exponent": 2 * x**3 + y}


@pytest.mark.parametrize("name", audited(E.AGREES, E.AGREES_UP_TO))
def test_a_mutated_printed_form_no_longer_agrees(name):
    """Every check of every agreeing row, its printed side mutated, decides "disagrees" for
    at least one mutation (each check alone, so a Numeric check cannot mask a Symbolic one)."""
    for ev in specs()[name].checks:
        if isinstance(ev, E.Symbolic):
            options = {k: replace(ev, printed=v) for k, v in mutations(ev.printed).items()}
        else:
            options = {k: replace(ev, printed=v) for k, v in
                       numeric_mutations(ev.printed).items()}
        got = {k: E.decide_check(m, FAST).verdict for k, m in options.items()}
        assert E.DISAGREES in got.values(), f"{name}: no mutation of {ev.printed} flips: {got}"


@pytest.mark.parametrize("name", audited(E.DISAGREES))
def test_the_derived_form_in_place_of_the_printed_one_agrees(name):
    checks = []
    for ev in specs()[name].checks:
        if isinstance(ev, E.Symbolic):
            if ev.via is not None and ev.corrected is None:
                pytest.fail(f"{name}: a Symbolic check with via needs `corrected`")
            checks.append(replace(ev, printed=ev.derived if ev.corrected is None
                                  else ev.corrected))
        else:
            checks.append(replace(ev, printed=ev.derived))
    row = E.decide(replace(specs()[name], checks=tuple(checks)), FAST)
    assert row.verdict == E.AGREES, (name, row.note, row.counterexample)


# -- the thresholds and the up-to check --------------------------------------------------------
@pytest.mark.parametrize("route", sorted(E.TOLERANCES))
def test_a_numeric_check_agrees_exactly_within_its_named_tolerance(route):
    tol = E.TOLERANCES[route]
    ok = E.Numeric(1.0 + tol / 2, 1.0, route, "test")
    bad = E.Numeric(1.0 + 2 * tol, 1.0, route, "test")
    assert E.decide_check(ok, FAST).verdict == E.AGREES
    assert E.decide_check(bad, FAST).verdict == E.DISAGREES
    with pytest.raises(ValueError, match="tol"):
        E.Numeric(1.0, 1.0, "nonsense", "test")


def test_an_up_to_whose_difference_does_not_vanish_is_refused():
    """The engine verifies the named change: a wrong label cannot buy "agrees_up_to"."""
    ev = E.Symbolic(2 * sp.sin(T), sp.sin(kappa * T), up_to=(E.KAPPA_1,))
    assert E.decide_check(ev, FAST).verdict == E.DISAGREES
    ok = E.Symbolic(sp.sin(T), sp.sin(kappa * T), up_to=(E.KAPPA_1,))
    assert E.decide_check(ok, FAST).verdict == E.AGREES_UP_TO


def test_52_disagrees_because_its_time_scale_is_missing():
    """(52) solves (50) only where theta_3^2 = kappa: under kappa = 1 (the normalisation of
    (51)) the residual stays; under the named relation theta_3^2 = kappa it would vanish,
    which the engine confirms, so the verdict rests on the choice of change, stated in the
    row."""
    row = E.decide(specs()["52.theta"], FAST)
    assert row.verdict == E.DISAGREES
    ev = specs()["52.theta"].checks[0]
    relation = E.UpTo("theta_3^2 = kappa", both={kappa: theta_3**2})
    assert E.decide_check(replace(ev, up_to=(relation,)), FAST).verdict == E.AGREES_UP_TO


def test_contradictory_evidence_stops_the_audit():
    spec = E.Audited("12", (E.Numeric(1.0, 1.0, "exact", "a"), E.Numeric(2.0, 1.0, "exact", "b")))
    with pytest.raises(AssertionError, match="contradictory"):
        E.decide(spec, FAST)


def test_every_printed_part_has_exactly_one_row_from_the_sections():
    names = [p.name for e in printed.EQUATIONS.values() for p in e.parts]
    assert sorted(specs()) == sorted(names)
    pending = {n for n, s in specs().items() if isinstance(s, E.Pending)}
    assert pending <= {p.name for e in ("53", "54", "58", "59", "63", "64")   # chaos only
                       for p in printed.EQUATIONS[e].parts}


def test_the_derived_column_is_rendered_from_sympy_not_typed():
    with pytest.raises(TypeError, match="sympy"):
        E.decide(E.Definition("12", "typed text"), FAST)


# -- no verdict literal outside the engine ----------------------------------------------------
DECIDED = {E.AGREES, E.AGREES_UP_TO, E.DISAGREES}
#: modules that read verdicts for display and never set one
READERS = {"pipeline/report.py"}


def verdict_literals(source: str, banned) -> list[int]:
    """Line numbers of string constants equal to a banned verdict."""
    return [node.lineno for node in ast.walk(ast.parse(source))
            if isinstance(node, ast.Constant) and node.value in banned]


def test_the_literal_scan_finds_a_verdict_passed_as_a_string():
    assert verdict_literals('Row("12", "agrees", "", "", "", "")', DECIDED) == [1]
    assert verdict_literals('note = "it agrees with (12)"', DECIDED) == []


def test_no_verdict_literal_outside_the_engine():
    """A verdict is the engine's: audit section modules spell no verdict or row kind, the rest
    of the library no decided verdict (core/printed.py's equation kind "definition" is a kind of
    printed equation, not a row)."""
    found = {}
    for path in sorted(LIB.rglob("*.py")):
        rel = path.relative_to(LIB).as_posix()
        if rel == "audit/engine.py" or rel in READERS:
            continue
        banned = set(E.VERDICTS) if rel.startswith("audit/") else DECIDED
        lines = verdict_literals(path.read_text(), banned)
        if lines:
            found[rel] = lines
    assert not found, f"verdict literals outside dipteran/audit/engine.py: {found}"


def test_fast_route_gives_the_verdicts_of_the_full_route(rebuild):
    """The full route is the rebuild's audit (config `audit:`: sympy first, then 200 points
    at 30 digits), read from its table rather than computed a second time."""
    table = pd.read_csv(rebuild / "results" / "tables" / "equation_audit.csv", dtype=str)
    full = dict(zip(table["equation"], table["verdict"]))
    assert len(full) == len(table) and full == verdicts()
