"""Every number in a caption (workflow/report/NAME.rst) and in the audit's figure notes
(dipteran.audit.statics.FIGURE_EVIDENCE) is a configured value or is checked here against the
figure's table (results/data/NAME.csv) or the audit.

The mechanism, for every figure (present and future):
  * a number that is a value of the figure's config block (figures.NAME, any depth) is
    explained by the config (an integer literal only by an equal value);
  * equation, figure, section and panel references, and text inside ``code`` are not numbers;
  * every other number must have an entry in CHECKS[NAME][literal] (FIGURE_EVIDENCE: in
    NOTE_CHECKS[row][literal]): (function of the results, relation).  relation "=" means the
    computed value, rounded as the literal is written, is the literal; "<=" means the computed
    value does not exceed it (a stated bound).  The function may return several values (every
    place the literal stands for); each must satisfy the relation.  It reads the results
    through `Results` (csv(name), audit()) and may use the hand-typed oracles of tests/oracles.py;
    a residual evaluated at stored numbers is taken beyond what their 10-digit rounding allows
    (oracles.rounding_bound), and a "to 10^-n (tests/...)" is read from the cited test.
  * BACKLOG[NAME] lists the numbers not yet checked, literally: the test fails when a caption
    gains a number that is neither explained nor in the backlog, and when a backlog entry is no
    longer in the caption (so the backlog only shrinks).  A new figure starts with an empty
    backlog.
"""
import inspect
import json
import math
import re
from functools import lru_cache
from pathlib import Path

import mpmath
import numpy as np
import pandas as pd
import pytest
import sympy
import yaml
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq, fsolve, minimize_scalar

import dipteran
from dipteran.audit.statics import FIGURE_EVIDENCE
from dipteran.bifurcation import regions, sets
from dipteran.experiment import synthetic
from dipteran.forced import sweep
from dipteran.free import conservative
from dipteran.statics import landscape
from oracles import CSV_REL, K, M, PEN, damping, rounding_bound, theta3

ROOT = Path(__file__).resolve().parents[1]
CAPTIONS = ROOT / "workflow" / "report"
RESULTS = ROOT / "results"

_SUP = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")
#: a number: 0.125, −1.79, 3.4·10⁻¹³, 10⁻¹², 1e-12, 1/16
NUMBER = re.compile(r"(?<![\w.⁰¹²³⁴⁵⁶⁷⁸⁹⁻·/])[−-]?(?:\d+(?:\.\d+)?(?:·10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+|e-?\d+)?"
                    r"|10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)(?:/\d+)?(?!\.?\d|[\w⁰¹²³⁴⁵⁶⁷⁸⁹⁻·])")
#: references and code, removed before numbers are read
NOT_NUMBERS = [r"``[^`]*``", r"`[^`]*`", r"Eqs?\.\s*\([^)]*\)(?:\s*(?:[–-]|and|,)\s*\([^)]*\))*",
               r"Eqs?\.\s*\d+[a-z]?\b", r"\brows?\s+\d+(?:\s*[–-]\s*\d+)?",
               r"\(\d+[a-z]?\)(?:\s*[–-]\s*\(\d+[a-z]?\))?", r"Figs?\.\s*\d+(?:\s*[–-]\s*\d+)?",
               r"Sec(?:tion|\.)s?\s*[\d.]+", r"Table\s*\d+", r"\b(?:fig|ext_)\w*",
               r"tests/\S+", r"(?m)^\s*\d+\.(?=\s)"]


def value_of(literal: str) -> float:
    s = literal.replace("−", "-").translate(_SUP)
    if "/" in s:
        a, b = s.split("/")
        return float(a) / float(b) if float(b) else float(a)
    if "·10" in s:
        mant, exp = s.split("·10")
        return float(mant) * 10.0 ** int(exp)
    if s.startswith("10") and len(s) > 2 and s[2] == "-":
        return 10.0 ** int(s[2:])
    return float(s)


def half_unit(literal: str) -> float:
    """Half a unit in the last written digit (the rounding the literal claims)."""
    s = literal.replace("−", "-").translate(_SUP)
    if "/" in s:
        return 1e-12
    mant, exp = (s.split("·10") + ["0"])[:2] if "·10" in s else (s.split("e") + ["0"])[:2]
    if s.startswith("10") and "·" not in s and len(s) > 2 and s[2] == "-":
        return 0.05 * value_of(literal)
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return 0.5 * 10.0 ** (-decimals) * 10.0 ** int(exp)


#: a decimal written against a symbol (0.75εa², 0.0375A²) is a number too; an integer there
#: (2π, 2ξ, 1T) is a formula's coefficient
GLUED_DECIMAL = re.compile(r"(?<![\w.⁰¹²³⁴⁵⁶⁷⁸⁹⁻·/])[−-]?\d+\.\d+(?=[^\W\d_])(?!e-?\d)")


def numbers(text: str) -> list[str]:
    for pattern in NOT_NUMBERS:
        text = re.sub(pattern, " ", text)
    found = [*NUMBER.finditer(text), *GLUED_DECIMAL.finditer(text)]
    return [m.group() for m in sorted(found, key=lambda m: m.start())]


def _flat(x):
    if isinstance(x, dict):
        for v in x.values():
            yield from _flat(v)
    elif isinstance(x, list):
        for v in x:
            yield from _flat(v)
    elif isinstance(x, (int, float)) and not isinstance(x, bool):
        yield float(x)


@lru_cache(maxsize=1)
def config_figures() -> dict:
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["figures"]


def configured(name: str, literal: str) -> bool:
    """A configured value as written (rounded to the literal's digits); an integer literal
    only when a configured value equals it (else "2" would be explained by any value in
    [1.5, 2.5])."""
    v = value_of(literal)
    integer = re.fullmatch(r"[−-]?\d+", literal) is not None
    tol = 0.0 if integer else half_unit(literal)
    return any(math.isclose(v, c, rel_tol=0, abs_tol=tol)
               for c in _flat(config_figures().get(name, {})))


class Results:
    """The committed results a check reads."""

    @staticmethod
    @lru_cache(maxsize=None)
    def csv(name: str) -> pd.DataFrame:
        return pd.read_csv(RESULTS / "data" / f"{name}.csv")

    @staticmethod
    @lru_cache(maxsize=1)
    def audit() -> pd.DataFrame:
        return pd.read_csv(RESULTS / "tables" / "equation_audit.csv").set_index("equation")


R = Results


def series(name, panel, label):
    t = R.csv(name)
    return t[(t.panel == panel) & (t.series == label)].dropna(subset=["x", "y"]).sort_values("x")


def pitchforks(name, panel, what="x"):
    t = R.csv(name)
    return t[(t.panel == panel) & t.series.str.startswith("pitchfork")].sort_values("x")[what]


def fig06_printed_theta3(what):
    pr = series("fig06", "b", "as printed, Eq. (17) theta3")
    dv = series("fig06", "b", "theta3:center")
    return {"lo": pr.x.min(), "hi": pr.x.max(), "top": pr.y.max(), "top_derived": dv.y.max(),
            "diff": np.max(np.abs(np.interp(pr.x, dv.x, dv.y) - pr.y))}[what]


def fig06_gamma0_difference():
    pr = series("fig06", "d", "as printed, Eq. (17) theta3")
    dv = series("fig06", "d", "theta3:center")
    both = pr.merge(dv, on="x")
    return np.max(np.abs(both.y_x - both.y_y))


def fig06_branch_moment():
    """max |M_s| at the stored theta_3 branch points beyond what the 10-digit rounding of theta
    and alpha allows (oracles.rounding_bound)."""
    beta = config_figures()["fig06"]["beta_diagram"]
    worst = 0.0
    for panel in config_figures()["fig06"]["panels"]:
        r = series("fig06", panel["letters"][1], "theta3:center")
        m = np.abs(M(r.y, r.x, beta, panel["gamma"]))
        worst = max(worst, np.max(m - rounding_bound(M, r.y, r.x, beta, panel["gamma"],
                                                     stored=(0, 1))))
    return max(worst, 0.0)


def fig08_branch_points():
    t = R.csv("fig08")
    b = t[t.series.str.contains("branch")]
    ga = np.where(b.panel == "a", b.z, b.series.str.extract(r"gamma=([-\d.e]+):", expand=False)
                  .astype(float))
    return b.x.to_numpy(), b.y.to_numpy(), ga


def fig08_max_K():
    """max over the stored branch points of |K| beyond what the table's 10-digit rounding of
    theta and alpha allows (oracles.rounding_bound): the stored K of the unrounded points."""
    th, al, ga = fig08_branch_points()
    be = config_figures()["fig08"]["beta"]
    slack = rounding_bound(K, th, al, be, ga, stored=(0, 1))
    return max(float(np.max(np.abs(K(th, al, be, ga)) - slack)), 0.0)


