"""Figs. 5, 12-14, 16, 18, 20 and ext_elliptic_error: each is built from the committed config
into a scratch folder, and the numbers in its table are checked against oracles typed here:
the energy PEN = (sqrt(D) - 1)^2/2 + gamma (1 - cos theta) (D the squared spring length), its
stiffness by hand, the approximations' energies from their printed right-hand sides, and
periods by event-located integration (scipy)."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from oracles import CSV_REL, K, M, PEN, build, rounding_bound, rows, theta3
from dipteran.pipeline import config
from dipteran.figures.ext_elliptic_error import table

FIGS = ["fig05", "fig12", "fig13", "fig14", "fig16", "fig18", "fig20", "ext_elliptic_error"]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    return build(FIGS, tmp_path_factory)


def curve_energy(r, V, kappa):
    """(H at the stored points, the stored energy, the tolerance that CSV rounding allows)."""
    ok = np.isfinite(r.y)
    x, y, z = r.x[ok].to_numpy(), r.y[ok].to_numpy(), r.z[ok].to_numpy()
    H = lambda x, y: kappa * y**2 / 2 + V(x)
    return H(x, y), z, 1e-12 + CSV_REL * np.abs(z) + rounding_bound(H, x, y, stored=(0, 1))


@pytest.mark.slow
def test_fig05_orbits_are_level_sets_and_separatrices_pass_the_saddles(built):
    cfg, t = built["fig05"]
    be, ga, ka = cfg["beta"], cfg["gamma"], cfg["kappa"]
    for row, al in enumerate(cfg["alphas"]):
        letter = "bdfh"[row]
        V = lambda th: PEN(th, al, be, ga)
        for family in ("small", "middle", "separatrix", "large"):
            for _, r in rows(t, letter, family).groupby("series"):
                H, z, tol = curve_energy(r, V, ka)
                assert np.all(np.abs(H - z) <= tol)
        seps = sorted({float(x.split("=")[1]) for x in rows(t, letter, "separatrix").series})
        saddles = [th for th in (0.0, np.pi) if (al == be and th == 0.0) or K(th, al, be, ga) < 0]
        assert np.allclose(seps, sorted({round(V(th), 12) for th in saddles}), atol=1e-12,
                           rtol=CSV_REL)


@pytest.mark.slow
def test_fig12_full_model_conserves_the_oracle_energy(built):
    cfg, t = built["fig12"]
    al, be, ga, ka = cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"]
    for th0, w0 in cfg["initial"]:
        r = rows(t, "a", f"full:{th0:g},{w0:g}")
        energy = lambda th, w: ka * w**2 / 2 + PEN(th, al, be, ga)
        tol = 1e-10 + rounding_bound(energy, r.y, r.z, stored=(0, 1))
        assert np.all(np.abs(energy(r.y, r.z) - energy(th0, w0)) < tol)


@pytest.mark.slow
def test_fig13_frequency_is_sqrt_of_stiffness(built):
    cfg, t = built["fig13"]
    ga, ka = cfg["gamma"], cfg["kappa"]
    for letter, where in zip("abc", (lambda a, b: 0.0, lambda a, b: np.pi, theta3)):
        for beta in cfg["betas"]:
            r = t[(t.panel == letter) & (t.series == f"Omega_n:beta={beta:g}")]
            assert len(r) == len(parts_alpha(cfg))
            r = r.dropna(subset=["y"])
            # theta = pi is a center only for alpha + beta < 1 (gamma = 0)
            assert (len(r) == 0) if (letter == "b" and beta >= 1) else (len(r) > 5), (letter, beta)
            Omega = lambda a: np.sqrt(K(where(a, beta), a, beta, ga) / ka)
            for a, W in zip(r.x[::37], r.y[::37]):
                tol = 1e-9 * W + CSV_REL * W + rounding_bound(Omega, a, stored=(0,))
                assert abs(W - Omega(a)) <= tol


def parts_alpha(cfg):
    return np.linspace(cfg["alpha"]["min"], cfg["alpha"]["max"], cfg["alpha"]["n"])


def ode_frequency(al, be, ga, ka, th0, w0, rotation):
    rhs = lambda T, y: (y[1], -M(y[0], al, be, ga) / ka)
    ev = (lambda T, y: y[0] - (th0 + 2 * np.pi)) if rotation else (lambda T, y: y[1])
    sol = solve_ivp(rhs, (0, 500), (th0, w0), method="DOP853", rtol=1e-12, atol=1e-13, events=ev)
    times = [x for x in sol.t_events[0] if x > 1e-9]      # a start on omega = 0 is no crossing
    T = times[0] if rotation else times[1]
    return 2 * np.pi / T


@pytest.mark.slow
def test_fig14_backbones_against_integration(built):
    cfg, t = built["fig14"]
    ga, ka = cfg["gamma"], cfg["kappa"]
    for panel in cfg["panels"]:
        la = panel["letters"][0]
        for point in panel["points"]:
            al, be = point["alpha"], point["beta"]
            tag = f"alpha={al:g},beta={be:g}"
            inwell = rows(t, la, f"{tag}:in-well")
            center = 0.0 if K(0.0, al, be, ga) > 0 else (np.pi if K(np.pi, al, be, ga) > 0
                                                       else theta3(al, be, ga))
            assert inwell.x.iloc[0] == pytest.approx(math.sqrt(K(center, al, be, ga) / ka),
                                                     rel=1e-9 + CSV_REL)
            assert inwell.y.iloc[0] == 0.0
            # an orbit in the middle of the branch: start at its right turning point
            i = len(inwell) // 2
            A, H, W = inwell.y.iloc[i], inwell.z.iloc[i], inwell.x.iloc[i]
            hi = center
            while PEN(hi, al, be, ga) < H:        # scan to the right turning point
                hi += 1e-3
            hi = brentq(lambda x: PEN(x, al, be, ga) - H, hi - 1e-3, hi, xtol=1e-15)
            assert ode_frequency(al, be, ga, ka, hi, 0.0, False) == pytest.approx(W, rel=1e-8)
            rot = rows(t, la, f"{tag}:rotation")
            assert np.allclose(rot.y, np.pi, rtol=CSV_REL, atol=0)
            H, W = rot.z.iloc[-1], rot.x.iloc[-1]
            top = max(PEN(0.0, al, be, ga), PEN(np.pi, al, be, ga))
            th_top = 0.0 if PEN(0.0, al, be, ga) >= PEN(np.pi, al, be, ga) else np.pi
            w0 = math.sqrt(2 * (H - top) / ka)
            assert ode_frequency(al, be, ga, ka, th_top, w0, True) == pytest.approx(W, rel=1e-8)
        if panel.get("printed"):
            for point in panel["points"]:
                tag = f"alpha={point['alpha']:g},beta={point['beta']:g}"
                pr = rows(t, la, f"as printed, Eqs. (37)-(41):{tag}")
                exact = rows(t, la, f"{tag}:in-well").iloc[1:]
                merged = pr.merge(exact, on="z")      # same energies
                merged = merged[merged.x_y > 0]       # the exact branch ends at Omega = 0
                assert len(merged) > 3
                # gamma = 0, kappa = 1: the printed frequency is twice the true one
                assert np.allclose(merged.x_x, 2 * merged.x_y, rtol=1e-9 + 2 * CSV_REL)
                assert np.allclose(merged.y_x, merged.y_y, rtol=1e-9 + 2 * CSV_REL)


@pytest.mark.slow
def test_fig16_18_20_orbits_are_level_sets_of_the_approximations(built):
    cfg, t = built["fig16"]
    th3 = theta3(cfg["alpha"], cfg["beta"], cfg["gamma"])
    # from (50): theta3^2 th - th^3; the caption's H_3 puts the saddle 0 at level theta3^4/4
    duffing = lambda th: -th3**2 * th**2 / 2 + th**4 / 4 + th3**4 / 4
    cfg18, t18 = built["fig18"]
    K0 = K(0.0, cfg18["alpha"], cfg18["beta"], cfg18["gamma"])
    pend = lambda th: K0 * (1 - np.cos(th))                        # (55) with K_1 = K(0)
    # (60) with K = -K(0)/pi^2; the caption's H_5 puts the separatrix (the barriers +-pi) at 0
    soft = lambda th: K0 * th**2 / 2 - K0 * th**4 / (4 * np.pi**2) - K0 * np.pi**2 / 4
    for (c, tt), V in ((built["fig16"], duffing), (built["fig18"], pend), (built["fig20"], soft)):
        for family in ("small", "separatrix", "large"):
            for _, r in rows(tt, "b", family).groupby("series"):
                H, z, tol = curve_energy(r, V, c["kappa"])
                assert np.all(np.abs(H - z) <= tol)
    # the printed homoclinic (52): omega^2 = theta^2 (1 - theta^2/(2 theta_3^2)), not the
    # separatrix omega^2 = theta^2 (theta_3^2 - theta^2/2) of (50) unless theta_3 = 1
    r = rows(t, "b", "as printed, Eq. (52)").dropna(subset=["x", "y"])
    assert len(r) > 100
    res52 = lambda x, y: y**2 - x**2 * (1 - x**2 / (2 * th3**2))
    assert np.all(np.abs(res52(r.x, r.y)) <= 1e-12 + rounding_bound(res52, r.x, r.y, stored=(0, 1)))
    # the printed (62): omega = 2 - theta^2/2 on |theta| < 2
    r = rows(built["fig20"][1], "b", "as printed, Eq. (62)").dropna(subset=["x", "y"])
    assert len(r) > 100
    res62 = lambda x, y: np.abs(y) - (2 - x**2 / 2)
    assert np.all(np.abs(res62(r.x, r.y)) <= 1e-12 + rounding_bound(res62, r.x, r.y, stored=(0, 1)))
    assert np.max(np.abs(r.x)) < 2


@pytest.mark.slow
def test_ext_elliptic_error_table(built):
    cfg, tidy = built["ext_elliptic_error"]
    tab = table(tidy)
    assert list(tab.columns) == ["alpha", "beta", "s", "form", "T_full_quadrature",
                                 "T_full_integration", "T_form", "period_ratio",
                                 "max_theta_error", "modulus"]
    assert np.max(np.abs(tab.T_full_integration / tab.T_full_quadrature - 1)) < 1e-9
    assert np.allclose(tab.period_ratio, tab.T_form / tab.T_full_quadrature, rtol=1e-12)
    # smallest energy: the exact forms' period ratio is near the linear one sqrt(K_model/K_approx)
    s0 = min(cfg["s"])
    duff = tab[(tab.form == "duffing") & (tab.s == s0)].iloc[0]
    th3 = theta3(duff.alpha, duff.beta)
    lin = math.sqrt(K(th3, duff.alpha, duff.beta, 0.0) / (2 * th3**2))
    assert duff.period_ratio == pytest.approx(lin, rel=0.02)
    for form in ("soft_duffing", "pendulum"):     # both matched to K(0): ratio -> 1
        assert tab[(tab.form == form) & (tab.s == s0)].period_ratio.iloc[0] == pytest.approx(1, rel=0.06)


@pytest.mark.parametrize("key, value, message", [
    (("fig12", "printed"), ["36"], "printed"),
    (("fig14", "closest"), 0.5, "closest"),
    (("ext_elliptic_error", "points", 0, "forms"), ["cubic"], "forms"),
])
def test_config_fragments_reject_bad_values(key, value, message):
    cfg = config.load("config/config.yaml", "config/schema.yaml")
    node = cfg["figures"]
    for k in key[:-1]:
        node = node[k]
    node[key[-1]] = value
    with pytest.raises(config.ConfigError, match=message):
        config.validate(cfg, "config/schema.yaml")
