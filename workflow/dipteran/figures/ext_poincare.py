"""Extension: Poincare sections (stroboscopic, T = 0 mod 2 pi/Omega0) of chaotic attractors of
the full model (10), each with its two Lyapunov exponents (`chaos.lyapunov`) and the
Kaplan-Yorke dimension of the section, 1 + lambda_1/|lambda_2|."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.chaos.lyapunov import lyapunov
from dipteran.core.params import Params
from dipteran.pipeline import plotting

SECTION = "Section 5.3: chaos"


def run(cfg: dict, out: dict):
    frames = []
    pts = cfg["points"]
    with plotting.style():
        fig, axes = plt.subplots(1, len(pts), figsize=(4.2 * len(pts), 4.4), squeeze=False)
        for ax, pt, letter in zip(axes[0], pts, "abcdef"):
            p = Params(**cfg["model"], M0=pt["M0"], Omega=pt["Omega"])
            ex = lyapunov(p, pt["start"], cfg["periods"], transient=cfg["transient"],
                          steps_per_period=cfg["steps_per_period"])
            th = np.angle(np.exp(1j * ex.strobe[:, 0]))    # wrapped into (-pi, pi]
            om = ex.strobe[:, 1]
            (l1, l2), (e1, e2) = ex.exponents, ex.errors
            dky = 1 + l1 / abs(l2)
            ax.plot(th, om, ",", color="k", rasterized=True)
            ax.set(xlabel=r"$\theta$ (mod $2\pi$)", ylabel=r"$\omega$", xlim=(-np.pi, np.pi),
                   title=rf"$\Omega_0 = {pt['Omega']:g}$, $M_0 = {pt['M0']:g}$" "\n"
                         rf"$\lambda_1 = {l1:.4f} \pm {e1:.4f}$, "
                         rf"$\lambda_2 = {l2:.4f} \pm {e2:.4f}$, $D_{{KY}} = {dky:.3f}$")
            plotting.panel_letter(ax, letter)
            frames += [plotting.tidy(letter, "section", th, om),
                       plotting.tidy(letter, "exponents", [1, 2], ex.exponents, ex.errors),
                       plotting.tidy(letter, "kaplan_yorke", [0], [dky])]
        fig.suptitle(rf"stroboscopic sections, $\xi = {cfg['model']['xi']:g}$, "
                     f"{cfg['periods']} periods after {cfg['transient']}")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
