"""Audit evidence of Section 2: the energies (1)-(4), the Lagrange equation (5), the equation
of motion (6), its nondimensionalisation (7)-(9) and the first-order systems (10), (11),
each printed part against the Lagrangian of dipteran.core.model."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from dipteran.audit.engine import (Audited, Definition, Symbolic, UpTo, plain, residual, rhs)
from dipteran.core import model, printed
from dipteran.core.printed import part
from dipteran.core.symbols import (M0, Omega, alpha, beta, gamma, kappa, omega, omega0,
                                   omega_T, t, theta, xi)

I_SYM = sp.Symbol("I", positive=True)


@lru_cache(maxsize=1)
def evidence() -> list:
    dv = model.derived()
    th = model.th
    inertia = model.inertia
    rows = [
        Audited("1", (Symbolic(rhs("1").subs(I_SYM, inertia), model.kinetic, up_to=(
            UpTo("factor 2: KE = (1/2) I thetadot^2 with I = 2 m d^2", printed=lambda e: e / 2),
        )),), "KE of both wings"),
        Audited("1.I", (Symbolic(rhs("1.I"), inertia),), "I = 2 m d^2: two wings, mass m at "
                "radius d"),
    ]
    pe = model.potential_elastic + model.potential_gravity
    rows.append(Audited("2", (Symbolic(plain(rhs("2")), sp.diff(plain(pe), theta),
                                       via=lambda e: sp.diff(e, theta),
                                       corrected=plain(pe)),),
                        "compared through d/dtheta (a potential is fixed up to a constant): "
                        "the gravity term 2 m g d is printed without (1 - cos theta), so it "
                        "exerts no moment, and a + b stands for a^2 + b^2", shown=pe))
    rows.append(Audited("3", (Symbolic(rhs("3"), model.rayleigh, up_to=(
        UpTo("factor 1/2: Psi of a single damper (the derivation has two, one per wing)",
             printed=lambda e: 2 * e),)),),
        "Psi of one damper; the mechanism has one damper per wing"))
    rows.append(Audited("4", (Symbolic(rhs("4"), model.generalized_force, up_to=(
        UpTo("typo: omega printed for omega_0", printed={printed.omega_print: omega0}),)),),
        "moment m0 on each wing"))
    # (5): the printed operator, its placeholders filled with the model's energies
    Pi, Psi, Q = model.lagrangian, model.rayleigh, model.generalized_force
    dPsi_dthd = sp.Symbol("dPsi/dthetadot")
    fill = {printed.dPi_dthd: Pi.diff(th.diff(t)), printed.dPi_dth: Pi.diff(th),
            printed.dPsi_dth: Psi.diff(th), dPsi_dthd: Psi.diff(th.diff(t))}
    rows.append(Audited("5", (Symbolic(
        part("5").expr.lhs, model.eom_dimensional,
        via=lambda e: plain(e.subs(fill).doit() - Q),
        corrected=part("5").expr.lhs.subs(printed.dPsi_dth, dPsi_dthd),
        up_to=(UpTo("typo: dPsi/dthetadot, not dPsi/dtheta",
                    printed={printed.dPsi_dth: dPsi_dthd}),)),),
        "the printed operator applied to the model's KE, PE, Psi, Q; with dPsi/dtheta the "
        "damping term would be quadratic in thetadot"))
    rows.append(Definition("5.Pi", model.lagrangian, "Lagrange function Pi = KE - PE"))
    per_wing = sp.expand(model.eom_dimensional / model.N_WINGS)
    rows.append(Audited("6", (Symbolic(residual("6").subs(I_SYM, inertia), per_wing,
                                       mode="proportional"),),
                        "derived equation divided by 2 (one wing): m d^2 thetaddot + c(ab "
                        "sin)^2/L^2 thetadot + (k a b (1 - l/L) + m g d) sin = m0 sin(omega0 t "
                        "+ phi); the printed inertia I = 2 m d^2 is twice that, and 2 m g (no "
                        "length) is not a moment"))
    groups = model.GROUPS
    for key, sym in [("alpha", alpha), ("beta", beta), ("xi", xi), ("M0", M0),
                     ("Omega0", Omega)]:
        rows.append(Audited(f"7.{key}", (Symbolic(rhs(f"7.{key}"), groups[sym]),),
                            "dimensionless group"))
    rows.append(Audited("7.omega_n", (Symbolic(rhs("7.omega_n"), model.OMEGA_N),),
                        "the time unit"))
    rows.append(Audited("7.gamma", (Symbolic(rhs("7.gamma"), groups[gamma]),),
                        "printed 2 m g/(k l^2) has units 1/m: a length (the radius d of the "
                        "masses) is missing, and the factor 2 cancels against the two springs"))
    rows.append(Audited("7.kappa", (Symbolic(
        rhs("7.kappa").subs(I_SYM, inertia), groups[kappa].subs(I_SYM, inertia),
        up_to=(UpTo("factor 2: kappa = I/(2 m l^2)", printed=lambda e: e / 2),)),),
        "kappa = I/(2 m l^2) = d^2/l^2: the equation is divided by 2 k l^2 (two springs)"))
    rows.append(Audited("8.theta", (Symbolic(rhs("8.theta"), theta),),
                        "the angle is not rescaled (it is already dimensionless); the printed "
                        "map would change every trigonometric term of (9)"))
    rows.append(Audited("8.T", (Symbolic(rhs("8.T"), model.OMEGA_N * t),), "T = omega_n t"))
    rows.append(Audited("9", (Symbolic(residual("9"), model._dimensionless_eom(),
                                       mode="proportional"),),
                        "the dimensionless equation, derived by substituting (7), (8) into the "
                        "derived (6) and dividing by 2 k l^2"))
    for n in ("10", "11"):
        rows.append(Audited(f"{n}.theta", (Symbolic(part(f"{n}.theta").expr.rhs, omega),),
                            "definition of omega"))
    rows.append(Audited("10.omega", (Symbolic(residual("10.omega"),
                                              kappa * (omega_T - dv["rhs_omega"]),
                                              mode="proportional"),),
                        "first-order form of (9)"))
    rows.append(Audited("11.omega", (Symbolic(residual("11.omega"), kappa * (
        omega_T - dv["rhs_omega"]).subs({xi: 0, M0: 0}), mode="proportional"),),
        "system (10) with xi = M0 = 0"))
    return rows


