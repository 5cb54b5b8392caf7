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
            # B1 rises without bound at alpha = beta: shown within the window, cells above
            # are left out; the B2 dome is low (gamma <= alpha beta/(alpha+beta) - alpha beta):
            # its own z range, so that it is not flattened by the window of B1
            top = g_hi if name == "B1" else min(g_hi, 1.15 * float(np.nanmax(G)))
            if name == "B1":          # two sheets on their own domains: clean edges at the window
                for A1, B1, G1 in _b1_sheets(a_s, b_s, g_lo, g_hi):
                    parts.surface(ax, A1, B1, G1, (r"$\alpha$", r"$\beta$", r"$\gamma$"),
                                  view=(25, -120), clip=(g_lo - 1e-9, g_hi + 1e-9))
            else:
                parts.surface(ax, A, B, G, (r"$\alpha$", r"$\beta$", r"$\gamma$"),
                              view=(25, -120), clip=(g_lo, top))
            ax.set_zlim(g_lo, top)
            ax.zaxis.set_rotate_label(False)        # an upright gamma (rotated it reads lambda)
            ax.set_zlabel(r"$\gamma$", rotation=0, fontsize=12)
            frames.append(plotting.tidy("ab"[j], name, A, B, G))
            if name == "B2":          # printed: alpha beta - alpha beta/(alpha + beta) - gamma
                Gp = _printed_gamma_B2(A, B)
                Gp = np.where((Gp >= g_lo) & (Gp <= top), Gp, np.nan)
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


def _b1_sheets(a_s, b_s, g_lo, g_hi):
    """B1 as two sheets, alpha < beta and alpha > beta, each sampled for every beta on the
    alpha interval where g_lo <= gamma_B1 <= g_hi (gamma_B1 rises monotonically towards the
    cusp alpha = beta on both sides; the ends found by brentq), so that the sheets end on the
    window's edges instead of in grid steps.  Rows where a sheet is empty are NaN."""
    from scipy.optimize import brentq

    g = lambda a, b: float(evaluate_grid("gamma_B1", 0.0, alpha=np.array([a]), beta=b)[0])
    n = len(a_s)
    u = np.linspace(0.0, 1.0, n)
    out = []
    for side in (-1, 1):
        A, B, G = (np.full((len(b_s), n), np.nan) for _ in range(3))
        for i, b in enumerate(b_s):
            cusp = b + side * 1e-7 * max(b, 1.0)     # gamma ~ b^2/1e-7 there, far above
            edge = a_s[0] if side < 0 else a_s[-1]
            if (edge - b) * side <= 0:
                continue
            ends = []
            for level in (g_lo, g_hi):
                f = lambda a: g(a, b) - level
                if f(edge) >= 0:            # already above the level at the domain edge
                    ends.append(edge)
                else:
                    ends.append(brentq(f, edge, cusp, xtol=1e-14))
            if ends[0] == ends[1]:          # the whole side lies above the window
                continue
            A[i] = ends[0] + (ends[1] - ends[0]) * u
            B[i] = b
            G[i] = evaluate_grid("gamma_B1", 0.0, alpha=A[i], beta=b)
        out.append((A, B, G))
    return out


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
