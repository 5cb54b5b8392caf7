"""Fig. 9: the stiffness at the equilibria theta_2 = pi (Eq. 21, K_2) and theta_3,4 (Eq. 22,
K_3), derived, over (alpha, beta); the printed K_3 of Eq. (22) dashed."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.core.numeric import evaluate_grid
from dipteran.figures.layout import parts

SECTION = "Section 4: bifurcation"
#: (name, label, printed part or None): the printed K_2 of Eq. (21) agrees, K_3 of (22) not
QUANTITIES = (("K2", r"$K_2 = K(\pi)$", None), ("K3", r"$K_3 = K(\theta_{3,4})$", "22"))


def _values(name, A, B, gamma):
    """K_2 everywhere; K_3 only where theta_3,4 exist (NaN elsewhere)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        v = evaluate_grid(name, 0.0, alpha=A, beta=B, gamma=gamma)
        if name == "K3":
            exists = evaluate_grid("theta3_exists", 0.0, alpha=A, beta=B, gamma=gamma) > 0
            v = np.where(exists, v, np.nan)                  # Eq. (17), derived
    return v


def run(cfg: dict, out: dict):
    gamma = cfg["gamma"]
    a_s, b_s = parts.grid(cfg, "alpha_surface"), parts.grid(cfg, "beta_surface")
    a_c = parts.grid(cfg, "alpha_curves")
    A, B = np.meshgrid(a_s, b_s)
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(9.0, 7.6))
        for row, (name, label, printed) in enumerate(QUANTITIES):
            la, lb = ("ab", "cd")[row]
            ax = fig.add_subplot(2, 2, 2 * row + 1, projection="3d")
            Z = _values(name, A, B, gamma)
            parts.surface(ax, A, B, Z, (r"$\alpha$", r"$\beta$", label))
            ax.set_title(rf"{label},  $\gamma={gamma:g}$")
            plotting.panel_letter(ax, la)
            frames.append(plotting.tidy(la, name, A, B, Z))
            ax = fig.add_subplot(2, 2, 2 * row + 2)
            ax.axhline(0.0, color="0.6", linewidth=0.8)
            for j, beta in enumerate(cfg["beta_curves"]):
                v = _values(name, a_c, beta, gamma)
                ax.plot(a_c, v, color=f"C{j}", label=rf"$\beta={beta:g}$")
                frames.append(plotting.tidy(lb, f"{name}:beta={beta:g}", a_c, v))
                if printed:
                    with np.errstate(invalid="ignore"):
                        vp = np.where(np.isfinite(v), parts.printed_fn(printed)(a_c, beta, gamma),
                                      np.nan)
                    ax.plot(a_c, vp, color=f"C{j}", **plotting.PRINTED_STYLE)
                    frames.append(plotting.tidy(lb, f"as printed, Eq. ({printed}):beta={beta:g}",
                                                a_c, vp))
            if printed:
                ax.plot([], [], color="0.3", label=f"as printed, Eq. ({printed})",
                        **plotting.PRINTED_STYLE)
            ax.set(xlabel=r"$\alpha$", ylabel=label, xlim=(a_c[0], a_c[-1]),
                   title=rf"{label},  $\gamma={gamma:g}$")
            ax.legend(loc="best")
            plotting.panel_letter(ax, lb)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
