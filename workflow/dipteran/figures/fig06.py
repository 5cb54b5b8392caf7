"""Fig. 6: the equilibrium set E of Eq. (15), derived: surfaces theta_3,4(alpha, beta) of
Eq. (17) in theta-alpha-beta space and bifurcation diagrams theta-alpha at one beta, with every
pitchfork located and classified by `bifurcation.pitchforks`."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.bifurcation.sets import pitchforks
from dipteran.core.numeric import evaluate_grid
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria
from dipteran.figures.layout import parts

SECTION = "Section 4: bifurcation"


def run(cfg: dict, out: dict):
    a_s, b_s = parts.grid(cfg, "alpha_surface"), parts.grid(cfg, "beta_surface")
    a_d = parts.grid(cfg, "alpha_diagram")
    beta = cfg["beta_diagram"]
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(10.0, 3.9 * len(cfg["panels"])))
        for row, panel in enumerate(cfg["panels"]):
            gamma, (la, lb) = panel["gamma"], panel["letters"]
            ax = fig.add_subplot(len(cfg["panels"]), 2, 2 * row + 1, projection="3d")
            frames += _surface(ax, a_s, b_s, gamma, la)
            plotting.panel_letter(ax, la)
            ax = fig.add_subplot(len(cfg["panels"]), 2, 2 * row + 2)
            frames += _diagram(ax, a_d, beta, gamma, lb)
            plotting.panel_letter(ax, lb)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])


def _surface(ax, a_s, b_s, gamma, letter):
    """theta_3 and theta_4 = -theta_3 over (alpha, beta) where they exist; the planes theta = 0,
    +-pi of theta_1, theta_2 shaded where they are centers; B1, B2 drawn on them."""
    A, B = np.meshgrid(a_s, b_s)
    with np.errstate(invalid="ignore", divide="ignore"):
        k1 = evaluate_grid("K1", 0.0, alpha=A, beta=B, gamma=gamma)
        k2 = evaluate_grid("K2", 0.0, alpha=A, beta=B, gamma=gamma)
    A3, B3, th3 = _theta3_sheet(a_s, b_s, gamma, len(a_s))
    ok = np.isfinite(th3)
    frames = [plotting.tidy(letter, "theta3", A3[ok], B3[ok], th3[ok])]
    for sign in (1, -1):
        ax.plot_surface(A3, B3, np.ma.masked_invalid(sign * th3), cmap="viridis", vmin=-np.pi,
                        vmax=np.pi, linewidth=0, antialiased=False, rcount=A3.shape[0],
                        ccount=A3.shape[1], rasterized=True)
    for k, levels, name in ((k1, [0.0], "theta1"), (k2, [np.pi, -np.pi], "theta2")):
        center = np.where(k > 0, 1.0, np.nan)
        for z in levels:
            ax.plot_surface(A, B, z * center, color="0.6", alpha=0.3, linewidth=0,
                            antialiased=True, rcount=len(b_s), ccount=len(a_s), rasterized=True)
        sel = k > 0                                   # the cells where theta1 / theta2 is a center
        frames.append(plotting.tidy(letter, f"{name}:center", A[sel], B[sel],
                                    np.full(sel.sum(), float(levels[0]))))
    ax.set(xlabel=r"$\alpha$", ylabel=r"$\beta$", zlabel=r"$\theta$")
    ax.set_zticks(*parts.THETA_TICKS)
    ax.set_title(rf"$\gamma={gamma:g}$: $\theta_{{3,4}}$ (colour), centers $\theta_{{1,2}}$ (grey)")
    ax.view_init(elev=22, azim=-55)
    return frames


def _exists(a, b, gamma):
    """Where theta_3,4 exist (Eq. 17, derived) and cos(theta_3)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        c3 = evaluate_grid("cos_theta3", 0.0, alpha=a, beta=b, gamma=gamma)
        exists = evaluate_grid("theta3_exists", 0.0, alpha=a, beta=b, gamma=gamma) > 0
    return exists, c3


def _theta3_sheet(a_s, b_s, gamma, n):
    """theta_3(alpha, beta) on a grid that follows its domain: for each beta the alpha interval
    where theta_3 exists (found on a 4x finer alpha grid, its ends bisected to 1e-13) sampled
    at n points clustered towards the ends (theta_3 rises like a square root from a
    pitchfork), so that the sheet ends on the pitchfork curve instead of in grid steps.
    Rows without theta_3 are NaN."""
    fine = np.linspace(a_s[0], a_s[-1], 4 * len(a_s))
    u = 0.5 * (1 - np.cos(np.pi * np.linspace(0, 1, n)))
    A, B, TH = (np.full((len(b_s), n), np.nan) for _ in range(3))
    for i, b in enumerate(b_s):
        ok = _exists(fine, b, gamma)[0]
        if not ok.any():
            continue
        idx = np.flatnonzero(ok)
        if np.any(np.diff(idx) > 1):
            raise ValueError(f"fig06: theta_3 exists on more than one alpha interval at "
                             f"beta = {b:g}, gamma = {gamma:g}")
        ends = []
        for j, step in ((idx[0], -1), (idx[-1], 1)):
            inside, outside = fine[j], fine[j + step] if 0 <= j + step < len(fine) else None
            if outside is not None:
                while abs(outside - inside) > 1e-13:
                    mid = 0.5 * (inside + outside)
                    inside, outside = (mid, outside) if _exists(np.array([mid]), b,
                                                                gamma)[0][0] else (inside, mid)
            ends.append(inside)
        A[i] = ends[0] + (ends[1] - ends[0]) * u
        B[i] = b
        c3 = _exists(A[i], b, gamma)[1]
        TH[i] = np.arccos(np.clip(c3, -1, 1))
    return A, B, TH


