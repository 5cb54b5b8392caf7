"""Figs. 2 and 4 (Section 3): the plotted potential PEN and moment M_s against the geometry
typed by hand in tests/oracles.py, and the marked equilibria against M = 0 and the sign of K."""
import numpy as np
import pytest

from oracles import CSV_REL, PEN, K, M, build, rounding_bound

FIGS = ["fig02", "fig04"]
ORACLE = {"fig02": PEN, "fig04": M}


def close_to_oracle(value, f, *args, stored):
    """value (a CSV number) equals f(*args) up to what the CSV's rounding allows: its own
    rounding and that of the stored arguments, propagated through f."""
    exact = f(*args)
    bound = CSV_REL * np.abs(value) + rounding_bound(f, *args, stored=stored) + 1e-12
    return np.all(np.abs(value - exact) <= bound)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    return build(FIGS, tmp_path_factory)


@pytest.mark.slow
@pytest.mark.parametrize("name", FIGS)
def test_surfaces_and_curves_follow_the_hand_oracle(built, name):
    cfg, t = built[name]
    f, beta = ORACLE[name], cfg["beta"]
    for panel in cfg["panels"]:
        surf, curves = panel["letters"]
        s = t[(t.panel == surf) & (t.series == "surface")].dropna(subset=["z"])
        assert len(s) > 100
        s = s[~((s.x == 0) & (s.y == beta))]   # the cusp alpha = beta at theta = 0: M undefined
        assert close_to_oracle(s.z.to_numpy(), f, s.x.to_numpy(), s.y.to_numpy(), beta,
                               panel["gamma"], stored=(0, 1))
        for a in cfg["alpha_curves"]:
            r = t[(t.panel == curves) & (t.series == f"alpha={a:g}")].dropna(subset=["y"])
            assert len(r) > 100
            if a == beta:       # the cusp: the figure draws the one-sided limits at theta = 0
                r = r[np.abs(r.x) > 1e-12]
            assert close_to_oracle(r.y.to_numpy(), f, r.x.to_numpy(), a, beta, panel["gamma"],
                                   stored=(0,))


@pytest.mark.slow
@pytest.mark.parametrize("name", FIGS)
def test_marked_equilibria_are_zeros_of_the_moment_with_the_stiffness_sign(built, name):
    cfg, t = built[name]
    for panel in cfg["panels"]:
        marks = t[(t.panel == panel["letters"][1]) & t.series.str.contains(":")]
        assert len(marks) > 5
        for _, r in marks.iterrows():
            a = float(r.series.split(":")[0].split("=")[1])
            kind = r.series.split(":")[1]
            if a == cfg["beta"] and r.x == 0:   # the cusp: a saddle where M jumps (+-beta)
                assert kind == "saddle"
                continue
            assert close_to_oracle(0.0, M, r.x, a, cfg["beta"], panel["gamma"], stored=(0,)), \
                r.series
            k = K(r.x, a, cfg["beta"], panel["gamma"])      # K = 0: degenerate (on B1)
            assert (k > -1e-9) if kind == "center" else (k < 1e-9 or not np.isfinite(k)), \
                r.series
