"""Audit evidence of the free vibration, Eqs. (32)-(43), and of the conservative
approximations of Section 5.3, Eqs. (50)-(52), (55)-(57), (60)-(62).

The primary check of each row is symbolic where the printed part is an expression (the
integrand, a first integral through dH/dT along the printed flow, a closed-form orbit through
its residual in the printed ODE); the rest are values of one quantity from the printed form and
from the derivation: exact periods by quadrature (dipteran.free.conservative), the printed
recipe (37)-(41) (dipteran.free.printed_recipe), exact elliptic solutions (dipteran.free.elliptic).
"""
from __future__ import annotations

from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dipteran.audit.engine import (KAPPA_1, Audited, Definition, Numeric, Symbolic, UpTo, at,
                                   fmt, rhs)
from dipteran.core import model, printed
from dipteran.core.numeric import evaluate
from dipteran.core.params import Params
from dipteran.core.symbols import (H, K, M0, T, alpha, beta, gamma, kappa, omega, theta,
                                   theta_3, theta_4, xi, xi0)
from dipteran.free import elliptic
from dipteran.free.conservative import DPS, orbit, separatrix_energies, travel_time
from dipteran.free.printed_recipe import _PrintedPotential, ode_period, printed_recipe
from dipteran.statics.landscape import equilibria

K_1 = printed.K_1
PROTOTYPE = Params(1.0, 1.5)          # region IV, PEN(0) = 1/8 < PEN(pi) = 9/8
SINGLE = Params(2.5, 1.0)             # region II: center 0, saddle pi
#: random points closer than this to a turning point (H = PEN) are skipped
EDGE = 1e-3


# -- symbolic helpers ------------------------------------------------------------------------------
def _force(number: str) -> sp.Expr:
    """kappa d(omega)/dT of the printed approximation `number` without damping and forcing."""
    return sp.expand(printed.part(f"{number}.omega").expr.rhs.subs({M0: 0, xi0: 0, xi: 0}))


def dHdT(force):
    """H -> dH/dT along theta' = omega, kappa omega' = force (a first integral gives 0)."""
    return lambda Hexpr: (sp.diff(Hexpr, theta) * omega + sp.diff(Hexpr, omega) * force / kappa)


def residual_in(force):
    """theta(T) -> kappa theta'' - force(theta(T)) (a solution gives 0)."""
    return lambda th: kappa * sp.diff(th, T, 2) - force.subs(theta, th)


def _solves(orbit_expr, force, **subs) -> None:
    """Refuse a derived closed-form orbit that does not solve its ODE (symbolic)."""
    r = residual_in(force)(orbit_expr).subs(subs)
    if sp.simplify(sp.expand_trig(r).rewrite(sp.exp)) != 0:
        raise AssertionError(f"derived orbit {orbit_expr} leaves the residual {r}")


def _drift(Hexpr, force, values, y0, t_end=20.0) -> float:
    """max - min of H along a DOP853 integration of theta' = omega, kappa omega' = force."""
    F = sp.lambdify(theta, force.subs(values), "numpy")
    Hf = sp.lambdify((theta, omega), Hexpr.subs(values), "numpy")
    kap = float(values[kappa])
    sol = solve_ivp(lambda t, y: (y[1], F(y[0]) / kap), (0, t_end), y0, method="DOP853",
                    rtol=1e-12, atol=1e-14, dense_output=True)
    th, om = sol.sol(np.linspace(0, t_end, 400))
    return float(np.ptp(Hf(th, om)))


@lru_cache(maxsize=1)
def _pen_mp():
    return sp.lambdify((theta, alpha, beta, gamma), model.derived()["potential"], "mpmath")


def _below(p) -> bool:
    """Points where H > PEN(theta) (the integrand of (32) is real): PEN from model.derived()."""
    return p[H] > _pen_mp()(p[theta], p[alpha], p[beta], p.get(gamma, 0)) + EDGE


