"""Evidence for the audit of the free-vibration equations (32)-(43) and of the conservative
approximations of Section 5.3, Eqs. (50)-(52), (55)-(57), (60)-(62).

`audit_evidence()` returns one Evidence row per printed part (equation, verdict, derived,
counterexample, note), each from a symbolic check (sympy: the residual of an ODE, dH/dT along
the flow) and a numeric one (exact periods by quadrature, integration, elliptic solutions).
`printed_recipe(p, H)` evaluates the printed recipe (37)-(41) for the period and frequency.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dipteran.free import elliptic
from dipteran.free.printed_recipe import _f, _PrintedPotential, ode_period, printed_recipe

from dipteran.core import printed
from dipteran.free.conservative import DPS, orbit, separatrix_energies, travel_time
from dipteran.integrate.simulate import Event, simulate
from dipteran.core.numeric import evaluate, expression
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria
from dipteran.core.symbols import (H, K, M0, T, alpha, beta, gamma, kappa, omega, theta, theta_3,
                      theta_4, xi, xi0)

K_1 = printed.K_1


@dataclass(frozen=True)
class Evidence:
    """One audit row: the printed part, its verdict (audit.VERDICTS), the derived (corrected)
    form, a numeric counterexample where it does not hold, and how it was checked."""

    equation: str
    verdict: str
    derived: str
    counterexample: str
    note: str


# -- symbolic helpers ------------------------------------------------------------------------------
def _rhs(number: str) -> sp.Expr:
    """kappa d(omega)/dT of the printed approximation `number` without damping and forcing."""
    return sp.expand(printed.part(f"{number}.omega").expr.rhs.subs({M0: 0, xi0: 0, xi: 0}))


def _dHdT(Hexpr, force) -> sp.Expr:
    """dH/dT along theta' = omega, kappa omega' = force."""
    return sp.factor(sp.simplify(sp.diff(Hexpr, theta) * omega
                                 + sp.diff(Hexpr, omega) * force / kappa))


def _residual(theta_T, force) -> sp.Expr:
    """kappa theta''(T) - force(theta(T)) for a closed form theta(T), simplified in exp(T)."""
    r = kappa * sp.diff(theta_T, T, 2) - force.subs(theta, theta_T)
    return sp.factor(sp.simplify(sp.expand_trig(r).rewrite(sp.exp)))


def _residual_tanh(theta_x, force, lam=1) -> sp.Expr:
    """kappa theta'' - force(theta) for theta = theta_x(x), x = tanh(lam T) (so that
    d/dT = lam (1 - x^2) d/dx), simplified as a function of x = tanh(lam T), 0 <= x < 1."""
    d = lambda f: lam * (1 - _X**2) * sp.diff(f, _X)
    r = kappa * d(d(theta_x)) - force.subs(theta, theta_x)
    return sp.factor(sp.simplify(r))


_X = sp.Symbol("x", positive=True)     # tanh of the scaled time


def _equal_at_points(a, b, symbols) -> bool:
    """a == b at a few points (values in (0, 1) and beyond): a check that a displayed form is
    the simplified one, where sympy's simplify stalls on square roots."""
    pts = [(0.13, 0.71, 1.37), (0.52, 1.3, 0.6), (0.91, 0.45, 2.2)]
    return all(abs(complex((a - b).subs(dict(zip(symbols, v))))) < 1e-12 for v in pts)


def _same(a, b) -> bool:
    """a == b as functions of T (sympy, in exp(T))."""
    return sp.simplify(sp.expand_trig(a - b).rewrite(sp.exp)) == 0


def _drift(Hfun, force_fun, kappa_val, y0, t_end=20.0) -> float:
    """max - min of H along a DOP853 integration of theta' = omega, kappa omega' = force."""
    sol = solve_ivp(lambda t, y: (y[1], force_fun(y[0]) / kappa_val), (0, t_end), y0,
                    method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)
    ts = np.linspace(0, t_end, 400)
    th, om = sol.sol(ts)
    h = Hfun(th, om)
    return float(h.max() - h.min())


# -- the rows ----------------------------------------------------------------------------------------
PROTOTYPE = Params(1.0, 1.5)          # region IV, PEN(0) = 1/8 < PEN(pi) = 9/8
SINGLE = Params(2.5, 1.0)             # region II: center 0, saddle pi


