"""dipteran.pipeline.plotting saves deterministic bytes: an axes moved by a last-bit amount
(below every pixel and every written coordinate) gives the same SVG, a visible change does not,
and the clip paths the SVG uses are all defined."""
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from dipteran.pipeline import plotting  # noqa: E402


def _svg(tmp_path, name, bottom):
    with plotting.style():
        fig = plt.figure()
        ax = fig.add_axes([0.125, bottom, 0.775, 0.77])
        ax.plot([0, 1, 2], [0, 1, 0])
        ax.set_xlabel("x")
        plotting.save_figure(fig, tmp_path / f"{name}.png", tmp_path / f"{name}.svg")
    return (tmp_path / f"{name}.svg").read_bytes()


def test_a_last_bit_move_of_an_axes_keeps_the_svg_bytes(tmp_path):
    a = _svg(tmp_path, "a", 0.11)
    b = _svg(tmp_path, "b", 0.11 + 2e-16)
    assert 0.11 + 2e-16 != 0.11
    assert a == b


def test_a_visible_move_changes_the_svg(tmp_path):
    assert _svg(tmp_path, "a", 0.11) != _svg(tmp_path, "b", 0.15)


def test_every_clip_path_used_is_defined(tmp_path):
    text = _svg(tmp_path, "a", 0.11).decode()
    used = set(re.findall(r"url\(#(clip\d+)\)", text))
    defined = set(re.findall(r'<clipPath id="(clip\d+)"', text))
    assert used and used == defined