def evidence() -> list:
    return list(_evidence())


@lru_cache(maxsize=1)
def _evidence() -> tuple:
    return tuple(_periods() + _levels() + _elliptic_forms() + _energy_bands() + _duffing()
                 + _pendulum() + _soft_duffing())


# -- (32), (36)-(41) ------------------------------------------------------------------------------
def _periods() -> list:
    dv = model.derived()
    p = PROTOTYPE
    th0 = 0.5
    E0 = float(evaluate("potential", th0, p))
    orb = orbit(p, th0)
    T_ode = ode_period(p, th0)
    rec = printed_recipe(p, E0)
    pg = Params(1.0, 1.5, 0.3, 2.0)
    og = orbit(pg, 0.4)
    dTdth = sp.sqrt(kappa) / sp.sqrt(2 * H - 2 * dv["potential"])
    printed_int = printed.part("32").expr.rhs.function
    ratio = sp.simplify((printed_int / dTdth).subs(gamma, 0))
    rows = [Audited("32", (
        Symbolic(printed_int, dTdth, constraint=_below, up_to=(KAPPA_1,)),
        Numeric(_printed_half(pg, og.energy), og.period / 2, "quadrature",
                f"{at(pg, 'gamma', 'kappa')}, orbit through (0.4, 0): half period "
                "from the printed integral between its own turning points / by quadrature")),
        f"dT/dtheta = sqrt(kappa/(2(H - PEN))); printed/derived integrand at gamma = 0: "
        f"{ratio} (sqrt(kappa) missing); the printed gamma (1 - cos theta) is half the derived "
        f"2 gamma (1 - cos theta) under the root; the integral theta_0 -> theta is the travel "
        f"time, a period is twice the integral between the turning points (3 kinds: "
        f"dipteran.period)")]
    th3 = next(e for e in equilibria(p) if e.label == "theta3")
    T_small = [orbit(p, th3.theta + a).period for a in (2e-3, 1e-3)]
    rich = (4 * T_small[1] - T_small[0]) / 3
    up_ev = [e for e in dv["eigenvalues"] if not sp.sympify(e).could_extract_minus_sign()][0]
    printed_36 = rhs("36")
    rows.append(Audited("36", (
        Symbolic(printed_36, sp.sqrt(-up_ev**2), constraint=lambda q: q[K] > EDGE),
        Numeric(2 * np.pi / float(printed_36.subs({K: th3.stiffness, kappa: p.kappa})), rich,
                "quadrature", f"{at(PROTOTYPE)} at theta_3: 2 pi/Omega_n (printed) / the "
                "Richardson limit of exact small-orbit periods")),
        "linear frequency = |eigenvalue| at a center", sp.sqrt(-up_ev**2)))
    gamma0 = UpTo("kappa dropped (holds for kappa = 1); gamma = 0 as stated",
                  printed={gamma: 0}, derived={kappa: 1, gamma: 0})
    rows.append(Audited("37", (
        Symbolic(printed.part("37").expr.rhs.function, dTdth, constraint=_below,
                 up_to=(gamma0,)),
        Numeric(rec["T"], orb.period / 2, "quadrature",
                f"{at(p, 'gamma', 'kappa')}, H = PEN(0.5) = {fmt(E0)}: (37) between "
                f"the turning points (38) / half the exact period", up_to=gamma0)),
        f"the text states gamma = 0; the event-located DOP853 period there is {fmt(T_ode, 13)}"))
    rows += _turning_points(dv, p, orb, rec, pg, og)
    rows.append(Definition("39", None, f"half the peak-to-peak angle (FreeOrbit.amplitude); "
                                       f"{at(PROTOTYPE)}, H = PEN(0.5): (39) with (38) = "
                                       f"{fmt(rec['A_f'], 13)}, exact {fmt(orb.amplitude, 13)}"))
    where = f"{at(p, 'gamma', 'kappa')}, H = PEN(0.5) = {fmt(E0)}"
    rows.append(Audited("40", (
        Numeric(rec["T"], orb.period, "quadrature",
                f"{where}: T_fin - T_ini by (37), (38) / the period by quadrature"),
        Numeric(rec["T"], T_ode, "integration", f"{where}: T_fin - T_ini by (37), (38) / the "
                                                f"period by event-located integration")),
        "T = 2 (T_fin - T_ini): the time between the turning points is half a period",
        sp.Eq(sp.Symbol("T"), 2 * (printed.T_fin - printed.T_ini))))
    rows.append(Audited("41", (
        Numeric(rec["Omega"], orb.frequency, "quadrature",
                f"{where}: 2 pi/(T_fin - T_ini) by (37), (38) / the frequency of the motion"),),
        "Omega = 2 pi/T = pi/(T_fin - T_ini); follows from (40)",
        sp.Eq(printed.Omega_bare, sp.pi / (printed.T_fin - printed.T_ini))))
    return rows