@lru_cache(maxsize=1)
def audit_evidence() -> tuple[Evidence, ...]:
    """Every row, in paper order."""
    rows = (_periods() + _elliptic_forms() + _energy_bands() + _duffing() + _pendulum()
            + _soft_duffing())
    order = [pt.name for eq in printed.EQUATIONS.values() for pt in eq.parts]
    return tuple(sorted(rows, key=lambda r: order.index(r.equation)))


def _periods() -> list[Evidence]:
    p = PROTOTYPE
    th0 = 0.5
    E0 = float(evaluate("potential", th0, p))
    orb = orbit(p, th0)
    T_ode = ode_period(p, th0)
    rec = printed_recipe(p, E0)
    pg = Params(1.0, 1.5, 0.3, 2.0)
    og = orbit(pg, 0.4)
    rows = []
    integrand = sp.sqrt(kappa) / sp.sqrt(2 * (H - expression("potential")))
    printed_int = printed.part("32").expr.rhs.function
    ratio = sp.simplify((printed_int / integrand).subs(gamma, 0))
    rows.append(Evidence(
        "32", "disagrees", "T = integral sqrt(kappa) dtheta / sqrt(2 (H - PEN)), PEN with "
        "gamma (1 - cos theta); period = 2 x integral between turning points (3 kinds: "
        "dipteran.period)",
        f"alpha=1, beta=1.5, gamma=0.3, kappa=2, orbit through (0.4, 0): exact period "
        f"{_f(og.period)} (quadrature), half of it {_f(og.period / 2)}; the printed integral "
        f"between its own turning points gives {_f(_printed_half(pg, og.energy))}",
        f"printed/derived integrand at gamma = 0: {ratio} (sympy): sqrt(kappa) missing; at "
        f"gamma != 0 the printed gamma (1 - cos theta) is half the derived 2 gamma (1 - cos "
        f"theta) under the root; the integral theta_0 -> theta is the travel time, a period is "
        f"twice it between the turning points (alpha=1, beta=1.5: 2 x {_f(rec['T'])} = "
        f"{_f(2 * rec['T'])} = exact {_f(orb.period)})"))
    W = float(np.sqrt(next(e.stiffness for e in equilibria(p) if e.label == "theta3")))
    T_small = [orbit(p, np.arccos(0.75) + a).period for a in (2e-3, 1e-3)]
    rich = (4 * T_small[1] - T_small[0]) / 3
    rows.append(Evidence(
        "36", "agrees", "Omega_n = sqrt(K/kappa) (linear limit at a center)", "",
        f"the exact period of small orbits tends to 2 pi/Omega_n: alpha=1, beta=1.5 at theta_3, "
        f"Richardson limit {_f(rich, 13)} vs 2 pi/sqrt(K3) = {_f(2 * np.pi / W, 13)}"))
    half = rec["T"]
    rows.append(Evidence(
        "37", "agrees_up_to", "integral_{theta_ini}^{theta_fin} sqrt(kappa) dtheta/sqrt(2 (H - "
        "PEN)) = T_fin - T_ini (for gamma = 0 as stated)",
        "alpha=1, beta=1.5, gamma=0.3, kappa=2: see (32)",
        f"kappa dropped (holds for kappa = 1), gamma = 0 as stated; numerically alpha=1, "
        f"beta=1.5, gamma=0, kappa=1, H = PEN(0.5) = {_f(E0)}: (37) between the turning points "
        f"(38) = {_f(half, 13)} = half the exact period {_f(orb.period, 13)} (quadrature; "
        f"{_f(T_ode, 13)} by event-located DOP853)"))
    pen_g = lambda x: float(evaluate("potential", x, pg))
    try:
        rec_g = printed_recipe(pg, og.energy)
        miss = max(abs(pen_g(rec_g[k]) - og.energy) for k in ("theta_ini", "theta_fin"))
        ce_g = (f"gamma=0.3 (alpha=1, beta=1.5): |PEN(theta_printed) - H| = {_f(miss, 3)}: "
                f"the printed angles are not turning points for gamma != 0")
    except ValueError as err:
        ce_g = f"gamma=0.3: {err}"
    lo, hi = orb.turning_points
    dev = max(abs(rec["theta_fin"] - lo), abs(rec["theta_ini"] - hi))
    for part in ("38.ini", "38.fin"):
        rows.append(Evidence(
            part, "agrees", "roots of PEN(theta) = H at gamma = 0", "",
            f"numerically alpha=1, beta=1.5, H = PEN(0.5): (38) vs the turning points of "
            f"dipteran.period differ by {_f(dev, 2)}; theta_ini is the larger angle (acos "
            f"decreases), contrary to the ordering 0 < theta_ini < theta_fin of (37); valid "
            f"for gamma = 0 only ({ce_g}); both are real only inside region IV's wells"))
    rows.append(Evidence(
        "39", "definition", "A_f = (theta_max - theta_min)/2", "",
        f"half the peak-to-peak angle (FreeOrbit.amplitude); alpha=1, beta=1.5, H = PEN(0.5): "
        f"(39) with (38) = {_f(rec['A_f'], 13)}, exact {_f(orb.amplitude, 13)}"))
    rows.append(Evidence(
        "40", "disagrees", "T = 2 (T_fin - T_ini): the time between the turning points is half "
        "a period",
        f"alpha=1, beta=1.5, gamma=0, kappa=1, H = PEN(0.5) = {_f(E0)}: T_fin - T_ini = "
        f"{_f(half)} by (37); the period is {_f(orb.period)} (quadrature) = {_f(T_ode)} "
        f"(event-located integration)", "factor 2"))
    rows.append(Evidence(
        "41", "disagrees", "Omega = 2 pi/T = pi/(T_fin - T_ini)",
        f"same point: printed 2 pi/(T_fin - T_ini) = {_f(rec['Omega'])}, the frequency of the "
        f"motion is {_f(orb.frequency)}", "twice the frequency (follows from (40))"))
    return rows


