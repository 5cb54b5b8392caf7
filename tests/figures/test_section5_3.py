"""Figs. 17, 19, 21 and ext_melnikov_exact: the plotted thresholds against hand-typed oracles.

Corrected thresholds are typed here as derived by hand (energy balance along the separatrix,
Fourier transforms of sech and sech^2), printed ones from the paper's text; the exact
full-model threshold is checked against an independent route: the Melnikov integrals
accumulated along a scipy DOP853 integration of the separatrix from its symmetric point
towards the saddle, with the moment and damping typed by hand (tests/oracles.py)."""
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from oracles import CSV_REL, PEN, Dsq, K, M, build, rounding_bound, rows, theta3

FIGS = ["fig17", "fig19", "fig21", "ext_melnikov_exact"]


#: where the DOP853 oracle stops short of the saddle: |theta - theta_s| = SADDLE_GAP
SADDLE_GAP = 1e-6


def melnikov_ratio(cfg_or_point, W, orbit, kappa=None):
    """R = J_c/|F| by DOP853 along the separatrix (`melnikov_integrals`)."""
    J, F_half = melnikov_integrals(cfg_or_point, W, orbit, kappa)
    return J / abs(F_half)


def melnikov_integrals(cfg_or_point, W, orbit, kappa=None):
    """(J_c, F/2) by DOP853 along the separatrix, from its symmetric point (T = 0) until
    |theta - theta_s| = SADDLE_GAP (closer, the integration error drives it off the stable
    manifold; the rest of the orbit adds at most SADDLE_GAP to F/2 = int |omega| trig dT)."""
    al, be, ga = cfg_or_point["alpha"], cfg_or_point["beta"], cfg_or_point["gamma"]
    ka = kappa if kappa is not None else cfg_or_point["kappa"]
    if orbit == "homoclinic":
        saddle, trig = 0.0, math.sin
        th0 = brentq(lambda th: PEN(th, al, be, ga) - PEN(0.0, al, be, ga), theta3(al, be, ga),
                     math.pi, xtol=1e-15)
        y0 = [th0, 0.0, 0.0, 0.0]
    else:
        saddle, trig = math.pi, math.cos
        y0 = [0.0, math.sqrt(2 * (PEN(math.pi, al, be, ga) - PEN(0.0, al, be, ga)) / ka), 0, 0]

    def rhs(T, y):
        th, om = y[0], y[1]
        c = 2 * (al * be * math.sin(th)) ** 2 / Dsq(th, al, be)
        return [om, -M(th, al, be, ga) / ka, c * om**2, abs(om) * trig(W * T)]

    near = lambda T, y: abs(y[0] - saddle) - SADDLE_GAP
    near.terminal = True
    sol = solve_ivp(rhs, (0, 400), y0, method="DOP853", rtol=1e-12, atol=1e-14, events=near)
    return sol.y[2, -1], sol.y[3, -1]


def _near(r, x0):
    """(x, y) of the row whose x is closest to x0."""
    i = int(np.argmin(np.abs(r.x.to_numpy() - x0)))
    return float(r.x.iloc[i]), float(r.y.iloc[i])


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    return build(FIGS, tmp_path_factory)


def _corrected(name, cfg, W):
    al, be, ga, ka = cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"]
    if name == "fig17":
        t3 = theta3(al, be, ga)
        return 4 * math.sqrt(2) * t3**3 * np.cosh(np.pi * W * math.sqrt(ka) / (2 * t3)) / (
            3 * np.pi * ka * W)
    K0 = K(0.0, al, be, ga)
    if name == "fig19":
        return 8 / np.pi * math.sqrt(K0 / ka) * np.cosh(np.pi * W * math.sqrt(ka / K0) / 2)
    Ks = -K0 / np.pi**2
    nu = np.pi * math.sqrt(-Ks / (2 * ka))
    return 4 * np.pi**2 * (-Ks) * np.sinh(np.pi * W / (2 * nu)) / (3 * ka * W)


def _printed(name, cfg, W):
    if name == "fig17":            # (54), theta_1 read as theta_3
        t = theta3(cfg["alpha"], cfg["beta"], cfg["gamma"])
        return 4 * t**3 / (3 * math.sqrt(2) * np.pi * W) * np.cosh(np.pi * W / (2 * t))
    if name == "fig19":            # (59), theta_3 read as pi
        return 2 * np.pi / (3 * np.pi) / np.tanh(np.pi * W / 2)
    return 2 * np.pi / (3 * np.pi) / np.sinh(np.pi * W / 2)      # (64), theta_1 = pi


