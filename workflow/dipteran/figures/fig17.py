"""Fig. 17: chaos threshold of the double-well Duffing approximation (50), Eqs. (53)-(54).

The layout shared by Figs. 17, 19 and 21 (`draw_thresholds`): (a) the critical surface
M0 = xi_0 R(Omega_0) over Omega_0-xi_0, up to the top of the M0 axis
(`layout.threshold_surface.strip`: xi_0 <= M0_max/R, an exact edge); (b) M0 against
Omega_0 for a few xi_0; (c) M0 against xi_0 for a few Omega_0, up to the top alike; (d)
xi_0 = M0/R against Omega_0 for a few M0.  Corrected closed form
solid, as printed dashed, and the exact first-order threshold of the full model (10) on the
separatrix the approximation stands for (xi_0 read as the model's xi) dotted."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from dipteran.chaos import approximations as A
from dipteran.chaos import melnikov as M
from dipteran.chaos.melnikov_exact import melnikov
from dipteran.core.params import Params
from dipteran.figures.layout.threshold_surface import strip
from dipteran.pipeline import plotting

SECTION = "Section 5.3: chaos (Melnikov thresholds)"
EXACT_STYLE = dict(linestyle=":", linewidth=1.6)


def ratios(key: str, p: Params, Om: np.ndarray, exact: bool):
    """{'corrected', 'printed'[, 'exact']: R = M0/xi_0 at threshold over Omega_0}."""
    vals = A.coefficients(key, p)
    R_c = sp.lambdify(M.Omega, M.closed_form(key).ratio.subs(vals), "numpy")
    out = {"corrected": np.broadcast_to(R_c(Om), Om.shape).astype(float),
           "printed": np.array([M.printed_ratio(key, vals, w) for w in Om])}
    if exact:
        out["exact"] = melnikov(p, Om, A.ORBIT[key]).ratio
    return out, vals


def exact_curve(p: Params, Om: np.ndarray, orbit: str, step: float = 0.1, passes: int = 8):
    """(Omega, R) of the full model on Om, refined by bisection where log R changes by more
    than `step` between neighbours (near a zero of F, a pole of R)."""
    grid, R = Om, melnikov(p, Om, orbit).ratio
    for _ in range(passes):
        with np.errstate(divide="ignore", invalid="ignore"):
            steep = np.flatnonzero(np.abs(np.diff(np.log(R))) > step)
        if not len(steep):
            break
        mid = (grid[steep] + grid[steep + 1]) / 2
        grid = np.concatenate([grid, mid])
        R = np.concatenate([R, melnikov(p, mid, orbit).ratio])
        order = np.argsort(grid)
        grid, R = grid[order], R[order]
    return grid, R


def _span(r: dict, geometric: bool = False) -> np.ndarray:
    """The grid of a {min, max, n} block (geometric: denser where R ~ 1/Omega_0 is steep)."""
    return (np.geomspace if geometric else np.linspace)(r["min"], r["max"], r["n"])


def shown(y, top, bottom=0.0):
    """y with the points outside [bottom, top] left out of the drawing, except those next to
    a point inside: the segment between them is drawn and the axes clip it at their edge, so
    a curve runs exactly to the edge.  A point above and a point below never join (no line
    across a pole, where R jumps from +inf to -inf): both are left out."""
    y = np.asarray(y, dtype=float)
    inside = np.asarray((y >= bottom) & (y <= top))
    near = inside.copy()
    near[1:] |= inside[:-1]
    near[:-1] |= inside[1:]
    with np.errstate(invalid="ignore"):
        side = np.where(inside, 0, np.sign(y - top) + np.sign(y - bottom))     # +-2 outside
    flip = np.zeros_like(inside)
    flip[1:] |= side[1:] * side[:-1] < 0
    flip[:-1] |= side[:-1] * side[1:] < 0
    return np.where(near & ~flip & np.isfinite(y), y, np.nan)


def legend_below(ax, ncol=4):
    """The legend under the axes, off the data."""
    ax.legend(fontsize=7, ncol=ncol, loc="upper center", bbox_to_anchor=(0.5, -0.16),
              frameon=False)


def draw_thresholds(key: str, cfg: dict, out: dict):
    p = Params(cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"])
    Om, xis = _span(cfg["Omega"], geometric=True), _span(cfg["xi"])
    R, vals = ratios(key, p, Om, False)
    grid = {s: Om for s in R}
    if cfg["exact"]:
        grid["exact"], R["exact"] = exact_curve(p, Om, A.ORBIT[key])
    number = M.PRINTED[key][1]
    label = {"corrected": "corrected", "printed": f"as printed, Eq. ({number})",
             "exact": f"exact, full model ({A.ORBIT[key]})"}
    style = {"corrected": dict(linestyle="-"), "printed": plotting.PRINTED_STYLE,
             "exact": EXACT_STYLE}
    top = cfg["M0_max"]
    frames = [plotting.tidy("R", s, grid[s], R[s]) for s in R]
    with plotting.style():
        fig = plt.figure(figsize=(10.5, 10.5))
        ax = fig.add_subplot(2, 2, 1, projection="3d")
        for s, cmap in (("corrected", "viridis"), ("printed", None)):     # on the Omega grid
            W, X, Z = strip(Om, R[s], xis[0], xis[-1], len(xis), top)
            if cmap:
                ax.plot_surface(W, X, Z, cmap=cmap, vmin=0, vmax=top, linewidth=0,
                                antialiased=False, rasterized=True, alpha=0.9)
            else:
                ax.plot_wireframe(W, X, Z, color="k", linewidth=0.4, linestyle="--",
                                  rstride=max(1, len(xis) // 8), cstride=max(1, len(Om) // 12))
            frames.append(plotting.tidy("a", s, W, X, Z))
        ax.set_xlabel(r"$\Omega_0$")
        ax.set_ylabel(r"$\xi_0$")
        ax.set_zlabel(r"$M_0$")
        ax.set_zlim(0, top)
        ax.set_title("surface: corrected; wireframe: " + label["printed"], fontsize=8)
        ax.view_init(elev=25, azim=-125)
        plotting.panel_letter(ax, "a")
        R_at = ratios(key, p, np.array(cfg["Omega_curves"], dtype=float), cfg["exact"])[0]
        panels = [("b", cfg["xi_curves"], r"\xi_0"), ("c", cfg["Omega_curves"], r"\Omega_0"),
                  ("d", cfg["M0_curves"], "M_0")]
        for i, (letter, family, sym) in enumerate(panels):
            ax = fig.add_subplot(2, 2, i + 2)
            for j, v in enumerate(family):
                for s in R:
                    x = grid[s]
                    if letter == "b":
                        y = v * R[s]
                    elif letter == "c":       # the line M0 = xi_0 R up to the axis' top
                        _, x, y = (a[:, 0] for a in strip([v], R_at[s][j:j + 1], xis[0],
                                                          xis[-1], len(xis), top))
                    else:
                        with np.errstate(divide="ignore"):
                            y = v / R[s]
                    ax.plot(x, shown(y, cfg["xi"]["max"] if letter == "d" else top),
                            color=f"C{j}", **style[s],
                            label=rf"${sym}={v:g}$" if s == "corrected" else None)
                    frames.append(plotting.tidy(letter, f"{s}:{v:g}", x, y))
            for s in R:          # the line styles, once, in black
                ax.plot([], [], color="k", **style[s], label=label[s])
            if letter == "d":
                ax.set_ylim(0, cfg["xi"]["max"])
                ax.set_ylabel(r"$\xi_0$ at threshold")
            else:
                ax.set_ylim(0, top)
                ax.set_ylabel(r"$M_0$ at threshold")
            ax.set_xlabel(r"$\xi_0$" if letter == "c" else r"$\Omega_0$")
            legend_below(ax, ncol=3)
            plotting.panel_letter(ax, letter)
        coef = ", ".join(f"{sp.latex(k)}={float(v):.4g}" for k, v in vals.items())
        fig.suptitle(rf"Eq. ({A.EQUATION[key]}) at $\alpha={p.alpha:g},\ \beta={p.beta:g},\ "
                     rf"\gamma={p.gamma:g}$: ${coef}$", fontsize=9)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])


def run(cfg: dict, out: dict):
    return draw_thresholds("duffing", cfg, out)