def _printed_half(p: Params, energy: float) -> float:
    """The printed integral (32)/(37) between the printed integrand's own turning points (the
    roots of 2H = (sqrt(D) - 1)^2 + gamma (1 - cos theta)) of the well around theta_3."""
    V = _PrintedPotential(p)
    with mpmath.workdps(DPS):
        E = mpmath.mpf(energy)
        th3 = mpmath.mpf(next(e.theta for e in equilibria(p) if e.label == "theta3"))
        c = mpmath.findroot(V.moment, th3)           # the printed well's bottom
        lo = mpmath.findroot(lambda x: V(x) - E, (mpmath.mpf("1e-6"), c), solver="anderson")
        hi = mpmath.findroot(lambda x: V(x) - E, (c, mpmath.pi - mpmath.mpf("1e-6")),
                             solver="anderson")
        return float(travel_time(V, E, lo, hi, [c]))


def _elliptic_forms() -> list[Evidence]:
    """(33)-(35): the ODE each printed form solves, against the exact forms of (50), (60)."""
    q, p = SINGLE, PROTOTYPE
    rows = []
    # (33) in region II: the printed modulus is >= 1 for every orbit (H >= PEN(0) = H_1)
    th0 = 0.5
    f33 = elliptic.printed_solution("33", q, th0)
    soft = elliptic.soft_duffing(q).solution(th0)
    T_full = orbit(q, th0).period
    rows += [
        Evidence("33.theta", "disagrees",
                 "soft Duffing (60), K = -K(0)/pi^2: theta = A sn(lambda T + u0, m), m = b A^2/"
                 "(2a - b A^2), lambda = sqrt((b A^2/2 - a)/kappa) (dipteran.free.elliptic)",
                 f"alpha=2.5, beta=1 (region II), theta_0 = 0.5 at rest: the printed form starts "
                 f"at theta = 0 (sn(0) = 0), its period is {_f(f33.period)}; exact (60): m = "
                 f"{_f(soft.m)}, lambda = {_f(soft.lam)}, period {_f(soft.period)}; full model "
                 f"{_f(T_full)}",
                 "theta_0 sn(T, k) solves theta'' = -(1 + k^2) theta + 2 k^2 theta^3/theta_0^2 "
                 "(unit time scale): a soft cubic, but (60)/(11) only if k^2 = theta_0^2/(2 pi^2 "
                 "- theta_0^2) and K(0) (1 - theta_0^2/(2 pi^2)) = kappa; checked at high "
                 "precision in tests/test_free_audit.py"),
        Evidence("33.k", "disagrees",
                 "m = A^2/(2 pi^2 - A^2) (parameter of the exact (60) solution, amplitude A)",
                 f"alpha=2.5, beta=1, theta_0 = 0.5: printed k = {_f(f33.k)} (outside the stated "
                 f"(0, 1)); exact m = {_f(soft.m)}",
                 "k = 2H/(1 - |alpha - beta|)^2 = H/PEN(0); in regions II, III the well bottom is "
                 "PEN(0), so k >= 1 for every orbit; in region I the well is at pi and an sn "
                 "about 0 is centred on the saddle")]
    # (34), (35) in region IV: s = H/H_1 (gamma = 0: H measured from the well bottom PEN(theta_3) = 0)
    duff = elliptic.double_well_duffing(p)
    H1 = float(evaluate("PEN1", 0.0, p))
    E_b = duff.a**2 / (4 * duff.b)
    th_dn, w_cn = 0.5, 0.6       # at rest at 0.5 (in-well); (0, 0.6) across the wells of (50)
    f34 = elliptic.printed_solution("34", p, 0.9, 0.1)
    s34 = float(evaluate("hamiltonian", 0.9, p, omega_values=0.1)) / H1
    f35 = elliptic.printed_solution("35", p, th_dn)
    s35 = float(evaluate("potential", th_dn, p)) / H1
    sol_cn = duff.solution(0.0, w_cn)
    sol_dn = duff.solution(th_dn, 0.0)
    rows += [
        Evidence("34.theta", "disagrees",
                 "double-well Duffing (50): across the wells (E > 0) theta = A cn(lambda T + u0, "
                 "m), m = b A^2/(2 (b A^2 - a)), lambda = sqrt((b A^2 - a)/kappa), a = theta_3^2, "
                 "b = 1",
                 f"alpha=1, beta=1.5, (theta_0, omega_0) = (0.9, 0.1): H/H_1 = {_f(s34)} < 1, an "
                 f"in-well orbit (theta > 0 always), but theta_0 cn(T, {_f(f34.k)}) changes sign; "
                 f"period printed {_f(f34.period)}, full model {_f(orbit(p, 0.9, 0.1).period)}",
                 "theta_0 cn(T, k) solves theta'' = (2k^2 - 1) theta - 2 k^2 theta^3/theta_0^2: a "
                 "cubic with unit time scale; (50) only for the modulus and time scale derived"),
        Evidence("34.k", "disagrees",
                 "m = (1 + (E_b/E)^(1/2))/2 in (1/2, 1), E > E_b the energy above the well "
                 "bottom and E_b = theta_3^4/4 the barrier height of (50)",
                 f"printed k = H/H_1 in (0, 1) selects the in-well band, where cn is not the "
                 f"solution; (0, {w_cn}) for (50): exact m = {_f(sol_cn.m)}, lambda = "
                 f"{_f(sol_cn.lam)}", ""),
        Evidence("35.theta", "disagrees",
                 "double-well Duffing (50): in one well (E < 0) theta = A dn(lambda T + u0, m), "
                 "m = 2 - 2a/(b A^2), lambda = A sqrt(b/(2 kappa))",
                 f"alpha=1, beta=1.5, theta_0 = 0.5 at rest (in-well, H/H_1 = {_f(s35)}): printed "
                 f"k = {_f(f35.k)} > 1, theta_0 dn(T, k) = theta_0 cn(k T, 1/k) swings between "
                 f"+-0.5 with period {_f(f35.period)}; full model: 0.5 <= theta <= "
                 f"{_f(orbit(p, 0.5).turning_points[1])}, period {_f(orbit(p, 0.5).period)}; "
                 f"exact (50): m = {_f(sol_dn.m)}, period {_f(sol_dn.period)}",
                 "theta_0 dn(T, k) solves theta'' = (2 - k^2) theta - 2 theta^3/theta_0^2 "
                 "(unit time scale, theta_0 the outer turning point)"),
        Evidence("35.k", "disagrees",
                 "m = 2 r/(1 + r), r = (E/E_b)^(1/2), E < E_b the energy above the well bottom "
                 "of (50)",
                 f"printed k = H_1/H in (0, 1) needs H > H_1, the cross-well band, where dn is "
                 f"not the solution; alpha=1, beta=1.5, theta_0 = 0.5: printed k = {_f(f35.k)}, "
                 f"exact m = {_f(sol_dn.m)} (E_b = {_f(E_b)})", "the inverse of (33), (34)'s k")]
    return rows


