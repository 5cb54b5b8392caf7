"""Fig. 22(b): the static moment against theta: bench data with error bars, the theory of
Eq. (13b) at the nominal geometry (alpha = a/l, beta = b/l, gamma = m g d/(k l^2)) and at
the fitted parameters (dipteran.experiment.identify.fit_static), and the residuals.  The
photograph of Fig. 22(a) cannot be reproduced."""
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from dipteran.experiment import identify
from dipteran.pipeline import plotting
from dipteran.pipeline.provenance import DATA_HASH_SERIES, NOT_DRAWN_SERIES
from dipteran.pipeline.figure_checks import INTENDED

SECTION = "Section 6: experimental validation"


def label(meta, files=None) -> str:
    """What the data are: SYNTHETIC only when every file drawn is marked synthetic in its
    sidecar (meta["synthetic"] lists those); `files` the files drawn (default: all)."""
    drawn = set(meta["files"] if files is None else (f"{f}.csv" for f in files))
    marked = drawn & set(meta["synthetic"])
    if drawn and marked == drawn:
        return "SYNTHETIC data (virtual prototype)"
    return f"bench data ({len(marked)} of {len(drawn)} files SYNTHETIC)" if marked else "bench data"


def fitted_values(fit: pd.DataFrame, data_set: str) -> dict:
    rows = fit[fit["data_set"] == data_set]
    return dict(zip(rows["parameter"], rows["value"]))


def provenance(meta) -> pd.DataFrame:
    """The tidy series that records the bench data a figure was drawn from (its hash)."""
    return plotting.tidy("meta", f"{DATA_HASH_SERIES}{meta['data_hash']}", [np.nan], [np.nan])



def not_drawn(out: dict, meta, reason: str) -> pd.DataFrame:
    """A figure that says it cannot be drawn from this folder (and why), instead of failing or
    leaving another data set's figure in place; its table records the reason and the data."""
    with plotting.style():
        fig = plt.figure(figsize=(6.4, 1.6))
        fig.text(0.5, 0.5, f"Not drawn from {meta['folder']}:\n{reason}", ha="center",
                 va="center", fontsize=9, wrap=True)
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table([provenance(meta), plotting.tidy("meta", NOT_DRAWN_SERIES + reason,
                                                                [np.nan], [np.nan])], out["csv"])


def coordinate_units(meta) -> tuple[str, str]:
    """(frequency label, amplitude unit) of the folder's model class."""
    if meta["model"] == "duffing":
        return r"$\omega$ (rad/s)", "m"
    return r"$\Omega_0$ (units of $\omega_n = \sqrt{k/m}$)", "rad"


def run(cfg: dict, out: dict):
    inp = cfg["inputs"]
    meta = json.loads(Path(inp["meta"]).read_text())
    st = pd.read_csv(inp["static"])
    if st.empty:
        return not_drawn(out, meta, "the folder holds no static_moment file" +
                         (" (model duffing has no static kind)" if meta["model"] == "duffing"
                          else ""))
    fit = pd.read_csv(inp["fit"])
    v = fitted_values(fit, "static")
    nom = meta["nominal"]
    th = np.linspace(-np.pi, np.pi, cfg["theta_points"])
    nominal = identify.static_model(th, 0.0, {"alpha": nom["alpha"], "beta": nom["beta"],
                                              "gamma": nom["gamma"], "sigma": 1.0, "delta": 0.0,
                                              "bias": 0.0, "mu_s": 0.0})
    frames = [provenance(meta), plotting.tidy("a", "theory:nominal", th, nominal)]
    with plotting.style():
        fig, (ax, axr) = plt.subplots(2, 1, figsize=(6.4, 6.0), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1.2]})
        ax.plot(th, nominal, color="0.4", lw=1.0, ls="--",
                label=rf"Eq. (13b), nominal $\alpha$={nom['alpha']:.3g}, $\beta$={nom['beta']:.3g}, "
                      rf"$\gamma$={nom['gamma']:.3g}")
        for s, name, color in ((1, "up", "C0"), (-1, "down", "C3")):
            curve = identify.static_model(th, s, v)
            ax.plot(th, curve, color=color, lw=1.0, label=f"fitted, approached {name}")
            frames.append(plotting.tidy("a", f"theory:fitted:{name}", th, curve))
            d = st[st["direction"] == s] if (st["direction"] != 0).any() else st
            # up and down readings differ by twice the friction: they overlap on purpose
            eb = ax.errorbar(d["theta"], d["moment"], yerr=d["u_moment"], xerr=d["u_theta"],
                             fmt="o", ms=3, color=color, elinewidth=0.8, capsize=0,
                             label=f"{label(meta, st['file'].unique())}, {name}")
            eb.lines[0].set_gid(INTENDED)
            r = (d["moment"] - identify.static_model(d["theta"], d["direction"], v)) / d["u_moment"]
            axr.plot(d["theta"], r, "o", ms=3, color=color, gid=INTENDED)
            frames += [plotting.tidy("a", f"data:{name}", d["theta"], d["moment"], d["u_moment"]),
                       plotting.tidy("b", f"residual:{name}", d["theta"], r)]
            if (st["direction"] == 0).all():
                break
        axr.axhline(0, color="0.5", lw=0.6)
        ax.set(ylabel=r"$M_s$ (units of $2kl^2$)",
               title=f"{label(meta, st['file'].unique())}\nfitted " + ", ".join(
                   f"{n} = {v[n]:.4g}" for n in ("alpha", "beta", "gamma", "sigma")))
        axr.set(xlabel=r"$\theta$ (rad)", ylabel="residual / u", xlim=(-np.pi, np.pi))
        ax.legend(fontsize=6, loc="upper left")
        plotting.panel_letter(ax, "a")
        plotting.panel_letter(axr, "b")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
