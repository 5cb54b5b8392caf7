"""Layout checks a referee would make at a glance, computed from a drawn matplotlib figure's
artists (not its pixels): a legend box over plotted data, text over text (or under a legend
box), anything outside the canvas, an empty axes, a line segment that jumps across a gap
(a curve drawn through a region where its quantity is undefined), and a marker hidden under a
marker of another line (coincident points drawn on top of one another).

`check(fig)` draws the figure once with the Agg renderer and returns a list of `Problem`s
(empty when the figure is clean). An artist whose gid is `INTENDED` is exempt from the checks
that concern it (an intended jump, a deliberate annotation over a curve).
"""
from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np
from matplotlib.collections import Collection, QuadMesh
from matplotlib.contour import ContourSet
from matplotlib.lines import Line2D
from matplotlib.transforms import Bbox

#: gid that exempts an artist from the checks
INTENDED = "intended"
#: a segment longer than this fraction of its axes (in axes coordinates, x or y) is a jump ...
JUMP_FRACTION = 0.25
#: ... when it is also this many times longer than the line's median segment
JUMP_RATIO = 20.0
#: lines with fewer points are drawn on purpose point to point (reference lines, markers)
JUMP_MIN_POINTS = 10
#: markers of two lines closer than this fraction of the smaller marker hide one another
MARKER_OVERLAP = 1.0 / 3.0
#: a marker line with more points than this is a dot-sampled curve, not a set of items
MARKER_ITEMS = 10
#: overlaps smaller than this many pixels (in both directions) are rounding, not overlap
PIXEL_SLACK = 1.0


class FigureLayoutError(ValueError):
    """A figure failed the layout checks (raised by plotting.save_figure)."""


@dataclass(frozen=True)
class Problem:
    kind: str       # legend-over-data | text-overlap | outside-canvas | empty-axes | line-jump
                    # | hidden-marker
    where: str      # which axes / artist
    detail: str

    def __str__(self):
        return f"{self.kind} [{self.where}]: {self.detail}"


def check(fig) -> list[Problem]:
    """Every layout problem of `fig` (drawn here once)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    problems = []
    for ax in _axes(fig):
        problems += (_empty(ax) + _legend_over_data(ax, renderer) + _jumps(ax)
                     + _hidden_markers(ax))
    problems += _text_overlaps(fig, renderer) + _outside_canvas(fig, renderer)
    return problems


def _axes(fig):
    return [ax for ax in fig.get_axes() if ax.get_visible()]


def _name(ax) -> str:
    title = ax.get_title() or ax.get_label() or ""
    return f"axes {_axes(ax.figure).index(ax)}" + (f" '{title}'" if title else "")


def _is_3d(ax) -> bool:
    return hasattr(ax, "get_zlim")


def _is_field(c) -> bool:
    """A filled background field (contourf, pcolormesh): a legend may sit on it, as on an image."""
    return isinstance(c, QuadMesh) or (isinstance(c, ContourSet) and c.filled)


def _data_artists(ax):
    """Lines and collections that carry plotted data (not the axes' own decorations, not a
    filled background field)."""
    arts = [a for a in ax.get_lines() if a.get_visible() and a.get_gid() != INTENDED]
    arts += [c for c in ax.collections
             if c.get_visible() and c.get_gid() != INTENDED and not _is_field(c)]
    return arts


def _empty(ax) -> list[Problem]:
    if ax.has_data() or ax.images or ax.collections or ax.get_lines():
        return []
    if not ax.axison and not ax.texts:     # an axes deliberately hidden as a spacer
        return []
    return [Problem("empty-axes", _name(ax), "no line, collection or image is plotted")]


def _display_points(artist, ax) -> np.ndarray:
    """The artist's data points in display (pixel) coordinates, finite ones only."""
    if isinstance(artist, Line2D):
        xy = np.column_stack([np.asarray(artist.get_xdata(), float),
                              np.asarray(artist.get_ydata(), float)])
        pts = artist.get_transform().transform(xy) if len(xy) else xy
    elif isinstance(artist, Collection):
        offsets = artist.get_offsets()
        if len(offsets) and artist.get_offset_transform() is not None and len(artist.get_paths()) <= 1:
            pts = artist.get_offset_transform().transform(offsets)
        else:
            paths = [p.vertices for p in artist.get_paths() if len(p.vertices)]
            pts = artist.get_transform().transform(np.vstack(paths)) if paths else np.empty((0, 2))
    else:
        return np.empty((0, 2))
    pts = np.asarray(pts, float)
    return pts[np.all(np.isfinite(pts), axis=1)]