def _energy_bands() -> list[Evidence]:
    """(42), (43): the energy bands of the orbit kinds, from the separatrix levels (fig14)."""
    reg1, reg2 = Params(0.3, 0.4), SINGLE
    iv, iv2 = PROTOTYPE, Params(0.6, 0.7)
    e = lambda p, name: float(evaluate(name, 0.0, p))
    H1_1, H2_1 = e(reg1, "PEN1"), e(reg1, "PEN2")
    H1_2, H2_2 = e(reg2, "PEN1"), e(reg2, "PEN2")
    H1_4, H2_4 = e(iv, "PEN1"), e(iv, "PEN2")
    H1_5, H2_5 = e(iv2, "PEN1"), e(iv2, "PEN2")
    band = lambda p: separatrix_energies(p)
    return [
        Evidence("42.AF1", "disagrees",
                 "libration band PEN(center) < H < PEN(saddle): H_1 < H < H_2 (regions II, III, "
                 "center 0) or H_2 < H < H_1 (region I, center pi)",
                 f"alpha=0.3, beta=0.4 (region I): the printed 0 < H < H_2 = {_f(H2_1)} holds no "
                 f"orbit (H_2 is the well bottom); the librations fill ({_f(H2_1)}, {_f(H1_1)}); "
                 f"alpha=2.5, beta=1 (II): none below H_1 = {_f(H1_2)}",
                 f"from the separatrix levels (dipteran.free.conservative) and the backbones of "
                 f"fig14(a); gamma = 0 (H_2 of (42) is PEN(pi) only there)"),
        Evidence("42.AF2", "disagrees", "rotation band H > max(H_1, H_2)",
                 f"alpha=0.3, beta=0.4 (region I): orbits with H_2 = {_f(H2_1)} < H < H_1 = "
                 f"{_f(H1_1)} are librations, not rotations",
                 f"agrees in regions II, III (H_2 > H_1: rotation above {_f(H2_2)} for alpha=2.5, "
                 f"beta=1); fig14(a)"),
        Evidence("43.AF3", "disagrees", "in-well band 0 < H < min(H_1, H_2) (gamma = 0)",
                 f"alpha=1, beta=1.5: in-well only up to H_1 = {_f(H1_4)}, not H_2 = {_f(H2_4)} "
                 f"(the text's H < H_1 is right here); alpha=0.6, beta=0.7: up to H_2 = "
                 f"{_f(H2_5)} < H_1 = {_f(H1_5)}",
                 f"separatrix levels {band(iv)} and {band(iv2)}; fig14(b)"),
        Evidence("43.AF4", "disagrees",
                 "cross-well band min(H_1, H_2) < H < max(H_1, H_2)",
                 f"alpha=0.6, beta=0.7 (H_2 = {_f(H2_5)} < H_1 = {_f(H1_5)}): the printed "
                 f"H_1 < H < H_2 is empty; the cross-well orbits (over the saddle at pi) fill "
                 f"({_f(H2_5)}, {_f(H1_5)})",
                 "agrees when H_1 < H_2, i.e. max(alpha, beta) > 1 (gamma = 0); fig14(b)"),
        Evidence("43.AF5", "disagrees", "rotation band H > max(H_1, H_2)",
                 f"alpha=0.6, beta=0.7: orbits with {_f(H2_5)} < H < {_f(H1_5)} are cross-well, "
                 f"not rotations",
                 "agrees when H_1 < H_2 (max(alpha, beta) > 1); fig14(b)")]