def _turning_points(dv, p, orb, rec, pg, og) -> list:
    """(38): the roots of PEN(theta) = H at gamma = 0, solved for cos(theta) by sympy: the
    outer turning point (larger angle, smaller cosine) and the inner one."""
    x = sp.Symbol("x", real=True)
    pen0 = dv["potential"].subs(gamma, 0).subs(sp.cos(theta), x)
    roots = sp.solve(sp.Eq(pen0, H), x)
    ref = {alpha: 1, beta: sp.Rational(3, 2), H: sp.Rational(1, 20)}
    outer, inner = sorted(roots, key=lambda r: float(r.subs(ref)))
    lo, hi = orb.turning_points
    try:
        rec_g = printed_recipe(pg, og.energy)
        pen_g = lambda v: float(evaluate("potential", v, pg))
        miss = max(abs(pen_g(rec_g[k]) - og.energy) for k in ("theta_ini", "theta_fin"))
        gamma_note = (f"{at(pg, 'gamma', 'kappa')}: |PEN(theta_printed) - H| = "
                      f"{fmt(miss, 3)}: the printed angles are turning points for gamma = 0 "
                      f"only")
    except ValueError as err:
        gamma_note = f"gamma=0.3: {err}"
    rows = []
    for name, root, angle, exact in (("38.ini", outer, "theta_ini", hi),
                                     ("38.fin", inner, "theta_fin", lo)):
        rows.append(Audited(name, (
            Symbolic(sp.cos(rhs(name)), root, constraint=lambda q: q[H] < 0.5),
            Numeric(rec[angle], exact, "quadrature",
                    f"{at(p, 'gamma')}, H = PEN(0.5): (38) / the turning point of "
                    "dipteran.period")),
            f"cos of a turning point of PEN(theta) = H at gamma = 0, solved by sympy; "
            f"theta_ini is the larger angle (acos decreases), contrary to (37)'s 0 < theta_ini "
            f"< theta_fin; {gamma_note}; both are real only inside region IV's wells"))
    return rows


def _levels() -> list:
    dv = model.derived()
    return [Audited("38.H1", (Symbolic(rhs("38.H1"), dv["PEN1"]),), "H1 = PEN(0)"),
            Audited("42.H2", (Symbolic(rhs("42.H2"), dv["PEN2"], holds_when=UpTo(
                "gamma = 0", {gamma: 0}, {gamma: 0})),), "H2 = PEN(pi)"),
            Audited("43.H1", (Symbolic(rhs("43.H1"), dv["PEN1"]),), "H1 = PEN(0)")]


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


# -- (33)-(35) ------------------------------------------------------------------------------
_A, _lam, _u0, _m = sp.symbols("A lambda u_0 m")


