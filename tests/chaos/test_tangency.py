"""The first homoclinic/heteroclinic tangency of the full model (10) from the manifolds of the
saddle orbit: tangency / (xi R) -> 1 as xi -> 0 with R the first-order Melnikov threshold of
the library, itself checked against an independent Melnikov quadrature (melnikov_oracle: the
free separatrix integrated from its symmetric point); the separation changes sign at the
located M0; bad input; and the ext_tangency figure's table against its caption."""
import numpy as np
import pytest

import dipteran as D
from chaos.melnikov_oracle import melnikov_ratio
from dipteran.chaos.manifolds import separation
from dipteran.chaos.melnikov_exact import melnikov_threshold
from oracles import build

PROTO = D.Params(1.0, 1.5, 0.0, 1.0)
XIS = {"homoclinic": (0.1, 0.05, 0.02), "heteroclinic": (0.05, 0.02, 0.01)}


@pytest.mark.parametrize("orbit", ["homoclinic", "heteroclinic"])
def test_library_melnikov_ratio_matches_an_independent_separatrix_quadrature(orbit):
    assert abs(melnikov_threshold(PROTO, 1.0, orbit) / melnikov_ratio(PROTO, 1.0, orbit) - 1) < 2e-6


@pytest.mark.parametrize("orbit", ["homoclinic", "heteroclinic"])
def test_tangency_over_melnikov_prediction_tends_to_one_as_xi_vanishes(orbit):
    R = melnikov_threshold(PROTO, 1.0, orbit)
    dev = []
    for xi in XIS[orbit]:
        tg = D.tangency(PROTO.replace(xi=xi), 1.0, orbit)
        assert tg.error < 1e-4 * tg.M0
        dev.append(abs(tg.M0 / (xi * R) - 1))
    assert dev[0] > dev[1] > dev[2], dev                 # the trend, xi decreasing
    assert dev[2] < dev[0] / 3 and dev[2] < 1e-3, dev


def test_manifolds_separate_below_and_intersect_above_the_tangency():
    p = PROTO.replace(xi=0.05)
    tg = D.tangency(p, 1.0, "homoclinic")
    below = separation(p.replace(M0=0.95 * tg.M0, Omega=1.0), "homoclinic")
    above = separation(p.replace(M0=1.05 * tg.M0, Omega=1.0), "homoclinic")
    assert below.max_d < 0 < above.max_d
    assert above.d.min() < 0                              # a transverse crossing: d changes sign


def test_tangency_refuses_orbits_that_do_not_exist_and_bad_arguments():
    single_well = D.Params(2.5, 1.0, 0.0, 1.0, xi=0.05)   # region II: no saddle at theta = 0
    with pytest.raises(ValueError, match="homoclinic"):
        D.tangency(single_well, 1.0, "homoclinic")
    with pytest.raises(ValueError, match="orbit"):
        D.tangency(PROTO.replace(xi=0.05), 1.0, "tangle")
    with pytest.raises(ValueError, match="xi"):
        D.tangency(PROTO, 1.0)
    with pytest.raises(ValueError, match="Omega"):
        D.tangency(PROTO.replace(xi=0.05), -1.0)


@pytest.mark.rebuild
def test_ext_tangency_table_shows_the_ratio_trend_and_tangencies_on_the_melnikov_curves(tmp_path_factory):
    cfg, table = build(["ext_tangency"], tmp_path_factory)["ext_tangency"]
    for orbit in ("homoclinic", "heteroclinic"):
        r = table[(table.panel == "c") & (table.series == f"ratio:{orbit}")].sort_values("x")
        dev = np.abs(r.y.to_numpy() - 1)
        assert len(r) >= 3 and dev[0] < dev[-1] and dev[0] < 1e-4    # smallest xi first
        tg = table[(table.panel == "d") & (table.series == f"tangency:{orbit}")]
        mel = table[(table.panel == "d") & (table.series == f"melnikov:{orbit}")]
        pred = np.interp(tg.x, mel.x, mel.y)
        assert np.all(np.abs(tg.y / pred - 1) < 0.02)      # caption: the points sit on the curves
    # caption: the homoclinic deviation is far smaller than the heteroclinic one
    for xi in cfg["xi"]["homoclinic"]:
        h = table[(table.panel == "c") & (table.series == "ratio:homoclinic") & (table.x == xi)].y
        e = table[(table.panel == "c") & (table.series == "ratio:heteroclinic") & (table.x == xi)].y
        if len(e):
            assert abs(h.iloc[0] - 1) < abs(e.iloc[0] - 1)