def fig10_B2_top():
    b2 = R.csv("fig10")
    b2 = b2[(b2.panel == "b") & (b2.series == "B2")]
    return b2.z.max()


def fig10_B2_top_at(what):
    b2 = R.csv("fig10")
    b2 = b2[(b2.panel == "b") & (b2.series == "B2")]
    return b2.loc[b2.z.idxmax(), what]


def fig10_polish():
    """max |K(0)| at the stored B1 points beyond what the 10-digit rounding allows."""
    t = R.csv("fig10")
    worst = 0.0
    for p in ("c", "d"):
        ga = config_figures()["fig10"]["plane_gammas"][0 if p == "c" else 1]
        b = t[(t.panel == p) & t.series.str.startswith("B1:")].dropna(subset=["x", "y"])
        al, be = b.x.to_numpy(), b.y.to_numpy()
        worst = max(worst, np.max(np.abs(K(0.0, al, be, ga))
                                  - rounding_bound(K, 0.0, al, be, ga, stored=(1, 2))))
    return max(worst, 0.0)


def fig10_printed_B2_on_the_diagonal():
    """Where the printed B2 curve of (d) crosses alpha = beta (linear between stored points)."""
    t = R.csv("fig10")
    r = t[(t.panel == "d") & t.series.str.startswith("as printed")]
    x, y = r.x.to_numpy(), r.y.to_numpy()
    d = x - y
    i = next(k for k in range(len(d) - 1) if np.isfinite(d[k] + d[k + 1]) and d[k] * d[k + 1] <= 0)
    w = d[i] / (d[i] - d[i + 1])
    return x[i] + w * (x[i + 1] - x[i])


#: caption numbers checked against the results: figure -> literal -> (value(), relation)
CHECKS = {
    "fig02": {"0.125": (lambda: series("fig02", "b", "alpha=0.5:center:theta1").y.iloc[0], "=")},
    "fig06": {
        "1": (lambda: pitchforks("fig06", "d").iloc[0], "="),
        "3": (lambda: pitchforks("fig06", "d").iloc[1], "="),
        "18": (lambda: pitchforks("fig06", "d", "z").iloc[1], "="),
        "1.17539": (lambda: pitchforks("fig06", "b").iloc[0], "="),
        "2.92116": (lambda: pitchforks("fig06", "b").iloc[1], "="),
        "4.93": (lambda: pitchforks("fig06", "b", "z").iloc[0], "="),
        "21.8": (lambda: pitchforks("fig06", "b", "z").iloc[1], "="),
        "1/16": (fig10_B2_top, "<="),
        "50": (lambda: sets.DPS, "="),
        "1.2·10⁻¹⁵": (fig06_gamma0_difference, "<="),
        "1.338": (lambda: fig06_printed_theta3("lo"), "="),
        "2.666": (lambda: fig06_printed_theta3("hi"), "="),
        "1.175": (lambda: pitchforks("fig06", "b").iloc[0], "="),
        "2.921": (lambda: pitchforks("fig06", "b").iloc[1], "="),
        "0.340": (lambda: fig06_printed_theta3("top"), "="),
        "0.455": (lambda: fig06_printed_theta3("top_derived"), "="),
        "0.271": (lambda: fig06_printed_theta3("diff"), "="),
        "0.4254": (lambda: series("fig06", "b", "as printed, Eq. (24) B2").x.iloc[0], "="),
    },
    "fig10": {
        "1/16": (fig10_B2_top, "<="),
        "10⁻¹²": (fig10_polish, "<="),
        "0.585": (lambda: fig10_printed_B2_on_the_diagonal(), "="),
    },
}
def fig06_theta1_branch():
    return series("fig06", "b", "theta1:center").y.abs().max()


def fig06_K_at_pitchforks():
    cfg = config_figures()["fig06"]
    worst = 0.0
    for panel in cfg["panels"]:
        pf = pitchforks("fig06", panel["letters"][1])
        worst = max(worst, np.max(np.abs(K(0.0, pf.to_numpy(), cfg["beta_diagram"],
                                           panel["gamma"]))))
    return worst


# -- helpers shared by the checks below -------------------------------------------------------
def rows(name, panel=None, prefix=None, exact=None):
    t = R.csv(name)
    if panel is not None:
        t = t[t.panel == panel]
    if prefix is not None:
        t = t[t.series.str.startswith(prefix)]
    if exact is not None:
        t = t[t.series == exact]
    return t


def cfg(name):
    return config_figures()[name]