@pytest.mark.parametrize("name", FIGS[:3])
def test_threshold_ratio_curves_match_hand_derived_and_printed_oracles(built, name):
    cfg, t = built[name]
    for series, oracle in (("corrected", _corrected), ("printed", _printed)):
        r = rows(t, "R", series)
        assert len(r) == cfg["Omega"]["n"]
        assert np.allclose(r.y, oracle(name, cfg, r.x.to_numpy()), rtol=2e-9, atol=0)


@pytest.mark.parametrize("name", FIGS[:3])
def test_panels_are_the_ratio_scaled(built, name):
    cfg, t = built[name]
    for series in ("corrected", "printed", "exact"):
        R = rows(t, "R", series).set_index("x").y
        for xi in cfg["xi_curves"]:
            b = rows(t, "b", f"{series}:{xi:g}")
            assert np.allclose(b.y.to_numpy(), xi * R.loc[b.x].to_numpy(), rtol=2e-9)
        for m0 in cfg["M0_curves"]:
            d = rows(t, "d", f"{series}:{m0:g}")
            assert np.allclose(d.y.to_numpy() * R.loc[d.x].to_numpy(), m0, rtol=2e-9)
        for W in cfg["Omega_curves"]:          # (c): M0 = xi_0 R(Omega_0), a line through 0
            c = rows(t, "c", f"{series}:{W:g}")
            slope = c.y.iloc[-1] / c.x.iloc[-1]
            assert np.allclose(c.y, slope * c.x, rtol=2e-9, atol=1e-12)
            if series != "exact":
                oracle = {"corrected": _corrected, "printed": _printed}[series]
                assert math.isclose(slope, float(oracle(name, cfg, np.array(W))), rel_tol=2e-9)


@pytest.mark.parametrize("name,orbit", [("fig17", "homoclinic"), ("fig19", "heteroclinic")])
def test_exact_threshold_against_dop853_along_the_separatrix_oracle(built, name, orbit):
    cfg, t = built[name]
    r = rows(t, "R", "exact")
    x, y = _near(r, 0.5)
    assert math.isclose(y, melnikov_ratio(cfg, x, orbit), rel_tol=1e-5)


def test_ext_forcing_integral_changes_sign_near_omega_2_at_the_prototype(built):
    # the caption of fig17 and ext_melnikov_exact: F of the homoclinic loop at (1, 1.5, 0)
    # crosses zero near Omega_0 = 2, where the exact first-order threshold is infinite
    _, t = built["ext_melnikov_exact"]
    F = rows(t, "c", "F:homoclinic:alpha=1,beta=1.5,gamma=0")
    s = np.sign(F.y.to_numpy())
    crossings = F.x.to_numpy()[1:][s[1:] != s[:-1]]
    assert len(crossings) and 1.8 < crossings[0] < 2.2


def test_ext_exact_points_against_dop853_along_the_separatrix_oracle(built):
    cfg, t = built["ext_melnikov_exact"]
    for pt in cfg["points"][:1] + cfg["points"][3:4]:
        name = f"{pt['orbit']}:alpha={pt['alpha']:g},beta={pt['beta']:g},gamma={pt['gamma']:g}"
        r = rows(t, "ab"[pt["orbit"] == "heteroclinic"], f"exact:{name}")
        x, y = _near(r, 0.5)
        assert math.isclose(y, melnikov_ratio(pt, x, pt["orbit"], cfg["kappa"]), rel_tol=1e-5)


