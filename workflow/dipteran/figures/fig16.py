"""Fig. 16: the double-well Duffing approximation (50): Hamiltonian H_3 of Eq. (51) (a first
integral only for kappa = 1, drawn as kappa omega^2/2 + (theta^2 - theta_3^2)^2/4, zero at the
well bottoms) and its phase portrait, with the printed homoclinic orbit (52) dashed."""
import numpy as np
import sympy as sp

from dipteran.core import printed
from dipteran.free.elliptic import double_well_duffing
from dipteran.core.params import Params
from dipteran.core.symbols import T, omega, theta, theta_3, theta_4
from dipteran.figures.layout.approximation import draw, printed_level, printed_orbit

SECTION = "Section 5.3: chaos (approximations)"


def run(cfg: dict, out: dict):
    p = Params(cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"])
    duff = double_well_duffing(p)
    th3 = float(np.sqrt(duff.a))
    hom = [sp.lambdify(T, printed.part(f"52.{x}").expr.rhs.subs(theta_3, th3), "numpy")
           for x in ("theta", "omega")]
    curves = []
    for sign in (1, -1):       # the printed loop (52) and its mirror image
        th, om = printed_orbit(*hom)
        curves.append((sign * th, sign * om))
    th_p = np.r_[curves[0][0], np.nan, curves[1][0]]
    om_p = np.r_[curves[0][1], np.nan, curves[1][1]]
    window = 1.45 * np.sqrt(2) * th3
    shown = [(rf"as printed, Eq. (52), $\theta_3={th3:.4g}$", th_p, om_p)]
    if p.kappa != 1.0:          # H_3 as printed (unit inertia) is not conserved: its separatrix
        H3 = printed.part("51").expr.rhs.subs(theta_4, -theta_3).subs(theta_3, th3)
        V3 = sp.lambdify(theta, H3.subs(omega, 0), "numpy")      # printed potential of (51)
        th, om = printed_level(V3, 1.0, th3**4 / 4, np.linspace(-window, window, 801))
        shown.append(("as printed, Eq. (51), separatrix", th, om))
    title = (rf"(50): $\kappa\ddot\theta = -\theta(\theta-\theta_3)(\theta-\theta_4)$, "
             rf"$\theta_{{3,4}} = \pm{th3:.4g}$ ($\alpha={p.alpha:g},\ \beta={p.beta:g}$), "
             rf"$\kappa={p.kappa:g}$")
    # H_3 of (51): kappa omega^2/2 + (theta^2 - theta_3^2)^2/4 = the cubic's energy + a^2/(4b)
    return draw(cfg, out, duff, 0.0, [-th3, th3], title, shown, window,
                offset=duff.a**2 / (4 * duff.b))