def _elliptic_forms() -> list:
    """(33)-(35): the printed forms' periods and moduli against the full model (quadrature)
    and the exact solutions of the approximations (50), (60) (dipteran.free.elliptic)."""
    q, p = SINGLE, PROTOTYPE
    th0 = 0.5
    f33 = elliptic.printed_solution("33", q, th0)
    soft = elliptic.soft_duffing(q).solution(th0)
    duff = elliptic.double_well_duffing(p)
    E_b = duff.a**2 / (4 * duff.b)
    H1 = float(evaluate("PEN1", 0.0, p))
    w_cn = 0.6                   # (0, 0.6): across the wells of (50)
    f34 = elliptic.printed_solution("34", p, 0.9, 0.1)
    f34_cross = elliptic.printed_solution("34", p, 0.0, w_cn)
    f35 = elliptic.printed_solution("35", p, th0)
    sol_cn, sol_dn = duff.solution(0.0, w_cn), duff.solution(th0, 0.0)
    s34 = float(evaluate("hamiltonian", 0.9, p, omega_values=0.1)) / H1
    sn, cn, dn = printed.sn, printed.cn, printed.dn
    lam_form = lambda f: sp.Eq(theta, _A * f(_lam * T + _u0, _m))
    return [
        Audited("33.theta", (Numeric(f33.period, orbit(q, th0).period, "quadrature",
                                     f"{at(SINGLE)} (region II), theta_0 = 0.5 at rest: "
                                     "period of the printed form / of the full model"),),
                f"the printed form starts at theta = 0 (sn(0) = 0); exact (60): A sn(lambda T + "
                f"u0, m), m = b A^2/(2a - b A^2), lambda = sqrt((b A^2/2 - a)/kappa): m = "
                f"{fmt(soft.m)}, period {fmt(soft.period)}; theta_0 sn(T, k) solves theta'' = "
                f"-(1 + k^2) theta + 2 k^2 theta^3/theta_0^2 (unit time scale; "
                f"tests/audit/test_free.py)", lam_form(sn)),
        Audited("33.k", (Numeric(f33.k**2, soft.m, "quadrature",
                                 f"{at(SINGLE)}, theta_0 = 0.5: parameter k^2 of the printed "
                                 "modulus / m of the exact (60) solution"),),
                "k = 2H/(1 - |alpha - beta|)^2 = H/PEN(0); in regions II, III the well bottom "
                "is PEN(0), so k >= 1 for every orbit; in region I the well is at pi",
                sp.Eq(_m, _A**2 / (2 * sp.pi**2 - _A**2))),
        Audited("34.theta", (Numeric(f34.period, orbit(p, 0.9, 0.1).period, "quadrature",
                                     f"{at(PROTOTYPE)}, (theta_0, omega_0) = (0.9, 0.1): period "
                                     "of the printed form / of the full model"),),
                f"H/H_1 = {fmt(s34)} < 1: an in-well orbit (theta > 0 always), but theta_0 "
                f"cn(T, k) changes sign; theta_0 cn(T, k) solves theta'' = (2k^2 - 1) theta - "
                f"2 k^2 theta^3/theta_0^2, a unit time scale; (50) across the wells: A cn(lambda "
                f"T + u0, m), m = b A^2/(2 (b A^2 - a)), lambda = sqrt((b A^2 - a)/kappa)",
                lam_form(cn)),
        Audited("34.k", (Numeric(f34_cross.k**2, sol_cn.m, "quadrature",
                                 f"{at(PROTOTYPE)}, (0, {w_cn}) across the wells: k^2 of the "
                                 f"printed modulus / m of the exact (50) solution"),),
                f"printed k = H/H_1 is < 1 only in the in-well band, where cn is not the "
                f"solution; exact m = (1 + (E_b/E)^(1/2))/2, E_b = theta_3^4/4 = {fmt(E_b)}",
                sp.Eq(_m, (1 + sp.sqrt(sp.Symbol("E_b") / sp.Symbol("E"))) / 2)),
        Audited("35.theta", (Numeric(f35.period, orbit(p, th0).period, "quadrature",
                                     f"{at(PROTOTYPE)}, theta_0 = 0.5 at rest: period of the "
                                     "printed form / of the full model"),),
                f"printed k = {fmt(f35.k)} > 1: theta_0 dn(T, k) = theta_0 cn(k T, 1/k) swings "
                f"between +-0.5; the full model stays in 0.5 <= theta <= "
                f"{fmt(orbit(p, th0).turning_points[1])}; exact (50) in one well: A dn(lambda T "
                f"+ u0, m), m = 2 - 2a/(b A^2), lambda = A sqrt(b/(2 kappa)), period "
                f"{fmt(sol_dn.period)}", lam_form(dn)),
        Audited("35.k", (Numeric(f35.k**2, sol_dn.m, "quadrature",
                                 f"{at(PROTOTYPE)}, theta_0 = 0.5: k^2 of the printed modulus "
                                 "/ m of the exact (50) solution"),),
                "printed k = H_1/H < 1 needs H > H_1, the cross-well band, where dn is not the "
                "solution; exact m = 2 r/(1 + r), r = (E/E_b)^(1/2); the inverse of (33), "
                "(34)'s k", sp.Eq(_m, 2 * sp.Symbol("r") / (1 + sp.Symbol("r"))))]


