"""The first homoclinic/heteroclinic tangency of the full model (10) from the manifolds of the
saddle orbit: tangency / (xi R) -> 1 as xi -> 0 with R the first-order Melnikov threshold of
the library, itself checked against an independent Melnikov quadrature (melnikov_oracle: the
free separatrix integrated from its symmetric point), at Omega0 = 1 and at the small Omega0
(0.4 - 0.7) that need multiple shooting of the saddle orbit; the saddle orbit against single
shooting (forced.shooting) and its small multiplier against Liouville's formula; the located
M0 against a brute-force scan of the separation; a manifold folded in phase measured along its
trace, one folded back before every section refused with a reason; the tangency the same on
every section; bad input; and
the ext_tangency figure's table against its caption."""
import numpy as np
import pytest
from scipy.integrate import simpson

import dipteran as D
from chaos.melnikov_oracle import melnikov_ratio
from dipteran.chaos.manifolds import (ManifoldFold, SaddleLost, _branch, geometry, saddle_orbit,
                                      separation)
from dipteran.core.numeric import evaluate
from dipteran.forced.shooting import periodic_orbit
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


@pytest.mark.parametrize("orbit", ["homoclinic", "heteroclinic"])
def test_multiple_shooting_saddle_orbit_matches_single_shooting_at_omega_1(orbit):
    # oracle: forced.shooting.periodic_orbit, Newton on the whole-period map (works at Omega0 = 1)
    p = PROTO.replace(xi=0.05, M0=0.05, Omega=1.0)
    orb = saddle_orbit(p, geometry(p, orbit))
    assert len(orb.nodes) > 1
    single = periodic_orbit(p, orb.y0 + [1e-6, -1e-6])
    assert np.allclose(single.y0, orb.y0, atol=1e-8)
    mu = np.sort(np.abs(single.multipliers))
    assert abs(orb.mu_u / mu[1] - 1) < 1e-7 and abs(orb.mu_s / mu[0] - 1) < 1e-5


@pytest.mark.parametrize("orbit", ["homoclinic", "heteroclinic"])
def test_small_multiplier_at_omega_0_4_obeys_liouville(orbit):
    # oracle: det(monodromy) = mu_u mu_s = exp(-int_0^T C(theta*)/kappa dT) (Liouville; C the
    # model's damping coefficient along the orbit).  At Omega0 = 0.4, mu_u ~ 1e8: the product of
    # the segment Jacobians would give mu_s ~ 1e-8 only to an absolute round-off ~ 1e-8
    p = PROTO.replace(xi=0.1, M0=0.09, Omega=0.4)
    orb = saddle_orbit(p, geometry(p, orbit))
    assert orb.mu_u > 1e6
    T, n = orb.period, len(orb.nodes)
    damping = 0.0
    for k in range(n):
        t = np.linspace(orb.times[k], orb.times[k] + T / n, 401)
        tr = D.simulate(p, orb.nodes[k], t[-1], t_eval=t, t0=t[0], rtol=1e-12, atol=1e-13)
        damping += simpson(evaluate("damping_coefficient", tr.theta, p) / p.kappa, x=t)
    assert damping > 1e-3                               # the test sees the damping
    assert abs(np.log(orb.mu_u) + np.log(orb.mu_s) + damping) < 1e-6 * np.log(orb.mu_u)


SMALL_OMEGA = (0.4, 0.5, 0.6, 0.7)


@pytest.mark.parametrize("orbit", ["homoclinic", "heteroclinic"])
def test_tangency_over_melnikov_tends_to_one_at_small_omega(orbit):
    # oracle: D.melnikov_threshold, the first-order Melnikov threshold (an independent route)
    for Om in SMALL_OMEGA:
        R = D.melnikov_threshold(PROTO, Om, orbit)
        dev, err = [], []
        for xi in (0.02, 0.01, 0.005):
            tg = D.tangency(PROTO.replace(xi=xi), Om, orbit)
            dev.append(abs(tg.M0 / (xi * R) - 1))
            err.append(tg.error / tg.M0)
        assert max(err) < 1e-5, (Om, err)
        assert dev[2] < 1e-4 and dev[2] < dev[0], (Om, dev)
        if orbit == "homoclinic":                      # heteroclinic: already at the error bar
            assert dev[0] > dev[1] > dev[2] and dev[2] < dev[0] / 4, (Om, dev)


@pytest.mark.parametrize("orbit, xi, Om", [("homoclinic", 0.05, 0.5), ("heteroclinic", 0.05, 0.4),
                                           ("heteroclinic", 0.05, 1.6), ("heteroclinic", 0.1, 1.2),
                                           ("heteroclinic", 0.05, 2.0)])
def test_tangency_is_the_first_sign_change_of_a_brute_force_scan(orbit, xi, Om):
    # oracle: the separation g(M0) = max d on a grid from 0.1 to 1.05 x the located M0 (each
    # orbit continued afresh from the linear response): negative below, positive above; at
    # (heteroclinic, 1.6) the tangency lies 21 % below Melnikov's first-order value; at
    # (heteroclinic, 0.1, 1.2) W^u folds in phase below the tangency; at (heteroclinic, 2.0)
    # the first-order forcing integral nearly vanishes and the tangency is 0.07 x xi R
    p = PROTO.replace(xi=xi)
    tg = D.tangency(p, Om, orbit)
    grid = np.concatenate([np.linspace(0.1, 0.95, 8), [0.999, 1.001, 1.02, 1.05]])
    g = [separation(p.replace(M0=f * tg.M0, Omega=Om), orbit).max_d for f in grid]
    assert all(v < 0 for v in g[:9]) and all(v > 0 for v in g[9:]), g
    assert np.all(np.diff(g) > 0), g                    # one crossing: no earlier tangency