@pytest.mark.parametrize("name", FIGS[:3])
def test_caption_parameters_are_the_config_block(built, name):
    import re
    cfg, _ = built[name]
    text = (Path(__file__).resolve().parents[2] / "workflow" / "report" / f"{name}.rst").read_text()
    m = re.search(r"\(α, β, γ, κ\) = \(([^)]*)\)", text)
    assert m, f"{name}.rst names no parameter point"
    got = [float(v) for v in m.group(1).split(",")]
    assert got == [cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"]]


def _columns(t, panel, series):
    """The stored vertices of one surface or line family, grouped by Omega_0 (x of panel a)."""
    return rows(t, panel, series).groupby("x", sort=True)


@pytest.mark.parametrize("name", FIGS[:3])
def test_surface_stays_under_the_axis_top_with_its_edge_on_it_hand_derived_oracle(built, name):
    # panel (a): every vertex is xi_0 R(Omega_0) with R the hand-typed threshold; none above
    # M0_max; each Omega_0 column runs evenly from xi_min up to min(xi_max, M0_max/R), so its
    # last vertex is on M0 = M0_max or on xi_0 = xi_max (a clipped rectangle fails both ways)
    cfg, t = built[name]
    top, lo, hi, n = cfg["M0_max"], cfg["xi"]["min"], cfg["xi"]["max"], cfg["xi"]["n"]
    for series, oracle in (("corrected", _corrected), ("printed", _printed)):
        a = rows(t, "a", series)
        assert len(a) == n * cfg["Omega"]["n"] and np.isfinite(a[["x", "y", "z"]]).all().all()
        assert (a.z <= top * (1 + CSV_REL)).all() and (a.z >= 0).all()
        x, y, z = (a[k].to_numpy() for k in ("x", "y", "z"))
        R = lambda W: oracle(name, cfg, W)
        tol = rounding_bound(lambda W, xi: xi * R(W), x, y, stored=[0, 1]) + np.abs(z) * CSV_REL
        assert np.all(np.abs(z - y * R(x)) <= tol)
        for W, col in _columns(t, "a", series):
            xi = col.y.to_numpy()
            edge = min(hi, top / float(R(np.array(W))))
            assert math.isclose(xi[0], lo, abs_tol=1e-12)
            assert math.isclose(xi[-1], edge, rel_tol=1e-8), (series, W)
            assert np.allclose(np.diff(xi), (edge - lo) / (n - 1), rtol=1e-6, atol=1e-12)
            on_top = math.isclose(col.z.iloc[-1], top, rel_tol=1e-9)
            assert on_top or math.isclose(xi[-1], hi, rel_tol=1e-9), (series, W)


@pytest.mark.parametrize("name,orbit", [("fig17", "homoclinic"), ("fig19", "heteroclinic"),
                                        ("fig21", "heteroclinic")])
def test_panel_c_lines_end_at_the_axis_top_dop853_oracle(built, name, orbit):
    # panel (c): M0 = xi_0 R up to min(xi_max, M0_max/R); the exact slope against the DOP853
    # integration of the separatrix (independent of dipteran.chaos.melnikov_exact)
    cfg, t = built[name]
    top, hi = cfg["M0_max"], cfg["xi"]["max"]
    for W in cfg["Omega_curves"]:
        for series in ("corrected", "printed", "exact"):
            c = rows(t, "c", f"{series}:{W:g}")
            assert (c.y <= top * (1 + CSV_REL)).all()
            end_x, end_y = float(c.x.iloc[-1]), float(c.y.iloc[-1])
            assert math.isclose(end_y, top, rel_tol=1e-9) or math.isclose(end_x, hi, rel_tol=1e-9)
        J, F_half = melnikov_integrals(cfg, W, orbit)
        # the oracle's F/2 is short by at most SADDLE_GAP: amplified near a zero of F
        assert math.isclose(end_y / end_x, J / abs(F_half),
                            rel_tol=1e-6 + 2 * SADDLE_GAP / abs(F_half)), W


# -- layout.threshold_surface: the strip under the top of the M0 axis -------------------------
def test_xi_top_limits_by_hand():
    from dipteran.figures.layout.threshold_surface import xi_top
    got = xi_top([0.0, 1.0, 8.0, np.inf, -1.0, np.nan], xi_max=0.5, M0_max=2.0)
    assert np.array_equal(got, [0.5, 0.5, 0.25, 0.0, np.nan, np.nan], equal_nan=True)


def test_strip_across_the_exact_pole_is_xi_R_under_the_top_dop853_oracle():
    # the full model's homoclinic threshold at Fig. 17's point has a pole where F changes
    # sign near Omega_0 = 2.07: columns there shrink to xi_0 = 0, each vertex M0 = xi R with
    # R from the DOP853 integration, none above the top, the last on M0 = M0_max
    from dipteran.chaos.melnikov_exact import melnikov
    from dipteran.core.params import Params
    from dipteran.figures.layout.threshold_surface import strip
    pt = dict(alpha=1.0, beta=1.5, gamma=0.0, kappa=1.0)
    p = Params(**pt)
    pole = brentq(lambda W: float(melnikov(p, W).F[0]), 1.9, 2.3, xtol=1e-14)
    Om = np.array([1.0, 1.9, 2.0, pole, 2.1, 2.3])
    R = melnikov(p, Om).ratio
    R[3] = np.inf                              # the limit at the zero of F, explicitly
    top, n = 2.0, 7
    W, X, Z = strip(Om, R, 0.0, 0.5, n, top)
    assert W.shape == X.shape == Z.shape == (n, len(Om)) and np.isfinite(Z).all()
    assert (Z <= top * (1 + 1e-15)).all() and (Z >= 0).all()
    assert np.array_equal(X[:, 3], np.zeros(n)) and np.allclose(Z[:, 3], np.linspace(0, top, n))
    for j in (0, 1, 2, 4, 5):
        J, F_half = melnikov_integrals(pt, Om[j], "homoclinic")
        rel = 1e-6 + 2 * SADDLE_GAP / abs(F_half)
        assert np.allclose(Z[:, j], X[:, j] * J / abs(F_half), rtol=rel, atol=0)
        assert math.isclose(Z[-1, j], top, rel_tol=1e-12) or X[-1, j] == 0.5
    assert X[-1, 2] < X[-1, 1] and X[-1, 4] < X[-1, 5]     # the edge falls into the pole


@pytest.mark.parametrize("kw,word", [(dict(xi_min=0.6), "xi range"), (dict(M0_max=0.0), "M0_max"),
                                     (dict(n=1), "n = 1"), (dict(R=[1.0]), "shapes")])
def test_strip_rejects_bad_input_naming_it(kw, word):
    from dipteran.figures.layout.threshold_surface import strip
    args = dict(Omega=[1.0, 2.0], R=[1.0, 2.0], xi_min=0.0, xi_max=0.5, n=5, M0_max=2.0) | kw
    with pytest.raises(ValueError, match=word):
        strip(**args)


def test_strip_leaves_out_columns_without_a_threshold_on_the_axis():
    # R < 0, R NaN, or xi_min R > M0_max: no part of the column lies in 0 <= M0 <= M0_max
    from dipteran.figures.layout.threshold_surface import strip
    _, X, Z = strip([1.0, 2.0, 3.0, 4.0], [-1.0, np.nan, 30.0, 2.0], 0.1, 0.5, 3, 2.0)
    assert np.isnan(Z[:, :3]).all() and np.isnan(X[:, :3]).all()
    assert np.allclose(X[:, 3], [0.1, 0.3, 0.5]) and np.allclose(Z[:, 3], [0.2, 0.6, 1.0])


def test_shown_runs_curves_to_the_axis_edge_and_never_across_a_pole():
    """Random curves with poles: every point inside [0, top] is drawn, every drawn point
    outside has a neighbour inside, and no drawn segment joins a point above the top to one
    below the bottom (a line across a pole)."""
    from dipteran.figures.fig17 import shown
    rng = np.random.default_rng(3)
    for _ in range(200):
        y = rng.standard_cauchy(40)
        top = 2.0
        s = shown(y, top)
        inside = (y >= 0) & (y <= top)
        assert np.array_equal(s[inside], y[inside])
        out = np.flatnonzero(np.isfinite(s) & ~inside)
        assert all(inside[max(i - 1, 0):i + 2].any() for i in out)
        side = np.where(inside, 0, np.where(y > top, 1, -1))
        for i in np.flatnonzero(~inside):         # an edge point is drawn unless by a pole
            nb = side[max(i - 1, 0):i + 2]
            if (nb == 0).any() and not (nb == -side[i]).any():
                assert np.isfinite(s[i]), (i, y[max(i - 1, 0):i + 2])
        drawn = np.isfinite(s[:-1]) & np.isfinite(s[1:])
        across = ((s[:-1] > top) & (s[1:] < 0)) | ((s[:-1] < 0) & (s[1:] > top))
        assert not (drawn & across).any()
