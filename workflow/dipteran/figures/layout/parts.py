"""Small drawing parts shared by the Section 3-4 figures (Figs. 3, 6-11, ext_region_map)."""
from __future__ import annotations

import numpy as np
from matplotlib.ticker import MaxNLocator
from matplotlib.tri import Triangulation

from dipteran.pipeline import plotting

THETA_TICKS = (np.linspace(-np.pi, np.pi, 5), [r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"])
#: center (stable) branches solid, saddle (unstable) branches dotted; printed forms dashed
STABLE = dict(linestyle="-", linewidth=1.6)
UNSTABLE = dict(linestyle=":", linewidth=1.4)
PRINTED = dict(plotting.PRINTED_STYLE, color="C3")
MARK = {"center": dict(marker="o", mfc="k", mec="k"), "saddle": dict(marker="o", mfc="w", mec="k")}
#: one fill colour per region label (regions.LABELS)
REGION_COLORS = {"I": "#cfe3f3", "II": "#f6dcc0", "III": "#e4d4ee", "IV": "#d3ecd0",
                 "B1": "#555555", "B2": "#555555"}


def spread(points, tol: float = 1e-9, edges=None) -> list[float]:
    """Horizontal offsets, in marker diameters, for markers at `points` [(x, y)]: markers that
    coincide (within tol) are set side by side, -(k-1)/2 ... (k-1)/2 in order, so that none
    hides another (e.g. a degenerate center on B1 under a saddle of another curve); 0 alone.
    At an x edge of the axes (edges = (lo, hi)) they are set inwards: 0 ... k-1 from lo,
    0 ... -(k-1) from hi."""
    keys = [(round(x / tol) * tol, round(y / tol) * tol) for x, y in points]
    count = {k: keys.count(k) for k in keys}
    seen = {}
    out = []
    for (x, _), k in zip(points, keys):
        i = seen.get(k, 0)
        seen[k] = i + 1
        if count[k] == 1:
            out.append(0.0)
        elif edges is not None and abs(x - edges[0]) <= tol:
            out.append(float(i))
        elif edges is not None and abs(x - edges[1]) <= tol:
            out.append(-float(i))
        else:
            out.append(i - (count[k] - 1) / 2)
    return out


def marker(ax, x: float, y: float, shift: float = 0.0, ms: float = 4.0, **kw):
    """One marker at (x, y), moved `shift` marker diameters to the right on the page (the
    offsets of `spread`); the data point itself is unchanged in the tables."""
    from matplotlib.transforms import offset_copy
    tr = offset_copy(ax.transData, fig=ax.figure, x=shift * 1.1 * ms, y=0.0, units="points")
    return ax.plot([x], [y], ls="none", ms=ms, transform=tr, **kw)


def grid(cfg: dict, key: str) -> np.ndarray:
    """linspace from a config range {min, max, n}; ValueError naming the key if min >= max."""
    rng = cfg[key]
    if not rng["min"] < rng["max"]:
        raise ValueError(f"figure config {key}: min = {rng['min']!r} must be < max = "
                         f"{rng['max']!r}")
    return np.linspace(rng["min"], rng["max"], rng["n"])


def theta_axis(ax, axis: str = "x", lim=(-np.pi, np.pi)):
    """theta ticks in multiples of pi/2 on the x or y axis."""
    if axis == "x":
        ax.set_xticks(*THETA_TICKS)
        ax.set_xlim(*lim)
        ax.set_xlabel(r"$\theta$")
    else:
        ax.set_yticks(*THETA_TICKS)
        ax.set_ylim(*lim)
        ax.set_ylabel(r"$\theta$")


def surface(ax, X, Y, Z, labels, clip=None, cmap="viridis", view=(28, -60), diagonal=False):
    """A 3D surface; NaN cells are left out, and so are values outside clip = (lo, hi) (set to
    NaN: a clipped value is not drawn, rather than drawn flat at the clip level as a false
    floor or ceiling). labels: (x, y, z) axis labels. Rasterized
    in the SVG (a vector surface of thousands of facets is megabytes and no sharper).
    diagonal: draw each grid cell as two triangles split along its (i, j)-(i+1, j+1) diagonal,
    so that a crease along the grid diagonal (the cusp alpha = beta) stays sharp."""
    Zp = np.array(Z, float)
    Zp[~np.isfinite(Zp)] = np.nan
    if clip is not None:
        with np.errstate(invalid="ignore"):
            Zp[(Zp < clip[0]) | (Zp > clip[1])] = np.nan
    if diagonal:
        ny, nx = Zp.shape
        k = np.arange(ny * nx).reshape(ny, nx)
        a, b, c, d = k[:-1, :-1].ravel(), k[:-1, 1:].ravel(), k[1:, :-1].ravel(), k[1:, 1:].ravel()
        tri = Triangulation(np.ravel(X), np.ravel(Y), np.r_[np.c_[a, b, d], np.c_[a, d, c]])
        z = Zp.ravel()
        tri.set_mask(~np.isfinite(z[tri.triangles]).all(axis=1))     # cells with a NaN: out
        ax.plot_trisurf(tri, np.nan_to_num(z), cmap=cmap, linewidth=0, antialiased=False,
                        rasterized=True)
    else:
        ax.plot_surface(X, Y, np.ma.masked_invalid(Zp), cmap=cmap, linewidth=0,
                        antialiased=False, rcount=Zp.shape[0], ccount=Zp.shape[1],
                        rasterized=True)
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_zlabel(labels[2])
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(5))
    if clip is not None:
        ax.set_zlim(*clip)
    ax.view_init(elev=view[0], azim=view[1])


def label_regions(ax, A, B, labels, names=("I", "II", "III", "IV")):
    """Write each region's name at the cell of that region nearest to its centroid."""
    for name in names:
        sel = labels == name
        if sel.sum() < 4:
            continue
        a, b = A[sel], B[sel]
        i = np.argmin((a - a.mean()) ** 2 + (b - b.mean()) ** 2)
        ax.text(a[i], b[i], name, ha="center", va="center", fontweight="bold", fontsize=10)


def region_runs(letter: str, A, B, labels):
    """The region labels of a grid as runs along alpha, one tidy row per run: series
    "region:LABEL", x = first alpha, y = beta, z = last alpha of the run (the grid's alpha
    values between x and z carry the label). A few thousand rows instead of one per cell."""
    rows = {}
    for j in range(labels.shape[0]):
        lab = labels[j]
        starts = np.flatnonzero(np.r_[True, lab[1:] != lab[:-1]])
        ends = np.r_[starts[1:] - 1, len(lab) - 1]
        for s, e in zip(starts, ends):
            rows.setdefault(lab[s], []).append((A[j, s], B[j, s], A[j, e]))
    return [plotting.tidy(letter, f"region:{lab}", *np.array(r).T) for lab, r in sorted(rows.items())]


def region_image(ax, A, B, labels):
    """Fill the alpha-beta plane by region label (nearest-cell colours, no interpolation)."""
    from matplotlib.colors import ListedColormap
    order = list(REGION_COLORS)
    code = np.vectorize(order.index)(labels)
    ax.pcolormesh(A, B, code, cmap=ListedColormap(list(REGION_COLORS.values())),
                  vmin=-0.5, vmax=len(order) - 0.5, shading="nearest", rasterized=True)


def printed_fn(part: str):
    """numpy f(alpha, beta, gamma) of a printed part (its right-hand side for an equation),
    n = 0 where it has a 2 n pi: the "as printed" overlays."""
    import sympy as sp

    from dipteran.core.printed import n, part as printed_part
    from dipteran.core.symbols import alpha, beta, gamma
    expr = printed_part(part).expr
    expr = expr.rhs if isinstance(expr, sp.Eq) else expr
    return sp.lambdify((alpha, beta, gamma), expr.subs(n, 0), modules="numpy")
