"""Fig. 15: amplitude-frequency surfaces A_p(s, xi) of the Duffing approximation (44) for four
epsilon, from the derived one-harmonic balance (dipteran.forced.duffing), with the relation (47) and
the backbone as printed; the multivalued (jump) region and each sheet's stability marked."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import Normalize

from dipteran.forced import duffing

from dipteran.pipeline import plotting
from dipteran.figures.layout import branches

SECTION = "Section 5.2: forced response"
SHEETS = ("lower", "upper")          # s_-(A) left of the backbone, s_+(A) right of it
UNSTABLE_GREY = (0.78, 0.78, 0.78, 1.0)


def _peak(xi, eps, kappa, B, A_max, start=1e-3):
    """The amplitude where the sheets that leave `start` meet (the resonance peak: the first
    A above start without a solution), capped at A_max.  A soft spring (eps < 0) can have a
    second, detached piece beyond the Duffing hilltop; it is not part of these sheets."""
    ok = lambda A: np.isfinite(duffing.frequencies(A, xi, eps, kappa, B)[1])
    grid = np.linspace(start, A_max, 801)
    good = ok(grid)
    if good.all():
        return A_max
    k = int(np.argmin(good))                   # the first amplitude without a solution
    if k == 0:
        return start
    lo, hi = grid[k - 1], grid[k]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    return lo


def _sheets(cfg, eps):
    """Vertices (s, xi, A) of the two sheets over a (xi, t) grid, A clustered at the peak;
    each sheet starts where it enters the box (s = 0 for the lower, s = s_max for the upper)."""
    kappa, B, s_max, A_max = cfg["kappa"], cfg["B"], cfg["s_max"], cfg["A_max"]
    xis = np.linspace(cfg["xi"]["min"], cfg["xi"]["max"], cfg["xi"]["n"])
    n = cfg["A_points"]
    out = {}
    for k, sheet in enumerate(SHEETS):
        S, A = np.full((len(xis), n), np.nan), np.full((len(xis), n), np.nan)
        for i, xi in enumerate(xis):
            edge = duffing.amplitudes(s_max, xi, eps, kappa, B)
            top = _peak(xi, eps, kappa, B, A_max, edge[0] if len(edge) else 1e-3)
            if sheet == "lower":
                edge = duffing.amplitudes(1e-9, xi, eps, kappa, B)
            start = edge[0] if len(edge) else 1e-3
            if start >= top:
                continue
            A[i] = _row(start, top, xi, eps, kappa, B, k, n)
            S[i] = duffing.frequencies(A[i], xi, eps, kappa, B)[k]
            S[i, 0] = 0.0 if sheet == "lower" else s_max      # the edge, exactly
        S = np.where(S <= s_max, S, np.nan)
        XI = np.broadcast_to(xis[:, None], S.shape)
        out[sheet] = (S, XI, np.where(np.isfinite(S), A, np.nan))
    return out


def _row(start, top, xi, eps, kappa, B, k, n, dense=2001):
    """n amplitudes from start to top for sheet k at one xi, with this sheet's folds (the
    extrema of s_k(A), where its stability changes) at the same indices n/2 and 3n/4 in every
    row, so that the stability boundary runs along grid lines instead of in steps; a row
    without folds puts both at its steepest point (where the folds are born), clustered at
    the peak (sine spacing)."""
    a = np.linspace(start, top, dense)
    s_k = duffing.frequencies(a, xi, eps, kappa, B)[k]
    ds = np.diff(s_k)
    ok = np.isfinite(ds)
    turns = np.flatnonzero(ok[1:] & ok[:-1] & (np.sign(ds[1:]) != np.sign(ds[:-1]))) + 1
    if len(turns) >= 2:
        f1, f2 = a[turns[0]], a[turns[-1]]
    else:
        slope = np.where(ok, np.abs(ds), np.inf)
        f1 = f2 = a[int(np.argmin(slope[1:-1])) + 1] if ok.sum() > 2 else 0.5 * (start + top)
    n1, n2 = n // 2, n // 4
    n3 = n - n1 - n2
    last = np.sin(0.5 * np.pi * np.linspace(0, 1, n3 + 1))[1:]
    return np.r_[np.linspace(start, f1, n1, endpoint=False),
                 np.linspace(f1, f2, n2, endpoint=False), f2 + (top - f2) * last]


def _face_stable(A, XI, eps, cfg, k):
    """Stability at the center of each grid cell (i, j)-(i+1, j+1) of sheet k, stored at
    (i, j) (plot_surface colours a face by that corner); NaN cells count as stable (not
    drawn)."""
    Am = 0.25 * (A[:-1, :-1] + A[1:, :-1] + A[:-1, 1:] + A[1:, 1:])
    Xm = 0.5 * (XI[:-1, :-1] + XI[1:, :-1])
    Sm = duffing.frequencies(Am, Xm, eps, cfg["kappa"], cfg["B"])[k]
    st = np.ones(A.shape, bool)
    st[:-1, :-1] = duffing.stable(Am, Sm, Xm, eps, cfg["kappa"]) | ~np.isfinite(Sm)
    return st


def _multivalued(cfg, eps, n=121):
    """Number of amplitudes of the derived relation on an (s, xi) grid (3: the jump region)."""
    s = np.linspace(0.01, cfg["s_max"], n)
    xis = np.linspace(cfg["xi"]["min"], cfg["xi"]["max"], n)
    S, XI = np.meshgrid(s, xis)
    return S, XI, duffing.solution_count(S, XI, eps, cfg["kappa"], cfg["B"])


def _curve(A, xi, eps, cfg, form):
    """The response curve at one xi as a polyline (s, A, stable) through both sheets, NaN
    where there is no solution (the line breaks there); A gets the peak amplitude added."""
    if form == "derived":
        edge = duffing.amplitudes(cfg["s_max"], xi, eps, cfg["kappa"], cfg["B"])
        A = np.union1d(A, [_peak(xi, eps, cfg["kappa"], cfg["B"], cfg["A_max"], edge[0])])
    lo, hi = duffing.frequencies(A, xi, eps, cfg["kappa"], cfg["B"], form)
    s = np.concatenate([lo, hi[::-1]])
    a = np.concatenate([A, A[::-1]])
    s = np.where(s <= cfg["s_max"], s, np.nan)
    st = duffing.stable(a, s, xi, eps, cfg["kappa"]) if form == "derived" else np.ones_like(s)
    return s, a, np.asarray(st, bool) | ~np.isfinite(s)


def run(cfg: dict, out: dict):
    kappa, B, s_max, A_max = cfg["kappa"], cfg["B"], cfg["s_max"], cfg["A_max"]
    eps_list = cfg["epsilons"]
    letters = "abcdefgh"
    A_line = np.geomspace(1e-3, A_max, 1200)
    A_bb = np.linspace(0, A_max, 300)
    frames = []
    norm = Normalize(0, A_max)
    cmap = plt.get_cmap("viridis")
    with plotting.style():
        fig = plt.figure(figsize=(4.0 * len(eps_list), 7.6))
        for j, eps in enumerate(eps_list):
            la, lb = letters[j], letters[j + len(eps_list)]
            # -- (a-d): the surfaces -----------------------------------------------------
            ax = fig.add_subplot(2, len(eps_list), j + 1, projection="3d")
            for k, (sheet, (S, XI, A)) in enumerate(_sheets(cfg, eps).items()):
                st = duffing.stable(A, S, XI, eps, kappa) | ~np.isfinite(S)   # NaN: not drawn
                colors = np.where(_face_stable(A, XI, eps, cfg, k)[..., None],
                                  cmap(norm(np.nan_to_num(A))), UNSTABLE_GREY)
                ax.plot_surface(S, XI, A, facecolors=colors, shade=False, linewidth=0,
                                antialiased=False, rcount=S.shape[0], ccount=S.shape[1],
                                rasterized=True)
                ok = np.isfinite(S)
                frames.append(plotting.tidy(la, f"surface:{sheet}", S[ok], XI[ok], A[ok]))
                bad = ok & ~st
                frames.append(plotting.tidy(la, f"surface:{sheet}:unstable", S[bad], XI[bad],
                                            A[bad]))
            fa, fs, fx = duffing.fold_curve(np.linspace(0.05, A_max, 400), eps, kappa, B)
            keep = (fs <= s_max) & (fx <= cfg["xi"]["max"]) & (fx >= cfg["xi"]["min"])
            order = np.argsort(fa[keep])
            ax.plot(fs[keep][order], fx[keep][order], fa[keep][order], "k-", lw=1.0, zorder=5)
            frames.append(plotting.tidy(la, "fold", fs[keep][order], fx[keep][order],
                                        fa[keep][order]))
            Sg, Xg, count = _multivalued(cfg, eps)
            if np.any(count == 3):
                ax.contourf(Sg, Xg, (count == 3).astype(float), levels=[0.5, 1.5],
                            zdir="z", offset=0.0, colors=["tab:red"], alpha=0.45)
            multi = count == 3
            frames.append(plotting.tidy(la, "multivalued", Sg[multi], Xg[multi], count[multi]))
            for form, style in (("derived", dict(color="k", lw=1.0)),
                                ("printed", dict(color="k", **plotting.PRINTED_STYLE))):
                sb = duffing.backbone(A_bb, eps, kappa, form)
                ok = np.isfinite(sb) & (sb >= 0) & (sb <= s_max)
                ax.plot(sb[ok], np.zeros(ok.sum()) + cfg["xi"]["min"], A_bb[ok], **style)
                frames.append(plotting.tidy(la, f"backbone:{form}", sb[ok], A_bb[ok]))
            for xi, color in zip(cfg["slices_xi"], ("tab:red", "tab:orange", "tab:purple")):
                s, a, _ = _curve(A_line, xi, eps, cfg, "printed47")
                ax.plot(s, np.full_like(s, xi), a, color=color, **plotting.PRINTED_STYLE)
            ax.set_xlim(0, s_max)
            ax.set_ylim(cfg["xi"]["min"], cfg["xi"]["max"])
            ax.set_zlim(0, A_max)
            ax.set_xlabel("$s$")
            ax.set_ylabel(r"$\xi$")
            ax.set_zlabel("$A_p$")
            ax.set_title(rf"$\varepsilon={eps:g}$, $B={B:g}$, $\kappa={kappa:g}$")
            ax.view_init(elev=24, azim=-62)
            plotting.panel_letter(ax, la)
            # -- (e-h): slices at fixed xi ------------------------------------------------
            ax = fig.add_subplot(2, len(eps_list), j + 1 + len(eps_list))
            for xi, color in zip(cfg["slices_xi"], ("tab:red", "tab:orange", "tab:purple")):
                s, a, st = _curve(A_line, xi, eps, cfg, "derived")
                branches.draw(ax, s, a, st, color, 1.3, rf"$\xi={xi:g}$ derived")
                ok = np.isfinite(s)
                frames.append(plotting.tidy(lb, f"derived:xi={xi:g}", s[ok], a[ok],
                                            st[ok].astype(float)))
                s, a, _ = _curve(A_line, xi, eps, cfg, "printed47")
                ax.plot(s, a, color=color, **plotting.PRINTED_STYLE,
                        label=rf"$\xi={xi:g}$ as printed, Eq. (47)")
                ok = np.isfinite(s)
                frames.append(plotting.tidy(lb, f"printed47:xi={xi:g}", s[ok], a[ok]))
            for form, style, lab in (("derived", dict(color="k", lw=0.9), "backbone, derived"),
                                     ("printed", dict(color="k", **plotting.PRINTED_STYLE),
                                      r"backbone as printed, $s=1+0.75\varepsilon a^2$")):
                sb = duffing.backbone(A_bb, eps, kappa, form)
                ok = np.isfinite(sb) & (sb >= 0) & (sb <= s_max)
                ax.plot(sb[ok], A_bb[ok], label=lab, **style)
            ax.set_xlim(0, s_max)
            ax.set_ylim(0, A_max)
            ax.set_xlabel("$s=\\Omega_0/\\Omega_n$")
            ax.set_ylabel("$A_p$")
            ax.set_title(rf"$\varepsilon={eps:g}$: slices; dotted = unstable (slow flow)")
            if j == 1:
                ax.legend(loc="upper right", ncol=1, fontsize=6)
            plotting.panel_letter(ax, lb)
        fig.tight_layout()
        fig.subplots_adjust(right=0.975)       # room for the last 3D panel's z label
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
