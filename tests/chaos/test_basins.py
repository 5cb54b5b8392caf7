"""The basin labels against the wells; the fractalisation measures against grids whose answer
is known (a straight boundary, noise); and the ext_basins / ext_lyapunov_map tables against
their captions.  Their chunking: tests/pipeline/test_chunks.py."""
import numpy as np
import pytest

import dipteran as D
from dipteran.chaos import basins
from oracles import build

MODEL = {"alpha": 1.0, "beta": 1.5, "gamma": 0.0, "kappa": 1.0, "xi": 0.1}


def test_starts_at_the_well_bottoms_belong_to_their_wells():
    p = D.Params(**MODEL, M0=0.02, Omega=1.0)
    th3 = [e.theta for e in D.equilibria(p) if e.label == "theta3"][0]
    lab = basins.labels(p, np.array([[th3, 0.0], [-th3, 0.0]]), 20, 64)
    assert list(lab) == [1, 0]


def test_uncertainty_exponent_is_one_for_a_straight_boundary_and_zero_for_noise():
    x, y = np.meshgrid(np.arange(200), np.arange(200))
    smooth = (x + 0.37 * y > 130).astype(int)
    noise = np.random.default_rng(0).integers(0, 2, (200, 200))
    assert abs(basins.uncertainty(smooth)[2] - 1) < 0.05
    assert abs(basins.uncertainty(noise)[2]) < 0.05
    S_b, S_bb = basins.basin_entropy(noise)
    assert S_bb > np.log(2) - 0.15 and S_b > 0.5             # fully mixed: near ln 2
    assert basins.basin_entropy(smooth)[1] < np.log(2)        # a smooth boundary stays below


@pytest.mark.rebuild
def test_ext_basins_fractalise_above_the_tangency(tmp_path_factory):
    cfg, table = build(["ext_basins"], tmp_path_factory)["ext_basins"]
    tg = table[(table.panel == "tangency") & (table.series == "M0")].y.iloc[0]
    below, above = cfg["cases"]
    assert below["M0"] < tg < above["M0"]                     # caption: below and above
    m = {c: table[(table.panel == c) & (table.series == "measure")].y.to_numpy() for c in "ab"}
    assert m["a"][0] > 0.85 and m["b"][0] < 0.7              # alpha_u drops far below 1
    assert m["b"][1] > m["a"][1]                              # S_b grows
    assert max(m["a"][2], m["b"][2]) < np.log(2)              # caption: ln 2 inconclusive


@pytest.mark.rebuild
def test_ext_lyapunov_map_chaos_lies_above_the_homoclinic_melnikov_curve(tmp_path_factory):
    cfg, table = build(["ext_lyapunov_map"], tmp_path_factory)["ext_lyapunov_map"]
    lam = table[table.series == "lambda1"]
    mel = table[table.series == "melnikov:homoclinic"]
    chaotic = lam[lam.z > cfg["chaos_level"]]
    assert len(chaotic) > 10
    assert np.all(chaotic.y > np.interp(chaotic.x, mel.x, mel.y))   # caption: only above
    below = lam[lam.y < 0.9 * np.interp(lam.x, mel.x, mel.y)]
    assert len(below) > 50 and np.all(below.z < 0)