def vertex(x, y, mode="max"):
    """Abscissa and value of the extremum of sampled y(x), by a parabola through the extreme
    sample and its neighbours (the samples themselves are too coarse for the written digits)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(y)
    x, y = x[ok], y[ok]
    i = int(np.argmax(y) if mode == "max" else np.argmin(y))
    i = min(max(i, 1), len(x) - 2)
    a, b, c = np.polyfit(x[i - 1:i + 2], y[i - 1:i + 2], 2)
    xv = -b / (2 * a)
    return xv, c - b * b / (4 * a)


def level(series_name):
    """The energy level written in a series name '...:H=<level>'."""
    return float(series_name.rsplit("H=", 1)[1])


# -- Fig. 5 -----------------------------------------------------------------------------------
def fig05_pen(panel, kind, where):
    """PEN at the stored equilibria of a panel (oracle PEN), at theta = 0 or pi."""
    c = cfg("fig05")
    alpha = c["alphas"]["bdfh".index(panel)]
    x = rows("fig05", panel, exact=f"equilibrium:{kind}").x
    x = x[np.isclose(np.abs(x), where)]
    return PEN(x.to_numpy(), alpha, c["beta"], c["gamma"])


def fig05_separatrix_levels(panel):
    return np.array([level(s) for s in rows("fig05", panel, prefix="separatrix").series.unique()])


# -- Fig. 7 -----------------------------------------------------------------------------------
def fig07_K_peak(alpha):
    """theta > 0 of the largest K on the stored curve of panel (b), refined by the oracle K."""
    c = cfg("fig07")
    r = rows("fig07", "b", exact=f"alpha={alpha:g}")
    r = r[r.x > 0]
    x0 = r.x.to_numpy()[np.nanargmax(r.y.to_numpy())]
    h = np.diff(r.x.to_numpy()).max()
    res = minimize_scalar(lambda th: -K(th, alpha, c["beta"], c["panels"][0]["gamma"]),
                          bounds=(x0 - 2 * h, x0 + 2 * h), method="bounded",
                          options={"xatol": 1e-10})
    return res.x


def fig07_center(alpha):
    return rows("fig07", "b", exact=f"alpha={alpha:g}:center:theta3").x.iloc[0]


# -- Fig. 8 -----------------------------------------------------------------------------------
def fig08_gamma_step():
    g = sorted({float(s.split(":")[0][6:]) for s in rows("fig08", "a").series})
    return np.diff(g)


def fig08_branches(gamma):
    b = rows("fig08", "b", prefix=f"gamma={gamma:g}:branch").series.unique()
    return len(b)


def fig08_pitchfork(gamma, k):
    return np.sort(rows("fig08", "b", exact=f"gamma={gamma:g}:pitchfork:B1").y.to_numpy())[k]


#: the working precision of the caption's "at 40 digits" (the check evaluates K at it)
FIG08_DIGITS = 40


def fig08_max_K_digits():
    """as fig08_max_K, with K evaluated at FIG08_DIGITS digits at the stored numbers."""
    th, al, ga = fig08_branch_points()
    be = cfg("fig08")["beta"]
    slack = rounding_bound(K, th, al, be, ga, stored=(0, 1))
    mp = mpmath.mpf
    with mpmath.workdps(FIG08_DIGITS):
        k = np.array([float(abs(K(mp(float(a)), mp(float(b)), mp(be), mp(float(g)), lib=mpmath)))
                      for a, b, g in zip(th, al, ga)])
    return max(float(np.max(k - slack)), 0.0)


# -- Fig. 9 -----------------------------------------------------------------------------------
def fig09_K2_top():
    return rows("fig09", "b", prefix="K2:").y.max()


def fig09_K3_peak(beta):
    r = rows("fig09", "d", exact=f"K3:beta={beta:g}")
    return vertex(r.x, r.y)[0]


def fig09_printed_ratio(beta):
    """printed / derived K3 along the curve of (d) where both exist."""
    d = rows("fig09", "d", exact=f"K3:beta={beta:g}").set_index("x").y
    p = rows("fig09", "d", exact=f"as printed, Eq. (22):beta={beta:g}").set_index("x").y
    q = (p / d).dropna()
    return q[np.isfinite(q)]


def fig09_ratio_vs_inverse_alpha_beta():
    worst = 0.0
    for beta in cfg("fig09")["beta_curves"]:
        q = fig09_printed_ratio(beta)
        worst = max(worst, np.max(np.abs(q.to_numpy() * q.index.to_numpy() * beta - 1)))
    return worst


# -- Figs. 16, 18, 20: the approximations' phase portraits ------------------------------------
def center_x(name):
    return np.abs(rows(name, "b", exact="equilibrium:center").x).max()


def fig16_height_ratio():
    pr = rows("fig16", "b", prefix="as printed, Eq. (52)").y.abs().max()
    return pr / rows("fig16", "b", prefix="separatrix").y.abs().max()


def fig18_K1():
    """K1 from the shape of the pendulum's separatrix in the table: kappa omega^2/2 - K1 cos
    theta is constant on it, so omega^2 is linear in cos theta with slope 2 K1/kappa."""
    r = rows("fig18", "b", prefix="separatrix").dropna(subset=["y"])
    return cfg("fig18")["kappa"] * np.polyfit(np.cos(r.x), r.y ** 2, 1)[0] / 2


def fig18_too_tall():
    pr = rows("fig18", "b", prefix="as printed").y.abs().max()
    return 100 * (pr / rows("fig18", "b", prefix="separatrix").y.abs().max() - 1)


def fig18_K_pi():
    c = cfg("fig18")
    x = rows("fig18", "b", exact="equilibrium:saddle").x.to_numpy()
    return K(x, c["alpha"], c["beta"], c["gamma"])


def fig20_K():
    """K of (60) from the shape of the table's separatrix: on it kappa omega^2/2 +
    K (theta^2 - pi^2)^2/4 is constant, so omega^2 is linear in (theta^2 - pi^2)^2 with slope
    -K/(2 kappa) (a least-squares fit; free of the level's additive convention)."""
    r = rows("fig20", "b", prefix="separatrix").dropna(subset=["y"])
    u = (r.x.to_numpy() ** 2 - np.pi ** 2) ** 2
    slope = np.polyfit(u, r.y.to_numpy() ** 2, 1)[0]
    return -2 * cfg("fig20")["kappa"] * slope


def fig20_residual_coefficients():
    """Fit kappa theta'' + K theta (theta^2 - pi^2) = a x + b x^3 (x = theta/2) along the stored
    printed orbit (62), theta'' = omega d(omega)/d(theta); returns a/(pi^2 K + 2 kappa) and
    b/(2K + kappa)."""
    kap, k = cfg("fig20")["kappa"], fig20_K()
    r = rows("fig20", "b", exact="as printed, Eq. (62)")
    r = r[(r.y > 0.05)].sort_values("x")
    th, om = r.x.to_numpy(), r.y.to_numpy()
    acc = om * np.gradient(om, th)
    res = kap * acc + k * th * (th ** 2 - np.pi ** 2)
    x = th / 2
    (a, b), *_ = np.linalg.lstsq(np.c_[x, x ** 3], res, rcond=None)
    return a / (np.pi ** 2 * k + 2 * kap), b / (2 * k + kap)


# -- Figs. 17, 19: the closed-form thresholds --------------------------------------------------
def fig17_coefficient():
    """c of the corrected R = c sqrt2 theta3^3 cosh(pi Omega sqrt(kappa)/(2 theta3))/(3 pi kappa
    Omega), from the table's R and the oracle theta3."""
    c = cfg("fig17")
    r = rows("fig17", "R", exact="corrected")
    t3, kap, om = theta3(c["alpha"], c["beta"]), c["kappa"], r.x.to_numpy()
    form = np.sqrt(2) * t3 ** 3 * np.cosh(np.pi * om * np.sqrt(kap) / (2 * t3)) / (
        3 * np.pi * kap * om)
    return r.y.to_numpy() / form


def fig19_coefficient():
    """c of the corrected R = (c/pi) sqrt(K1/kappa) cosh(pi Omega sqrt(kappa)/(2 sqrt K1)),
    K1 = K(0) by the oracle."""
    c = cfg("fig19")
    k1, kap = K(0.0, c["alpha"], c["beta"], c["gamma"]), c["kappa"]
    r = rows("fig19", "R", exact="corrected")
    form = np.sqrt(k1 / kap) * np.cosh(np.pi * r.x.to_numpy() * np.sqrt(kap) / (2 * np.sqrt(k1)))
    return np.pi * r.y.to_numpy() / form


# -- Fig. 11 ----------------------------------------------------------------------------------
def fig11_printed_set():
    s = rows("fig11", "a", prefix="set").series
    return np.array([int(x[3:].split(":")[0]) for x in s if "as printed" in x])


CHECKS.update({
    "fig05": {
        "0.125": (lambda: np.r_[fig05_pen("b", "saddle", 0), fig05_pen("b", "saddle", np.pi),
                               fig05_separatrix_levels("b"), fig05_pen("f", "saddle", 0)], "="),
        "1.318": (lambda: rows("fig05", "b", exact="equilibrium:center").x.abs().to_numpy(), "="),
        "1.125": (lambda: fig05_pen("f", "saddle", np.pi), "="),
    },
    "fig07": {
        "0.811": (lambda: fig07_K_peak(1.5), "="),
        "0.723": (lambda: fig07_center(1.5), "="),
        "1.112": (lambda: fig07_K_peak(0.5), "="),
        "1.318": (lambda: fig07_center(0.5), "="),
    },
    "fig08": {
        "10⁻¹²": (fig08_max_K, "<="),
        "40": (lambda: FIG08_DIGITS, "="),
        "3.4·10⁻¹³": (fig08_max_K_digits, "<="),
        "0.1": (fig08_gamma_step, "="),
        "5": (lambda: fig08_branches(0), "="),
        "4": (lambda: [fig08_branches(g) for g in (0.5, 1, 1.5)], "="),
        "1.781": (lambda: fig08_pitchfork(0.5, 1), "="),
        "0.618": (lambda: fig08_pitchfork(1, 0), "="),
        "1.618": (lambda: fig08_pitchfork(1, 1), "="),
        "0.686": (lambda: fig08_pitchfork(1.5, 0), "="),
    },
    "fig09": {
        "0.0625": (fig09_K2_top, "="),
        "1.414": (lambda: fig09_K3_peak(1), "="),
        "1.803": (lambda: fig09_K3_peak(1.5), "="),
        "2·10⁻⁹": (fig09_ratio_vs_inverse_alpha_beta, "<="),
        "0.33": (lambda: fig09_printed_ratio(1.5).min(), "="),
        "1.33": (lambda: fig09_printed_ratio(1.5).max(), "="),
        "3.2": (lambda: fig09_printed_ratio(0.25).min(), "="),
        "5.3": (lambda: fig09_printed_ratio(0.25).max(), "="),
    },
    "fig11": {
        "60": (lambda: landscape.DPS, "="),
        "3": (fig11_printed_set, "="),
    },
    "fig16": {
        "0.7227": (lambda: center_x("fig16"), "="),
        "1.38": (fig16_height_ratio, "="),
        "1.045": (lambda: 2 * center_x("fig16") ** 2, "="),
        "0.984": (lambda: K(center_x("fig16"), *(cfg("fig16")[k] for k in ("alpha", "beta",
                                                                           "gamma"))), "="),
        "−0.522": (lambda: -center_x("fig16") ** 2, "="),
        "−1.5": (lambda: K(rows("fig16", "b", exact="equilibrium:saddle").x.to_numpy(),
                           *(cfg("fig16")[k] for k in ("alpha", "beta", "gamma"))), "="),
    },
    "fig17": {"4": (fig17_coefficient, "=")},
    "fig18": {
        "0.8333": (fig18_K1, "="),
        "0.833": (lambda: fig18_K1() / cfg("fig18")["kappa"], "="),
        "9.5": (fig18_too_tall, "="),
        "−1.79": (fig18_K_pi, "="),
        "−0.83": (lambda: -fig18_K1(), "="),
    },
    "fig19": {"8": (fig19_coefficient, "="), "4": (lambda: fig19_coefficient() / 2, "=")},
    "fig20": {
        "−0.0844": (fig20_K, "="),
        "11.8": (lambda: np.pi ** 2 / (-fig20_K() * np.pi ** 2), "="),
        "−2": (lambda: fig20_residual_coefficients()[0], "="),
        "4": (lambda: fig20_residual_coefficients()[1], "="),
    },
})


# -- independent periods: event-located integration and quadrature of the oracle PEN ----------
def event_period(p, th0, w0):
    """Period by event location (scipy DOP853 on the oracle moment M, rtol 1e-13): the second
    return of omega through 0 from a turning point, else the first return to theta0."""
    al, be, ga, kap = p

    def rhs(T, y):
        return (y[1], -M(y[0], al, be, ga) / kap)

    if w0 == 0.0:
        ev = lambda T, y: y[1]
    else:
        ev = lambda T, y: y[0] - th0
        ev.direction = np.sign(w0)
    sol = solve_ivp(rhs, (0.0, 100.0), (th0, w0), method="DOP853", rtol=1e-13, atol=1e-14,
                    events=ev)
    times = [t for t in sol.t_events[0] if t > 1e-6]
    return times[1] if w0 == 0.0 else times[0]


def symmetric_well_period(al, be, ga, kap, center, H=None, u=None, dps=30):
    """T = 4 int_0^u dtheta / sqrt(2 (H - PEN)/kappa) in a well symmetric about `center` (0 or
    pi at gamma = 0), with theta = center + u sin(phi): no turning-point singularity.  Given H,
    the turning point u is found by bisection-type root finding near a bracket of H; given u,
    H = PEN(center + u).  Returns (T, u)."""
    with mpmath.workdps(dps):
        pen = lambda d: PEN(center + d, al, be, ga, lib=mpmath)
        if u is None:
            H = mpmath.mpf(H)
            grid = np.linspace(1e-9, np.pi, 2001)
            vals = np.array([float(pen(mpmath.mpf(g)) - H) for g in grid])
            k = int(np.flatnonzero(np.sign(vals[1:]) != np.sign(vals[:-1]))[0])
            u = mpmath.findroot(lambda d: pen(d) - H, (grid[k], grid[k + 1]), solver="illinois")
        else:
            u = mpmath.mpf(u)
            H = pen(u)
        f = lambda phi: u * mpmath.cos(phi) / mpmath.sqrt(2 * abs(H - pen(u * mpmath.sin(phi))) / kap)
        return float(4 * mpmath.quad(f, [0, mpmath.pi / 4, mpmath.pi / 2],
                                     method="gauss-legendre")), float(u)


# -- Fig. 12 ----------------------------------------------------------------------------------
def fig12_params():
    c = cfg("fig12")
    return c["alpha"], c["beta"], c["gamma"], c["kappa"]


def fig12_start(ic):
    r = rows("fig12", "a", exact=f"full:{ic}")
    return r.y.iloc[0], r.z.iloc[0]


def fig12_period(ic):
    return event_period(fig12_params(), *fig12_start(ic))


def fig12_period_agreement():
    """dipteran.period (the caption's source of the periods) against event location."""
    p = dipteran.Params(*fig12_params())
    return max(abs(dipteran.period(p, *fig12_start(ic)).period / fig12_period(ic) - 1)
               for ic in ("0.01,0", "0.5,0", "0,0.2"))


def fig12_H(ic):
    (th, w), (al, be, ga, kap) = fig12_start(ic), fig12_params()
    return kap * w ** 2 / 2 + PEN(th, al, be, ga)


def fig12_theta_peak(ic, mode="max"):
    r = rows("fig12", "c", exact=f"full:{ic}")
    return vertex(r.x, r.y if mode == "max" else -r.y)[1] * (1 if mode == "max" else -1)


def fig12_printed_k(ic):
    """the printed modulus from the model's H: (1 - |alpha - beta|)^2/(2H) for (35), its inverse
    for (34)."""
    al, be = fig12_params()[:2]
    k = (1 - abs(al - be)) ** 2 / (2 * fig12_H(ic))
    return k if ic == "0.5,0" else 1 / k


def fig12_printed_period():
    """mean spacing of the maxima of the printed (35) curve."""
    r = rows("fig12", "c", prefix="as printed, Eq. (35)")
    x, y = r.x.to_numpy(), r.y.to_numpy()
    i = np.flatnonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:])) + 1
    tops = [vertex(x[k - 1:k + 2], y[k - 1:k + 2])[0] for k in i]
    return np.diff(tops).mean()