def _duffing() -> list[Evidence]:
    p = PROTOTYPE
    force = _rhs("50")
    th3 = next(e for e in equilibria(p) if e.label == "theta3")
    K3, K0 = th3.stiffness, next(e.stiffness for e in equilibria(p) if e.label == "theta1")
    sym = force.subs(theta_4, -theta_3)
    H3 = printed.part("51").expr.rhs
    dH = _dHdT(H3.subs(theta_4, -theta_3), sym)
    dH_gen = _dHdT(H3, force)
    kap = 2.0
    F3 = sp.lambdify(theta, sym.subs(theta_3, th3.theta), "numpy")
    H3f = sp.lambdify((theta, omega), H3.subs(theta_4, -theta_3).subs(theta_3, th3.theta), "numpy")
    drift = _drift(H3f, F3, kap, (0.3, 0.4))
    hom = printed.part("52.theta").expr.rhs
    if not _same(hom, sp.sqrt(2) * theta_3 * sp.sqrt(1 - sp.tanh(T) ** 2)):
        raise AssertionError(f"(52) is not sqrt(2) theta_3 sech(T): {hom}")
    res = _residual_tanh(sp.sqrt(2) * theta_3 * sp.sqrt(1 - _X**2), sym)
    shown = sp.sqrt(2) * theta_3 * (kappa - theta_3**2) * sp.sech(T) * (1 - 2 * sp.sech(T) ** 2)
    if not _equal_at_points(res, shown.subs(sp.sech(T), sp.sqrt(1 - _X**2)), (_X, theta_3, kappa)):
        raise AssertionError(f"residual of (52) is {res}, not {shown}")
    lam = theta_3 / sp.sqrt(kappa)
    res_c = _residual_tanh(sp.sqrt(2) * theta_3 * sp.sqrt(1 - _X**2), sym, lam)
    val = float(shown.subs({theta_3: th3.theta, kappa: 1, T: 1}))
    return [
        Evidence("50.theta", "agrees", "theta' = omega", "", "definition of omega"),
        Evidence("50.omega", "definition",
                 "kappa omega' = -theta (theta^2 - theta_3^2) (xi_0 = M0 = 0), an approximation",
                 "", f"a model choice ('topologically equal'), not derived from (10): it keeps "
                     f"the equilibria 0, +-theta_3 (theta_4 = -theta_3 by symmetry) and their "
                     f"kinds; its stiffness is 2 theta_3^2 at the wells and -theta_3^2 at 0 "
                     f"(alpha=1, beta=1.5: {_f(2 * th3.theta**2, 4)} and "
                     f"{_f(-th3.theta**2, 4)}) where (11) has K_3 = {_f(K3, 4)} and K(0) = "
                     f"{_f(K0, 4)}; damping and forcing: the chaos work"),
        Evidence("51", "agrees_up_to",
                 "H_3 = kappa omega^2/2 + (theta - theta_3)^2 (theta - theta_4)^2/4",
                 f"kappa = {kap}, theta_3 = {_f(th3.theta, 6)} (alpha=1, beta=1.5), from (0.3, "
                 f"0.4): the printed H_3 drifts by {_f(drift, 3)} along (50) (DOP853)",
                 f"kappa = 1 (and theta_4 = -theta_3, which holds): dH_3/dT along (50) = {dH} "
                 f"(sympy); for general theta_4: {sp.factor(dH_gen)}"),
        Evidence("52.theta", "agrees_up_to",
                 f"theta_hom = sqrt(2) theta_3 sech(theta_3 T/sqrt(kappa)) (residual in (50): "
                 f"{res_c})",
                 f"theta_3 = {_f(th3.theta, 6)}, kappa = 1, T = 1: residual kappa theta'' + theta "
                 f"(theta^2 - theta_3^2) = {_f(val, 4)}",
                 f"holds only for theta_3^2 = kappa (theta_3 = 1 at kappa = 1): the residual in "
                 f"(50) is {shown} (sympy)"),
        Evidence("52.omega", "agrees_up_to",
                 "omega_hom = -sqrt(2) theta_3^2/sqrt(kappa) sech(theta_3 T/sqrt(kappa)) "
                 "tanh(theta_3 T/sqrt(kappa))",
                 f"theta_3 = {_f(th3.theta, 6)}, kappa = 1, T = 1: printed "
                 f"{_f(float((-sp.sqrt(2) * th3.theta * sp.sech(1) * sp.tanh(1)).evalf()), 6)}, "
                 f"derived {_f(float((-sp.sqrt(2) * th3.theta**2 * sp.sech(th3.theta) * sp.tanh(th3.theta)).evalf()), 6)}",
                 "the T-derivative of the printed theta_hom (consistent with it); the orbit of "
                 "(50) only for theta_3^2 = kappa")]


