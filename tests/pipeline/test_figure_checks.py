"""dipteran.pipeline.figure_checks: each check passes a clean figure and fails on a figure broken
on purpose in exactly that way (the oracle is the construction of the broken figure)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from dipteran.pipeline.figure_checks import INTENDED, check  # noqa: E402


def kinds(fig):
    out = sorted({p.kind for p in check(fig)})
    plt.close(fig)
    return out


def clean_figure():
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3), layout="constrained")
    x = np.linspace(0, 1, 200)
    a.plot(x, x**2, label="x^2")
    a.legend(loc="upper left")            # the curve is low in the upper-left corner
    b.plot(x, np.sin(6 * x))
    a.set_xlabel("x")
    b.set_xlabel("x")
    return fig


def test_coincident_markers_of_two_curves_are_found():
    fig, ax = plt.subplots(layout="constrained")
    ax.plot([0.2, 0.5], [0.5, 0.5], ls="none", marker="o", mfc="k")      # a center ...
    ax.plot([0.5, 0.8], [0.5, 0.2], ls="none", marker="o", mfc="w")      # ... under a saddle
    ax.set(xlim=(0, 1), ylim=(0, 1))
    assert kinds(fig) == ["hidden-marker"]


def test_different_or_hollow_markers_laid_on_one_another_are_a_comparison():
    fig, ax = plt.subplots(layout="constrained")
    x = np.linspace(0.1, 0.9, 9)
    ax.plot(x, x, ls="none", marker="o", mfc="none", ms=5)              # hollow: HB
    ax.plot(x, x, ls="none", marker="^", ms=4)                          # filled, other symbol
    ax.set(xlim=(0, 1), ylim=(0, 1))
    assert kinds(fig) == []


def test_two_dot_sampled_curves_may_cross():
    fig, ax = plt.subplots(layout="constrained")
    x = np.linspace(0, 1, 41)
    ax.plot(x, x, ".", ms=3)
    ax.plot(x, 1 - x, ".", ms=3)          # they share the point (0.5, 0.5)
    ax.set(xlim=(0, 1), ylim=(0, 1))
    assert kinds(fig) == []


def test_coincident_markers_set_side_by_side_are_fine():
    from matplotlib.transforms import offset_copy
    fig, ax = plt.subplots(layout="constrained")
    ax.plot([0.5], [0.5], ls="none", marker="o", ms=5,
            transform=offset_copy(ax.transData, fig=fig, x=-3, units="points"))
    ax.plot([0.5], [0.5], ls="none", marker="o", ms=5,
            transform=offset_copy(ax.transData, fig=fig, x=3, units="points"))
    ax.set(xlim=(0, 1), ylim=(0, 1))
    assert kinds(fig) == []


def test_a_clean_figure_has_no_problem():
    fig = clean_figure()
    problems = check(fig)
    plt.close(fig)
    assert problems == []


def test_a_legend_over_the_curve_is_found():
    fig, ax = plt.subplots(layout="constrained")
    x = np.linspace(0, 1, 200)
    ax.plot(x, np.full_like(x, 0.98), label="a long legend label over the data")
    ax.plot(x, np.zeros_like(x))
    ax.set_ylim(0, 1)
    ax.legend(loc="upper center")
    assert kinds(fig) == ["legend-over-data"]


def test_overlapping_texts_are_found():
    fig, ax = plt.subplots(layout="constrained")
    ax.plot([0, 1], [0, 1])
    ax.text(0.5, 0.5, "first annotation")
    ax.text(0.52, 0.5, "second annotation")
    assert kinds(fig) == ["text-overlap"]


def test_a_legend_box_over_a_text_is_found():
    fig, ax = plt.subplots(layout="constrained")
    ax.plot([0, 1], [0, 0], label="a curve low in the axes")
    ax.set_ylim(0, 1)
    ax.legend(loc="upper right")
    ax.text(0.98, 0.97, "a note under the legend", transform=ax.transAxes, ha="right", va="top")
    assert kinds(fig) == ["text-overlap"]


def test_text_outside_the_canvas_is_found():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    ax.text(1.4, 0.5, "off the page", transform=ax.transAxes)
    assert "outside-canvas" in kinds(fig)


def test_an_empty_axes_is_found():
    fig, (a, b) = plt.subplots(1, 2, layout="constrained")
    a.plot([0, 1], [0, 1])
    b.set_title("nothing here")
    assert kinds(fig) == ["empty-axes"]


def test_a_hidden_spacer_axes_is_not_empty():
    fig, (a, b) = plt.subplots(1, 2, layout="constrained")
    a.plot([0, 1], [0, 1])
    b.axis("off")
    assert kinds(fig) == []


def test_a_curve_drawn_across_a_gap_is_found():
    fig, ax = plt.subplots(layout="constrained")
    x = np.r_[np.linspace(0, 0.3, 100), np.linspace(0.7, 1.0, 100)]   # undefined in between
    ax.plot(x, np.r_[np.zeros(100), np.ones(100)])
    assert kinds(fig) == ["line-jump"]


def test_a_jump_entering_the_view_from_far_outside_is_found():
    fig, ax = plt.subplots(layout="constrained")
    x = np.r_[np.linspace(0, 0.3, 100), 5.0]      # the last segment runs off to x = 5
    ax.plot(x, np.r_[np.zeros(100), 1.0])
    ax.set(xlim=(0, 1), ylim=(-0.1, 1.1))
    assert kinds(fig) == ["line-jump"]


def test_a_sparse_tail_outside_the_view_is_not_a_jump():
    fig, ax = plt.subplots(layout="constrained")
    x = np.r_[np.linspace(0, 1, 100), 3.0, 9.0]   # sparse samples beyond the view
    ax.plot(x, np.r_[np.linspace(0, 1, 100), 1.0, 1.0])
    ax.set(xlim=(0, 1), ylim=(-0.1, 1.1))
    assert kinds(fig) == []


def test_a_gap_broken_by_nan_is_fine():
    fig, ax = plt.subplots(layout="constrained")
    x = np.r_[np.linspace(0, 0.3, 100), np.nan, np.linspace(0.7, 1.0, 100)]
    ax.plot(x, np.r_[np.zeros(100), np.nan, np.ones(100)])
    assert kinds(fig) == []


def test_an_intended_jump_is_exempt():
    fig, ax = plt.subplots(layout="constrained")
    x = np.r_[np.linspace(0, 0.3, 100), np.linspace(0.7, 1.0, 100)]
    line, = ax.plot(x, np.r_[np.zeros(100), np.ones(100)])
    line.set_gid(INTENDED)
    assert kinds(fig) == []


@pytest.mark.parametrize("points", [2, 5])
def test_a_sparse_reference_line_is_not_a_jump(points):
    fig, ax = plt.subplots(layout="constrained")
    ax.plot(np.linspace(0, 1, points), np.linspace(0, 1, points))
    assert kinds(fig) == []


def test_a_legend_on_a_filled_background_field_is_fine():
    fig, ax = plt.subplots(layout="constrained")
    x, y = np.meshgrid(np.linspace(0, 1, 30), np.linspace(0, 1, 30))
    ax.contourf(x, y, x + y)
    ax.plot([0.9, 0.95], [0.1, 0.12], label="a point far from the legend")
    ax.legend(loc="upper left")
    assert kinds(fig) == []


def test_save_figure_refuses_a_broken_figure_and_names_it(tmp_path):
    from dipteran.pipeline import plotting
    from dipteran.pipeline.figure_checks import FigureLayoutError
    fig, (a, b) = plt.subplots(1, 2, layout="constrained")
    a.plot([0, 1], [0, 1])
    b.set_title("nothing here")
    png, svg = tmp_path / "figXX.png", tmp_path / "figXX.svg"
    with pytest.raises(FigureLayoutError, match=r"(?s)figure figXX: 1 layout problem.*empty-axes"):
        plotting.save_figure(fig, png, svg)
    assert not png.exists() and not svg.exists()
    fig = clean_figure()
    plotting.save_figure(fig, png, svg)
    assert png.stat().st_size > 0 and svg.stat().st_size > 0