def fig12_printed_speed():
    r = rows("fig12", "c", prefix="as printed")
    return max(np.abs(np.gradient(g.y.to_numpy(), g.x.to_numpy())).max()
               for _, g in r.groupby("series"))


# -- Fig. 13 ----------------------------------------------------------------------------------
def asserted_tolerance(test_file, needle):
    """The tolerance a cited test asserts on the line containing `needle` (``< tol`` or
    ``rel=tol``): a caption's "to 10^-n (tests/...)" is the test's claim, not the table's (the
    10-digit table cannot resolve it)."""
    line = next(ln for ln in (ROOT / test_file).read_text().splitlines() if needle in ln)
    return float(re.search(r"(?:<|\w+=)\s*([\d.]+e-?\d+)", line).group(1))


# -- Fig. 14 ----------------------------------------------------------------------------------
def fig14_branch(point, kind, panel=None):
    panel = panel or ("b" if point in ("alpha=1,beta=1.5", "alpha=0.6,beta=0.7") else "a")
    return rows("fig14", panel, exact=f"{point}:{kind}").sort_values("z")


def fig14_period_accuracy():
    """2 pi/Omega of the table against an independent quadrature at the table's H, on the
    in-well branches of the single wells (symmetric about their center), relative, beyond what
    the 10-digit rounding of Omega and H allows (dT/dH by a central difference)."""
    c = cfg("fig14")
    worst = 0.0
    for (al, be), center in (((2.5, 1.0), 0.0), ((0.5, 2.0), 0.0), ((0.3, 0.4), np.pi)):
        b = fig14_branch(f"alpha={al:g},beta={be:g}", "in-well")
        lo, hi = b.z.min(), b.z.max()
        b = b[(b.z > lo + 0.1 * (hi - lo)) & (b.z < lo + 0.8 * (hi - lo))]
        b = b.iloc[np.linspace(0, len(b) - 1, min(len(b), 5)).astype(int)]
        for om, H in zip(b.x, b.z):
            T = lambda h: symmetric_well_period(al, be, c["gamma"], c["kappa"], center, h)[0]
            dh = 1e-6 * H
            slack = 2 * CSV_REL * (1 + abs(T(H + dh) - T(H - dh)) / (2 * dh) * H / T(H))
            worst = max(worst, abs(T(H) * om / (2 * np.pi) - 1) - slack)
    return max(worst, 0.0)


def fig14_start(point):
    return fig14_branch(point, "in-well").x.iloc[0]


@lru_cache(maxsize=None)
def fig14_peak(point, what):
    """the largest Omega of an in-well backbone (single well, symmetric about its center) and
    its A_f: maximised over the amplitude by the independent quadrature, between the table's
    neighbours of its top sample (the 15 samples are too coarse for the written digits)."""
    c = cfg("fig14")
    al, be = (float(v.split("=")[1]) for v in point.split(","))
    center = np.pi if K(np.pi, al, be, c["gamma"]) > 0 else 0.0
    b = fig14_branch(point, "in-well").sort_values("y")
    i = int(np.argmax(b.x.to_numpy()))
    lo, hi = b.y.iloc[i - 1], b.y.iloc[i + 1]
    om = lambda u: 2 * np.pi / symmetric_well_period(al, be, c["gamma"], c["kappa"], center,
                                                     u=u)[0]
    res = minimize_scalar(lambda u: -om(u), bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-6})
    return {"Omega": -res.fun, "A": res.x}[what]


def fig14_levels(point):
    """the separatrix levels bounding the cross-well energies."""
    z = fig14_branch(point, "cross-well").z
    return z.min(), z.max()


