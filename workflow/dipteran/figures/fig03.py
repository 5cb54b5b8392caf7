"""Fig. 3: PEN_1 = PEN(0) and PEN_2 = PEN(+-pi) of Eq. (13a), derived, over (alpha, beta)."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.core.numeric import evaluate_grid
from dipteran.figures.layout import parts

SECTION = "Section 3: statics"
QUANTITIES = (("PEN1", r"$PEN_1 = PEN(0)$"), ("PEN2", r"$PEN_2 = PEN(\pm\pi)$"))
#: PEN_1 wide and pale under PEN_2, so that both show where they coincide
CURVE_STYLE = (dict(color="C0", linewidth=3.0, alpha=0.55), dict(color="C1", linewidth=1.2))
#: (elevation, azimuth) looking down the ridge alpha = beta of PEN_1 from the origin's side
RIDGE_VIEW = (38, -135)


def run(cfg: dict, out: dict):
    gamma = cfg["gamma"]
    a_s, b_s = parts.grid(cfg, "alpha_surface"), parts.grid(cfg, "beta_surface")
    a_c = parts.grid(cfg, "alpha_curves")
    A, B = np.meshgrid(a_s, b_s)
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(9.0, 7.4))
        for j, (name, label) in enumerate(QUANTITIES):
            ax = fig.add_subplot(2, 2, j + 1, projection="3d")
            Z = evaluate_grid(name, 0.0, alpha=A, beta=B, gamma=gamma)
            # PEN_1: the cusp crease alpha = beta kept sharp, and seen along its length so
            # that the ridge hides neither flank
            parts.surface(ax, A, B, Z, (r"$\alpha$", r"$\beta$", label),
                          diagonal=name == "PEN1", view=RIDGE_VIEW if name == "PEN1" else (28, -60))
            ax.set_title(rf"{label},  $\gamma={gamma:g}$")
            letter = "ab"[j]
            plotting.panel_letter(ax, letter)
            frames.append(plotting.tidy(letter, name, A, B, Z))
        for j, beta in enumerate(cfg["curve_betas"]):
            ax = fig.add_subplot(2, 2, 3 + j)
            letter = "cd"[j]
            for k, (name, label) in enumerate(QUANTITIES):
                v = evaluate_grid(name, 0.0, alpha=a_c, beta=beta, gamma=gamma)
                ax.plot(a_c, v, label=label, **CURVE_STYLE[k])
                frames.append(plotting.tidy(letter, f"{name}:beta={beta:g}", a_c, v))
            ax.set(xlabel=r"$\alpha$", ylabel=r"$PEN$", xlim=(a_c[0], a_c[-1]),
                   title=rf"$\beta={beta:g},\ \gamma={gamma:g}$")
            ax.legend(loc="upper left")
            plotting.panel_letter(ax, letter)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
