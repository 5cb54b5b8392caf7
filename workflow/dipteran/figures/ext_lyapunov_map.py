"""Extension: the largest Lyapunov exponent of the full model (10) over (Omega0, M0) at fixed
xi (the gathered chunk job `chaos.chunks`, input `grid`), with the first-order Melnikov
thresholds xi R(Omega0) of the homoclinic and heteroclinic orbits drawn on top."""
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import TwoSlopeNorm

from dipteran.chaos import chunks, lyapunov_map
from dipteran.chaos.manifolds import ORBITS
from dipteran.chaos.melnikov_exact import melnikov_threshold
from dipteran.pipeline import plotting

SECTION = "Section 5.3: chaos"
COLORS = {"homoclinic": "w", "heteroclinic": "k"}
STYLE = {"homoclinic": "-", "heteroclinic": "--"}


def run(cfg: dict, out: dict):
    p = chunks.model(cfg)
    grid = chunks.grid(cfg)
    table = pd.read_csv(cfg["inputs"]["grid"])
    Om, M0 = lyapunov_map.axes(grid)
    if len(table) != len(Om) * len(M0):
        raise ValueError(f"inputs.grid = {cfg['inputs']['grid']}: {len(table)} rows, the "
                         f"{cfg['fidelity']} grid has {len(Om) * len(M0)}")
    lam = table["lambda1"].to_numpy().reshape(len(Om), len(M0)).T
    frames = [plotting.tidy("a", "lambda1", table["Omega"], table["M0"], table["lambda1"])]
    Oc = np.linspace(Om[0], Om[-1], cfg["melnikov_points"])
    with plotting.style():
        fig, ax = plt.subplots(figsize=(7.0, 5.0))
        span = max(float(np.nanmax(np.abs(lam))), 1e-3)
        mesh = ax.pcolormesh(Om, M0, lam, shading="nearest", cmap="RdBu_r",
                             norm=TwoSlopeNorm(0.0, -span, span), rasterized=True)
        fig.colorbar(mesh, ax=ax, label=r"largest Lyapunov exponent $\lambda_1$ (per unit $T$)")
        ax.contour(Om, M0, lam, levels=[cfg["chaos_level"]], colors="0.3", linewidths=0.6)
        for orbit in ORBITS:
            R = np.array([melnikov_threshold(p, float(o), orbit) for o in Oc])
            ax.plot(Oc, p.xi * R, STYLE[orbit], color=COLORS[orbit], linewidth=1.6,
                    label=rf"Melnikov {orbit}: $M_0 = \xi R(\Omega_0)$")
            frames.append(plotting.tidy("a", f"melnikov:{orbit}", Oc, p.xi * R))
        ax.set(xlabel=r"$\Omega_0$", ylabel=r"$M_0$", xlim=(Om[0], Om[-1]),
               ylim=(M0[0], M0[-1]),
               title=rf"$\alpha = {p.alpha:g}$, $\beta = {p.beta:g}$, $\gamma = {p.gamma:g}$, "
                     rf"$\kappa = {p.kappa:g}$, $\xi = {p.xi:g}$; grid {len(Om)} x {len(M0)}, "
                     f"{grid['initial']} starts, {grid['periods']} periods")
        ax.legend(loc="upper left", framealpha=0.9)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