CHECKS.update({
    "fig12": {
        "0.7227": (lambda: theta3(*fig12_params()[:3]), "="),
        "0.125": (lambda: min(level(s) for s in rows("fig12", "b").series.unique()), "="),
        "1.125": (lambda: max(level(s) for s in rows("fig12", "b").series.unique()), "="),
        "10⁻¹²": (lambda: inspect.signature(conservative.trajectory).parameters["rtol"].default,
                  "="),
        "7.5·10⁻⁵": (lambda: PEN(0.0, *fig12_params()[:3]) - fig12_H("0.01,0"), "="),
        "11.97": (lambda: fig12_period("0.01,0"), "="),
        "0.9375": (lambda: fig12_theta_peak("0.5,0"), "="),
        "6.455": (lambda: fig12_period("0.5,0"), "="),
        "0.145": (lambda: fig12_H("0,0.2"), "="),
        "1.272": (lambda: fig12_theta_peak("0,0.2"), "="),
        "14.57": (lambda: fig12_period("0,0.2"), "="),
        "3·10⁻¹¹": (fig12_period_agreement, "<="),
        "5.44": (lambda: fig12_printed_k("0.5,0"), "="),
        "1.16": (lambda: [fig12_printed_period(), fig12_printed_k("0,0.2")], "="),
        "0.94": (lambda: fig12_theta_peak("0.5,0"), "="),
        "6.46": (lambda: fig12_period("0.5,0"), "="),
        "2.7": (fig12_printed_speed, "="),
    },
    "fig13": {"10⁻¹⁰": (lambda: asserted_tolerance("tests/free/test_conservative.py",
                                                  "small_amplitude_period(p, th_c)"), "=")},
    "fig14": {
        "10⁻¹²": (fig14_period_accuracy, "<="),
        "0.125": (lambda: fig14_levels("alpha=1,beta=1.5")[0], "="),
        "1.125": (lambda: fig14_levels("alpha=1,beta=1.5")[1], "="),
        "0.045": (lambda: fig14_levels("alpha=0.6,beta=0.7")[0], "="),
        "0.405": (lambda: fig14_levels("alpha=0.6,beta=0.7")[1], "="),
        "0.913": (lambda: fig14_start("alpha=2.5,beta=1"), "="),
        "1.048": (lambda: fig14_peak("alpha=2.5,beta=1", "Omega"), "="),
        "1.19": (lambda: fig14_peak("alpha=2.5,beta=1", "A"), "="),
        "0.577": (lambda: fig14_start("alpha=0.5,beta=2"), "="),
        "0.605": (lambda: fig14_peak("alpha=0.5,beta=2", "Omega"), "="),
        "1.08": (lambda: fig14_peak("alpha=0.5,beta=2", "A"), "="),
        "0.227": (lambda: fig14_start("alpha=0.3,beta=0.4"), "="),
        "0.294": (lambda: fig14_peak("alpha=0.3,beta=0.4", "Omega"), "="),
        "2.59": (lambda: fig14_peak("alpha=0.3,beta=0.4", "A"), "="),
    },
})


# -- ext_forced_response ----------------------------------------------------------------------
def efr_case(name):
    return next(c for c in cfg("ext_forced_response")["cases"] if c["name"] == name)


def efr_center(name):
    c = efr_case(name)
    return theta3(c["alpha"], c["beta"], c["gamma"]) if c["well"] == "theta3" else 0.0


@lru_cache(maxsize=None)
def efr_taylor(name):
    """K1, K2, K3 of the oracle moment and c, e of the oracle damping about the well's
    center (mpmath Taylor series at 30 digits)."""
    c = efr_case(name)
    th = mpmath.mpf(efr_center(name))
    with mpmath.workdps(30):
        m = mpmath.taylor(lambda u: M(th + u, c["alpha"], c["beta"], c["gamma"], lib=mpmath), 0, 3)
        d = mpmath.taylor(lambda u: damping(th + u, c["alpha"], c["beta"], c["xi"], lib=mpmath),
                          0, 2)
    return tuple(float(v) for v in m[1:]), (float(d[0]), float(d[2]))


def efr_fit(name, what):
    (k1, k2, k3), (c0, e2) = efr_taylor(name)
    kap, om = efr_case(name)["kappa"], np.sqrt(k1 / efr_case(name)["kappa"])
    return {"Omega_n": om, "cubic": k3 / k1, "eps": k3 / k1 - lindstedt_quadratic() * k2 ** 2 / k1 ** 2,
            "xi": c0 / (2 * kap * om), "eta": e2 / (2 * kap * om)}[what]


@lru_cache(maxsize=1)
def lindstedt_quadratic():
    """The weight q of the quadratic term in the effective cubic K3/K1 - q K2^2/K1^2 of
    u'' + K1 u + K2 u^2 + K3 u^3 = 0, by a second-order Lindstedt-Poincare expansion in sympy
    (u = a cos tau + a^2 u2 + a^3 u3, w^2 = K1 + a^2 w2): the frequency shift w2 is (3/4) K1
    times the effective cubic."""
    a, tau, K1, K2, K3, w2 = sympy.symbols("a tau K1 K2 K3 w2")
    u2, u3 = sympy.Function("u2")(tau), sympy.Function("u3")(tau)
    u = a * sympy.cos(tau) + a ** 2 * u2 + a ** 3 * u3
    res = sympy.expand((K1 + a ** 2 * w2) * u.diff(tau, 2) + K1 * u + K2 * u ** 2 + K3 * u ** 3)
    o2 = res.coeff(a, 2)
    sol2 = sympy.dsolve(o2, u2).rhs
    sol2 = sol2.subs({s: 0 for s in sol2.free_symbols if s.name.startswith("C")})
    o3 = sympy.expand(sympy.expand_trig(res.coeff(a, 3).subs(u2, sol2).doit()))
    secular = sympy.integrate(o3 * sympy.cos(tau), (tau, 0, 2 * sympy.pi))
    shift = sympy.solve(secular.subs(u3, 0).doit(), w2)[0]
    eff = sympy.simplify(shift / (sympy.Rational(3, 4) * K1))
    return float(-sympy.expand(eff).coeff(K2, 2) * K1 ** 2)


def efr_rows(name, kind):
    return R.csv("ext_forced_response")[lambda t: t.series == f"{name}:{kind}"]


def efr_hb_order(name):
    """the smallest tabulated H with max|r|/M0 below the configured tolerance, and the H of the
    stored HB branches."""
    r = efr_rows(name, "hb_residual")
    h = r[r.y < cfg("ext_forced_response")["hb_tol"]].x.min()
    named = {int(s.split(":")[1][4:]) for s in R.csv("ext_forced_response").series
             if s.startswith(f"{name}:hb_H")}
    return [h, *named]


def efr_fold(name, k):
    return np.sort(efr_rows(name, "fold").x.to_numpy())[k]


def efr_jump(name, direction, what):
    r = R.csv("ext_forced_response")
    r = r[r.series.str.startswith(f"{name}:jump_{direction}:")]
    return r[what].iloc[0]


def efr_pd(k):
    return np.sort(efr_rows("prototype_escape", "period_doubling").x.to_numpy())[::-1][k]


def efr_pd_multiplier():
    """the real multipliers at the stored 1T branch point nearest (in Omega and fundamental)
    the first period doubling: the most negative one (two rows per point, in branch order)."""
    pd_ = efr_rows("prototype_escape", "period_doubling").sort_values("x").iloc[-1]
    best = None
    for k in (0, 1):
        b = efr_rows("prototype_escape", f"shooting_T1:{k}")
        d = np.hypot(b.x.to_numpy() - pd_.x, b.y.to_numpy() - pd_.y)
        i = int(np.argmin(d))
        if best is None or d[i] < best[0]:
            mu = efr_rows("prototype_escape", f"shooting_T1:{k}:multiplier").iloc[2 * i:2 * i + 2]
            best = d[i], mu[mu.z == 0].y.min()
    return best[1]


def efr_escape_mean(where):
    """mean theta over one period of the 2T orbit (two forcing periods) at the start and end of
    the escape record of panel (f)."""
    e = efr_rows("prototype_escape", "escape_theta")
    x = e.x.to_numpy()
    sel = x < x.min() + 2 if where == "start" else x > x.max() - 2
    return e.y.to_numpy()[sel].mean()


def efr_escape_time():
    """forcing periods until theta first changes sign (leaves the well of theta3)."""
    e = efr_rows("prototype_escape", "escape_theta")
    return e.x.to_numpy()[np.argmax(e.y.to_numpy() < 0)]


def efr_peak(name, kind, what):
    r = efr_rows(name, kind)
    return r.loc[r.y.idxmax(), what]


