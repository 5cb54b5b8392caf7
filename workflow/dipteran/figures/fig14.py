"""Fig. 14: backbones (amplitude-frequency curves) of the free vibration, every branch (in-well,
cross-well, rotation) from the exact period; the printed recipe (37)-(41) dashed."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.free.conservative import backbones, separatrix_energies
from dipteran.free.printed_recipe import printed_recipe
from dipteran.core.params import Params
from dipteran.bifurcation.regions import region

SECTION = "Section 5.1: free vibration"
#: line style by branch (the paper: AF1/AF3 solid, AF4 dashed, AF2/AF5 dotted; dashed is kept
#: for the printed overlay here, so the cross-well branch is dash-dotted)
STYLE = {"in-well": "-", "cross-well": "-.", "rotation": ":"}


NAMES = {"theta1": "0", "theta2": r"$\pi$", "theta3": r"$\pm\theta_3$", "theta4": None}


def _structure(p: Params) -> str:
    """'IV: centers +-theta_3, saddles 0, pi' from dipteran.bifurcation.regions / equilibria."""
    r = region(p)
    names = lambda labels: ", ".join(NAMES[x] for x in labels if NAMES[x])
    return f"{r.label}: center {names(r.centers)}, saddle {names(r.saddles)}"


def run(cfg: dict, out: dict):
    gamma, kappa = cfg["gamma"], cfg["kappa"]
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(2, len(cfg["panels"]), figsize=(9.0, 7.6), squeeze=False)
        for col, panel in enumerate(cfg["panels"]):
            ax_a, ax_e = axes[0, col], axes[1, col]
            la, le = panel["letters"]
            for j, point in enumerate(panel["points"]):
                p = Params(point["alpha"], point["beta"], gamma, kappa)
                color = f"C{j}"
                name = rf"$\alpha={p.alpha:g},\ \beta={p.beta:g}$ ({_structure(p)})"
                tag = f"alpha={p.alpha:g},beta={p.beta:g}"
                for b in backbones(p, cfg["points"], cfg["closest"], cfg["rotation_span"]):
                    A, W, E = b.amplitude, b.frequency, b.energy
                    if b.limit is not None:          # the small-amplitude end point
                        A, W = np.r_[b.limit[0], A], np.r_[b.limit[1], W]
                        E = np.r_[b.band[0], E]
                    ax_a.plot(W, A, color=color, linestyle=STYLE[b.kind])
                    ax_e.plot(E, W, color=color, linestyle=STYLE[b.kind])
                    frames += [plotting.tidy(la, f"{tag}:{b.kind}", W, A, E),
                               plotting.tidy(le, f"{tag}:{b.kind}", E, W, A)]
                    if b.kind == "in-well" and panel.get("printed", False):
                        _printed(ax_a, ax_e, p, b, color, la, le, tag, frames)
                for H in separatrix_energies(p):
                    ax_e.axvline(H, color=color, linewidth=0.6, alpha=0.6)
                ax_a.plot([], [], color=color, label=name)
            for kind, ls in STYLE.items():
                ax_a.plot([], [], color="0.3", linestyle=ls, label=kind)
            if panel.get("printed", False):
                ax_a.plot([], [], color="0.3", label="as printed, Eqs. (37)-(41)",
                          **plotting.PRINTED_STYLE)
            ax_a.set(xlabel=r"frequency $\Omega = 2\pi/T$", ylabel=r"amplitude $A_f$",
                     xlim=(0, None), ylim=(0, 3.5), title=panel["title"])
            ax_a.legend(loc="upper right", fontsize=5.5)
            ax_e.set(xlabel=r"energy $H$", ylabel=r"frequency $\Omega$", ylim=(0, None),
                     title="frequency against energy (thin lines: separatrix levels)")
            plotting.panel_letter(ax_a, la)
            plotting.panel_letter(ax_e, le)
        fig.suptitle(rf"$\gamma={gamma:g},\ \kappa={kappa:g}$;  rotation: amplitude $\pi$ "
                     r"($\theta$ mod $2\pi$ sweeps the circle), $\Omega$ per revolution")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])


def _printed(ax_a, ax_e, p, branch, color, la, le, tag, frames):
    """The printed recipe along the in-well branch, where (38) gives real turning points."""
    rows = []
    for E in branch.energy:
        try:
            rec = printed_recipe(p, E)
        except ValueError:
            continue
        rows.append((E, rec["A_f"], rec["Omega"]))
    if not rows:
        return
    E, A, W = np.array(rows).T
    ax_a.plot(W, A, color=color, **plotting.PRINTED_STYLE)
    ax_e.plot(E, W, color=color, **plotting.PRINTED_STYLE)
    frames += [plotting.tidy(la, f"as printed, Eqs. (37)-(41):{tag}", W, A, E),
               plotting.tidy(le, f"as printed, Eqs. (37)-(41):{tag}", E, W, A)]