def _inside(pts, box: Bbox) -> np.ndarray:
    return ((pts[:, 0] > box.x0 + PIXEL_SLACK) & (pts[:, 0] < box.x1 - PIXEL_SLACK)
            & (pts[:, 1] > box.y0 + PIXEL_SLACK) & (pts[:, 1] < box.y1 - PIXEL_SLACK))


def _legend_over_data(ax, renderer) -> list[Problem]:
    legend = ax.get_legend()
    if legend is None or not legend.get_visible() or _is_3d(ax):
        return []
    box = legend.get_window_extent(renderer)
    axes_box = ax.get_window_extent(renderer)
    out = []
    for art in _data_artists(ax):
        pts = _display_points(art, ax)
        pts = pts[_inside(pts, axes_box)] if len(pts) else pts     # clipped points are hidden
        hits = int(_inside(pts, box).sum()) if len(pts) else 0
        if hits:
            out.append(Problem("legend-over-data", _name(ax),
                               f"{hits} point(s) of {art.get_label() or type(art).__name__!r} "
                               f"lie under the legend box"))
    return out


def _jumps(ax) -> list[Problem]:
    if _is_3d(ax):
        return []
    out = []
    to_axes = ax.transAxes.inverted()
    for line in ax.get_lines():
        if not line.get_visible() or line.get_gid() == INTENDED or line.get_linestyle() in ("None", "", " "):
            continue
        xy = np.column_stack([np.asarray(line.get_xdata(), float),
                              np.asarray(line.get_ydata(), float)])
        if np.isfinite(xy).all(axis=1).sum() < JUMP_MIN_POINTS:
            continue
        # per segment, in axes units, the part inside the axes (what is drawn; a segment far
        # outside the view is not seen); a segment touching a NaN is a break, not a segment
        ax_xy = to_axes.transform(line.get_transform().transform(xy))
        frac = np.abs(np.diff(_clip_to_unit_box(ax_xy[:-1], ax_xy[1:]), axis=1))[:, 0, :] \
            if len(ax_xy) > 1 else np.empty((0, 2))
        frac[~np.isfinite(frac).all(axis=1)] = 0.0
        length = np.hypot(frac[:, 0], frac[:, 1])
        median = np.median(length[length > 0]) if np.any(length > 0) else 0.0
        big = (np.max(frac, axis=1) > JUMP_FRACTION) & (length > JUMP_RATIO * median)
        if np.any(big):
            i = int(np.argmax(np.where(big, length, 0)))
            out.append(Problem("line-jump", _name(ax),
                               f"{line.get_label() or 'a line'!r}: segment {i} spans "
                               f"{np.max(frac[i]):.2f} of the axes, {length[i] / median:.0f}x "
                               f"its median segment"))
    return out


def _markers(ax):
    """(line, display points) of every visible line of a 2D axes that marks a few items
    (at most MARKER_ITEMS markers; a longer marker line is a curve sampled by dots, which
    meets another at a crossing), in view."""
    out = []
    box = ax.get_window_extent()
    for line in ax.get_lines():
        if (not line.get_visible() or line.get_gid() == INTENDED
                or line.get_marker() in (None, "None", "", " ", ",")
                or np.size(line.get_xdata()) > MARKER_ITEMS):
            continue
        pts = _display_points(line, ax)
        pts = pts[_inside(pts, box)] if len(pts) else pts
        if len(pts):
            out.append((line, pts))
    return out


def _covers(top, below) -> bool:
    """A marker of `top` hides one of `below` at the same place: the same symbol, at least as
    large, with an opaque face, drawn above it.  (Different symbols, or hollow ones, laid on
    one another are a deliberate comparison: both stay visible.)"""
    face = top.get_markerfacecolor()
    opaque = not (isinstance(face, str) and face.lower() == "none") and \
        (top.get_alpha() is None or top.get_alpha() >= 1.0)
    return (opaque and top.get_marker() == below.get_marker()
            and top.get_markersize() >= below.get_markersize())


def _hidden_markers(ax) -> list[Problem]:
    """A marker hidden under a marker of another line at the same place (closer than a third
    of the smaller marker; see _covers): coincident equilibria of two curves, say."""
    if _is_3d(ax):
        return []
    out = []
    px = ax.figure.dpi / 72.0
    drawn = _markers(ax)
    order = {id(line): (line.get_zorder(), k) for k, (line, _) in enumerate(drawn)}
    for (l1, p1), (l2, p2) in combinations(drawn, 2):
        (top, below) = (l1, l2) if order[id(l1)] > order[id(l2)] else (l2, l1)
        if not _covers(top, below):
            continue
        near = MARKER_OVERLAP * min(l1.get_markersize(), l2.get_markersize()) * px
        d = np.hypot(p1[:, None, 0] - p2[None, :, 0], p1[:, None, 1] - p2[None, :, 1])
        hits = int(np.sum(np.any(d < near, axis=1)))
        if hits:
            out.append(Problem("hidden-marker", _name(ax),
                               f"{hits} marker(s) of {below.get_label()!r} hidden under "
                               f"markers of {top.get_label()!r}"))
    return out