CHECKS["ext_forced_response"] = {
    "0.7227": (lambda: efr_center("prototype"), "="),
    "10/9": (lindstedt_quadratic, "="),
    "0.99216": (lambda: efr_fit("prototype", "Omega_n"), "="),
    "−0.98810": (lambda: efr_fit("prototype", "eps"), "="),
    "−0.93787": (lambda: efr_fit("prototype", "cubic"), "="),
    "0.01984": (lambda: efr_fit("prototype", "xi"), "="),
    "0.91287": (lambda: efr_fit("single_well", "Omega_n"), "="),
    "0.94444": (lambda: efr_fit("single_well", "eps"), "="),
    "0.152": (lambda: efr_fit("single_well", "eta"), "="),
    "16": (lambda: efr_hb_order("prototype"), "="),
    "20": (lambda: efr_hb_order("prototype_escape") + efr_hb_order("single_well"), "="),
    "4": (lambda: inspect.signature(sweep.settle).parameters["max_multiple"].default, "="),
    "0.940": (lambda: efr_jump("prototype", "up", "x"), "="),
    "0.945": (lambda: efr_jump("prototype", "up", "z"), "="),
    "0.943154": (lambda: efr_fold("prototype", 1), "="),
    "0.870": (lambda: efr_jump("prototype", "down", "x"), "="),
    "0.865": (lambda: efr_jump("prototype", "down", "z"), "="),
    "0.868305": (lambda: efr_fold("prototype", 0), "="),
    "0.929733": (lambda: efr_fold("prototype_escape", 0), "="),
    "0.925": (lambda: efr_jump("prototype_escape", "up", "x"), "="),
    "0.930": (lambda: efr_jump("prototype_escape", "up", "z"), "="),
    "0.708530": (lambda: efr_pd(0), "="),
    "−1": (efr_pd_multiplier, "="),
    "0.705": (lambda: efr_jump("prototype_escape", "down", "x"), "="),
    "0.701287": (lambda: efr_pd(1), "="),
    "0.700": (lambda: efr_jump("prototype_escape", "down", "z"), "="),
    "0.529": (lambda: efr_escape_mean("start"), "="),
    "−0.723": (lambda: efr_escape_mean("end"), "="),
    "10": (efr_escape_time, "="),
    "1.033047": (lambda: efr_fold("single_well", 1), "="),
    "1.030": (lambda: efr_jump("single_well", "up", "x"), "="),
    "1.035": (lambda: efr_jump("single_well", "up", "z"), "="),
    "0.990642": (lambda: efr_fold("single_well", 0), "="),
    "0.995": (lambda: efr_jump("single_well", "down", "x"), "="),
    "0.990": (lambda: efr_jump("single_well", "down", "z"), "="),
    "10⁻⁷": (lambda: asserted_tolerance("tests/forced/test_harmonic_balance.py",
                                        "w == pytest.approx(f.value"), "="),
    "10⁻⁸": (lambda: asserted_tolerance("tests/forced/test_harmonic_balance.py",
                                        "np.min(np.abs(mu - m))"), "="),
    "10⁻²": (lambda: efr_rows("single_well", "sweep_up:settled").z.tolist()
             + efr_rows("single_well", "sweep_down:settled").z.tolist(), "<="),
    "1.0728": (lambda: efr_peak("single_well", "hb1_duffing_fit", "x"), "="),
    "0.738": (lambda: efr_peak("single_well", "hb1_duffing_fit", "y"), "="),
    "1.0295": (lambda: efr_peak("single_well", "shooting_T1:0", "x"), "="),
    "0.858": (lambda: efr_peak("single_well", "shooting_T1:0", "y"), "="),
}


# -- ext_region_map, ext_melnikov_exact, ext_elliptic_error -----------------------------------
def region_map_I_bound():
    """the gammas of the panels that have region-I points, and K(pi; gamma = 0) at those points
    (K is linear in gamma with dK(pi)/dgamma = -1, so a point can be in I only for gamma below
    it): all must be below the caption's bound."""
    t = rows("ext_region_map", exact="region:I")
    gammas = dict(zip("abcdef", cfg("ext_region_map")["gammas"]))
    return [gammas[p] for p in t.panel.unique()] + list(K(np.pi, t.x.to_numpy(), t.y.to_numpy(),
                                                           0.0))


def elliptic_form(form, what, point="alpha=1,beta=1.5"):
    r = R.csv("ext_elliptic_error")
    return r[r.series == f"{form}:{point}:{what}"].sort_values("x")


def elliptic_duffing_limit():
    """sqrt(K3/(2 theta3^2)) by the oracles, and the table's period ratio of (50) extrapolated
    linearly to s = 0 from its two smallest s."""
    c = cfg("ext_elliptic_error")["points"][0]
    t3 = theta3(c["alpha"], c["beta"])
    r = elliptic_form("duffing", "period_ratio")
    (s0, s1), (r0, r1) = r.x.iloc[:2], r.y.iloc[:2]
    return [np.sqrt(K(t3, c["alpha"], c["beta"], 0.0) / (2 * t3 ** 2)),
            r0 - s0 * (r1 - r0) / (s1 - s0)]


def elliptic_printed_35_off():
    """the largest factor by which the period of (35) is off, in the in-well band s < 1."""
    r = elliptic_form("35", "period_ratio")
    r = r[r.x < 1].y
    return np.maximum(r, 1 / r).max()


def elliptic_quadrature_vs_integration():
    t = pd.read_csv(RESULTS / "tables" / "elliptic_vs_full.csv")
    return np.max(np.abs(t.T_full_integration / t.T_full_quadrature - 1))


CHECKS.update({
    "ext_region_map": {
        "10⁻⁹": (lambda: regions.AMBIGUOUS, "="),
        "60": (lambda: landscape.DPS, "="),
        "10⁻³": (lambda: asserted_tolerance("tests/bifurcation/test_regions.py",
                                            "def away_from_sets"), "="),
        "1/16": (region_map_I_bound, "<="),
    },
    "ext_melnikov_exact": {
        "10": (lambda: -np.log10(asserted_tolerance("tests/chaos/test_melnikov.py",
                                                    "math.isclose(a.J, b.J")), "="),
    },
    "ext_elliptic_error": {
        "10⁻¹¹": (elliptic_quadrature_vs_integration, "<="),
        "10⁻¹²": (lambda: asserted_tolerance("tests/free/test_elliptic.py",
                                             "abs(d2 - rhs(sys, th))"), "="),
        "50": (lambda: [float(re.search(r"^DPS = (\d+)", (ROOT / "tests/free/test_elliptic.py")
                                        .read_text(), re.M).group(1)),
                        elliptic_printed_35_off()], "="),
        "0.97": (elliptic_duffing_limit, "="),
        "1.022": (lambda: np.sqrt(2) * theta3(*(cfg("ext_elliptic_error")["points"][0][k]
                                                for k in ("alpha", "beta"))), "="),
        "20": (lambda: elliptic_form("34", "theta_error").y.max(), "="),
    },
})


# -- Fig. 15 ----------------------------------------------------------------------------------
def fig15_G(eps, n, kap=None, B=None):
    """The one-harmonic amplitude relation ((1 - kappa s^2 + (3/4) eps A^n)^2 + (2 xi s)^2) A^2
    = B^2, derived (n = 2) or as printed in Eq. (47) (n = 3): an oracle typed here."""
    c = cfg("fig15")
    kap, B = kap or c["kappa"], B or c["B"]
    return lambda A, s, xi: ((1 - kap * s ** 2 + 0.75 * eps * A ** n) ** 2
                             + (2 * xi * s) ** 2) * A ** 2 - B ** 2


def fig15_peak(eps, xi, form, what):
    """The peak of a slice of (e)-(h): dG/ds = 0 (the bracket is 2 xi^2/kappa) on G = 0, a root
    in A bracketed around the table's highest point, which must lie on the relation and within
    1 % below the peak."""
    c = cfg("fig15")
    kap, B, n = c["kappa"], c["B"], 2 if form == "derived" else 3
    panel = "efgh"[c["epsilons"].index(eps)]
    r = rows("fig15", panel, exact=f"{form if form == 'derived' else 'printed47'}:xi={xi:g}")
    top = r.loc[r.y.idxmax()]
    s2 = lambda A: (1 + 0.75 * eps * A ** n - 2 * xi ** 2 / kap) / kap
    A = brentq(lambda A: (4 * xi ** 4 / kap ** 2 + 4 * xi ** 2 * s2(A)) * A ** 2 - B ** 2,
               0.9 * top.y, 1.1 * top.y, xtol=1e-14)
    s = np.sqrt(s2(A))
    on_relation = abs(fig15_G(eps, n)(top.y, top.x, xi)) < 1e-6
    if not (on_relation and 0.99 * A <= top.y <= A * (1 + 1e-9)):
        return np.nan
    return {"s": s, "A": A}[what]


def fig15_cusp(eps, form):
    """xi_c where the multivalued region ends: G = dG/dA = d2G/dA2 = 0 (analytic derivatives by
    sympy of the oracle relation), started from the derived closed form; for the derived form
    the table's multivalued region must end within one xi step below it."""
    c = cfg("fig15")
    n = 2 if form == "derived" else 3
    A, s, xi = sympy.symbols("A s xi")
    G = fig15_G(eps, n)(A, s, xi)
    eqs = sympy.lambdify([(A, s, xi)], [G, G.diff(A), G.diff(A, 2)])
    z = (c["B"] / (0.75 * abs(eps))) ** (2 / 3)
    s0 = np.sqrt((1 + 1.125 * eps * z) / c["kappa"])
    A_c, s_c, xi_c = fsolve(eqs, (np.sqrt(z), s0, 0.75 * np.sqrt(3) / 4 * abs(eps) * z / s0),
                            xtol=1e-13)
    xi_c = abs(xi_c)
    if form == "derived":
        mv = rows("fig15", "abcd"[c["epsilons"].index(eps)], exact="multivalued").y.max()
        step = (c["xi"]["max"] - c["xi"]["min"]) / (c["xi"]["n"] - 1)
        if not mv <= xi_c < mv + step:
            return np.nan
    return xi_c


