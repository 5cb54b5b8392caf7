"""Drawing a solution branch with its stability: solid where stable, dotted where unstable
(the convention of Figs. 15 and ext_forced_response; dashed is kept for "as printed")."""
from __future__ import annotations

import numpy as np


def runs(x, y, flag):
    """Consecutive pieces of (x, y) with constant flag, each extended by one point so that the
    pieces join; yields (x, y, flag)."""
    x, y, flag = np.asarray(x), np.asarray(y), np.asarray(flag, bool)
    cuts = np.nonzero(np.diff(flag.astype(int)))[0] + 1
    edges = np.concatenate([[0], cuts, [len(x)]])
    for a, b in zip(edges[:-1], edges[1:]):
        yield x[a:min(b + 1, len(x))], y[a:min(b + 1, len(x))], bool(flag[a])


def draw(ax, x, y, stable, color, lw, label=None):
    """Stable pieces solid (width lw), unstable dotted (0.75 lw); the label on the first."""
    for k, (xs, ys, good) in enumerate(runs(x, y, stable)):
        ax.plot(xs, ys, color=color, lw=lw if good else 0.75 * lw, ls="-" if good else ":",
                label=label if k == 0 else None)
