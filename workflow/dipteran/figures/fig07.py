"""Fig. 7: the stiffness K(theta) = dM_s/dtheta of Eq. (18), derived, over theta and alpha."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria, stiffness
from dipteran.figures.layout import parts

SECTION = "Section 4: bifurcation"
#: how strongly the surface's theta grid is clustered at 0 (spacing there ~ 1/3 of uniform)
CLUSTER = 3.0


def run(cfg: dict, out: dict):
    beta, clip = cfg["beta"], tuple(cfg["K_clip"])
    if not clip[0] < 0 < clip[1]:
        raise ValueError(f"fig07 K_clip = {list(clip)}: need K_clip[0] < 0 < K_clip[1]")
    # an even number of points never holds theta = 0, where K is undefined if alpha = beta
    theta = np.linspace(-np.pi, np.pi, 2 * (cfg["theta_points"] // 2))
    # the surface grid is clustered towards theta = 0, where K dives to -inf near alpha = beta
    u = np.linspace(-1.0, 1.0, 2 * (cfg["theta_surface_points"] // 2))
    theta_s = np.pi * np.sinh(CLUSTER * u) / np.sinh(CLUSTER)
    # ... and its alpha grid towards alpha = beta (K(0) ~ -alpha beta/|alpha - beta| there)
    a_s = parts.grid(cfg, "alpha_surface")
    near = beta + np.r_[-1, 1][:, None] * np.geomspace(2e-3, 0.3, 16)
    a_s = np.union1d(a_s, near[(near > a_s[0]) & (near < a_s[-1])])
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(9.0, 3.7 * len(cfg["panels"])))
        for row, panel in enumerate(cfg["panels"]):
            gamma, (la, lb) = panel["gamma"], panel["letters"]
            TH, A = np.meshgrid(theta_s, a_s)
            Z = np.array([stiffness(theta_s, Params(float(a), beta, gamma)) for a in a_s])
            ax = fig.add_subplot(len(cfg["panels"]), 2, 2 * row + 1, projection="3d")
            parts.surface(ax, TH, A, Z, (r"$\theta$", r"$\alpha$", r"$K$"), clip=clip)
            ax.set_xticks(*parts.THETA_TICKS)
            ax.set_title(rf"$\beta={beta:g},\ \gamma={gamma:g}$ ($K$ shown within "
                         rf"[{clip[0]:g}, {clip[1]:g}])")
            plotting.panel_letter(ax, la)
            frames.append(plotting.tidy(la, "surface", TH, A, Z))
            ax = fig.add_subplot(len(cfg["panels"]), 2, 2 * row + 2)
            ax.axhline(0.0, color="0.6", linewidth=0.8)
            for j, a in enumerate(cfg["alpha_curves"]):
                p = Params(a, beta, gamma)
                k = stiffness(theta, p)
                ax.plot(theta, k, color=f"C{j}", label=rf"$\alpha={a:g}$")
                frames.append(plotting.tidy(lb, f"alpha={a:g}", theta, k))
                for e in equilibria(p):
                    if e.cusp:                 # K = -inf at the cusp: no marker
                        continue
                    for th_e in ([e.theta, -np.pi] if e.label == "theta2" else [e.theta]):
                        ax.plot([th_e], [e.stiffness], ls="none", ms=4, zorder=3,
                                **parts.MARK[e.kind])
                        frames.append(plotting.tidy(lb, f"alpha={a:g}:{e.kind}:{e.label}",
                                                    [th_e], [e.stiffness]))
            parts.theta_axis(ax, "x")
            ax.set(ylabel=r"$K$", ylim=clip,
                   title=rf"$\beta={beta:g},\ \gamma={gamma:g}$;  $\bullet$ center, $\circ$ saddle")
            ax.legend(loc="lower center", ncol=3)
            plotting.panel_letter(ax, lb)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
