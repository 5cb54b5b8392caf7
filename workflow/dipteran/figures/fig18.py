"""Fig. 18: the pendulum approximation (55) centred on the model's center with K_1 = K(theta_c):
Hamiltonian H_4 (Eq. (56) is a first integral only for K_1 = kappa; drawn as kappa omega^2/2 +
K_1 (1 - cos)) and its phase portrait; the printed separatrix of (56) = orbit (57) dashed."""
import numpy as np
import sympy as sp

from dipteran.core import printed
from dipteran.free.elliptic import pendulum
from dipteran.core.params import Params
from dipteran.core.symbols import T
from dipteran.figures.layout.approximation import draw, printed_orbit

SECTION = "Section 5.3: chaos (approximations)"


def run(cfg: dict, out: dict):
    p = Params(cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"])
    pend = pendulum(p)
    shown = []
    th_all, om_all = [], []
    for sign in ("plus", "minus"):     # (57) and its mirror image, about the center
        f = [sp.lambdify(T, printed.part(f"57.{x}.{sign}").expr.rhs, "numpy")
             for x in ("theta", "omega")]
        th, om = printed_orbit(*f)
        th_all += [pend.center + th, [np.nan], pend.center + th, [np.nan]]
        om_all += [om, [np.nan], -om, [np.nan]]
    shown.append(("as printed, Eqs. (56), (57): separatrix", np.concatenate(th_all),
                  np.concatenate(om_all)))
    title = (rf"(55): $\kappa\ddot\theta = -K_1\sin(\theta-\theta_c)$, $\theta_c={pend.center:.4g}$, "
             rf"$K_1 = K(\theta_c) = {pend.K1:.4g}$ ($\alpha={p.alpha:g},\ \beta={p.beta:g}$), "
             rf"$\kappa={p.kappa:g}$")
    return draw(cfg, out, pend, 0.0, [pend.center], title, shown, np.pi)
