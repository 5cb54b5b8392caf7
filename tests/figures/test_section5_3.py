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

from oracles import PEN, Dsq, K, M, build, rows, theta3

FIGS = ["fig17", "fig19", "fig21", "ext_melnikov_exact"]


def melnikov_ratio(cfg_or_point, W, orbit, kappa=None):
    """R = J_c/|F| by DOP853 along the separatrix, from its symmetric point (T = 0) until
    |theta - theta_s| = 1e-6 (closer, the integration error drives it off the stable manifold;
    the rest of the orbit adds ~1e-6 relative)."""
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

    near = lambda T, y: abs(y[0] - saddle) - 1e-6
    near.terminal = True
    sol = solve_ivp(rhs, (0, 400), y0, method="DOP853", rtol=1e-12, atol=1e-14, events=near)
    return sol.y[2, -1] / abs(sol.y[3, -1])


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
