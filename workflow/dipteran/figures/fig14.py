"""Fig. 14: backbones (amplitude-frequency curves) of the free vibration, every branch (in-well,
cross-well, rotation) from the exact period, drawn to its end points (Omega = 0 on a separatrix
level); rotation branches (all at A_f = pi) in a strip of their own; the printed recipe
(37)-(41) dashed."""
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


def _with_ends(b):
    """(Omega, A_f, H) of branch b with its end points: the small-amplitude limit of an
    in-well branch (A_f = 0, Omega_n) and Omega = 0 at each end on a separatrix level, where
    the period diverges; there A_f is that of the closest orbit (relative energy distance
    `closest`; A_f converges like its square root)."""
    W, A, E = b.frequency, b.amplitude, b.energy
    if b.limit is not None:                  # in-well: from the center up to the separatrix
        return (np.r_[b.limit[1], W, 0.0], np.r_[b.limit[0], A, A[-1]],
                np.r_[b.band[0], E, b.band[1]])
    if b.kind == "cross-well":               # between two separatrix levels
        return np.r_[0.0, W, 0.0], np.r_[A[0], A, A[-1]], np.r_[b.band[0], E, b.band[1]]
    return np.r_[0.0, W], np.r_[A[0], A], np.r_[b.band[0], E]     # rotation: above the top


def run(cfg: dict, out: dict):
    gamma, kappa = cfg["gamma"], cfg["kappa"]
    frames = []
    n_col = len(cfg["panels"])
    with plotting.style():
        fig = plt.figure(figsize=(4.75 * n_col, 10.4), layout="constrained")
        grid = fig.add_gridspec(3, n_col, height_ratios=[0.9, 3.0, 3.0])
        for col, panel in enumerate(cfg["panels"]):
            ax_a = fig.add_subplot(grid[1, col])
            ax_r = fig.add_subplot(grid[0, col], sharex=ax_a)
            ax_e = fig.add_subplot(grid[2, col])
            la, le = panel["letters"]
            handles = []
            for j, point in enumerate(panel["points"]):
                p = Params(point["alpha"], point["beta"], gamma, kappa)
                color = f"C{j}"
                name = rf"$\alpha={p.alpha:g},\ \beta={p.beta:g}$ ({_structure(p)})"
                tag = f"alpha={p.alpha:g},beta={p.beta:g}"
                for b in backbones(p, cfg["points"], cfg["closest"], cfg["rotation_span"]):
                    W, A, E = _with_ends(b)
                    if b.kind == "rotation":     # A_f = pi for every point: a strip, one row each
                        ax_r.plot(W, np.full(W.size, -j), color=color, linestyle=STYLE[b.kind])
                    else:
                        ax_a.plot(W, A, color=color, linestyle=STYLE[b.kind])
                    ax_e.plot(E, W, color=color, linestyle=STYLE[b.kind])
                    frames += [plotting.tidy(la, f"{tag}:{b.kind}", W, A, E),
                               plotting.tidy(le, f"{tag}:{b.kind}", E, W, A)]
                    if b.kind == "in-well" and panel.get("printed", False):
                        _printed(ax_a, ax_e, p, b, color, la, le, tag, frames)
                for H in separatrix_energies(p):
                    ax_e.axvline(H, color=color, linewidth=0.6, alpha=0.6)
                handles += ax_a.plot([], [], color=color, label=name)
            for kind, ls in STYLE.items():
                handles += ax_a.plot([], [], color="0.3", linestyle=ls, label=kind)
            if panel.get("printed", False):
                handles += ax_a.plot([], [], color="0.3", label="as printed, Eqs. (37)-(41)",
                                     **plotting.PRINTED_STYLE)
            n = len(panel["points"])
            ax_r.set(ylim=(-n + 0.5, 0.5), yticks=-np.arange(n),
                     yticklabels=[rf"$({q['alpha']:g}, {q['beta']:g})$" for q in panel["points"]],
                     title=f"{panel['title']}\nrotation: $A_f=\\pi$, one row per $(\\alpha, \\beta)$")
            ax_r.tick_params(labelbottom=False)
            ax_a.set(xlabel=r"frequency $\Omega = 2\pi/T$", ylabel=r"amplitude $A_f$",
                     xlim=(0, None), ylim=(0, 3.5), title="in-well and cross-well")
            ax_e.set(xlabel=r"energy $H$", ylabel=r"frequency $\Omega$", ylim=(0, None),
                     title="frequency against energy (thin lines: separatrix levels)")
            ax_e.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14),
                        fontsize=6.5, ncol=1)
            plotting.panel_letter(ax_r, la)
            plotting.panel_letter(ax_e, le)
        fig.suptitle(rf"$\gamma={gamma:g},\ \kappa={kappa:g}$;  rotation: $\theta$ mod $2\pi$ "
                     r"sweeps the circle, $\Omega$ per revolution")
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