def fig15_backbone(form, a):
    """s on the backbone of panel (d) at amplitude a: interpolated in the table (derived), or
    from the printed form's coefficient fitted to the table, s = 1 + c eps a^2 (the printed
    backbone leaves the frame before a = 3)."""
    eps = cfg("fig15")["epsilons"][3]
    r = rows("fig15", "d", exact=f"backbone:{form}").sort_values("y")
    if form == "derived":
        return np.interp(a, r.y, r.x)
    return 1 + fig15_printed_backbone_coefficient() * eps * a ** 2


def fig15_printed_backbone_coefficient():
    """c of the printed backbone s = 1 + c eps a^2, fitted to the table's panel (d)."""
    eps = cfg("fig15")["epsilons"][3]
    r = rows("fig15", "d", exact="backbone:printed")
    r = r[r.y > 0]
    return np.polyfit(eps * r.y ** 2, r.x - 1, 1)[0]


def fig15_backbone_coefficient():
    """d s/d(eps a^2) at a -> 0 on the derived backbone of (d): a fit in a^2 of the table."""
    eps = cfg("fig15")["epsilons"][3]
    r = rows("fig15", "d", exact="backbone:derived").sort_values("y")
    r = r[(r.y > 0) & (r.y < 0.2)]
    return np.polyfit(r.y ** 2, (r.x - 1) / (eps * r.y ** 2), 2)[-1]


def fig15_static_roots():
    """the positive roots of A(1 + (3/4) eps A^2) = B at eps < 0 (the static response)."""
    c = cfg("fig15")
    eps = c["epsilons"][0]
    r = np.roots([0.75 * eps, 0, 1, -c["B"]])
    return np.sort(r[np.isreal(r) & (r.real > 0)].real)


CHECKS["fig15"] = {
    "1.254": (lambda: fig15_peak(0.05, 0.1, "derived", "s"), "="),
    "3.97": (lambda: fig15_peak(0.05, 0.1, "derived", "A"), "="),
    "1.519": (lambda: fig15_peak(0.05, 0.1, "printed", "s"), "="),
    "3.28": (lambda: fig15_peak(0.05, 0.1, "printed", "A"), "="),
    "1.894": (lambda: fig15_peak(0.5, 0.1, "derived", "s"), "="),
    "2.64": (lambda: fig15_peak(0.5, 0.1, "derived", "A"), "="),
    "2.252": (lambda: fig15_peak(0.5, 0.1, "printed", "s"), "="),
    "2.22": (lambda: fig15_peak(0.5, 0.1, "printed", "A"), "="),
    "0.169": (lambda: fig15_cusp(0.05, "printed"), "="),
    "0.118": (lambda: fig15_cusp(0.05, "derived"), "="),
    "0.266": (lambda: fig15_cusp(0.5, "printed"), "="),
    "0.216": (lambda: fig15_cusp(0.5, "derived"), "="),
    "0.375": (fig15_backbone_coefficient, "="),
    "4.375": (lambda: fig15_backbone("printed", 3.0), "="),
    "2.09": (lambda: fig15_backbone("derived", 3.0), "="),
    "4.56": (lambda: fig15_static_roots()[1], "="),
    "4.47": (lambda: 1 / np.sqrt(abs(cfg("fig15")["epsilons"][0])), "="),
    "0.75": (fig15_printed_backbone_coefficient, "="),
    "0.0375": (lambda: -0.75 * cfg("fig15")["epsilons"][0], "="),
    "0.7": (lambda: rows("fig15", "a", exact="multivalued").x.max(), "="),
}


# -- Figs. 1, 22-24: the virtual prototype and its SYNTHETIC bench data -----------------------
DATA = ROOT / "data" / "experimental"


@lru_cache(maxsize=1)
def bench_meta() -> dict:
    return json.loads((RESULTS / "experiment" / "meta.json").read_text())


def bench_mm(key):
    return 1e3 * bench_meta()["geometry"][key]


@lru_cache(maxsize=None)
def sidecar(name) -> dict:
    return yaml.safe_load((DATA / f"{name}.yaml").read_text())


def fig01_length(panel, a, b):
    t = rows("fig01", panel).set_index("series")
    return float(np.hypot(*(t.loc[a, ["x", "y"]].to_numpy() - t.loc[b, ["x", "y"]].to_numpy())))


def fig22_zero_at_center():
    """the sign change of the nominal moment curve nearest theta = 0 (linear between samples)."""
    r = rows("fig22", "a", exact="theory:nominal").sort_values("x")
    x, y = r.x.to_numpy(), r.y.to_numpy()
    i = np.flatnonzero(np.sign(y[1:]) != np.sign(y[:-1]))
    roots = x[i] - y[i] * (x[i + 1] - x[i]) / (y[i + 1] - y[i])
    return roots[np.argmin(np.abs(roots))]


def fig23_releases():
    """the release angles (deg) named in the table's series, positive ascending then negative."""
    names = {re.search(r"release_([pm])(\d+)deg", s).groups() for s in rows("fig23", "a").series
             if "release_" in s}
    ang = sorted((1 if p == "p" else -1) * int(d) for p, d in names)
    return [a for a in ang if a > 0] + [a for a in ang if a < 0]


def fig23_dropped_percent():
    """missing frames of the filmed releases, percent: gaps in t against 1/frame_rate."""
    missing = total = 0
    for f in sorted(DATA.glob("release_*.csv")):
        t = pd.read_csv(f).t_ms.to_numpy()
        step = 1e3 / sidecar(f.stem)["instrument"]["frame_rate"]
        n = np.rint(np.diff(t) / step)
        missing += int(np.sum(n - 1))
        total += int(np.sum(n)) + 1
    return 100 * missing / total


def fig24_hz(which):
    """the sweep's frequency range in Hz, from the table's Omega_0 (units of sqrt(k/m))."""
    g = bench_meta()["geometry"]
    x = rows("fig24", "b", prefix="data:").x
    return (x.min() if which == "min" else x.max()) * np.sqrt(g["k"] / g["m"]) / (2 * np.pi)


def fig24_moment_Nmm():
    """M0 of results/experiment/sweeps.csv (units of 2 k l^2) in N mm."""
    g = bench_meta()["geometry"]
    m0 = pd.read_csv(RESULTS / "experiment" / "sweeps.csv").M0.unique()
    return m0 * 2 * g["k"] * g["l"] ** 2 * 1e3


def fig24_sweep_note(pattern):
    return float(re.search(pattern, sidecar("forced_sweep")["notes"]).group(1))


CHECKS.update({
    "fig01": {
        "100": (lambda: [fig01_length(p, "O", w) for p in "abc" for w in ("A", "mA")]
                + [bench_mm("l")], "="),
        "150": (lambda: [fig01_length(p, "O", "C") for p in "abc"], "="),
        "1.5": (lambda: fig01_length("a", "O", "C") / bench_mm("l"), "="),
    },
    "fig22": {
        "100": (lambda: [bench_mm(k) for k in ("a", "l", "d")] + [1e3 * synthetic.LEVER], "="),
        "150": (lambda: bench_mm("b"), "="),
        "15": (lambda: bench_mm("m"), "="),
        "40": (lambda: bench_meta()["geometry"]["k"], "="),
        "24": (lambda: [len(rows("fig22", "a", exact=f"data:{d}")) for d in ("up", "down")], "="),
        "1": (lambda: bench_meta()["nominal"]["alpha"], "="),
        "1.5": (lambda: bench_meta()["nominal"]["beta"], "="),
        "0": (fig22_zero_at_center, "="),
    },
    "fig23": {
        "60": (lambda: fig23_releases()[0], "="),
        "100": (lambda: fig23_releases()[1], "="),
        "150": (lambda: fig23_releases()[2], "="),
        "−120": (lambda: fig23_releases()[3:], "="),
        "240": (lambda: [sidecar(f.stem)["instrument"]["frame_rate"]
                         for f in DATA.glob("release_*.csv")], "="),
        "1": (lambda: [fig23_dropped_percent(), bench_meta()["nominal"]["alpha"]], "="),
        "1.5": (lambda: bench_meta()["nominal"]["beta"], "="),
    },
    "fig24": {
        "15": (fig24_moment_Nmm, "="),
        "5": (lambda: fig24_hz("min"), "="),
        "9": (lambda: fig24_hz("max"), "="),
        "60": (lambda: fig24_sweep_note(r"(\d+) forcing periods per step"), "="),
        "2": (lambda: 100 * fig24_sweep_note(r"tol ([\d.]+)"), "="),
    },
})