def _pendulum() -> list[Evidence]:
    q = SINGLE
    force = _rhs("55")
    pend = elliptic.pendulum(q)
    Kpi = next(e.stiffness for e in equilibria(q) if e.label == "theta2")
    H4 = printed.part("56").expr.rhs
    dH = _dHdT(H4, force)
    F = sp.lambdify(theta, force.subs(K_1, pend.K1), "numpy")
    H4f = sp.lambdify((theta, omega), H4, "numpy")
    drift = _drift(H4f, F, q.kappa, (1.0, 0.0))
    het = printed.part("57.theta.plus").expr.rhs
    res = _residual(het, force)
    shown = 2 * (K_1 - kappa) * sp.tanh(T) * sp.sech(T)
    if not _same(res, shown):
        raise AssertionError(f"residual of (57) is {res}, not {shown}")
    lam = sp.sqrt(K_1 / kappa)
    res_c = _residual(2 * sp.atan(sp.sinh(lam * T)), force)
    val = float(res.subs({K_1: pend.K1, kappa: q.kappa, T: 1}))
    return [
        Evidence("55.theta", "agrees", "theta' = omega", "", "definition of omega"),
        Evidence("55.omega", "definition",
                 "kappa omega' = -K_1 sin(theta - theta_c), K_1 = K(theta_c) > 0 at the center "
                 "theta_c (an approximation)",
                 "", f"a model choice: keeps the center 0 and the saddles +-pi of regions II, III "
                     f"with the linear stiffness K(0) (alpha=2.5, beta=1: K_1 = {_f(pend.K1, 6)}); "
                     f"its saddle stiffness -K_1 differs from K(pi) = {_f(Kpi, 6)}"),
        Evidence("55.K1", "agrees", "K_1 = K(theta_1), theta_1 = 0 (Eq. 17)", "",
                 "with theta_1 = 0 of Eq. (17) the pendulum's center is the model's center (II, "
                 "III)"),
        Evidence("55.theta1", "disagrees", "theta_1 = 0 (Eq. 17: theta_1 = 2 n pi)",
                 f"alpha=2.5, beta=1: K(pi) = {_f(Kpi, 6)} < 0 makes -K_1 sin(theta) a pendulum "
                 f"with its center at pi, where (11) has a saddle",
                 "the printed theta_1 = pi contradicts (17) and (56), whose center is at 0"),
        Evidence("56", "agrees_up_to", "H_4 = kappa omega^2/2 + K_1 (1 - cos theta)",
                 f"alpha=2.5, beta=1 (K_1 = {_f(pend.K1, 6)}, kappa = 1), from (1, 0): the printed "
                 f"H_4 drifts by {_f(drift, 3)} along (55)",
                 f"K_1 = kappa: dH_4/dT along (55) = {dH} (sympy)"),
        Evidence("57.theta.plus", "agrees_up_to",
                 f"theta_het1 = +-2 arctan(sinh(sqrt(K_1/kappa) T)) (residual in (55): {res_c})",
                 f"K_1 = {_f(pend.K1, 6)}, kappa = 1, T = 1: residual {_f(val, 4)}",
                 f"K_1 = kappa; residual of the printed form in (55): {shown} (sympy); a "
                 f"heteroclinic orbit (the text says homoclinic)"),
        Evidence("57.theta.minus", "agrees_up_to",
                 "theta_het1 = -2 arctan(sinh(sqrt(K_1/kappa) T))", "see 57.theta.plus",
                 "the mirror image of 57.theta.plus; K_1 = kappa"),
        Evidence("57.omega.plus", "agrees_up_to",
                 "omega_het1 = 2 sqrt(K_1/kappa) sech(sqrt(K_1/kappa) T)", "see 57.theta.plus",
                 "the T-derivative of 57.theta.plus; K_1 = kappa"),
        Evidence("57.omega.minus", "agrees_up_to",
                 "omega_het1 = -2 sqrt(K_1/kappa) sech(sqrt(K_1/kappa) T)", "see 57.theta.plus",
                 "the T-derivative of 57.theta.minus; K_1 = kappa")]


