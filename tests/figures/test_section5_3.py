"""Figs. 17, 19, 21 and ext_melnikov_exact: the plotted thresholds against hand-typed oracles.

Corrected thresholds are typed here as derived by hand (energy balance along the separatrix,
Fourier transforms of sech and sech^2), printed ones from the paper's text; the exact
full-model threshold is checked against the independent scipy quadrature of
tests/chaos/melnikov_oracle.py (nested adaptive quadrature in theta)."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from oracles import K, build, rows, theta3
from dipteran.core.params import Params

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "chaos"))
from melnikov_oracle import melnikov_ratio  # noqa: E402

FIGS = ["fig17", "fig19", "fig21", "ext_melnikov_exact"]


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
def test_exact_threshold_against_scipy_quadrature_oracle(built, name, orbit):
    cfg, t = built[name]
    p = Params(cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"])
    r = rows(t, "R", "exact")
    x, y = _near(r, 0.5)
    assert math.isclose(y, melnikov_ratio(p, x, orbit), rel_tol=1e-5)


def test_ext_forcing_integral_changes_sign_near_omega_2_at_the_prototype(built):
    # the caption of fig17 and ext_melnikov_exact: F of the homoclinic loop at (1, 1.5, 0)
    # crosses zero near Omega_0 = 2, where the exact first-order threshold is infinite
    _, t = built["ext_melnikov_exact"]
    F = rows(t, "c", "F:homoclinic:alpha=1,beta=1.5,gamma=0")
    s = np.sign(F.y.to_numpy())
    crossings = F.x.to_numpy()[1:][s[1:] != s[:-1]]
    assert len(crossings) and 1.8 < crossings[0] < 2.2


def test_ext_exact_points_against_scipy_quadrature_oracle(built):
    cfg, t = built["ext_melnikov_exact"]
    for pt in cfg["points"][:1] + cfg["points"][3:4]:
        p = Params(pt["alpha"], pt["beta"], pt["gamma"], cfg["kappa"])
        name = f"{pt['orbit']}:alpha={p.alpha:g},beta={p.beta:g},gamma={p.gamma:g}"
        r = rows(t, "ab"[pt["orbit"] == "heteroclinic"], f"exact:{name}")
        x, y = _near(r, 0.5)
        assert math.isclose(y, melnikov_ratio(p, x, pt["orbit"]), rel_tol=1e-5)


@pytest.mark.parametrize("name", FIGS[:3])
def test_caption_parameters_are_the_config_block(built, name):
    import re
    cfg, _ = built[name]
    text = (Path(__file__).resolve().parents[2] / "workflow" / "report" / f"{name}.rst").read_text()
    m = re.search(r"\(α, β, γ, κ\) = \(([^)]*)\)", text)
    assert m, f"{name}.rst names no parameter point"
    got = [float(v) for v in m.group(1).split(",")]
    assert got == [cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"]]