# -- (42), (43) -----------------------------------------------------------------------------------
def _bands(p: Params) -> dict:
    """The energy bands of the orbit kinds at p (gamma = 0 levels H_1 = PEN(0), H_2 = PEN(pi)),
    from the equilibria: librations from the lowest center up to the lowest saddle, cross-well
    orbits between the saddle levels, rotations above the highest saddle."""
    pen = {e.label: float(evaluate("potential", e.theta, p)) for e in equilibria(p)}
    kinds = {e.label: e.kind for e in equilibria(p)}
    bottom = min(v for k_, v in pen.items() if kinds[k_] == "center")
    levels = sorted(separatrix_energies(p))
    return {"libration": (bottom, levels[0]), "cross": (levels[0], levels[-1]),
            "rotation": levels[-1]}


def _printed_levels(p: Params):
    H1 = float(rhs("43.H1").subs({alpha: p.alpha, beta: p.beta}))
    H2 = float(rhs("42.H2").subs({alpha: p.alpha, beta: p.beta}))
    return H1, H2


def _energy_bands() -> list:
    reg1, reg2, iv, iv2 = Params(0.3, 0.4), SINGLE, PROTOTYPE, Params(0.6, 0.7)
    b1, b4, b5 = _bands(reg1), _bands(iv), _bands(iv2)
    (H1_1, H2_1), (H1_2, H2_2), (H1_5, H2_5) = (_printed_levels(x) for x in (reg1, reg2, iv2))
    Hc, Hs = sp.Symbol("H_center"), sp.Symbol("H_saddle")
    Hlo, Hhi = sp.Symbol("H_min"), sp.Symbol("H_max")
    return [
        Audited("42.AF1", (Numeric((0.0, H2_1), b1["libration"], "exact",
                                   f"{at(reg1)} (region I, center pi): the band "
                                   "printed (0, H_2) / the libration band"),),
                f"libration band PEN(center) < H < PEN(saddle): H_1 < H < H_2 (regions II, III, "
                f"center 0) or H_2 < H < H_1 (region I, center pi); {at(SINGLE)} (II): "
                f"none below H_1 = {fmt(H1_2)}; fig14(a); gamma = 0", sp.And(Hc < H, H < Hs)),
        Audited("42.AF2", (Numeric(H2_1, b1["rotation"], "exact",
                                   f"{at(reg1)} (region I): lower edge of the band "
                                   "printed H > H_2 / of the rotations"),),
                f"rotations above max(H_1, H_2); agrees in regions II, III (rotation above "
                f"{fmt(H2_2)} for {at(SINGLE)}); fig14(a)", Hhi < H),
        Audited("43.AF3", (Numeric((0.0, _printed_levels(iv)[1]), b4["libration"], "exact",
                                   f"{at(PROTOTYPE)}: the band printed (0, H_2) / the in-well "
                                   "band"),),
                f"in-well band 0 < H < min(H_1, H_2) (gamma = 0; the text's H < H_1 is right "
                f"for {at(PROTOTYPE)}); {at(iv2)}: up to H_2 = {fmt(H2_5)} < H_1 = "
                f"{fmt(H1_5)}; fig14(b)", sp.And(0 < H, H < Hlo)),
        Audited("43.AF4", (Numeric((H1_5, H2_5), b5["cross"], "exact",
                                   f"{at(iv2)}: the band printed (H_1, H_2) / the "
                                   "cross-well band"),),
                "cross-well band min(H_1, H_2) < H < max(H_1, H_2); agrees when H_1 < H_2, i.e. "
                "max(alpha, beta) > 1 (gamma = 0); fig14(b)", sp.And(Hlo < H, H < Hhi)),
        Audited("43.AF5", (Numeric(H2_5, b5["rotation"], "exact",
                                   f"{at(iv2)}: lower edge of the band printed H > H_2 "
                                   "/ of the rotations"),),
                "rotation band H > max(H_1, H_2); agrees when H_1 < H_2 (max(alpha, beta) > 1); "
                "fig14(b)", Hhi < H)]


