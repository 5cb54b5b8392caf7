"""The layout of Figs. 16, 18, 20: energy surface and phase portrait of one approximation of
Section 5.3 at a parameter point of the model, with the printed Hamiltonian's separatrix and
the printed separatrix orbit dashed where they differ, and the full model's separatrices
(thin grey) for comparison."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.free.conservative import separatrix_energies
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria, potential
from dipteran.figures.layout import parts
from dipteran.figures.layout.phase import STYLES, draw_levels, draw_surface, level_curve, mark_equilibria


def levels(E_bottom: float, E_sep: float, fractions: dict) -> list:
    """(family, H, style): small orbits below the separatrix level, the separatrix, large ones."""
    span = E_sep - E_bottom
    return ([("small", E_bottom + f * span, STYLES["small"]) for f in fractions["small"]]
            + [("separatrix", E_sep, STYLES["separatrix"])]
            + [("large", E_sep + f * span, STYLES["large"]) for f in fractions["large"]])


def draw(cfg: dict, out: dict, system, E_bottom: float, centers, title: str,
         printed: list, window: float, offset: float = 0.0):
    """system: elliptic.Cubic or Pendulum (potential, kappa, saddles, separatrix_energy);
    printed: [(label, theta array, omega array)] drawn dashed; window: |theta| range;
    offset: the constant added to system.potential so that the drawn H is the Hamiltonian the
    caption states (E_bottom includes it)."""
    p = Params(cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"])
    V, kappa = (lambda th: system.potential(th) + offset), system.kappa
    lev = levels(E_bottom, system.separatrix_energy + offset, cfg["levels"])
    theta = np.linspace(-window, window, cfg["theta_points"])
    extra = [s for s in system.saddles if abs(s) <= window]
    w_max = 1.1 * np.sqrt(2 * (max(H for _, H, _ in lev) - E_bottom) / kappa)
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(9.5, 4.9))
        ax = fig.add_subplot(1, 2, 1, projection="3d")
        th_s = np.linspace(-window, window, cfg["surface_points"])
        om_s = np.linspace(-w_max, w_max, cfg["surface_points"])
        TH, OM, Z = draw_surface(ax, V, kappa, th_s, om_s, None, levels=lev, extra=extra)
        ax.set_title(title, fontsize=8)
        plotting.panel_letter(ax, "a")
        frames.append(plotting.tidy("a", "surface", TH, OM, Z))
        ax = fig.add_subplot(1, 2, 2)
        small = [x for x in lev if x[0] == "small"]
        if len(system.saddles) == 2:        # small orbits: inside the well between the saddles
            inner = theta[(theta > system.saddles[0]) & (theta < system.saddles[1])]
            draw_levels(ax, V, kappa, small, inner, [], "b", frames)
            lev_b = [x for x in lev if x[0] != "small"]
        else:
            lev_b = lev
        draw_levels(ax, V, kappa, lev_b, theta, extra, "b", frames)
        for H in separatrix_energies(p):       # the model it approximates
            th, om = level_curve(lambda x: potential(x, p), p.kappa, H, theta,
                                 [e.theta for e in equilibria(p)
                                  if e.kind == "saddle" and abs(e.theta) <= window])
            ax.plot(th, om, color="0.55", lw=0.8, ls=":")
            ax.plot(th, -om, color="0.55", lw=0.8, ls=":")
            frames.append(plotting.tidy("b", f"full model (11) separatrix:H={H:.10g}",
                                        np.r_[th, th[::-1]], np.r_[om, -om[::-1]]))
        ax.plot([], [], color="0.55", lw=0.8, ls=":", label="full model (11), separatrix")
        for j, (label, th, om) in enumerate(printed):
            ax.plot(th, om, color=("k", "C4", "C5")[j], label=label, **plotting.PRINTED_STYLE)
            frames.append(plotting.tidy("b", label, th, om))
        mark_equilibria(ax, [(c, "center") for c in centers]
                        + [(s, "saddle") for s in extra], "b", frames)
        if window >= np.pi:
            parts.theta_axis(ax, lim=(-window, window))
            if window > np.pi:
                ax.set_xticks(np.linspace(-np.pi, np.pi, 5), parts.THETA_TICKS[1])
        ax.set(xlabel=r"$\theta$", ylabel=r"$\omega$", xlim=(-window, window),
               ylim=(-w_max, w_max), title=title)
        ax.title.set_fontsize(8)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, fontsize=6)
        plotting.panel_letter(ax, "b")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])


def printed_orbit(theta_T, omega_T, T_max: float = 8.0, n: int = 801):
    """The printed closed-form orbit (theta(T), omega(T)) sampled on [-T_max, T_max]."""
    T = np.linspace(-T_max, T_max, n)
    return theta_T(T), omega_T(T)


def printed_level(V, kappa: float, H: float, theta):
    """The upper and lower branch of the printed Hamiltonian's level H, joined for plotting."""
    th, om = level_curve(V, kappa, H, theta)
    return np.r_[th, np.nan, th], np.r_[om, np.nan, -om]