# -- small integers that stand in formulas or labels (configured() matches integers exactly) --
def melnikov_energy_factor():
    """c of |omega| = sqrt(c (H_s - PEN)/kappa) that reproduces the table's damping integral J
    of the heteroclinic orbits (J scales as sqrt(c); oracle PEN and damping at xi = 1)."""
    kap = cfg("ext_melnikov_exact")["kappa"]
    out = []
    for s, J in rows("ext_melnikov_exact", "J", prefix="heteroclinic").set_index("series").y.items():
        al, be, ga = (float(v.split("=")[1]) for v in s.split(":")[1].split(","))
        Hs = max(PEN(0.0, al, be, ga), PEN(np.pi, al, be, ga))   # the saddle level
        f = lambda th: damping(th, al, be, 1.0) * np.sqrt(max((Hs - PEN(th, al, be, ga)) / kap, 0))
        out.append((J / quad(f, -np.pi, np.pi, limit=200)[0]) ** 2)
    return out


def fig11_region_I_set():
    """the set whose theta2 = pi is a center (region I) in the table."""
    return [int(s[3:].split(":")[0]) for s in rows("fig11", "a").series.unique()
            if s.endswith("theta2:center")]


CHECKS["ext_melnikov_exact"]["2"] = (melnikov_energy_factor, "=")
CHECKS["fig01"]["1"] = (lambda: fig01_length("a", "O", "A") / bench_mm("l"), "=")
CHECKS["fig08"]["2"] = (lambda: fig08_pitchfork(0, 0), "=")
CHECKS["fig11"]["4"] = (fig11_region_I_set, "=")
CHECKS["fig16"]["2"] = (lambda: (rows("fig16", "b", prefix="as printed, Eq. (52)").x.abs().max()
                                 / center_x("fig16")) ** 2, "=")
CHECKS["fig18"]["2"] = (lambda: rows("fig18", "b", prefix="as printed").y.abs().max()
                        * np.sqrt(cfg("fig18")["kappa"]), "=")
CHECKS["fig20"]["2"] = (lambda: [rows("fig20", "b", exact="as printed, Eq. (62)").x.abs().max(),
                                 rows("fig20", "b", exact="as printed, Eq. (62)").y.abs().max(),
                                 (np.pi ** 2 / rows("fig20", "b", prefix="as printed, Eq. (61)")
                                  .y.abs().max()) ** 2], "=")


#: numbers of the audit's figure notes (FIGURE_EVIDENCE): row -> literal -> (value(), relation)
NOTE_CHECKS = {
    "15": {"1e-12": (fig06_branch_moment, "<=")},
    "17.theta1": {}, "17.theta2": {},
    "17.theta3": {"1.338": CHECKS["fig06"]["1.338"], "2.666": CHECKS["fig06"]["2.666"],
                  "1.175": CHECKS["fig06"]["1.175"], "2.921": CHECKS["fig06"]["2.921"],
                  "0.271": CHECKS["fig06"]["0.271"]},
    "19": {"3.4e-13": (fig08_max_K, "<=")},
    "24.B2": {"1/16": (fig10_B2_top, "<="), "0.4254": CHECKS["fig06"]["0.4254"]},
}


def ext_tangency_offsets(orbit):
    """100 (tangency / Melnikov - 1) at the tangency points of (d), Omega0 -> value."""
    d = rows("ext_tangency", "d")
    tg, mel = d[d.series == f"tangency:{orbit}"], d[d.series == f"melnikov:{orbit}"]
    return dict(zip(tg.x, 100 * (tg.y.to_numpy() / np.interp(tg.x, mel.x, mel.y) - 1)))


CHECKS["ext_tangency"] = {
    "0.3": (lambda: [abs(v) for o, v in ext_tangency_offsets("heteroclinic").items() if o <= 1],
            "<="),
    "2.9": (lambda: -ext_tangency_offsets("heteroclinic")[1.2], "="),
    "18": (lambda: -ext_tangency_offsets("heteroclinic")[1.5], "="),
    "2.5": (lambda: -ext_tangency_offsets("homoclinic")[0.4], "="),
    "0.8": (lambda: ext_tangency_offsets("homoclinic")[1.6], "="),
    "2.8": (lambda: ext_tangency_offsets("homoclinic")[1.7], "="),
}


#: not yet checked, literally (may only shrink; see the module docstring)
BACKLOG = {
}


def _caption_numbers(name):
    """The caption's numbers that need a check: all but configured values (a checked literal
    is checked even where it equals a configured value)."""
    checked = CHECKS.get(name, {})
    return [n for n in numbers((CAPTIONS / f"{name}.rst").read_text())
            if n in checked or not configured(name, n)]


def _check(literal, fn_rel):
    """A check's function returns one value or several (every place the literal stands for);
    each must satisfy the relation."""
    fn, rel = fn_rel
    got = np.atleast_1d(np.asarray(fn(), dtype=float)).ravel()
    want = value_of(literal)
    if got.size == 0 or not np.all(np.isfinite(got)):
        return False, f"no finite value computed ({got})"
    if rel == "<=":
        return bool(np.all(got <= want * (1 + 1e-12))), f"{got.max():.4g} > {literal}"
    bad = got[np.abs(got - want) > half_unit(literal) * (1 + 1e-9)]
    return bad.size == 0, f"{', '.join(f'{g:.10g}' for g in bad[:5])} is not {literal}"


CAPTION_NAMES = sorted(p.stem for p in CAPTIONS.glob("*.rst"))


@pytest.mark.parametrize("name", CAPTION_NAMES)
def test_every_caption_number_is_configured_checked_or_in_the_backlog(name):
    found = _caption_numbers(name)
    checked = CHECKS.get(name, {})
    backlog = list(BACKLOG.get(name, []))
    unexplained = []
    for n in found:
        if n in checked:
            continue
        if n in backlog:
            backlog.remove(n)
        else:
            unexplained.append(n)
    assert not unexplained, f"{name}.rst: numbers neither configured nor checked: {unexplained}"
    assert not backlog, f"{name}.rst: backlog entries no longer in the caption: {backlog}"


@pytest.mark.parametrize("name,literal", [(n, lit) for n, c in CHECKS.items() for lit in c])
def test_checked_caption_numbers_match_the_results(name, literal):
    assert literal in _caption_numbers(name), f"{name}.rst no longer says {literal}"
    ok, why = _check(literal, CHECKS[name][literal])
    assert ok, f"{name}.rst says {literal}: {why}"


def _note_numbers(row):
    text = FIGURE_EVIDENCE[row]
    figures = set(re.findall(r"\b(?:fig\d\d|ext_\w+)", text))
    return [n for n in numbers(text) if not any(configured(f, n) for f in figures)]


@pytest.mark.parametrize("row", sorted(FIGURE_EVIDENCE))
def test_every_number_of_an_audit_figure_note_is_configured_or_checked(row):
    checks = NOTE_CHECKS.get(row, {})
    unexplained = [n for n in _note_numbers(row) if n not in checks]
    assert not unexplained, f"FIGURE_EVIDENCE[{row!r}]: unchecked numbers {unexplained}"
    for literal, check in checks.items():
        assert literal in _note_numbers(row), f"FIGURE_EVIDENCE[{row!r}] no longer says {literal}"
        ok, why = _check(literal, check)
        assert ok, f"FIGURE_EVIDENCE[{row!r}] says {literal}: {why}"


def test_the_number_scan_reads_every_written_form():
    text = ("at most 1.2·10⁻¹⁵. \\|K\\| ≤ 10⁻¹²; 3.4·10⁻¹³, 1e-12, 0.125. Eq. (17) and 1/16, −1.79,"
            " 0.75εa² but not 2π")
    assert numbers(text) == ["1.2·10⁻¹⁵", "10⁻¹²", "3.4·10⁻¹³", "1e-12", "0.125", "1/16", "−1.79",
                             "0.75"]
    assert value_of("3.4·10⁻¹³") == pytest.approx(3.4e-13) and value_of("1/16") == 0.0625
    assert half_unit("0.271") == pytest.approx(5e-4)


def test_a_wrong_caption_number_fails_its_check():
    ok, _ = _check("0.272", CHECKS["fig06"]["0.271"])
    assert not ok