# -- (50)-(52): the double-well Duffing approximation ------------------------------------------
def _duffing() -> list:
    p = PROTOTYPE
    force = _force("50").subs(theta_4, -theta_3)          # theta_4 = -theta_3 by symmetry
    th3 = next(e for e in equilibria(p) if e.label == "theta3")
    K3, K0 = th3.stiffness, next(e.stiffness for e in equilibria(p) if e.label == "theta1")
    H3 = rhs("51").subs(theta_4, -theta_3)
    drift = _drift(H3, force, {theta_3: th3.theta, kappa: 2.0}, (0.3, 0.4))
    lam = theta_3 / sp.sqrt(kappa)
    hom = sp.sqrt(2) * theta_3 * sp.sech(lam * T)        # the homoclinic orbit of (50)
    _solves(hom.rewrite(sp.exp), force)
    norm = UpTo("kappa = 1 (the normalisation of (51))", both={kappa: 1})
    return [
        Audited("50.theta", (Symbolic(rhs("50.theta"), omega),), "definition of omega"),
        Definition("50.omega", None,
                   f"a model choice ('topologically equal'), not derived from (10): it keeps the "
                   f"equilibria 0, +-theta_3 (theta_4 = -theta_3 by symmetry) and their kinds; "
                   f"its stiffness is 2 theta_3^2 at the wells and -theta_3^2 at 0 "
                   f"({at(p)}: {fmt(2 * th3.theta**2, 4)} and {fmt(-th3.theta**2, 4)}) where "
                   f"(11) has K_3 = {fmt(K3, 4)} and K(0) = {fmt(K0, 4)}"),
        Audited("51", (Symbolic(H3, sp.Integer(0), via=dHdT(force), up_to=(norm,),
                                corrected=kappa * omega**2 / 2 + (theta**2 - theta_3**2)**2 / 4),),
                f"compared: dH_3/dT along (50) against 0 (theta_4 = -theta_3); kappa = 2, "
                f"theta_3 = {fmt(th3.theta, 6)} ({at(PROTOTYPE)}), from (0.3, 0.4): the "
                f"printed H_3 drifts by {fmt(drift, 3)} along (50) (DOP853)"),
        Audited("52.theta", (
            Symbolic(rhs("52.theta"), sp.Integer(0), via=residual_in(force), up_to=(norm,),
                     constraint=lambda q: q[theta_3] > 0, corrected=hom),
            Symbolic(rhs("52.theta"), hom, up_to=(norm,))),
            "compared: the residual kappa theta'' + theta (theta^2 - theta_3^2) of the printed "
            "form in (50), and the form against the homoclinic orbit of (50); the time scale "
            "theta_3/sqrt(kappa) is missing: the printed form holds only where theta_3^2 = "
            "kappa, a relation between a parameter and an equilibrium that the paper does not "
            f"impose (theta_3 = {fmt(th3.theta, 6)} at {at(PROTOTYPE)})", hom),
        Audited("52.omega", (Symbolic(rhs("52.omega"), sp.diff(hom, T), up_to=(norm,)),),
                "the T-derivative of the homoclinic orbit of (50); the printed form is the "
                "T-derivative of the printed theta_hom (consistent with it), so it fails as "
                "52.theta does", sp.diff(hom, T)),
    ]


