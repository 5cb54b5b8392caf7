"""Regions I-IV against brute-force equilibrium counting on grids.

The oracle counts the roots of the moment, typed by hand from the geometry in tests/oracles.py
(M = sin(theta) (alpha beta (1 - 1/sqrt(D)) + gamma), D the squared spring length), by sign
changes on a grid in (0, pi) that is geometric near 0 and pi, reads each root's kind from the
sign pattern (M from - to + as theta increases: a center), and names the region by the
definition of `dipteran.bifurcation.regions` (the module docstring), never by calling it.
"""
import numpy as np
import pandas as pd
import pytest

import dipteran as D
from dipteran import figures
from dipteran.bifurcation.regions import LABELS, _label, region_map
from dipteran.pipeline import chunks
from oracles import CSV_REL, K0, Kpi, M

ENDS = np.geomspace(1e-8, 0.05, 300)
THETA = np.unique(np.concatenate([ENDS, np.linspace(0.05, np.pi - 0.05, 1500), np.pi - ENDS]))


def brute_force_labels(al, be, ga):
    """Region labels by counting: al, be 1-D arrays of points, one gamma."""
    out = []
    for a, b in zip(np.array_split(al, max(1, len(al) // 400)),
                    np.array_split(be, max(1, len(be) // 400))):
        m = M(THETA[None, :], a[:, None], b[:, None], ga)
        s = np.sign(m)
        changes = s[:, :-1] * s[:, 1:] < 0
        up = changes & (s[:, 1:] > 0)             # - to +: a minimum of PEN, a center
        n_inner = changes.sum(axis=1)
        center0 = s[:, 0] > 0                      # M > 0 just right of 0: restoring
        center_pi = s[:, -1] < 0                   # M < 0 just left of pi: restoring
        for i in range(len(a)):
            if n_inner[i] == 1 and up[i].any() and not center0[i] and not center_pi[i]:
                out.append("IV")
            elif n_inner[i] == 0 and center0[i] and not center_pi[i]:
                out.append("II" if a[i] > b[i] else "III")
            elif n_inner[i] == 0 and center_pi[i] and not center0[i]:
                out.append("I")
            else:
                out.append(f"unexpected: {n_inner[i]} inner roots, center0={center0[i]}, "
                           f"center_pi={center_pi[i]}")
    return np.array(out)


def away_from_sets(al, be, ga, margin=1e-3):
    return (np.abs(K0(al, be, ga)) > margin) & (np.abs(Kpi(al, be, ga)) > margin)


GAMMAS = [-0.2, 0.0, 0.03, 0.05, 0.25, 1.0]


@pytest.mark.parametrize("ga", GAMMAS)
def test_region_map_matches_brute_force_counting(ga):
    a = np.linspace(0.01, 3.0, 71)
    A, B = np.meshgrid(a, a)
    got = region_map(A, B, ga)
    keep = away_from_sets(A, B, ga)
    assert keep.mean() > 0.9
    want = brute_force_labels(A[keep], B[keep], ga)
    bad = got[keep] != want
    assert not bad.any(), list(zip(A[keep][bad], B[keep][bad], got[keep][bad], want[bad]))[:5]
    # every label the map uses is a region or a set
    assert set(np.unique(got)) <= set(LABELS)


def expand_runs(rows, alpha):
    """Grid points (alpha, beta, label) from the figure's run rows (x = first alpha, y = beta,
    z = last alpha); the ends are CSV numbers, so a grid point within CSV_REL of one is in."""
    out = []
    for series, x0, y, x1 in zip(rows.series, rows.x, rows.y, rows.z):
        for a in alpha[(alpha >= x0 * (1 - CSV_REL)) & (alpha <= x1 * (1 + CSV_REL))]:
            out.append((a, y, series.removeprefix("region:")))
    return out


@pytest.mark.slow
def test_ext_region_map_figure_matches_brute_force_counting(tmp_path):
    n = 121
    cfg = {"gammas": GAMMAS, "alpha": {"min": 0.01, "max": 3.0, "n": n},
           "beta": {"min": 0.01, "max": 3.0, "n": n}, "chunk": 200,
           "inputs": {"grid": tmp_path / "grid.csv"}}
    parts = [tmp_path / f"chunk{i}.csv" for i in range(chunks.count("ext_region_map", cfg))]
    for i, path in enumerate(parts):                  # the sweep as the workflow runs it
        chunks.write_chunk("ext_region_map", cfg, i, chunks.compute("ext_region_map", cfg, i),
                           path)
    chunks.gather("ext_region_map", cfg, parts, cfg["inputs"]["grid"])
    out = {k: tmp_path / f"ext_region_map.{k}" for k in ("png", "svg", "csv")}
    figures.run("ext_region_map", cfg, out)
    assert out["png"].stat().st_size > 0 and out["svg"].stat().st_size > 0
    table = pd.read_csv(out["csv"])
    alpha = np.linspace(0.01, 3.0, n)
    for k, ga in enumerate(GAMMAS):
        rows = table[(table.panel == chr(ord("a") + k)) & table.series.str.startswith("region:")]
        cells = expand_runs(rows, alpha)
        assert len(cells) == n * n                  # every grid cell, once
        al, be, got = (np.array(v) for v in zip(*cells[::3]))
        keep = away_from_sets(al, be, ga)
        assert (got[keep] == brute_force_labels(al[keep], be[keep], ga)).all(), ga


@pytest.mark.parametrize("al, be, ga, label, degenerate", [
    (2.0, 1.0, 0.0, "B1", "theta1"),     # |alpha - beta| = 1, gamma = 0
    (1.0, 2.0, 0.0, "B1", "theta1"),
    (0.5, 1.0, 0.5, "B1", "theta1"),     # 0.5 (1 - 1/0.5) + 0.5 = 0
    (0.25, 0.75, 0.0, "B2", "theta2"),   # alpha + beta = 1, gamma = 0
    (0.25, 0.25, 0.0625, "B2", "theta2"),  # 1/16 (1 - 2) + 1/16 = 0
])
def test_points_exactly_on_a_set_say_so(al, be, ga, label, degenerate):
    assert K0(al, be, ga) == 0 or Kpi(al, be, ga) == 0     # exactly, in floats
    r = D.region(D.Params(al, be, ga))
    assert r.label == label and r.degenerate == (degenerate,)
    # the map hands such points to region(): the same answer
    assert region_map(np.array([al]), np.array([be]), ga)[0] == label


def test_region_and_region_map_agree_on_a_grid():
    a = np.linspace(0.05, 3.0, 15)
    for ga in [0.0, 0.05, 0.5]:
        A, B = np.meshgrid(a, a)
        m = region_map(A, B, ga)
        for i in np.ndindex(A.shape):
            assert D.region(D.Params(A[i], B[i], ga)).label == m[i], (A[i], B[i], ga)


@pytest.mark.parametrize("al, be, ga", [(1.0, 1.5, 0.0), (0.2, 0.3, 0.0), (3.0, 1.0, 0.0),
                                        (1.0, 3.0, 0.2), (1.0, 1.0, 0.0), (0.3, 0.3, 0.0),
                                        (0.25, 0.2, 0.03)])
def test_region_structure_matches_its_label(al, be, ga):
    r = D.region(D.Params(al, be, ga))
    expect = {"IV": ({"theta3", "theta4"}, {"theta1", "theta2"}),
              "I": ({"theta2"}, {"theta1"}),
              "II": ({"theta1"}, {"theta2"}), "III": ({"theta1"}, {"theta2"})}[r.label]
    assert (set(r.centers), set(r.saddles)) == expect
    assert len(r.equilibria) == (4 if r.label == "IV" else 2)
    assert r.K1 == pytest.approx(K0(al, be, ga)) or (al == be and r.K1 == -np.inf)
    assert r.K2 == pytest.approx(Kpi(al, be, ga))
    assert r.degenerate == ()


def test_cusp_line_is_never_a_single_well_at_zero():
    for s in [0.2, 0.45, 1.0, 2.0]:
        for ga in [0.0, 0.05, 1.0]:
            r = D.region(D.Params(s, s, ga))
            assert r.label in {"I", "IV"} and "theta1" in r.saddles


def test_II_and_III_are_mirror_images():
    rng = np.random.default_rng(7)
    for al, be, ga in rng.uniform([0.05, 0.05, -0.2], [3, 3, 1], size=(40, 3)):
        a, b = D.region(D.Params(al, be, ga)).label, D.region(D.Params(be, al, ga)).label
        assert {a, b} == {"II", "III"} if a in {"II", "III"} else a == b


def test_an_unknown_structure_is_refused():
    with pytest.raises(ValueError, match="no region for the equilibrium structure"):
        _label(frozenset({"theta1", "theta2"}), frozenset(), 2, 1.0, 2.0)
    with pytest.raises(ValueError, match="4 equilibria"):
        _label(frozenset({"theta1"}), frozenset(), 4, 1.0, 2.0)
