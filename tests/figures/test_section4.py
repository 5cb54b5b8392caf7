"""Figs. 3, 6-11 and ext_region_map: each is built from the committed config into a scratch
folder, and the numbers in its table are checked against oracles typed here from the geometry
(D = squared spring length, M = dPEN/dtheta and K = dM/dtheta by hand)."""
import numpy as np
import pytest
from scipy.optimize import brentq

from oracles import CSV_REL, K, M, build, rounding_bound, rows

FIGS = ["fig03", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "ext_region_map"]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    return build(FIGS, tmp_path_factory)


@pytest.mark.slow
def test_fig03_pen1_pen2(built):
    cfg, t = built["fig03"]
    for letter, beta in zip("cd", cfg["curve_betas"]):
        r1 = rows(t, letter, "PEN1")
        assert np.allclose(r1.y, 0.5 * (1 - np.abs(r1.x - beta)) ** 2, atol=1e-13)
        r2 = rows(t, letter, "PEN2")
        assert np.allclose(r2.y, 0.5 * (1 - (r2.x + beta)) ** 2 + 2 * cfg["gamma"], atol=1e-13)


@pytest.mark.slow
def test_fig06_pitchforks_and_branches(built):
    cfg, t = built["fig06"]
    beta = cfg["beta_diagram"]
    for panel in cfg["panels"]:
        letter, ga = panel["letters"][1], panel["gamma"]
        pf = rows(t, letter, "pitchfork:")
        assert len(pf) >= 1
        for _, r in pf.iterrows():       # (theta, alpha) stored: rounding_bound widens
            tol = lambda f: rounding_bound(f, r.y, r.x, beta, ga, stored=(0, 1))
            assert abs(K(r.y, r.x, beta, ga)) < 1e-10 + tol(K)
            assert abs(M(r.y, r.x, beta, ga)) < 1e-12 + tol(M)
            assert "supercritical" in r.series
        th3 = rows(t, letter, "theta3:center").dropna(subset=["y"])
        assert len(th3) > 10
        assert np.all(np.abs(M(th3.y, th3.x, beta, ga))
                      < 1e-12 + rounding_bound(M, th3.y, th3.x, beta, ga, stored=(0, 1)))
        assert np.all(K(th3.y, th3.x, beta, ga) > 0)


@pytest.mark.slow
def test_fig07_stiffness_curves(built):
    cfg, t = built["fig07"]
    for panel in cfg["panels"]:
        letter, ga = panel["letters"][1], panel["gamma"]
        for a in cfg["alpha_curves"]:
            r = t[(t.panel == letter) & (t.series == f"alpha={a:g}")]
            k = K(r.x, a, cfg["beta"], ga)
            tol = 1e-12 + CSV_REL * np.abs(k) + rounding_bound(K, r.x, a, cfg["beta"], ga,
                                                                stored=(0,))
            assert np.all(np.abs(r.y - k) <= tol)


@pytest.mark.slow
def test_fig08_every_stored_point_has_zero_stiffness(built):
    """The B0 curves of both panels: |K| <= 1e-12 at every stored point (float oracle at the
    stored floats; test_bifurcation checks the library's curves at 40 digits)."""
    cfg, t = built["fig08"]
    b = t[t.series.str.contains("branch")]
    ga = np.where(b.panel == "a", b.z, b.series.str.extract(r"gamma=([-\d.e]+):", expand=False)
                  .astype(float))
    args = (b.x.to_numpy(), b.y.to_numpy(), cfg["beta"], ga)
    k = K(*args)
    assert len(b) > 5000
    assert np.all(np.abs(k) <= 1e-12 + rounding_bound(K, *args, stored=(0, 1, 3)))


@pytest.mark.slow
def test_fig09_stiffness_at_the_equilibria(built):
    cfg, t = built["fig09"]
    ga = cfg["gamma"]
    for beta in cfg["beta_curves"]:
        r = t[(t.panel == "b") & (t.series == f"K2:beta={beta:g}")]
        assert np.allclose(r.y, K(np.pi, r.x, beta, ga), atol=1e-12)
        r = t[(t.panel == "d") & (t.series == f"K3:beta={beta:g}")].dropna(subset=["y"]).iloc[::25]
        for a, k3 in zip(r.x, r.y):
            th3 = brentq(lambda x: M(x, a, beta, ga), 1e-9, np.pi - 1e-9, xtol=1e-15)
            assert k3 == pytest.approx(K(th3, a, beta, ga), rel=1e-8, abs=1e-10)


@pytest.mark.slow
def test_fig10_sets_and_regions(built):
    cfg, t = built["fig10"]
    for letter, ga in zip("cd", cfg["plane_gammas"]):
        for name, th in (("B1:", 0.0), ("B2:", np.pi)):
            r = rows(t, letter, name)
            assert np.all(np.abs(K(th, r.x, r.y, ga))
                          <= 1e-12 + rounding_bound(K, th, r.x, r.y, ga, stored=(1, 2)))
        # away from the sets (where floats cannot tell): in IV theta_3 exists (M changes sign
        # on (0, pi)); in I theta = pi is a center (test_regions counts all of them)
        # the run rows (x = first alpha, y = beta, z = last alpha) expanded to grid cells
        alpha = np.linspace(cfg["alpha_plane"]["min"], cfg["alpha_plane"]["max"],
                            cfg["alpha_plane"]["n"])
        cells = {}
        for _, r in t[(t.panel == letter) & t.series.str.startswith("region:")].iterrows():
            a = alpha[(alpha >= r.x * (1 - 2 * CSV_REL)) & (alpha <= r.z * (1 + 2 * CSV_REL))]
            cells.setdefault(r.series, []).append(np.c_[a, np.full(len(a), r.y)])
        assert sum(len(c) for v in cells.values() for c in v) == alpha.size * cfg["beta_plane"]["n"]
        far = lambda c: c[(np.abs(K(0.0, c[:, 0], c[:, 1], ga)) > 1e-6)
                          & (np.abs(K(np.pi, c[:, 0], c[:, 1], ga)) > 1e-6)]
        iv = far(np.concatenate(cells["region:IV"])[::7])
        assert len(iv) > 100
        assert np.all(M(1e-7, iv[:, 0], iv[:, 1], ga) < 0)
        assert np.all(M(np.pi - 1e-7, iv[:, 0], iv[:, 1], ga) > 0)
        one = far(np.concatenate(cells["region:I"]))
        assert len(one) > 10 and np.all(K(np.pi, one[:, 0], one[:, 1], ga) > 0)


@pytest.mark.slow
def test_fig11_points_carry_kappa(built):
    cfg, t = built["fig11"]
    for j, s in enumerate(cfg["sets"]):
        pts = t[(t.panel == "a") & t.series.str.match(rf"set{j}:theta\d:")]
        assert len(pts) >= 2
        for _, r in pts.iterrows():
            label = r.series.split(":")[1]
            if label in ("theta1", "theta2"):
                th = 0.0 if label == "theta1" else np.pi
                assert r.x == 0.0
                assert r.y * s["kappa"] == pytest.approx(K(th, s["alpha"], s["beta"], s["gamma"]))
            else:
                # q = K/kappa > 0 and p = -2 xi (alpha beta sin)^2 / (D kappa) at theta_3
                assert r.y > 0 and r.x <= 0 and (r.x == 0) == (s["xi"] == 0)
