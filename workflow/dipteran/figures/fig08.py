"""Fig. 8: the zero-stiffness set B0 = {K = 0} of Eq. (19), derived: the surface in
theta-alpha-gamma space (as level curves in gamma) and every branch of K(theta, alpha) = 0 for
a few gamma, each traced by `bifurcation.zero_stiffness_curves`."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.bifurcation.sets import pitchforks, zero_stiffness_curves
from dipteran.core.params import Params
from dipteran.figures.layout import parts

SECTION = "Section 4: bifurcation"


def run(cfg: dict, out: dict):
    beta = cfg["beta"]
    g_lo, g_hi = cfg["gamma_surface"]
    if not g_lo < g_hi:
        raise ValueError(f"fig08 gamma_surface = {[g_lo, g_hi]}: need min < max")
    th_s = np.linspace(-np.pi, np.pi, cfg["theta_surface_points"])
    a_s = parts.grid(cfg, "alpha_surface")
    th_c = np.linspace(-np.pi, np.pi, cfg["theta_trace_points"])
    a_c = parts.grid(cfg, "alpha_trace")
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(10.0, 4.3))
        ax = fig.add_subplot(1, 2, 1, projection="3d")
        # the surface as its level curves: each one traced and polished like those of (b)
        levels = np.linspace(g_lo, g_hi, cfg["gamma_levels"])
        colors = plt.get_cmap("viridis")((levels - g_lo) / (g_hi - g_lo))
        for gamma, color in zip(levels, colors):
            for i, c in enumerate(zero_stiffness_curves(beta, gamma, th_s, a_s)):
                ax.plot(c[:, 0], c[:, 1], np.full(len(c), gamma), color=color, linewidth=1.0)
                frames.append(plotting.tidy("a", f"gamma={gamma:.6g}:branch{i}", c[:, 0],
                                            c[:, 1], np.full(len(c), gamma)))
        ax.set(xlabel=r"$\theta$", ylabel=r"$\alpha$", zlabel=r"$\gamma$",
               xlim=(-np.pi, np.pi), ylim=(a_s[0], a_s[-1]), zlim=(g_lo, g_hi))
        ax.set_xticks(*parts.THETA_TICKS)
        ax.view_init(elev=30, azim=-65)
        ax.set_title(rf"$B_0$: $K(\theta,\alpha,\gamma)=0$,  $\beta={beta:g}$ (level curves)")
        plotting.panel_letter(ax, "a")
        ax = fig.add_subplot(1, 2, 2)
        on_sets = set()                 # the bifurcation sets the stars lie on
        for j, gamma in enumerate(cfg["gamma_curves"]):
            curves = zero_stiffness_curves(beta, gamma, th_c, a_c)
            for i, c in enumerate(curves):
                ax.plot(c[:, 0], c[:, 1], color=f"C{j}",
                        label=rf"$\gamma={gamma:g}$" if i == 0 else None)
                frames.append(plotting.tidy("b", f"gamma={gamma:g}:branch{i}", c[:, 0],
                                            c[:, 1]))
            # where a branch crosses theta = 0 or pi the equilibrium there is a pitchfork
            for pf in pitchforks(Params(float(a_c[0]), beta, gamma), "alpha", a_c[0], a_c[-1]):
                on_sets.add(pf.set)
                for th in ([pf.theta, -pf.theta] if pf.theta else [0.0]):
                    ax.plot([th], [pf.value], marker="*", ms=9, mfc=f"C{j}", mec="k",
                            ls="none", zorder=4)
                frames.append(plotting.tidy("b", f"gamma={gamma:g}:pitchfork:{pf.set}",
                                            [pf.theta], [pf.value]))
        ax.plot([0.0], [beta], marker="o", ms=6, mfc="w", mec="k", ls="none", zorder=5,
                label=rf"$(0,\beta)$: $K$ undefined")
        ax.plot([], [], marker="*", ms=8, mfc="0.7", mec="k", ls="none",
                label="pitchfork (on " + ", ".join(f"${x[0]}_{x[1:]}$" for x in sorted(on_sets))
                + ")")
        parts.theta_axis(ax, "x")
        ax.set(ylabel=r"$\alpha$", ylim=(a_c[0], a_c[-1]),
               title=rf"$K(\theta,\alpha)=0$ at $\beta={beta:g}$, every branch")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, fontsize=6.5)
        plotting.panel_letter(ax, "b")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
