"""ext_melnikov_exact: the exact first-order Melnikov threshold R = M0_crit/xi of the full model
(10) on its own separatrices, for points across the regions, against the approximations.

(a) homoclinic loops (region IV), (b) heteroclinic connections, each R(Omega_0) exact (solid)
beside the corrected closed form of the approximation at that point (dash-dot) and the
printed one (dashed); (c) the signed forcing integral F(Omega_0), whose zeros make R infinite."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from dipteran.chaos.melnikov_exact import melnikov
from dipteran.core.params import Params
from dipteran.figures.fig17 import exact_curve, legend_below, ratios, shown
from dipteran.pipeline import plotting

SECTION = "Section 5.3: chaos (Melnikov thresholds)"
APPROX_STYLE = dict(linestyle="-.", linewidth=1.0)


def run(cfg: dict, out: dict):
    Om = np.geomspace(cfg["Omega"]["min"], cfg["Omega"]["max"], cfg["Omega"]["n"])
    top = 1e3
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(1, 3, figsize=(13.5, 6.0))
        for j, pt in enumerate(cfg["points"]):
            p = Params(pt["alpha"], pt["beta"], pt["gamma"], cfg["kappa"])
            name = f"{pt['orbit']}:alpha={p.alpha:g},beta={p.beta:g},gamma={p.gamma:g}"
            grid, _ = exact_curve(p, Om, pt["orbit"])
            mel = melnikov(p, grid, pt["orbit"])
            ax = axes[0 if pt["orbit"] == "homoclinic" else 1]
            lbl = rf"$\alpha={p.alpha:g},\beta={p.beta:g},\gamma={p.gamma:g}$"
            ax.semilogy(grid, shown(mel.ratio, top), color=f"C{j}", label=lbl + " exact")
            frames.append(plotting.tidy("ab"[ax is axes[1]], f"exact:{name}", grid, mel.ratio))
            for key in pt["approximations"]:
                R, _ = ratios(key, p, Om, False)
                ax.semilogy(Om, shown(R["corrected"], top), color=f"C{j}", **APPROX_STYLE)
                ax.semilogy(Om, shown(R["printed"], top), color=f"C{j}", **plotting.PRINTED_STYLE)
                for s in ("corrected", "printed"):
                    frames.append(plotting.tidy("ab"[ax is axes[1]], f"{s}:{key}:{name}", Om,
                                                R[s]))
            axes[2].plot(grid, mel.F, color=f"C{j}", linestyle="-" if pt["orbit"] == "homoclinic"
                         else "--", label=lbl + f" {pt['orbit'][:3]}.")
            frames.append(plotting.tidy("c", f"F:{name}", grid, mel.F))
            frames.append(plotting.tidy("J", name, [0.0], [mel.J]))
        for ax, title in zip(axes[:2], ("homoclinic loops of the saddle (region IV)",
                                        "heteroclinic connections")):
            ax.plot([], [], "k", label="exact, full model (10)")
            ax.plot([], [], "k", **APPROX_STYLE, label="corrected approximation")
            ax.plot([], [], "k", **plotting.PRINTED_STYLE, label="as printed, Eq. (54)/(59)/(64)")
            ax.set_xlabel(r"$\Omega_0$")
            ax.set_ylabel(r"$R = M_{0,\mathrm{crit}}/\xi$")
            ax.set_ylim(1e-2, top)
            ax.set_title(title, fontsize=9)
            legend_below(ax, ncol=2)
        axes[2].axhline(0.0, color="k", linewidth=0.6)
        axes[2].set_xlabel(r"$\Omega_0$")
        axes[2].set_ylabel(r"$F(\Omega_0) = 2\int_0^\infty |\omega_s| \,\{\sin,\cos\}(\Omega_0 T)\,dT$")
        axes[2].set_title("forcing integral (its zeros: R infinite)", fontsize=9)
        legend_below(axes[2], ncol=2)
        for ax, letter in zip(axes, "abc"):
            plotting.panel_letter(ax, letter)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
