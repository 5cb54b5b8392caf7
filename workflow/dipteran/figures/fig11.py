"""Fig. 11: the trace-determinant (p-q) classification of singular points, Eqs. (25)-(27),
with the system's own equilibria placed on it (`stability.linearize`, the derived damped
Jacobian, kappa kept), and phase portraits of the system (10) near four of them."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.core.numeric import evaluate_grid
from dipteran.core.params import Params
from dipteran.bifurcation.stability import linearize
from dipteran.figures.layout import parts

SECTION = "Section 4: bifurcation"
MARKERS = "osD^vP"
FILL = {"saddles": "#f4d0d0", "stable nodes": "#cfe8cf", "unstable nodes": "#f6e0c0",
        "stable foci": "#cfe0f4", "unstable foci": "#f4f0c8"}


def run(cfg: dict, out: dict):
    sets = [Params(**s) for s in cfg["sets"]]
    lins = [linearize(p) for p in sets]
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(11.0, 8.2), layout="constrained")
        grid = fig.add_gridspec(2, 4)
        ax = fig.add_subplot(grid[:, :2])
        frames += _plane(ax, sets, lins, cfg["p_max"], cfg["q_range"])
        plotting.panel_letter(ax, "a")
        for k, por in enumerate(cfg["portraits"]):
            ax = fig.add_subplot(grid[k // 2, 2 + k % 2])
            frames += _portrait(ax, sets, lins, por, cfg["window"], "bcde"[k])
            plotting.panel_letter(ax, "bcde"[k])
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])


def _plane(ax, sets, lins, p_max, q_range):
    """Regions of the p-q plane, Delta = 0, the center half-line, and the equilibria."""
    q_lo, q_hi = q_range
    if not (p_max > 0 and q_lo < 0 < q_hi):
        raise ValueError(f"fig11 p_max = {p_max}, q_range = {q_range}: need p_max > 0 and "
                         f"q_range[0] < 0 < q_range[1]")
    p = np.linspace(-p_max, p_max, 801)
    par = np.minimum(p ** 2 / 4, q_hi)
    ax.fill_between(p, q_lo, 0, color=FILL["saddles"], lw=0)
    for side, sl in (("stable", p <= 0), ("unstable", p >= 0)):
        ax.fill_between(p[sl], 0, par[sl], color=FILL[f"{side} nodes"], lw=0)
        ax.fill_between(p[sl], par[sl], q_hi, color=FILL[f"{side} foci"], lw=0)
    ax.plot(p, p ** 2 / 4, color="k", linewidth=1.2, label=r"$\Delta=p^2-4q=0$ (degenerate nodes)")
    ax.plot([0, 0], [0, q_hi], color="C2", linewidth=2.4, label=r"$p=0,\ q>0$: centers")
    ax.axhline(0.0, color="k", linewidth=0.8)
    for text, (x, y) in {"saddles": (-0.6 * p_max, q_lo / 2), "stable\nnodes": (-0.8 * p_max, 0.06 * q_hi),
                         "unstable\nnodes": (0.8 * p_max, 0.06 * q_hi),
                         "stable foci": (-0.45 * p_max, 0.85 * q_hi),
                         "unstable foci": (0.45 * p_max, 0.85 * q_hi)}.items():
        ax.text(x, y, text, ha="center", va="center", fontsize=8, color="0.25")
    frames = [plotting.tidy("a", "Delta=0", p, p ** 2 / 4)]
    marks = []          # (p, q, set) of every equilibrium; coincident ones set side by side
    for j, (prm, lin) in enumerate(zip(sets, lins)):
        name = f"set {j}: " + _params(prm)
        pts = [(l.trace, l.det, l) for l in lin if np.isfinite(l.det)]
        marks += [(x, y, j) for x, y, _ in pts]
        ax.plot([], [], ls="none", ms=7, marker=MARKERS[j % len(MARKERS)], mfc=f"C{j}",
                mec="k", label=name)
        for x, y, l in pts:
            frames.append(plotting.tidy("a", f"set{j}:{l.equilibrium.label}:{l.kind}", [x], [y],
                                        [prm.xi]))
        # Eq. (25) as printed: a21 = -K (no 1/kappa) and a22 = 0, so q = K, p = 0
        if prm.kappa != 1 and prm.xi == 0:
            qp = [l.equilibrium.stiffness for l in lin if np.isfinite(l.det)]
            ax.plot([0.0] * len(qp), qp, ls="none", ms=9, marker=MARKERS[j % len(MARKERS)],
                    mfc="none", mec="C3", label=f"as printed, Eq. (25): set {j}", zorder=5)
            frames.append(plotting.tidy("a", f"set{j}:as printed, Eq. (25)", [0.0] * len(qp),
                                        qp))
    for (x, y, j), shift in zip(marks, parts.spread([(x, y) for x, y, _ in marks])):
        parts.marker(ax, x, y, shift, ms=7, marker=MARKERS[j % len(MARKERS)], mfc=f"C{j}",
                     mec="k", zorder=4)
    ax.set(xlim=(-p_max, p_max), ylim=(q_lo, q_hi), xlabel=r"$p=\mathrm{tr}\,J$",
           ylabel=r"$q=\det J$", title="singular points of system (10), $M_0=0$")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=6.2)
    return frames


def _params(prm: Params) -> str:
    return (rf"$\alpha={prm.alpha:g},\ \beta={prm.beta:g},\ \gamma={prm.gamma:g},\ "
            rf"\kappa={prm.kappa:g},\ \xi={prm.xi:g}$")


def _portrait(ax, sets, lins, por, window, letter):
    """Trajectories of the full system (10) with M0 = 0 near one equilibrium (streamlines)."""
    prm = sets[por["set"]]
    matches = [l for l in lins[por["set"]] if l.equilibrium.label == por["label"]]
    if not matches:
        raise ValueError(f"fig11 portraits: set {por['set']} has no equilibrium "
                         f"{por['label']!r}; it has {[l.equilibrium.label for l in lins[por['set']]]}")
    lin = matches[0]
    th0 = lin.equilibrium.theta
    th = np.linspace(th0 - window, th0 + window, 41)
    om = np.linspace(-window, window, 41)
    TH, OM = np.meshgrid(th, om)
    kw = prm.as_dict()
    U = evaluate_grid("rhs_theta", TH, OM, **kw)
    V = evaluate_grid("rhs_omega", TH, OM, **kw)
    ax.streamplot(TH, OM, U, V, density=0.9, color="0.35", linewidth=0.7, arrowsize=0.7)
    ax.plot([th0], [0.0], marker="o", ms=6, mfc="C3", mec="k", zorder=4)
    frames = []
    for i, lam in enumerate(lin.eigenvalues):      # real eigenvalues: eigenvectors (1, lambda)
        if lam.imag == 0:
            s = np.linspace(-window, window, 3) / np.hypot(1.0, lam.real)
            ax.plot(th0 + s, lam.real * s, color=f"C{i}", linewidth=1.3,
                    label=rf"$(1, \lambda_{i + 1})$, $\lambda_{i + 1}={lam.real:.3g}$")
            frames.append(plotting.tidy(letter, f"eigenvector:{lam.real!r}", th0 + s, lam.real * s))
    if frames:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), fontsize=6, ncol=2,
                  title="eigenvectors", title_fontsize=6)
    label = lin.equilibrium.label.replace("theta", r"\theta_")
    ax.set(xlim=(th[0], th[-1]), ylim=(om[0], om[-1]), xlabel=r"$\theta$", ylabel=r"$\omega$")
    ax.set_title(f"{lin.kind} at ${label}$\n{_params(prm)}\n"
                 rf"$p={lin.trace:.3g},\ q={lin.det:.3g}$", fontsize=7.5)
    return frames + [plotting.tidy(letter, "field", TH, OM, np.hypot(U, V)),
                     plotting.tidy(letter, f"equilibrium:{lin.kind}", [th0], [0.0])]
