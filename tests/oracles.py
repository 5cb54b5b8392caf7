"""Independent oracles shared by the figure tests: the geometry typed by hand (D = squared
spring length in its stable form, PEN, M = dPEN/dtheta, K = dM/dtheta), and a builder that
reads the figures of the session's one rebuild (tests/conftest.py)."""
import math

import numpy as np
import pandas as pd

from conftest import rebuild_root
from dipteran.pipeline import config


# every geometry oracle takes `lib`: numpy (default, arrays), math (floats) or mpmath
# (working precision), so that no test types the geometry again

def Dsq(th, al, be, lib=np):
    """(spring length / l)^2 = alpha^2 + beta^2 - 2 alpha beta cos(theta), without the
    cancellation near theta = 0 when alpha ~ beta."""
    return (al - be) ** 2 + 4 * al * be * lib.sin(th / 2) ** 2


def PEN(th, al, be, ga, lib=np):
    return (lib.sqrt(Dsq(th, al, be, lib)) - 1) ** 2 / 2 + ga * (1 - lib.cos(th))


def M(th, al, be, ga, lib=np):
    """dPEN/dtheta by hand."""
    return lib.sin(th) * (al * be * (1 - 1 / lib.sqrt(Dsq(th, al, be, lib))) + ga)


@np.errstate(divide="ignore", invalid="ignore")     # the cusp alpha = beta at theta = 0
def K(th, al, be, ga, lib=np):
    """dM/dtheta by hand."""
    d = Dsq(th, al, be, lib)
    return (lib.cos(th) * (al * be * (1 - 1 / lib.sqrt(d)) + ga)
            + (al * be * lib.sin(th)) ** 2 / d ** 1.5)


@np.errstate(divide="ignore")                       # alpha = beta: K(0) = -inf
def K0(al, be, ga, lib=np):
    """K(0) in closed form: alpha beta (1 - 1/|alpha - beta|) + gamma (sqrt(D(0)) = |alpha -
    beta|); zero on the bifurcation set B1."""
    return al * be * (1 - 1 / lib.fabs(al - be)) + ga


def Kpi(al, be, ga):
    """K(pi) in closed form: -(alpha beta (1 - 1/(alpha + beta)) + gamma) (sqrt(D(pi)) = alpha
    + beta; plain arithmetic, so any backend); zero on the bifurcation set B2."""
    return -(al * be * (1 - 1 / (al + be)) + ga)


def damping(th, al, be, xi, lib=np):
    """The damping coefficient of system (10): 2 xi (alpha beta sin theta)^2 / D (the
    spring-length rate squared, per theta-dot squared)."""
    return 2 * xi * (al * be * lib.sin(th)) ** 2 / Dsq(th, al, be, lib)


#: the figure CSVs keep 10 significant digits (plotting.FLOAT_FORMAT "%.10g"): a stored number
#: is the true one to within half a unit of its 10th digit, at most a relative 5e-10 (1.000..)
CSV_REL = 5e-10


def rounding_bound(f, *args, stored):
    """How far f can move when its arguments at the positions `stored` are CSV numbers: the sum
    of |df/dx_i| |x_i| CSV_REL (central differences), doubled for the second-order rest. Add it
    to an oracle's tolerance wherever the oracle is evaluated at stored numbers."""
    args = [np.asarray(a, dtype=float) for a in args]
    total = 0.0
    for i in stored:
        h = np.maximum(np.abs(args[i]), 1e-3) * 1e-7
        up, dn = list(args), list(args)
        up[i], dn[i] = args[i] + h, args[i] - h
        total = total + np.abs((f(*up) - f(*dn)) / (2 * h)) * np.abs(args[i]) * CSV_REL
    return 2 * total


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
