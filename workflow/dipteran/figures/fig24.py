"""Fig. 24(b): forced response of the bench -- stepped sweeps (and raw forced records) in
whatever directions and at whatever drive levels the folder holds -- over the continued 1T
response of the fitted model at each level (stable solid, unstable dashed, folds x).  A jump
is marked where a sweep's amplitude changes between two steps by more than JUMP_FACTOR times
its median step change and JUMP_SIGMAS standard uncertainties; when both sweeps jump, the
points carry the paper's letters (the down sweep starts at A and jumps from C to D, the up
sweep starts at E and jumps from F to B), else each jump is marked by its direction.  The
photograph of Fig. 24(a) cannot be reproduced."""
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from dipteran.figures.fig22 import coordinate_units, label, not_drawn, provenance
from dipteran.pipeline import plotting
from dipteran.pipeline.figure_checks import INTENDED

SECTION = "Section 6: experimental validation"

#: a jump: an amplitude change this many times the sweep's median step change ...
JUMP_FACTOR = 5.0
#: ... and this many standard uncertainties of the two amplitudes (where they are given)
JUMP_SIGMAS = 5.0
#: the paper's letters: (start, before the jump, after it) of the down and the up sweep
LETTERS = {"down": "ACD", "up": "EFB"}
MARKERS = {"up": ("^", "C0"), "down": ("v", "C3"), "stepped": ("o", "C2")}


def jump(s: pd.DataFrame):
    """(start, before, after) as (Omega, amplitude) of one sweep ordered in its direction, or
    None when no change between consecutive steps stands out (see the module doc)."""
    if len(s) < 3:
        return None
    a, w = s["amplitude"].to_numpy(), s["Omega"].to_numpy()
    u = s["u_amplitude"].fillna(0.0).to_numpy()
    d = np.abs(np.diff(a))
    j = int(np.argmax(d))
    if d[j] <= JUMP_FACTOR * np.median(d) or d[j] <= JUMP_SIGMAS * np.hypot(u[j], u[j + 1]):
        return None
    return (w[0], a[0]), (w[j], a[j]), (w[j + 1], a[j + 1])


def jump_points(sweeps: pd.DataFrame) -> dict:
    """Label -> (Omega, amplitude) of every detected jump: the paper's letters A-F when both
    sweeps (down and up) jump, else 'jump DIRECTION' and 'after DIRECTION'."""
    found = {}
    for direction in ("down", "up"):
        s = sweeps[sweeps["direction"] == direction].sort_values(
            "Omega", ascending=direction == "up")
        found[direction] = jump(s)
    if all(found.values()):
        return {letter: point for direction, pts in found.items()
                for letter, point in zip(LETTERS[direction], pts)}
    return {name: point for direction, pts in found.items() if pts
            for name, point in ((f"jump {direction}", pts[1]), (f"after {direction}", pts[2]))}


def run(cfg: dict, out: dict):
    inp = cfg["inputs"]
    meta = json.loads(Path(inp["meta"]).read_text())
    sw, th = pd.read_csv(inp["sweeps"]), pd.read_csv(inp["theory"])
    if sw.empty:
        return not_drawn(out, meta, "the folder holds no forced_sweep and no stepped "
                         "forced_record")
    freq, unit = coordinate_units(meta)
    levels = sorted(th["M0"].unique())        # the fitted model's drive levels
    frames = [provenance(meta)]
    with plotting.style():
        fig, ax = plt.subplots(figsize=(8.4, 4.6))
        labelled = set()
        br = th[th["point"] == "branch"]
        for li, M0 in enumerate(levels):
            shade = f"{0.2 + 0.45 * li / max(len(levels) - 1, 1):.2f}"
            for k, b in br[np.isclose(br["M0"], M0)].groupby("branch"):
                w, a, st = b["Omega"].to_numpy(), b["amplitude"].to_numpy(), b["stable"].to_numpy()
                cuts = np.r_[0, np.nonzero(st[1:] != st[:-1])[0] + 1, st.size]
                for i, j in zip(cuts[:-1], cuts[1:]):     # runs of equal stability, end to end
                    name = f"theory, level {M0:.4g}: {'stable' if st[i] else 'unstable'}"
                    ax.plot(w[i:j + 1], a[i:j + 1], color=shade, ls="-" if st[i] else "--",
                            lw=1.0, label=None if name in labelled else name)
                    labelled.add(name)
                for stable, name in ((True, "stable"), (False, "unstable")):
                    frames.append(plotting.tidy("b", f"theory:{M0:.6g}:{name}:branch{k}", w,
                                                np.where(st == stable, a, np.nan)))
        folds = th[th["point"] == "fold"]
        if len(folds):
            ax.plot(folds["Omega"], folds["amplitude"], "x", color="k", ms=6,
                    label="folds (theory)")
            frames.append(plotting.tidy("b", "theory:fold", folds["Omega"], folds["amplitude"]))
        for direction in sorted(sw["direction"].unique()):
            marker, color = MARKERS.get(direction, ("o", "C2"))
            s = sw[sw["direction"] == direction]
            # the two sweeps coincide where the response is unique: drawn on purpose
            eb = ax.errorbar(s["Omega"], s["amplitude"], yerr=s["u_amplitude"], fmt=marker, ms=4,
                             mfc="none", color=color, elinewidth=0.6, capsize=0,
                             label=f"{label(meta, s['file'].unique())}, {direction}")
            eb.lines[0].set_gid(INTENDED)
            frames.append(plotting.tidy("b", f"data:{direction}", s["Omega"], s["amplitude"],
                                        s["u_amplitude"]))
        for i, (name, (x, y)) in enumerate(jump_points(sw).items()):
            ax.annotate(name, (x, y), textcoords="offset points",
                        xytext=(6, 5 if i % 2 == 0 else -11), fontsize=8, fontweight="bold")
            frames.append(plotting.tidy("b", f"jump:{name}", [x], [y]))
        level = ", ".join(f"{m:.4g}" for m in levels)
        ax.set(xlabel=freq, ylabel=f"amplitude (half peak-to-peak, {unit})",
               title=f"{label(meta, sw['file'].unique())}: forced response, drive level "
                     f"{level} ({'units of 2kl²' if meta['model'] == 'dipteran' else 'm/s²'})")
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        plotting.panel_letter(ax, "b")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
