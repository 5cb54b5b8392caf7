"""Extension: the first homoclinic and heteroclinic tangencies of the full model (10), found
from the manifolds of the saddle orbit (`chaos.tangency`), against the first-order Melnikov
threshold p.xi * R(Omega0) (`chaos.melnikov_exact.melnikov_threshold`)."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.chaos.manifolds import ORBITS, separation
from dipteran.chaos.melnikov_exact import melnikov_threshold
from dipteran.chaos.tangency import tangency
from dipteran.core.params import Params
from dipteran.figures.layout import parts
from dipteran.pipeline import plotting
from dipteran.pipeline.io import known_digits

SECTION = "Section 5.3: chaos"
COLORS = {"homoclinic": "C0", "heteroclinic": "C3"}
MARKERS = {"homoclinic": "o", "heteroclinic": "s"}
STRIDE = 8           # every 8th of the 4096 phases of d(tau) is drawn and tabulated
FACTOR_STYLE = {0: dict(linestyle="--"), 1: dict(linestyle="-"), 2: dict(linestyle=":")}


def run(cfg: dict, out: dict):
    p = Params(**cfg["model"])
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(2, 2, figsize=(9.5, 8.6))
        # (a), (b): the separation d of the manifolds over one forcing period
        Om = cfg["Omega"]
        for ax, orbit, letter in zip(axes[0], ORBITS, "ab"):
            tg = tangency(p, Om, orbit)
            for j, f in enumerate(cfg["factors"]):
                sep = separation(p.replace(M0=f * tg.M0, Omega=Om), orbit)
                T = sep.saddle.period
                tau, d = sep.tau[::STRIDE] / T, sep.d[::STRIDE]
                ax.plot(tau, d, color=COLORS[orbit], **FACTOR_STYLE[j % 3],
                        label=rf"$M_0 = {f:g}\,M_0^{{t}}$")
                frames.append(plotting.tidy(letter, f"d:factor={f:g}", tau, d,
                                            np.full(tau.shape, f * tg.M0)))
            ax.axhline(0.0, color="k", linewidth=0.8)
            what = r"$\omega$ at $\theta = \theta_3$" if orbit == "homoclinic" else r"$\omega$ at $\theta = 0$"
            ax.set(xlabel=r"crossing phase $\tau/T$", ylabel=f"separation $d$ ({what})",
                   title=f"{orbit}: $M_0^t = {tg.M0:.5g}$ at $\\Omega_0 = {Om:g}$, "
                         f"$\\xi = {p.xi:g}$", xlim=(0, 1))
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3)
            plotting.panel_letter(ax, letter)
            frames.append(plotting.tidy(letter, "tangency", [Om],
                                        *known_digits([tg.M0], [tg.error])))
        # (c) tangency / Melnikov against xi
        ax = axes[1, 0]
        for orbit in ORBITS:
            R = melnikov_threshold(p, Om, orbit)
            xis = np.array(cfg["xi"][orbit])
            tgs = [tangency(p.replace(xi=float(x)), Om, orbit, guess=float(x) * R) for x in xis]
            ratio = np.array([t.M0 for t in tgs]) / (xis * R)
            err = np.array([t.error for t in tgs]) / (xis * R)
            ax.errorbar(xis, np.abs(ratio - 1), yerr=err, marker=MARKERS[orbit], ms=4,
                        color=COLORS[orbit], label=f"{orbit}, $R = {R:.6g}$")
            frames.append(plotting.tidy("c", f"ratio:{orbit}", xis, *known_digits(ratio, err)))
        ax.set(xscale="log", yscale="log", xlabel=r"$\xi$",
               ylabel=r"$|M_0^{t}/(\xi R) - 1|$",
               title=rf"tangency / Melnikov $\to 1$ as $\xi \to 0$, $\Omega_0 = {Om:g}$")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=1)
        plotting.panel_letter(ax, "c")
        # (d) critical M0 against Omega0 at the xi of the model: Melnikov curves and tangencies
        ax = axes[1, 1]
        Oms = parts.grid(cfg, "Omega_curve")
        for orbit in ORBITS:
            R = np.array([melnikov_threshold(p, float(o), orbit) for o in Oms])
            ax.plot(Oms, p.xi * R, color=COLORS[orbit], label=f"Melnikov {orbit}")
            frames.append(plotting.tidy("d", f"melnikov:{orbit}", Oms, p.xi * R))
            pts = np.array(cfg["Omega_points"][orbit])
            tgs = [tangency(p, float(o), orbit, guess=p.xi * melnikov_threshold(p, float(o), orbit))
                   for o in pts]
            ax.plot(pts, [t.M0 for t in tgs], "o", ms=5, mfc="w", color=COLORS[orbit],
                    label=f"tangency {orbit}")
            frames.append(plotting.tidy("d", f"tangency:{orbit}", pts, *known_digits(
                [t.M0 for t in tgs], [t.error for t in tgs])))
        ax.set(xlabel=r"$\Omega_0$", ylabel=r"critical $M_0$", yscale="log",
               title=rf"$\xi = {p.xi:g}$: first tangency vs. $\xi R(\Omega_0)$")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
        plotting.panel_letter(ax, "d")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
