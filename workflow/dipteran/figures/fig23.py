"""Fig. 23(b): free releases from rest.  (a) per-cycle amplitude against frequency of every
release (processing: turning points, in-well and cross-well cycles) over the exact
conservative backbone of the nominal and the fitted model (exact orbits, in-well around the
right well and cross-well, dense in energy); (b, c) time histories of releases against the
fitted model from the same release (the kernels, with Coulomb friction half-swing by
half-swing).  The photograph of Fig. 23(a) cannot be reproduced."""
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from dipteran.core.params import Params
from dipteran.figures.fig22 import fitted_values, label, not_drawn, provenance
from dipteran.free.conservative import orbit, saddles, separatrix_energies
from dipteran.pipeline import plotting
from dipteran.pipeline.figure_checks import INTENDED
from dipteran.statics.landscape import equilibria, potential

SECTION = "Section 6: experimental validation"


#: energies near a separatrix end of a branch: relative distances CLOSEST ... 0.1 from it,
#: PER_DECADE per decade (the period grows as -log of the distance: a smooth curve needs them)
CLOSEST, PER_DECADE = 1e-7, 4


def _fractions(n: int, well: bool) -> np.ndarray:
    """Fractions of a branch's energy band: n evenly spread (in amplitude, energy ~ amplitude^2,
    from the bottom of a `well`), and logarithmic clusters at each separatrix end (the top;
    the bottom too unless `well`)."""
    decades = round(-np.log10(CLOSEST)) - 1
    ends = np.logspace(np.log10(CLOSEST), -1, PER_DECADE * decades + 1)
    even = np.linspace(0, 1, n + 2)[1:-1]
    t = np.r_[even ** 2 if well else even, 1 - ends, [] if well else ends]
    return np.unique(t)


def backbone(p: Params, n: int) -> pd.DataFrame:
    """(amplitude, frequency, kind) of the exact free orbits (dipteran.free.conservative.orbit)
    of the right well: in-well from its small-amplitude limit sqrt(K/kappa) up to the barrier,
    cross-well from the barrier up to the next separatrix level (releases from rest between the
    right well and pi); energies `_fractions` of each band, dense where the period diverges."""
    centre = max((e for e in equilibria(p) if e.kind == "center"), key=lambda e: e.theta)
    levels = separatrix_energies(p)
    E_c = float(potential(centre.theta, p))
    barrier = min(L for L in levels if L > E_c)
    saddle = min(saddles(p), key=lambda s: abs(s.energy - barrier)).theta
    rows = [(0.0, float(np.sqrt(centre.stiffness / p.kappa)), "in-well")]
    bands = [(centre.theta, E_c, barrier, True)]
    above = [L for L in levels if L > barrier]
    if above:
        bands.append((saddle, barrier, above[0], False))
    for theta0, lo, hi, well in bands:
        for t in _fractions(n, well):
            orb = orbit(p, theta0, float(np.sqrt(2 * t * (hi - lo) / p.kappa)))
            rows.append((orb.amplitude, orb.frequency, orb.kind))
    return pd.DataFrame(rows, columns=["amplitude", "frequency", "kind"])


def run(cfg: dict, out: dict):
    inp = cfg["inputs"]
    meta = json.loads(Path(inp["meta"]).read_text())
    cyc, pred = pd.read_csv(inp["cycles"]), pd.read_csv(inp["predictions"])
    if cyc.empty:
        return not_drawn(out, meta, "the folder holds no free_release file with cycles")
    if meta["model"] != "dipteran":
        return not_drawn(out, meta, "the exact backbone is the mechanism's (model dipteran); "
                         "the releases' fit is in the report")
    fit = pd.read_csv(inp["fit"])
    # the static parameters as the release fit refined them (it reports them beside kappa)
    v = {**meta["nominal"], **fitted_values(fit, "static"), **fitted_values(fit, "releases")}
    nom = meta["nominal"]
    models = {"nominal": Params(alpha=nom["alpha"], beta=nom["beta"], gamma=nom["gamma"],
                                kappa=nom["kappa"]),
              "fitted": Params(alpha=v["alpha"], beta=v["beta"], gamma=v["gamma"],
                               kappa=v["kappa"])}
    frames = [provenance(meta)]
    releases = list(dict.fromkeys(cyc["release"]))
    shown = releases[:cfg["histories"]]
    with plotting.style():
        fig = plt.figure(figsize=(9.0, 6.4))
        ax = fig.add_subplot(1, 2, 1)
        hist = [fig.add_subplot(len(shown), 2, 2 * (i + 1)) for i in range(len(shown))]
        for name, ls in (("nominal", "--"), ("fitted", "-")):
            bb = backbone(models[name], cfg["backbone_points"])
            for kind in ("in-well", "cross-well"):
                b = bb[bb["kind"] == kind]
                ax.plot(b["frequency"], b["amplitude"], color="0.3", ls=ls, lw=1.0,
                        label=f"exact backbone, {name}" if kind == "in-well" else None)
                frames.append(plotting.tidy("a", f"backbone:{name}:{kind}", b["frequency"],
                                            b["amplitude"]))
        for i, r in enumerate(releases):
            c = cyc[cyc["release"] == r]
            for kind, marker in (("in-well", "o"), ("cross-well", "s")):
                ck = c[c["kind"] == kind]
                # releases share one backbone: their cycles coincide on purpose
                ax.plot(ck["frequency"], ck["amplitude"], marker, ms=3, color=f"C{i}", mfc="none",
                        label=f"{r} ({kind})" if len(ck) else None, gid=INTENDED)
                frames.append(plotting.tidy("a", f"data:{r}:{kind}", ck["frequency"],
                                            ck["amplitude"]))
        ax.set(xlabel=r"frequency $\Omega$ (units of $\omega_n$)",
               ylabel="amplitude (half peak-to-peak, rad)",
               title=f"{label(meta, releases)}: releases from rest")
        ax.legend(fontsize=5.5, loc="upper right")
        plotting.panel_letter(ax, "a")
        for axh, r, letter in zip(hist, shown, "bcd"):
            x = pred[(pred["data_set"] == "release") & (pred["file"] == r)]
            axh.plot(x["x"], x["observed"], ".", ms=1.5, color="C0")
            axh.plot(x["x"], x["predicted"], "-", lw=0.8, color="C3")
            frames += [plotting.tidy(letter, f"data:{r}", x["x"], x["observed"]),
                       plotting.tidy(letter, f"model:{r}", x["x"], x["predicted"])]
            axh.set(xlabel=r"$T$ after the release", ylabel=r"$\theta$ (rad)")
            axh.set_title(f"{r}: data (dots), fitted model (line)", fontsize=7)
            plotting.panel_letter(axh, letter)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