# -- (55)-(57): the pendulum -------------------------------------------------------------------
def _pendulum() -> list:
    dv = model.derived()
    q = SINGLE
    force = _force("55")
    pend = elliptic.pendulum(q)
    Kpi = next(e.stiffness for e in equilibria(q) if e.label == "theta2")
    center = next(e.theta for e in equilibria(q) if e.kind == "center")
    H4 = rhs("56")
    drift = _drift(H4, force, {K_1: pend.K1, kappa: q.kappa}, (1.0, 0.0))
    lam = sp.sqrt(K_1 / kappa)
    het = 2 * sp.atan(sp.sinh(lam * T))                  # the heteroclinic orbit of (55)
    _solves(het, force)
    unit = UpTo("K_1 = kappa (time in units of sqrt(kappa/K_1), the normalisation of (56))",
                both={K_1: kappa})
    K_of = lambda e: e.replace(printed.Kf, lambda x: dv["stiffness"].subs(theta, x))
    rows = [
        Audited("55.theta", (Symbolic(rhs("55.theta"), omega),), "definition of omega"),
        Definition("55.omega", None,
                   f"a model choice: keeps the center 0 and the saddles +-pi of regions II, III "
                   f"with the linear stiffness K(0) ({at(SINGLE)}: K_1 = {fmt(pend.K1, 6)}); "
                   f"its saddle stiffness -K_1 differs from K(pi) = {fmt(Kpi, 6)}"),
        Audited("55.K1", (Symbolic(rhs("55.K1"), dv["K1"],
                                   via=lambda e: K_of(e).subs(printed.theta_1, 0),
                                   corrected=printed.Kf(printed.theta_1)),),
                "K_1 = K(theta_1) with theta_1 = 0 of Eq. (17): the pendulum's center is the "
                "model's center (regions II, III)"),
        Audited("55.theta1", (Numeric(float(rhs("55.theta1")), center, "exact",
                                      f"{at(SINGLE)}: the printed theta_1 / the center of "
                                      "(11) that (55) approximates"),),
                f"K(pi) = {fmt(Kpi, 6)} < 0 at {at(SINGLE)}: a pendulum centred at pi "
                f"sits on a saddle of (11); (17) and (56) put the center at 0",
                sp.Eq(printed.theta_1, 0)),
        Audited("56", (Symbolic(H4, sp.Integer(0), via=dHdT(force), up_to=(unit,),
                                corrected=kappa * omega**2 / 2 + K_1 * (1 - sp.cos(theta))),),
                f"compared: dH_4/dT along (55) against 0; {at(SINGLE)} (K_1 = "
                f"{fmt(pend.K1, 6)}, kappa = 1), from (1, 0): the printed H_4 drifts by "
                f"{fmt(drift, 3)} along (55)"),
    ]
    for sign, tag in ((1, "plus"), (-1, "minus")):
        rows.append(Audited(f"57.theta.{tag}", (
            Symbolic(rhs(f"57.theta.{tag}"), sp.Integer(0), via=residual_in(force),
                     up_to=(unit,), corrected=sign * het),),
            "compared: the residual kappa theta'' + K_1 sin(theta) of the printed form in "
            "(55); a heteroclinic orbit (the text says homoclinic)", sign * het))
        rows.append(Audited(f"57.omega.{tag}", (
            Symbolic(rhs(f"57.omega.{tag}"), sign * sp.diff(het, T), up_to=(unit,)),),
            "the T-derivative of the heteroclinic orbit of (55)",
            sp.simplify(sign * sp.diff(het, T))))
    return rows


