"""Fig. 24(b): forced response, stepped sweeps up and down (bench data) over the continued 1T
response of the fitted ideal model (dipteran.continue_orbits: stable solid, unstable dashed,
folds x), with the jump points of the paper's text: the down sweep starts at A and jumps
from C to D, the up sweep starts at E and jumps from F to B.  The photograph of Fig. 24(a)
cannot be reproduced."""
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from dipteran.figures.fig22 import label
from dipteran.pipeline import plotting
from dipteran.pipeline.figure_checks import INTENDED

SECTION = "Section 6: experimental validation"


def jump_points(sweeps: pd.DataFrame) -> dict:
    """Letter -> (Omega, amplitude): A, C, D on the down sweep; E, F, B on the up sweep (the
    largest amplitude change between consecutive steps is the jump)."""
    out = {}
    for direction, (start, before, after) in (("down", "ACD"), ("up", "EFB")):
        s = sweeps[sweeps["direction"] == direction]
        s = s.sort_values("Omega", ascending=direction == "up")
        a, w = s["amplitude"].to_numpy(), s["Omega"].to_numpy()
        j = int(np.argmax(np.abs(np.diff(a))))
        out[start], out[before], out[after] = (w[0], a[0]), (w[j], a[j]), (w[j + 1], a[j + 1])
    return out


def run(cfg: dict, out: dict):
    inp = cfg["inputs"]
    meta = json.loads(Path(inp["meta"]).read_text())
    sw, th = pd.read_csv(inp["sweeps"]), pd.read_csv(inp["theory"])
    br = th[th["point"] == "branch"]
    frames = []
    with plotting.style():
        fig, ax = plt.subplots(figsize=(8.4, 4.6))
        labelled = set()
        for k, b in br.groupby("branch"):
            w, a, st = b["Omega"].to_numpy(), b["amplitude"].to_numpy(), b["stable"].to_numpy()
            cuts = np.r_[0, np.nonzero(st[1:] != st[:-1])[0] + 1, st.size]
            for i, j in zip(cuts[:-1], cuts[1:]):     # runs of equal stability, joined end to end
                name = "stable" if st[i] else "unstable"
                ax.plot(w[i:j + 1], a[i:j + 1], color="0.2", ls="-" if st[i] else "--", lw=1.0,
                        label=None if name in labelled else f"theory, fitted model: {name}")
                labelled.add(name)
            for stable, name in ((True, "stable"), (False, "unstable")):
                frames.append(plotting.tidy("b", f"theory:{name}:branch{k}", w,
                                            np.where(st == stable, a, np.nan)))
        folds = th[th["point"] == "fold"]
        ax.plot(folds["Omega"], folds["amplitude"], "x", color="k", ms=6, label="folds (theory)")
        frames.append(plotting.tidy("b", "theory:fold", folds["Omega"], folds["amplitude"]))
        for direction, marker, color in (("up", "^", "C0"), ("down", "v", "C3")):
            s = sw[sw["direction"] == direction]
            # the two sweeps coincide where the response is unique: drawn on purpose
            eb = ax.errorbar(s["Omega"], s["amplitude"], yerr=s["u_amplitude"], fmt=marker, ms=4,
                             mfc="none", color=color, elinewidth=0.6, capsize=0,
                             label=f"{label(meta)}, sweep {direction}")
            eb.lines[0].set_gid(INTENDED)
            frames.append(plotting.tidy("b", f"data:{direction}", s["Omega"], s["amplitude"],
                                        s["u_amplitude"]))
        for letter, (x, y) in jump_points(sw).items():
            ax.annotate(letter, (x, y), textcoords="offset points", xytext=(5, 4), fontsize=9,
                        fontweight="bold")
            frames.append(plotting.tidy("b", f"jump:{letter}", [x], [y]))
        M0 = float(th["M0"].iloc[0])
        ax.set(xlabel=r"$\Omega_0$", ylabel=r"amplitude (half peak-to-peak, rad)",
               title=f"{label(meta)}: forced response, $M_0$ = {M0:.4g} (fitted units)")
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        plotting.panel_letter(ax, "b")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