def _diagram(ax, a_d, beta, gamma, letter):
    """theta against alpha: centers solid, saddles dotted, pitchforks starred and classified;
    the printed theta_3 (Eq. 17) and B2 (Eq. 24) dashed."""
    branches = {lab: np.full(len(a_d), np.nan) for lab in ("theta1", "theta2", "theta3", "theta4")}
    kinds = {lab: np.array([""] * len(a_d), dtype=object) for lab in branches}
    for i, a in enumerate(a_d):
        for e in equilibria(Params(float(a), beta, gamma)):
            branches[e.label][i], kinds[e.label][i] = e.theta, e.kind
    frames = []
    for lab, th in branches.items():
        for kind, style in (("center", parts.STABLE), ("saddle", parts.UNSTABLE)):
            y = np.where(kinds[lab] == kind, th, np.nan)
            if np.all(np.isnan(y)):
                continue
            ys = [y, -y] if lab == "theta2" else [y]          # theta = pi is also -pi
            for yy in ys:
                ax.plot(a_d, yy, color="k" if kind == "center" else "0.35", **style)
            frames.append(plotting.tidy(letter, f"{lab}:{kind}", a_d, y))
    ax.plot([], [], color="k", label="center (stable)", **parts.STABLE)
    ax.plot([], [], color="0.35", label="saddle (unstable)", **parts.UNSTABLE)
    # the printed Eq. (17): theta_3,4 = +-acos(((a^2+b^2)(1+g)^2 - 1) / (2ab(1+g)^2))
    with np.errstate(invalid="ignore"):
        th_p = parts.printed_fn("17.theta3")(a_d, beta, gamma)
    if np.any(np.isfinite(th_p)):
        ax.plot(a_d, th_p, label=r"$\theta_{3,4}$ as printed, Eq. (17)", **parts.PRINTED)
        ax.plot(a_d, -th_p, **parts.PRINTED)
        frames.append(plotting.tidy(letter, "as printed, Eq. (17) theta3", a_d, th_p))
    # the printed Eq. (24) B2 (with -gamma): where it would put a pitchfork at theta = pi
    b2 = parts.printed_fn("24.B2")(a_d, beta, gamma)
    a_b2 = [a_d[i] - b2[i] * (a_d[i + 1] - a_d[i]) / (b2[i + 1] - b2[i])
            for i in range(len(a_d) - 1) if b2[i] * b2[i + 1] < 0]
    if a_b2:
        ax.plot(a_b2 * 2, [np.pi] * len(a_b2) + [-np.pi] * len(a_b2), ls="none", marker="D",
                mfc="none", mec="C3", ms=7, label="B2 as printed, Eq. (24)")
        frames.append(plotting.tidy(letter, "as printed, Eq. (24) B2", a_b2, [np.pi] * len(a_b2)))
    for pf in pitchforks(Params(float(a_d[0]), beta, gamma), "alpha", a_d[0], a_d[-1]):
        ax.plot([pf.value], [pf.theta], marker="*", ms=11, mfc="C1", mec="k", ls="none",
                zorder=4)
        y_text = -2.0 if pf.theta == 0 else 2.0
        ax.annotate(f"{pf.set} {pf.criticality}\n" + rf"$\alpha={pf.value:.4f}$",
                    (pf.value, pf.theta), xytext=(pf.value, y_text), ha="center",
                    va="center", fontsize=7, arrowprops=dict(arrowstyle="-", color="0.4",
                                                              linewidth=0.6))
        frames.append(plotting.tidy(letter, f"pitchfork:{pf.set}:{pf.criticality}:"
                                    f"pair {pf.pair_side}", [pf.value], [pf.theta], [pf.cubic]))
    ax.plot([], [], marker="*", ms=9, mfc="C1", mec="k", ls="none",
            label="pitchfork (computed)")
    ax.set_xlim(a_d[0], a_d[-1])
    parts.theta_axis(ax, "y", lim=(-np.pi - 0.35, np.pi + 0.35))
    ax.set_xlabel(r"$\alpha$")
    ax.set_title(rf"$\beta={beta:g},\ \gamma={gamma:g}$")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.94), ncol=2, fontsize=6.5)
    return frames