def test_tangency_refuses_with_its_reason_where_a_manifold_folds_back_before_every_section():
    # at Omega0 = 1.7, xi = 0.1 the homoclinic W^u folds back before theta = theta_3 (a start
    # point's first crossing jumps: its trajectory grazes the section) from M0 ~ 0.51, before
    # the manifolds touch; the section 0.6 theta_3 nearer the saddle still serves.  At
    # Omega0 = 1.8 both fail: an error, never a value
    p = PROTO.replace(xi=0.1)
    assert separation(p.replace(M0=0.5, Omega=1.7), "homoclinic").max_d < 0
    with pytest.raises(ManifoldFold, match="jumps"):
        separation(p.replace(M0=0.55, Omega=1.7), "homoclinic")
    tg = D.tangency(p, 1.7, "homoclinic")
    assert tg.section == 0.6 and abs(tg.M0 / (0.1 * D.melnikov_threshold(p, 1.7)) - 1) < 0.05
    with pytest.raises(ManifoldFold, match="every section"):
        D.tangency(p, 1.8, "homoclinic")
    for orbit in ("homoclinic", "heteroclinic"):     # at Omega0 = 2 and the Melnikov amplitude
        q = p.replace(Omega=2.0, M0=0.1 * D.melnikov_threshold(p, 2.0, orbit))
        with pytest.raises(SaddleLost, match="not a saddle"):
            saddle_orbit(q, geometry(q, orbit))


@pytest.mark.parametrize("orbit, Om, others", [("homoclinic", 1.6, (0.6,)),
                                               ("heteroclinic", 1.2, (0.7, 0.35))])
def test_the_tangency_does_not_depend_on_the_section(orbit, Om, others):
    # oracle: the separation measured on other sections (nearer the departing saddle) changes
    # sign at the M0 located on the first, to 1e-5
    p = PROTO.replace(xi=0.1)
    tg = D.tangency(p, Om, orbit)
    assert tg.section == 1.0
    for section in others:
        g = [separation(p.replace(M0=f * tg.M0, Omega=Om), orbit, section=section).max_d
             for f in (1 - 1e-5, 1 + 1e-5)]
        assert g[0] < 0 < g[1], (section, g)


def test_a_manifold_folded_in_phase_is_measured_along_its_trace_and_melnikov_still_holds():
    # at Omega0 = 1.2 the heteroclinic W^u folds in phase (its crossing time falls somewhere)
    # from M0 ~ 0.62, below the tangency at xi = 0.1 (before the fold was refused: a spline
    # through the folded points had returned a jump at 0.629).  oracle: D.melnikov_threshold:
    # the deviation of tangency/(xi R) from 1 falls smoothly with xi, the folded point included
    p = PROTO.replace(xi=0.1, M0=0.7, Omega=1.2)
    geo = geometry(p, "heteroclinic")
    orb = saddle_orbit(p, geo)
    assert not _branch(orb, geo, False, 1e-7, 64).graph and _branch(orb, geo, True, 1e-7, 64).graph
    R = D.melnikov_threshold(PROTO, 1.2, "heteroclinic")
    dev = {xi: 1 - D.tangency(PROTO.replace(xi=xi), 1.2, "heteroclinic").M0 / (xi * R)
           for xi in (0.1, 0.05, 0.025)}
    assert 0 < dev[0.025] < dev[0.05] < dev[0.1] < 0.05, dev
    # between linear and quadratic in xi (quadratic as xi -> 0, as at Omega0 = 1 in panel (c)
    # of ext_tangency); the jump at 0.629 would have been 14x dev[0.05]
    assert 1.5 < dev[0.1] / dev[0.05] < 4 and 2 < dev[0.05] / dev[0.025] < 4.5, dev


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
        tg = table[(table.panel == "d") & (table.series == f"tangency:{orbit}")].sort_values("x")
        mel = table[(table.panel == "d") & (table.series == f"melnikov:{orbit}")]
        off = tg.y.to_numpy() / np.interp(tg.x, mel.x, mel.y) - 1
        near = (tg.x <= 1.6).to_numpy() if orbit == "homoclinic" else (tg.x <= 1.2).to_numpy()
        assert near.sum() >= 5 and np.all(np.abs(off[near]) < 0.03)   # caption: on the curves
        assert np.all(np.diff(off[(tg.x >= 1).to_numpy()]) * (1 if orbit == "homoclinic" else -1)
                      > 0)                    # caption: then above (below), ever more so
    # caption: the heteroclinic deviation falls roughly as xi^2, the homoclinic one is within its
    # error bar from xi = 0.02 down
    r = table[(table.panel == "c") & (table.series == "ratio:heteroclinic")]
    slope = np.polyfit(np.log(r.x), np.log(np.abs(r.y - 1)), 1)[0]
    assert 1.5 < slope < 2.5, slope
    r = table[(table.panel == "c") & (table.series == "ratio:homoclinic") & (table.x <= 0.02)]
    assert len(r) >= 2 and np.all(np.abs(r.y - 1) < r.z)
    # caption: the homoclinic deviation is far smaller than the heteroclinic one
    for xi in cfg["xi"]["homoclinic"]:
        h = table[(table.panel == "c") & (table.series == "ratio:homoclinic") & (table.x == xi)].y
        e = table[(table.panel == "c") & (table.series == "ratio:heteroclinic") & (table.x == xi)].y
        if len(e):
            assert abs(h.iloc[0] - 1) < abs(e.iloc[0] - 1)