def _soft_duffing() -> list[Evidence]:
    q = SINGLE
    force = _rhs("60")
    soft = elliptic.soft_duffing(q)
    K_val = soft.b                                   # (60)'s K = -K(0)/pi^2
    H5 = printed.part("61").expr.rhs
    dH = _dHdT(H5, force)
    F = sp.lambdify(theta, force.subs(K, K_val), "numpy")
    H5f = sp.lambdify((theta, omega), H5, "numpy")
    drift = _drift(H5f, F, q.kappa, (1.0, 0.0))
    het = printed.part("62.theta.plus").expr.rhs
    if not _same(het, 2 * sp.tanh(T)):
        raise AssertionError(f"(62) is not 2 tanh(T): {het}")
    res = sp.collect(sp.expand(_residual_tanh(2 * _X, force)), _X)
    need = sp.solve(sp.Poly(res, _X).coeffs(), K, dict=True)
    lam = sp.pi * sp.sqrt(-K / (2 * kappa))
    res_c = _residual_tanh(sp.pi * _X, force, lam)
    val = float(res.subs({K: -1, kappa: 1, _X: sp.tanh(sp.Rational(1, 2))}))
    coeff = {n: sp.factor(res.coeff(_X, n)) for n in (1, 3)}
    return [
        Evidence("60.theta", "agrees", "theta' = omega", "", "definition of omega"),
        Evidence("60.omega", "definition",
                 "kappa omega' = -K theta (theta^2 - pi^2), K = -K(0)/pi^2 < 0 (an "
                 "approximation)",
                 "", f"a model choice; only K < 0 gives the single soft well (center 0, saddles "
                     f"+-pi; alpha=2.5, beta=1: K = {_f(K_val, 6)}); K > 0 would make 0 a saddle "
                     f"and +-pi centers. The paper leaves K unspecified"),
        Evidence("61", "agrees_up_to", "H_5 = kappa omega^2/2 + K (theta^2 - pi^2)^2/4",
                 f"alpha=2.5, beta=1 (K = {_f(K_val, 6)}, kappa = 1), from (1, 0): the printed "
                 f"H_5 drifts by {_f(drift, 3)} along (60)",
                 f"K = -kappa (the sign: the printed -1/4 needs K < 0): dH_5/dT along (60) = "
                 f"{dH} (sympy)"),
        Evidence("62.theta.plus", "disagrees",
                 f"theta_het2 = +-pi tanh(pi T sqrt(-K/(2 kappa))) (residual in (60): {res_c})",
                 f"K = -1, kappa = 1 (where (61) holds), T = 1/2: residual {_f(val, 4)}; the "
                 f"orbit must end at the saddles +-pi, 2 tanh T ends at +-2",
                 f"no K makes it a solution: with x = tanh T the residual kappa theta'' + K theta "
                 f"(theta^2 - pi^2) is ({coeff[1]}) x + ({coeff[3]}) x^3 (sympy), zero only if "
                 f"K = -2 kappa/pi^2 and K = -kappa/2 at once (sympy.solve: {need or 'no K'})"),
        Evidence("62.theta.minus", "disagrees", "theta_het2 = -pi tanh(pi T sqrt(-K/(2 kappa)))",
                 "see 62.theta.plus", "the mirror image of 62.theta.plus"),
        Evidence("62.omega.plus", "disagrees",
                 "omega_het2 = pi^2 sqrt(-K/(2 kappa)) sech^2(pi T sqrt(-K/(2 kappa)))",
                 "see 62.theta.plus", "the T-derivative of the printed theta_het2 (consistent "
                                      "with it), not of the orbit"),
        Evidence("62.omega.minus", "disagrees",
                 "omega_het2 = -pi^2 sqrt(-K/(2 kappa)) sech^2(pi T sqrt(-K/(2 kappa)))",
                 "see 62.theta.plus", "the mirror image of 62.omega.plus")]