# -- (60)-(62): the soft single-well Duffing --------------------------------------------------
def _soft_duffing() -> list:
    q = SINGLE
    force = _force("60")
    soft = elliptic.soft_duffing(q)
    K_val = soft.b                                   # (60)'s K = -K(0)/pi^2
    H5 = rhs("61")
    drift = _drift(H5, force, {K: K_val, kappa: q.kappa}, (1.0, 0.0))
    lam = sp.pi * sp.sqrt(-K / (2 * kappa))
    het = sp.pi * sp.tanh(lam * T)                   # the heteroclinic orbit of (60), K < 0
    _solves(het, force)
    x = sp.Symbol("x")                               # x = tanh T: d/dT = (1 - x^2) d/dx
    d = lambda f: (1 - x**2) * sp.diff(f, x)
    res = sp.expand(kappa * d(d(2 * x)) - force.subs(theta, 2 * x))
    coeff = {n: sp.factor(res.coeff(x, n)) for n in (1, 3)}
    need = sp.solve([coeff[1], coeff[3]], K, dict=True)
    sign_K = UpTo("K = -kappa (the normalisation of (61); K < 0 for the soft well)",
                  both={K: -kappa})
    soft_well = lambda p_: p_[K] < 0
    rows = [
        Audited("60.theta", (Symbolic(rhs("60.theta"), omega),), "definition of omega"),
        Definition("60.omega", None,
                   f"a model choice; only K < 0 gives the single soft well (center 0, saddles "
                   f"+-pi; {at(SINGLE)}: K = {fmt(K_val, 6)}); K > 0 would make 0 a saddle "
                   f"and +-pi centers. The paper leaves K unspecified"),
        Audited("61", (Symbolic(H5, sp.Integer(0), via=dHdT(force), up_to=(sign_K,),
                                corrected=kappa * omega**2 / 2
                                + K * (theta**2 - sp.pi**2)**2 / 4),),
                f"compared: dH_5/dT along (60) against 0; {at(SINGLE)} (K = "
                f"{fmt(K_val, 6)}, kappa = 1), from (1, 0): the printed H_5 drifts by "
                f"{fmt(drift, 3)} along (60)"),
    ]
    for sign, tag in ((1, "plus"), (-1, "minus")):
        rows.append(Audited(f"62.theta.{tag}", (
            Symbolic(rhs(f"62.theta.{tag}"), sp.Integer(0), via=residual_in(force),
                     up_to=(sign_K,), constraint=soft_well, corrected=sign * het),),
            f"compared: the residual kappa theta'' + K theta (theta^2 - pi^2) of the printed "
            f"form in (60); with x = tanh T it is ({coeff[1]}) x + ({coeff[3]}) x^3 (sympy), "
            f"zero only if both coefficients vanish ({need or 'no K does'}); the orbit must end "
            f"at the saddles +-pi, 2 tanh T ends at +-2", sign * het))
        rows.append(Audited(f"62.omega.{tag}", (
            Symbolic(rhs(f"62.omega.{tag}"), sign * sp.diff(het, T), up_to=(sign_K,),
                     constraint=soft_well),),
            "the T-derivative of the heteroclinic orbit of (60); the printed form is the "
            "T-derivative of the printed theta_het2 (consistent with it), not of the orbit",
            sign * sp.diff(het, T)))
    return rows
