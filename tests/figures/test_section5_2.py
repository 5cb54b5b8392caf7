"""Fig. 15 and ext_forced_response from the session's one rebuild (tests/oracles.py build): the
tables are tidy, fig15's numbers satisfy the amplitude relation typed here (the oracle), and
the config blocks reject bad values naming the key."""
import copy

import numpy as np
import pytest
import yaml

from oracles import build, rounding_bound
from dipteran.pipeline import config
from dipteran.pipeline.config import ConfigError


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    return build(["fig15", "ext_forced_response"], tmp_path_factory)


def F(A, s, xi, eps, kappa=1.0, B=1.0):
    """The one-harmonic amplitude relation, typed here: ((1 - kappa s^2 + 3/4 eps A^2)^2 +
    (2 xi s)^2) A^2 - B^2."""
    return ((1 - kappa * s**2 + 0.75 * eps * A**2) ** 2 + (2 * xi * s) ** 2) * A**2 - B**2


@pytest.mark.slow
def test_fig15_surfaces_and_slices_solve_the_relation(built):
    cfg, t = built["fig15"]
    assert list(t.columns) == ["panel", "series", "x", "y", "z"]
    for letter, eps in zip("abcd", cfg["epsilons"]):
        for sheet in ("lower", "upper"):
            r = t[(t.panel == letter) & (t.series == f"surface:{sheet}")]
            assert len(r) > 500
            tol = 1e-8 + rounding_bound(F, r.z, r.x, r.y, eps, stored=(0, 1, 2))
            assert np.all(np.abs(F(r.z, r.x, r.y, eps)) < tol)
    for letter, eps in zip("efgh", cfg["epsilons"]):
        for xi in cfg["slices_xi"]:
            r = t[(t.panel == letter) & (t.series == f"derived:xi={xi:g}")]
            tol = 1e-8 + rounding_bound(F, r.y, r.x, xi, eps, stored=(0, 1))
            assert np.all(np.abs(F(r.y, r.x, xi, eps)) < tol)
            pr = t[(t.panel == letter) & (t.series == f"printed47:xi={xi:g}")]
            P47 = lambda A, s: ((1 - s**2 + 0.75 * eps * A**3) ** 2 + (2 * xi * s) ** 2) * A**2 - 1
            tol = 1e-8 + rounding_bound(P47, pr.y, pr.x, stored=(0, 1))
            assert np.all(np.abs(P47(pr.y, pr.x)) < tol)


@pytest.mark.slow
def test_fig15_backbones(built):
    cfg, t = built["fig15"]
    for letter, eps in zip("abcd", cfg["epsilons"]):
        d = t[(t.panel == letter) & (t.series == "backbone:derived")]
        assert np.allclose(d.x, np.sqrt(1 + 0.75 * eps * d.y**2), atol=1e-12)
        p = t[(t.panel == letter) & (t.series == "backbone:printed")]
        assert np.allclose(p.x, 1 + 0.75 * eps * p.y**2, atol=1e-12)


@pytest.mark.slow
def test_ext_forced_response_table_has_the_documented_series(built):
    cfg, t = built["ext_forced_response"]
    for case in cfg["cases"]:
        name = case["name"]
        for s in (f"{name}:shooting_T1:0", f"{name}:hb1_duffing_fit", f"{name}:sweep_up",
                  f"{name}:sweep_down", f"{name}:fold"):
            assert (t.series == s).any(), s
        assert t.series.str.startswith(f"{name}:jump_").any()
        assert t.series.str.match(rf"{name}:hb_H\d+:0").any()
    assert (t.series == "prototype_escape:shooting_T2:2").any()
    assert (t.series == "prototype_escape:jump_down:escape after period doubling").any()


def _shipped():
    return yaml.safe_load(open("config/config.yaml"))


@pytest.mark.parametrize("path,value,key", [
    (["figures", "fig15", "xi", "min"], -0.1, "figures.fig15.xi.min"),
    (["figures", "fig15", "epsilons"], [], "figures.fig15.epsilons"),
    (["figures", "ext_forced_response", "cases", 0, "well"], "theta9",
     "figures.ext_forced_response.cases.0.well"),
    (["figures", "ext_forced_response", "sweep", "tol"], 0.1,
     "figures.ext_forced_response.sweep.tol"),
    (["figures", "ext_forced_response", "cases", 1, "M0"], 0,
     "figures.ext_forced_response.cases.1.M0"),
])
def test_bad_config_values_are_rejected_naming_the_key(path, value, key):
    cfg = copy.deepcopy(_shipped())
    node = cfg
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        config.validate(cfg, "config/schema.yaml")