def _clip_to_unit_box(p0, p1):
    """Segments p0 -> p1 (n x 2, axes coordinates) clipped to the unit box (Liang-Barsky);
    returns an n x 2 x 2 array of (start, end); a segment outside the box becomes a point."""
    d = p1 - p0
    t0, t1 = np.zeros(len(p0)), np.ones(len(p0))
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in (0, 1):
            for edge, sign in ((0.0, -1.0), (1.0, 1.0)):
                q = sign * (edge - p0[:, k])          # distance to the edge, inward positive
                r = q / (sign * d[:, k])
                parallel = d[:, k] == 0
                entering = (sign * d[:, k]) < 0
                t0 = np.where(~parallel & entering, np.maximum(t0, r), t0)
                t1 = np.where(~parallel & ~entering, np.minimum(t1, r), t1)
                t1 = np.where(parallel & (q < 0), -1.0, t1)      # parallel and outside
    t1 = np.maximum(t1, t0)                                       # empty: a point
    return np.stack([p0 + t0[:, None] * d, p0 + t1[:, None] * d], axis=1)


def _drawn_texts(fig):
    """The texts a reader sees: figure texts, and per axes its titles, axis labels, the tick
    labels actually drawn (inside the view limits), annotations and legend entries."""
    texts = list(fig.texts) + [t for t in (getattr(fig, "_suptitle", None),) if t is not None]
    for leg in fig.legends:
        texts += leg.get_texts() + [leg.get_title()]
    for ax in _axes(fig):
        texts += [ax.title, ax._left_title, ax._right_title] + list(ax.texts)
        axes = [ax.xaxis, ax.yaxis] + ([ax.zaxis] if _is_3d(ax) else [])
        for axis in axes if ax.axison else []:
            texts.append(axis.label)
            for tick in axis._update_ticks():
                texts += [tick.label1, tick.label2]
        legend = ax.get_legend()
        if legend is not None and legend.get_visible():
            texts += legend.get_texts() + [legend.get_title()]
    return texts


def _texts(fig, renderer):
    """Every visible, non-empty drawn text with its pixel box (each text once)."""
    out, seen = [], set()
    for t in _drawn_texts(fig):
        if id(t) in seen:
            continue
        seen.add(id(t))
        if not t.get_visible() or not t.get_text().strip() or t.get_gid() == INTENDED:
            continue
        box = t.get_window_extent(renderer)
        if box.width > 0 and box.height > 0:
            out.append((t, box))
    return out


def _overlap(a: Bbox, b: Bbox) -> bool:
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > PIXEL_SLACK and
            min(a.y1, b.y1) - max(a.y0, b.y0) > PIXEL_SLACK)


def _legends(fig):
    legends = [ax.get_legend() for ax in _axes(fig)] + list(fig.legends)
    return [leg for leg in legends if leg is not None and leg.get_visible()]


def _text_overlaps(fig, renderer) -> list[Problem]:
    """Text over text, and a legend box over a text that is not its own."""
    out = []
    texts = _texts(fig, renderer)
    for (t1, b1), (t2, b2) in combinations(texts, 2):
        if _overlap(b1, b2):
            out.append(Problem("text-overlap", "figure",
                               f"{t1.get_text()!r} overlaps {t2.get_text()!r}"))
    for leg in _legends(fig):
        own = {id(t) for t in leg.get_texts() + [leg.get_title()]}
        box = leg.get_window_extent(renderer)
        for t, b in texts:
            if id(t) not in own and _overlap(box, b):
                out.append(Problem("text-overlap", "figure",
                                   f"a legend box covers the text {t.get_text()!r}"))
    return out


def _outside_canvas(fig, renderer) -> list[Problem]:
    canvas = fig.bbox
    out = []
    boxes = [(f"text {t.get_text()!r}", b) for t, b in _texts(fig, renderer)]
    boxes += [(_name(ax), ax.get_window_extent(renderer)) for ax in _axes(fig)]
    for what, b in boxes:
        if (b.x0 < canvas.x0 - PIXEL_SLACK or b.y0 < canvas.y0 - PIXEL_SLACK or
                b.x1 > canvas.x1 + PIXEL_SLACK or b.y1 > canvas.y1 + PIXEL_SLACK):
            out.append(Problem("outside-canvas", what, "extends beyond the figure's canvas"))
    return out
