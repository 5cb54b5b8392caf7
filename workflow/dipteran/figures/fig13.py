"""Fig. 13: the free-vibration frequency Omega_n = sqrt(K/kappa), Eq. (36) derived, at each
equilibrium where it is a center, against alpha; the printed K_3 of Eq. (22) dashed."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.core.numeric import evaluate_grid
from dipteran.figures.layout import parts

SECTION = "Section 5.1: free vibration"
#: (panel, equilibrium, stiffness expression, printed stiffness part or None)
PANELS = (("a", r"$S_1$: $\theta_1 = 0$", "K1", None),
          ("b", r"$S_2$: $\theta_2 = \pi$", "K2", None),
          ("c", r"$S_{3,4}$: $\theta_{3,4} = \pm\arccos(\cdot)$", "K3", "22"))


def frequency(name: str, alpha, beta, gamma, kappa):
    """sqrt(K/kappa) where the equilibrium exists and is a center (K > 0), NaN elsewhere."""
    with np.errstate(divide="ignore", invalid="ignore"):
        K = evaluate_grid(name, 0.0, alpha=alpha, beta=beta, gamma=gamma)
        if name == "K3":
            c3 = evaluate_grid("cos_theta3", 0.0, alpha=alpha, beta=beta, gamma=gamma)
            K = np.where((alpha * beta + gamma > 0) & (np.abs(c3) < 1), K, np.nan)
        return np.where(K > 0, np.sqrt(K / kappa), np.nan), K


def run(cfg: dict, out: dict):
    gamma, kappa = cfg["gamma"], cfg["kappa"]
    alpha = parts.grid(cfg, "alpha")
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.6), sharey=True)
        for ax, (letter, title, name, printed) in zip(axes, PANELS):
            for j, beta in enumerate(cfg["betas"]):
                W, K = frequency(name, alpha, beta, gamma, kappa)
                ax.plot(alpha, W, color=f"C{j}", label=rf"$\beta={beta:g}$")
                frames.append(plotting.tidy(letter, f"Omega_n:beta={beta:g}", alpha, W))
                if printed:
                    with np.errstate(invalid="ignore"):
                        Kp = parts.printed_fn(printed)(alpha, beta, gamma)
                        Wp = np.where(np.isfinite(W), np.sqrt(Kp / kappa), np.nan)
                    ax.plot(alpha, Wp, color=f"C{j}", **plotting.PRINTED_STYLE)
                    frames.append(plotting.tidy(letter, f"as printed, Eq. ({printed}):"
                                                        f"beta={beta:g}", alpha, Wp))
            if printed:
                ax.plot([], [], color="0.3", label=f"as printed, Eqs. (36), ({printed})",
                        **plotting.PRINTED_STYLE)
            ax.set(xlabel=r"$\alpha$", xlim=(alpha[0], alpha[-1]), ylim=(0, cfg["Omega_max"]),
                   title=f"{title}, where a center")
            ax.legend(loc="upper left", ncol=2)
            plotting.panel_letter(ax, letter)
        axes[0].set_ylabel(r"$\Omega_n = \sqrt{K/\kappa}$")
        fig.suptitle(rf"$\gamma={gamma:g},\ \kappa={kappa:g}$")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
