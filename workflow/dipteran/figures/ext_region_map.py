"""Extension: the regions I-IV of `dipteran.bifurcation.regions` over the alpha-beta plane for several
gamma (the gathered chunked sweep `regions.grid_rows`, input `grid`), with the bifurcation sets
B1, B2 (Eq. 24, derived) that bound them."""
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from dipteran.pipeline import plotting
from dipteran.bifurcation.sets import bifurcation_sets
from dipteran.bifurcation.regions import grid_axes, grid_labels
from dipteran.figures.layout import parts

SECTION = "Section 4: bifurcation"
SET_STYLE = {"B1": dict(color="k", linewidth=1.4), "B2": dict(color="C0", linewidth=1.4)}


def run(cfg: dict, out: dict):
    gammas, a, b = grid_axes(cfg)              # the axes the sweep labelled
    A, B = np.meshgrid(a, b)
    maps = grid_labels(pd.read_csv(cfg["inputs"]["grid"], keep_default_na=False), cfg)
    ncol = min(3, len(gammas))
    nrow = -(-len(gammas) // ncol)
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(nrow, ncol, figsize=(3.6 * ncol, 3.9 * nrow), squeeze=False,
                                 layout="constrained")
        handles = {}                    # one legend for all panels, below them
        for k, (ax, gamma) in enumerate(zip(axes.flat, gammas)):
            letter = chr(ord("a") + k)
            labels = maps[k]
            parts.region_image(ax, A, B, labels)
            parts.label_regions(ax, A, B, labels)
            frames += parts.region_runs(letter, A, B, labels)
            for name, curves in bifurcation_sets(gamma, a, b).items():
                for i, c in enumerate(curves):
                    ax.plot(c[:, 0], c[:, 1], label=name if i == 0 else None, **SET_STYLE[name])
                    frames.append(plotting.tidy(letter, f"{name}:branch{i}", c[:, 0], c[:, 1]))
            ax.set(xlabel=r"$\alpha$", ylabel=r"$\beta$", xlim=(a[0], a[-1]), ylim=(b[0], b[-1]),
                   aspect="equal", title=rf"$\gamma={gamma:g}$")
            handles.update(zip(*ax.get_legend_handles_labels()[::-1]))
            plotting.panel_letter(ax, letter)
        for ax in list(axes.flat)[len(gammas):]:
            ax.set_visible(False)
        fig.legend(list(handles.values()), list(handles), loc="outside lower center",
                   ncol=len(handles), fontsize=7)
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
