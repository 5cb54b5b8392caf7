"""Fig. 10: the bifurcation sets B1 = {K(0) = 0} and B2 = {K(pi) = 0} of Eq. (24), derived,
as surfaces gamma(alpha, beta) and as curves in the alpha-beta plane with the regions I-IV of
`dipteran.bifurcation.regions`; the printed B2 (with -gamma) dashed."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.bifurcation.sets import bifurcation_sets, zero_set
from dipteran.core.numeric import evaluate_grid
from dipteran.bifurcation.regions import region_map
from dipteran.figures.layout import parts

SECTION = "Section 4: bifurcation"
SET_STYLE = {"B1": dict(color="k", linewidth=1.6), "B2": dict(color="C0", linewidth=1.6)}


def run(cfg: dict, out: dict):
    g_lo, g_hi = cfg["gamma_surface"]
    if not g_lo < g_hi:
        raise ValueError(f"fig10 gamma_surface = {[g_lo, g_hi]}: need min < max")
    a_s, b_s = parts.grid(cfg, "alpha_surface"), parts.grid(cfg, "beta_surface")
    a_p, b_p = parts.grid(cfg, "alpha_plane"), parts.grid(cfg, "beta_plane")
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(9.6, 8.4))
        A, B = np.meshgrid(a_s, b_s)
        for j, name in enumerate(("B1", "B2")):
            ax = fig.add_subplot(2, 2, j + 1, projection="3d")
            with np.errstate(divide="ignore", invalid="ignore"):
                G = evaluate_grid(f"gamma_{name}", 0.0, alpha=A, beta=B)
            G = np.where(G >= g_lo, G, np.nan)       # B1 rises without bound at alpha = beta:
            parts.surface(ax, A, B, G, (r"$\alpha$", r"$\beta$", r"$\gamma$"), view=(25, -120),
                          clip=(g_lo, g_hi))           # held flat at the top of the window
            ax.set_zlim(g_lo, g_hi)
            frames.append(plotting.tidy("ab"[j], name, A, B, G))
            if name == "B2":          # printed: alpha beta - alpha beta/(alpha + beta) - gamma
                Gp = _printed_gamma_B2(A, B)
                Gp = np.where((Gp >= g_lo) & (Gp <= g_hi), Gp, np.nan)
                step = max(1, len(a_s) // 20)
                ax.plot_wireframe(A[::step, ::step], B[::step, ::step],
                                  np.ma.masked_invalid(Gp[::step, ::step]), color="C3",
                                  linewidth=0.6, linestyle="--", rasterized=True)
                ax.plot([], [], color="C3", label="as printed, Eq. (24)",
                        **plotting.PRINTED_STYLE)
                ax.legend(loc="upper right")
                frames.append(plotting.tidy("b", "as printed, Eq. (24) B2", A, B, Gp))
            ax.set_title(rf"${name[0]}_{name[1]}$ (derived): $\gamma(\alpha,\beta)$")
            plotting.panel_letter(ax, "ab"[j])
        for j, gamma in enumerate(cfg["plane_gammas"]):
            ax = fig.add_subplot(2, 2, 3 + j)
            frames += _plane(ax, a_p, b_p, gamma, "cd"[j])
            plotting.panel_letter(ax, "cd"[j])
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])


def _printed_gamma_B2(A, B):
    """The gamma on the printed B2 of Eq. (24): its expression is linear in gamma."""
    f = parts.printed_fn("24.B2")
    return f(A, B, 0.0) / (f(A, B, 0.0) - f(A, B, 1.0))


def _plane(ax, a_p, b_p, gamma, letter):
    """The alpha-beta plane at one gamma: regions filled and named, B1 and B2 drawn."""
    A, B = np.meshgrid(a_p, b_p)
    labels = region_map(A, B, gamma)
    parts.region_image(ax, A, B, labels)
    parts.label_regions(ax, A, B, labels)
    frames = parts.region_runs(letter, A, B, labels)
    for name, curves in bifurcation_sets(gamma, a_p, b_p).items():
        for i, c in enumerate(curves):
            ax.plot(c[:, 0], c[:, 1], label=name if i == 0 else None, **SET_STYLE[name])
            frames.append(plotting.tidy(letter, f"{name}:branch{i}", c[:, 0], c[:, 1]))
    printed = parts.printed_fn("24.B2")
    for i, c in enumerate(zero_set(lambda x, y: printed(x, y, gamma), a_p, b_p)):
        ax.plot(c[:, 0], c[:, 1], color="C3", label="B2 as printed, Eq. (24)" if i == 0 else None,
                **plotting.PRINTED_STYLE)
        frames.append(plotting.tidy(letter, f"as printed, Eq. (24) B2:branch{i}", c[:, 0],
                                    c[:, 1]))
    ax.plot(a_p, a_p, color="0.4", linewidth=0.6, linestyle="-.", label=r"$\alpha=\beta$ (cusp)")
    ax.set(xlabel=r"$\alpha$", ylabel=r"$\beta$", xlim=(a_p[0], a_p[-1]), ylim=(b_p[0], b_p[-1]),
           aspect="equal", title=rf"$\alpha$-$\beta$ plane, $\gamma={gamma:g}$")
    ax.legend(loc="upper left", fontsize=6.5, framealpha=0.9)
    return frames
