"""Fig. 20: the single-well soft Duffing approximation (60) with K = -K(0)/pi^2: Hamiltonian H_5
(Eq. (61) is a first integral only for K = -kappa; drawn as kappa omega^2/2 + K (theta^2 -
pi^2)^2/4, zero at the saddles) and its phase portrait; the printed separatrix of (61) and
orbit (62) dashed."""
import numpy as np
import sympy as sp

from dipteran.core import printed
from dipteran.free.elliptic import soft_duffing
from dipteran.core.params import Params
from dipteran.core.symbols import T, omega, theta
from dipteran.figures.layout.approximation import draw, printed_level, printed_orbit

SECTION = "Section 5.3: chaos (approximations)"


def run(cfg: dict, out: dict):
    p = Params(cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"])
    soft = soft_duffing(p)
    K = soft.b                     # (60): kappa theta'' = -K theta (theta^2 - pi^2)
    window = cfg["window"] * np.pi
    H5 = printed.part("61").expr.rhs                      # omega^2/2 + V5(theta)
    V5 = sp.lambdify(theta, H5.subs(omega, 0), "numpy")
    th5, om5 = printed_level(V5, 1.0, float(V5(np.pi)), np.linspace(-window, window, 801))
    shown = [("as printed, Eq. (61), separatrix (K = -1)", th5, om5)]
    th_all, om_all = [], []
    for sign in ("plus", "minus"):
        f = [sp.lambdify(T, printed.part(f"62.{x}.{sign}").expr.rhs, "numpy")
             for x in ("theta", "omega")]
        th, om = printed_orbit(*f)
        th_all += [th, [np.nan]]
        om_all += [om, [np.nan]]
    shown.append(("as printed, Eq. (62)", np.concatenate(th_all), np.concatenate(om_all)))
    title = (rf"(60): $\kappa\ddot\theta = -K\theta(\theta^2-\pi^2)$, $K = -K(0)/\pi^2 = {K:.4g}$ "
             rf"($\alpha={p.alpha:g},\ \beta={p.beta:g}$), $\kappa={p.kappa:g}$")
    # H_5 = kappa omega^2/2 + K (theta^2 - pi^2)^2/4 = the cubic's energy + a^2/(4b) = K pi^4/4
    offset = soft.a**2 / (4 * soft.b)
    return draw(cfg, out, soft, offset, [0.0], title, shown, window, offset=offset)
