"""Independent oracles shared by the figure tests: the geometry typed by hand (D = squared
spring length in its stable form, PEN, M = dPEN/dtheta, K = dM/dtheta), and a builder that
reads the figures of the session's one rebuild (tests/conftest.py)."""
import math

import numpy as np
import pandas as pd

from conftest import rebuild_root
from dipteran.pipeline import config


def Dsq(th, al, be):
    return (al - be) ** 2 + 4 * al * be * np.sin(th / 2) ** 2


def PEN(th, al, be, ga):
    return (np.sqrt(Dsq(th, al, be)) - 1) ** 2 / 2 + ga * (1 - np.cos(th))


def M(th, al, be, ga):
    return np.sin(th) * (al * be * (1 - 1 / np.sqrt(Dsq(th, al, be))) + ga)


@np.errstate(divide="ignore", invalid="ignore")     # the cusp alpha = beta at theta = 0
def K(th, al, be, ga):
    d = Dsq(th, al, be)
    return np.cos(th) * (al * be * (1 - 1 / np.sqrt(d)) + ga) + (al * be * np.sin(th)) ** 2 / d ** 1.5


def theta3(al, be, ga=0.0):
    ab = al * be
    return math.acos((al**2 + be**2 - (ab / (ab + ga)) ** 2) / (2 * ab))


def build(names, tmp_path_factory) -> dict:
    """name -> (config block, plotted table) for each figure, read from the session's one
    rebuild of the pipeline (tests/conftest.py): no figure is built twice per test run."""
    repo = rebuild_root(tmp_path_factory)
    cfg = config.load(repo / "config" / "config.yaml", repo / "config" / "schema.yaml")["figures"]
    out = {}
    for name in names:
        paths = {k: repo / "results" / sub / f"{name}.{k}"
                 for sub, k in (("figures", "png"), ("figures", "svg"), ("data", "csv"))}
        assert all(paths[k].stat().st_size > 0 for k in paths), paths
        out[name] = (cfg[name], pd.read_csv(paths["csv"]))
    return out


def rows(table, panel, prefix):
    return table[(table.panel == panel) & table.series.str.startswith(prefix)]
