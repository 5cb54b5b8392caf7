"""Energy surfaces and phase portraits of a conservative oscillator H = kappa omega^2/2 + V(theta)
(Figs. 5, 16, 18, 20): each orbit is drawn from its energy as omega = +-sqrt(2 (H - V)/kappa),
with its turning points (roots of V = H) inserted into the grid, so that closed orbits close
and separatrices run into their saddles; no contouring."""
from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from dipteran.pipeline import plotting
from dipteran.figures.layout import parts

#: line styles of the paper's Fig. 5 caption, by orbit family
STYLES = {"small": dict(linestyle="--", color="C0"), "middle": dict(linestyle="-.", color="C2"),
          "separatrix": dict(linestyle="-.", color="C3", linewidth=1.4),
          "large": dict(linestyle="-", color="C1")}


def level_curve(V, kappa: float, H: float, theta, extra=()):
    """(theta, omega >= 0) on the level H: theta is the grid with `extra` points (saddles) and
    the roots of V = H inserted; omega is NaN where V > H (no motion)."""
    th = np.union1d(np.asarray(theta, float), np.asarray(extra, float))
    f = H - V(th)
    roots = [brentq(lambda x: H - V(x), th[i], th[i + 1], xtol=1e-15, rtol=1e-15)
             for i in np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0]]
    th = np.union1d(th, roots)
    f = H - V(th)
    f[np.isin(th, roots)] = 0.0
    f[np.abs(f) <= 1e-13 * max(1.0, abs(H))] = 0.0            # a saddle on its own level
    with np.errstate(invalid="ignore"):
        om = np.where(f >= 0, np.sqrt(2 * np.maximum(f, 0.0) / kappa), np.nan)
    return th, om


def draw_levels(ax, V, kappa, levels, theta, extra, panel, frames, prefix=""):
    """Draw each (family, H) of `levels` as the upper and lower branch; record them in frames."""
    seen = set()
    for family, H, style in levels:
        th, om = level_curve(V, kappa, H, theta, extra)
        label = None if family in seen else family
        seen.add(family)
        ax.plot(th, om, label=label, **style)
        ax.plot(th, -om, **style)
        frames.append(plotting.tidy(panel, f"{prefix}{family}:H={H:.10g}",
                                    np.r_[th, th[::-1]], np.r_[om, -om[::-1]],
                                    np.full(2 * th.size, H)))


def draw_surface(ax, V, kappa, theta, omega, z_max, labels=(r"$\theta$", r"$\omega$", r"$H$"),
                 levels=(), extra=()):
    """H over (theta, omega), held flat above z_max (None: not clipped); the levels drawn on it
    as 3D curves.  Returns (Theta, Omega, H) of the grid."""
    TH, OM = np.meshgrid(theta, omega)
    Z = kappa * OM**2 / 2 + V(TH)
    z_max = float(np.nanmax(Z)) if z_max is None else z_max
    parts.surface(ax, TH, OM, Z, labels, clip=(float(np.nanmin(Z)), z_max), view=(30, -62))
    for family, H, style in levels:
        if H > z_max:
            continue
        th, om = level_curve(V, kappa, H, theta, extra)
        for sign in (1, -1):
            ax.plot(th, sign * om, np.full(th.size, H), color=style.get("color", "k"),
                    linestyle=style.get("linestyle", "-"), linewidth=0.9, zorder=5)
    return TH, OM, Z


def mark_equilibria(ax, points, panel, frames):
    """points: (theta, kind) pairs; filled center, open saddle, on omega = 0."""
    for th, kind in points:
        ax.plot([th], [0.0], ls="none", ms=4.5, zorder=6, **parts.MARK[kind])
        frames.append(plotting.tidy(panel, f"equilibrium:{kind}", [th], [0.0]))
