"""The layout shared by Figs. 2 and 4: for each gamma, a theta-alpha surface of one static
quantity beside its theta-curves for a few alpha, with the equilibria marked on the curves."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.core.params import Params
from dipteran.statics.landscape import cusp_limits, equilibria
from dipteran.figures.layout import parts



def _values(fn, theta, p: Params):
    """fn on theta; where alpha = beta the cusp at theta = 0 is split into its one-sided limits."""
    if p.alpha != p.beta or fn.__name__ == "potential":
        return theta, fn(theta, p)
    left, right = theta[theta < 0], theta[theta > 0]
    lo, hi = cusp_limits(p)
    if fn.__name__ != "moment":
        raise ValueError(f"{fn.__name__} is unbounded at the cusp alpha = beta = {p.alpha}")
    th = np.concatenate([left, [0.0, np.nan, 0.0], right])
    val = np.concatenate([fn(left, p), [lo, np.nan, hi], fn(right, p)])
    return th, val


def draw(fn, label: str, cfg: dict, out: dict, mark_at: str):
    """Draw the figure; mark_at = 'value' puts equilibria at fn(theta_e), 'zero' on the axis."""
    beta = cfg["beta"]
    theta = np.linspace(-np.pi, np.pi, cfg["theta_points"])
    alpha_grid = np.linspace(cfg["alpha_surface"]["min"], cfg["alpha_surface"]["max"],
                             cfg["alpha_surface"]["n"])
    theta_s = np.linspace(-np.pi, np.pi, 61)
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(9.0, 3.6 * len(cfg["panels"])))
        for row, panel in enumerate(cfg["panels"]):
            gamma = panel["gamma"]
            la, lb = panel["letters"]
            # surface: alpha values that hit alpha = beta exactly are avoided by the cusp rule
            TH, AL = np.meshgrid(theta_s, alpha_grid)
            Z = np.empty_like(TH)
            for i, a in enumerate(alpha_grid):
                p = Params(a, beta, gamma)
                th_i, z_i = _values(fn, theta_s, p)
                Z[i] = np.interp(theta_s, th_i[np.isfinite(z_i)], z_i[np.isfinite(z_i)]) \
                    if len(th_i) != len(theta_s) else z_i
            ax = fig.add_subplot(len(cfg["panels"]), 2, 2 * row + 1, projection="3d")
            ax.plot_surface(TH, AL, Z, cmap="viridis", linewidth=0, antialiased=False,
                            rcount=len(alpha_grid), ccount=len(theta_s), rasterized=True)
            ax.set_xlabel(r"$\theta$")
            ax.set_ylabel(r"$\alpha$")
            ax.set_zlabel(label)
            ax.set_title(rf"$\beta={beta:g},\ \gamma={gamma:g}$")
            ax.view_init(elev=28, azim=-60)
            plotting.panel_letter(ax, la)
            frames.append(plotting.tidy(la, "surface", TH, AL, Z))
            ax = fig.add_subplot(len(cfg["panels"]), 2, 2 * row + 2)
            marks = []                      # (theta, value, kind, color) of every equilibrium
            for j, a in enumerate(cfg["alpha_curves"]):
                p = Params(a, beta, gamma)
                th_c, v = _values(fn, theta, p)
                (line,) = ax.plot(th_c, v, label=rf"$\alpha={a:g}$", color=f"C{j}")
                frames.append(plotting.tidy(lb, f"alpha={a:g}", th_c, v))
                for e in equilibria(p):
                    for th_e in ([e.theta, -np.pi] if e.label == "theta2" else [e.theta]):
                        y_e = 0.0 if mark_at == "zero" else float(fn(np.array([th_e]), p)[0])
                        marks.append((th_e, y_e, e.kind, f"C{j}"))
                        frames.append(plotting.tidy(lb, f"alpha={a:g}:{e.kind}:{e.label}",
                                                    [th_e], [y_e]))
            # coincident equilibria of different curves side by side, ringed in their colour
            shifts = parts.spread([(x, y) for x, y, _, _ in marks], edges=(-np.pi, np.pi))
            for (x, y, kind, color), shift in zip(marks, shifts):
                style = dict(parts.MARK[kind], mec=color if shift else "k")
                parts.marker(ax, x, y, shift, ms=4.5 if shift else 4, zorder=3, **style)
            ax.set_xlim(-np.pi, np.pi)
            ax.set_xticks(np.linspace(-np.pi, np.pi, 5),
                          [r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"])
            ax.set_xlabel(r"$\theta$")
            ax.set_ylabel(label)
            ax.set_title(rf"$\beta={beta:g},\ \gamma={gamma:g}$;  $\bullet$ center, $\circ$ saddle")
            ax.legend(loc="best", ncol=2)
            plotting.panel_letter(ax, lb)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
