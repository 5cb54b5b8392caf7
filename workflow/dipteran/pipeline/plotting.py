"""Shared figure style, panel letters, tidy data tables and deterministic saving."""
from __future__ import annotations

import io
import re
from contextlib import contextmanager
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from dipteran.pipeline import figure_checks  # noqa: E402
from dipteran.pipeline.io import atomic_write, write_text  # noqa: E402,F401  (re-exported)

RC_FILE = Path(__file__).with_name("matplotlibrc")
TIDY_COLUMNS = ["panel", "series", "x", "y", "z"]
#: float format of every figure table: 10 significant digits (the plotted numbers; the
#: computations keep full precision)
FLOAT_FORMAT = "%.10g"
#: line styles of the paper's figures, and of the "as printed" overlays
PRINTED_STYLE = dict(linestyle="--", linewidth=1.0)


@contextmanager
def style():
    """The project's matplotlib style, applied for the duration of one figure."""
    with matplotlib.rc_context(fname=str(RC_FILE)):
        yield


def panel_letter(ax, letter: str):
    """Put '(a)' in the upper-left corner of a panel (2D or 3D axes)."""
    if hasattr(ax, "text2D"):
        ax.text2D(0.0, 1.0, f"({letter})", transform=ax.transAxes, fontweight="bold", va="top")
    else:
        ax.text(-0.12, 1.04, f"({letter})", transform=ax.transAxes, fontweight="bold", va="bottom")


def save_figure(fig, png: Path, svg: Path):
    """Check the figure's layout (dipteran.pipeline.figure_checks: legend over data, text
    over text, outside the canvas, empty axes, line jumps) and save PNG and SVG with
    deterministic bytes (no timestamps, fixed SVG hash salt).  A figure with a layout problem
    is not saved: FigureLayoutError names the figure and each problem."""
    problems = figure_checks.check(fig)
    if problems:
        plt.close(fig)
        raise figure_checks.FigureLayoutError(
            f"figure {Path(png).stem}: {len(problems)} layout problem(s):\n"
            + "\n".join(f"  {p}" for p in problems))
    atomic_write(png, lambda f: fig.savefig(f, format="png", metadata={"Software": None}))
    atomic_write(svg, lambda f: _write_svg(fig, f))
    plt.close(fig)


#: matplotlib names an SVG clip path by a hash of its rectangle's full-precision floats, so a
#: last-bit change of an axes' position (invisible in every pixel and coordinate) renames it
_CLIP_ID = re.compile(r'(?<=id=")p[0-9a-f]{10}(?=")|(?<=url\(#)p[0-9a-f]{10}(?=\))')


def _write_svg(fig, path):
    """SVG without timestamps, its clip paths numbered in order of first use (stable bytes)."""
    buf = io.StringIO()
    fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    names: dict[str, str] = {}
    text = _CLIP_ID.sub(lambda m: names.setdefault(m.group(0), f"clip{len(names) + 1}"),
                        buf.getvalue())
    Path(path).write_text(text)


def tidy(panel: str, series: str, x, y, z=None) -> pd.DataFrame:
    """One series of plotted numbers in the tidy layout (panel, series, x, y, z)."""
    x, y = np.ravel(x), np.ravel(y)
    z = np.full(x.shape, np.nan) if z is None else np.ravel(z)
    return pd.DataFrame({"panel": panel, "series": series, "x": x, "y": y, "z": z})


def save_table(frames, path: Path):
    """Concatenate tidy frames and write them as CSV with FLOAT_FORMAT (10 significant digits)."""
    table = pd.concat(list(frames), ignore_index=True)
    atomic_write(path, lambda f: table.to_csv(f, index=False, float_format=FLOAT_FORMAT))
    return table
