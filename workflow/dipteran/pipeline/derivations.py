"""A readable Markdown + LaTeX document of every derived expression, keyed to the paper."""
from __future__ import annotations

import sympy as sp

from dipteran.chaos.melnikov import derivation_markdown
from dipteran.core import model
from dipteran.core.symbols import M0, kappa, xi

_INTRO = """# The model of Han & Zhang, derived

Every expression below is computed by `dipteran.core.model` (sympy) from the four energies of the
mechanism; nothing is typed in.  Equation numbers are the paper's; `equation_audit.csv` says
for each whether the printed form agrees.

## Physical reading
"""


def _eq(lhs: str, expr) -> str:
    return f"$$ {lhs} = {sp.latex(expr)} $$\n"


def document() -> str:
    """The derivation document as Markdown text (deterministic)."""
    dv = model.derived()
    th, t = model.th, model.t
    out = [_INTRO, model.__doc__.split("Physical reading (Fig. 1(c), Table 1).")[1]
           .split("Everything else here")[0].strip() + "\n"]
    out.append("\n## Section 2: energies and equations of motion\n")
    out.append("Kinetic energy (Eq. 1):\n" + _eq("KE", model.kinetic))
    out.append("Potential energy (Eq. 2):\n" +
               _eq("PE", model.potential_elastic + model.potential_gravity))
    out.append("Rayleigh dissipation (Eq. 3):\n" + _eq(r"\Psi", sp.simplify(model.rayleigh)))
    out.append("Generalized force (Eq. 4):\n" + _eq("Q", model.generalized_force))
    out.append(r"Lagrange's equation (Eq. 5): $\frac{d}{dt}\frac{\partial \Pi}{\partial\dot\theta}"
               r" - \frac{\partial \Pi}{\partial\theta} + \frac{\partial \Psi}{\partial\dot\theta}"
               r" = Q$, $\Pi = KE - PE$." + "\n\n")
    out.append("Equation of motion, dimensional (Eq. 6), as residual $= 0$:\n" +
               _eq("0", sp.collect(model.eom_dimensional, [th.diff(t, 2), th.diff(t)])))
    out.append(f"with $I = {sp.latex(model.inertia)}$.\n\n")
    out.append("Dimensionless groups (Eq. 7) and time (Eq. 8), $T = \\omega_n t$:\n\n")
    for sym, val in model.GROUPS.items():
        out.append(f"- ${sp.latex(sym)} = {sp.latex(val)}$\n")
    out.append(f"- $\\omega_n = {sp.latex(model.OMEGA_N)}$; the equation is divided by "
               f"${sp.latex(model.MOMENT_UNIT)}$; $\\theta$ stays the angle (no scaling).\n")
    out.append("\nDimensionless equation (Eq. 9) and first-order system (Eq. 10), "
               r"$\omega = d\theta/dT$:" + "\n")
    out.append(_eq(r"\frac{d\theta}{dT}", dv["rhs_theta"]))
    out.append(_eq(r"\frac{d\omega}{dT}", dv["rhs_omega"]))
    out.append("Conservative system (Eq. 11): the same with $\\xi = M_0 = 0$:\n" +
               _eq(r"\kappa\frac{d\omega}{dT}", sp.simplify(
                   (dv["rhs_omega"] * kappa).subs({xi: 0, M0: 0}))))
    out.append("\n## Section 3: statics\n")
    for label, key in [("PEN (Eq. 12)", "potential"), ("PEN_1 = PEN(0) (Eq. 13a)", "PEN1"),
                       ("PEN_2 = PEN(\\pi) (Eq. 13a)", "PEN2"), ("M_s (Eq. 13b)", "moment"),
                       ("H (Eq. 14)", "hamiltonian")]:
        out.append(f"{label}:\n" + _eq(label.split(" (")[0], dv[key]))
    out.append("\n## Section 4: equilibria, stiffness, bifurcation sets, stability\n")
    out.append("Equilibria (Eq. 17): $M_s = \\sin\\theta\\,\\cdot\\,b(\\theta)$ with\n" +
               _eq("b(\\theta)", dv["moment_bracket"]))
    out.append("so $\\theta_1 = 0$, $\\theta_2 = \\pi$, and $\\theta_{3,4} = \\pm\\arccos c_3$ "
               "where $b = 0$:\n" + _eq("c_3", dv["cos_theta3"]))
    out.append("which exist where the spring length $L_3$ solving $b = 0$ is positive and "
               "$c_3$ is a cosine:\n" + _eq("L_3", dv["spring_length_theta3"])
               + "$$ " + sp.latex(dv["theta3_exists"]) + " $$\n\n")
    out.append("Stiffness (Eq. 18), $K = dM_s/d\\theta$:\n" + _eq("K", dv["stiffness"]))
    out.append("At the equilibria (Eqs. 21, 22):\n" + _eq("K_1 = K(0)", dv["K1"]) +
               _eq("K_2 = K(\\pi)", dv["K2"]) + _eq("K_{3,4} = K(\\theta_{3,4})", dv["K3"]))
    out.append("Bifurcation sets (Eq. 24): pitchforks where an equilibrium's stiffness "
               "vanishes,\n$B_1: K_1 = 0$ (at $\\theta = 0$), $B_2: K_2 = 0$ (at "
               "$\\theta = \\pi$); there $c_3 = \\pm 1$ and $\\theta_{3,4}$ are born. $K$ is "
               "linear in $\\gamma$, so each set is a graph (and so is $B_0$, Eq. 19):\n" +
               _eq("\\gamma_{B_1}", dv["gamma_B1"]) + _eq("\\gamma_{B_2}", dv["gamma_B2"]) +
               _eq("\\gamma_{B_0}", dv["gamma_B0"]))
    out.append("Jacobian of system (10) (Eq. 25 at $\\xi = M_0 = 0$):\n" +
               _eq("J", dv["jacobian"]))
    out.append("Conservative Jacobian at an equilibrium (Eq. 25), characteristic polynomial "
               "(Eq. 26), eigenvalues and eigenvectors (Eqs. 27-31):\n" +
               _eq("J", dv["jacobian_K"]) + _eq(r"\det(\lambda I - J)",
                                                 dv["characteristic_polynomial"]))
    for ev, vec in zip(dv["eigenvalues"], dv["eigenvectors"]):
        out.append(f"$$ \\lambda = {sp.latex(ev)},\\quad v = {sp.latex(vec.T)}^T $$\n")
    out.append(derivation_markdown())          # Section 5.3 (dipteran.chaos.melnikov)
    return "".join(out)
