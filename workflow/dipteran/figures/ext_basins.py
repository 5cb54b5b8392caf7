"""Extension: basins of attraction of the double well of the full model (10) at the
stroboscopic phase T = 0, below and above the first homoclinic tangency (the gathered chunk job
`chaos.chunks`, input `grid`), with their uncertainty exponents and basin entropies."""
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import ListedColormap
from matplotlib.ticker import NullFormatter

from dipteran.chaos import basins, chunks
from dipteran.chaos.melnikov_exact import melnikov_threshold
from dipteran.chaos.tangency import tangency
from dipteran.pipeline import plotting

SECTION = "Section 5.3: chaos"
CMAP = ListedColormap(["#3b6fb6", "#e8a33d", "#f2f2f2"])      # left, right, cross


def run(cfg: dict, out: dict):
    p = chunks.model(cfg)
    grid = chunks.grid(cfg)
    table = pd.read_csv(cfg["inputs"]["grid"])
    th, om = basins.axes(grid, cfg["window"])
    n = len(th)
    if len(table) != len(cfg["cases"]) * n * n:
        raise ValueError(f"inputs.grid = {cfg['inputs']['grid']}: {len(table)} rows, the "
                         f"{cfg['fidelity']} grid has {len(cfg['cases']) * n * n}")
    tg = tangency(p, p.Omega, "homoclinic")
    R = melnikov_threshold(p, p.Omega, "homoclinic")
    frames = [plotting.tidy("tangency", "M0", [p.Omega], [tg.M0], [tg.error]),
              plotting.tidy("tangency", "melnikov", [p.Omega], [p.xi * R])]
    ncase = len(cfg["cases"])
    with plotting.style():
        fig, axes = plt.subplots(2, ncase, figsize=(4.6 * ncase, 8.4),
                                 gridspec_kw={"height_ratios": [3, 1.6]}, squeeze=False)
        for j, case in enumerate(cfg["cases"]):
            letter = chr(ord("a") + j)
            rows = table[table["case"] == case["name"]]
            lab = rows["label"].to_numpy().reshape(n, n)     # rows omega0, columns theta0
            ks, f, a = basins.uncertainty(lab)
            S_b, S_bb = basins.basin_entropy(lab)
            shares = np.bincount(lab.ravel(), minlength=3) / lab.size
            ax = axes[0, j]
            ax.imshow(lab, origin="lower", extent=[*cfg["window"]["theta"], *cfg["window"]["omega"]],
                      cmap=CMAP, vmin=-0.5, vmax=2.5, aspect="auto", interpolation="nearest",
                      rasterized=True)
            ax.set(xlabel=r"$\theta_0$", ylabel=r"$\omega_0$",
                   title=f"{case['name']}: $M_0 = {case['M0']:g}$ = "
                         f"{case['M0'] / tg.M0:.3g} x tangency\n"
                         f"$\\alpha_u = {a:.2f}$, $S_b = {S_b:.2f}$, $S_{{bb}} = {S_bb:.2f}$")
            plotting.panel_letter(ax, letter)
            frames += [plotting.tidy(letter, "label", rows["theta0"], rows["omega0"], rows["label"]),
                       plotting.tidy(letter, "share", [0, 1, 2], shares),
                       plotting.tidy(letter, "measure", [0, 1, 2], [a, S_b, S_bb])]
            ax = axes[1, j]
            eps = ks * (cfg["window"]["theta"][1] - cfg["window"]["theta"][0]) / n
            ax.loglog(eps, f, "o-", color="k", ms=4)
            ax.loglog(eps, f[0] * (eps / eps[0]), ":", color="0.5", label=r"slope 1 (smooth)")
            ax.set(xlabel=r"$\varepsilon$ (rad)", ylabel=r"uncertain fraction $f(\varepsilon)$",
                   title=rf"$f \sim \varepsilon^{{\alpha_u}}$, $\alpha_u = {a:.2f}$ "
                         rf"(dimension {2 - a:.2f})")
            ax.legend(loc="lower right")
            for axis in (ax.xaxis, ax.yaxis):
                axis.set_minor_formatter(NullFormatter())
            plotting.panel_letter(ax, chr(ord("a") + ncase + j))
            frames.append(plotting.tidy(chr(ord("a") + ncase + j), "uncertain_fraction", eps, f))
        handles = [plt.Rectangle((0, 0), 1, 1, color=CMAP(i)) for i in range(3)]
        fig.legend(handles, [basins.LABELS[i] for i in range(3)], loc="upper center", ncol=3)
        fig.suptitle(rf"$\Omega_0 = {p.Omega:g}$, $\xi = {p.xi:g}$: first homoclinic tangency "
                     rf"$M_0^t = {tg.M0:.5g}$ (Melnikov $\xi R = {p.xi * R:.5g}$)", y=0.965)
        fig.tight_layout(rect=(0, 0, 1, 0.95))
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
