"""Fig. 5: Hamiltonian surfaces H(theta, omega), Eq. (14) derived, and phase portraits of the
free system (11) for several alpha; the separatrices are the levels of the saddles, computed."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.free.conservative import separatrix_energies
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria, potential
from dipteran.figures.layout import parts
from dipteran.figures.layout.phase import STYLES, draw_levels, draw_surface, mark_equilibria

SECTION = "Section 3: statics"


def levels(p: Params, fractions: dict) -> list:
    """(family, H, style): small orbits below the lowest saddle level, middle orbits between two
    saddle levels, the separatrices (dotted when a middle family exists, as in Fig. 5(f)) and
    large orbits above the highest saddle level."""
    eqs = equilibria(p)
    E_min = min(float(potential(np.array(e.theta), p)) for e in eqs if e.kind == "center")
    S = separatrix_energies(p)
    out = [("small", E_min + f * (S[0] - E_min), STYLES["small"]) for f in fractions["small"]]
    sep_style = STYLES["separatrix"]
    if len(S) > 1:
        out += [("middle", S[0] + f * (S[-1] - S[0]), STYLES["middle"])
                for f in fractions["middle"]]
        sep_style = dict(sep_style, linestyle=":")
    out += [("separatrix", H, sep_style) for H in S]
    out += [("large", S[-1] + f * (S[-1] - E_min), STYLES["large"]) for f in fractions["large"]]
    return out


def run(cfg: dict, out: dict):
    beta, gamma, kappa = cfg["beta"], cfg["gamma"], cfg["kappa"]
    theta = np.linspace(-np.pi, np.pi, cfg["theta_points"])
    theta_s = np.linspace(-np.pi, np.pi, cfg["surface_points"])
    frames = []
    n = len(cfg["alphas"])
    with plotting.style():
        fig = plt.figure(figsize=(10.0, 3.3 * n))
        for row, alpha in enumerate(cfg["alphas"]):
            p = Params(alpha, beta, gamma, kappa)
            V = lambda th, p=p: potential(th, p)
            lev = levels(p, cfg["levels"])
            saddles = [e.theta for e in equilibria(p) if e.kind == "saddle"]
            extra = saddles + [-np.pi, np.pi]
            w_max = 1.08 * np.sqrt(2 * (max(H for _, H, _ in lev)
                                        - min(V(theta))) / kappa)
            la, lb = "abcdefgh"[2 * row], "abcdefgh"[2 * row + 1]
            ax = fig.add_subplot(n, 2, 2 * row + 1, projection="3d")
            omega_s = np.linspace(-w_max, w_max, cfg["surface_points"])
            TH, OM, Z = draw_surface(ax, V, kappa, theta_s, omega_s, None, levels=lev,
                                     extra=extra)
            ax.set_title(rf"$\alpha={alpha:g},\ \beta={beta:g}$")
            plotting.panel_letter(ax, la)
            frames.append(plotting.tidy(la, "surface", TH, OM, Z))
            ax = fig.add_subplot(n, 2, 2 * row + 2)
            draw_levels(ax, V, kappa, lev, theta, extra, lb, frames)
            mark_equilibria(ax, [(e.theta, e.kind) for e in equilibria(p)]
                            + [(-np.pi, e.kind) for e in equilibria(p) if e.label == "theta2"],
                            lb, frames)
            parts.theta_axis(ax)
            ax.set(ylabel=r"$\omega$", ylim=(-w_max, w_max),
                   title=rf"$\alpha={alpha:g},\ \beta={beta:g}$;  separatrix levels "
                         + ", ".join(f"{H:.4g}" for H in separatrix_energies(p)))
            ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize=6)
            plotting.panel_letter(ax, lb)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
