"""The regions I-IV of Section 4.3 (Fig. 10), defined from the equilibrium structure.

The paper names the regions only in its Fig. 10 ("I, II and III for single stable of soft
characteristic ... region IV for double stable of double well") and its text is not
consistent about which equilibrium is the center in I-III (Sec. 4.2: "K_2 is positive for
regions I, II, III", i.e. the center is theta = pi; Sec. 5.1: small oscillations "around the
center S_1", theta = 0). The definition used here reads the equilibria of system (11) in
(-pi, pi] (`statics.equilibria`): which are centers (the wells), which saddles, which
degenerate.

  IV   double well: four equilibria; centers theta_3,4 = +-acos(.) (Eq. 17), saddles 0, pi
  I    single well at theta = pi: two equilibria; center pi, saddle 0
  II   single well at theta = 0 with alpha > beta: center 0, saddle pi
  III  single well at theta = 0 with alpha < beta: center 0, saddle pi
  B1   on the bifurcation set B1 (Eq. 24): theta = 0 is degenerate (K(0) = 0)
  B2   on the bifurcation set B2 (Eq. 24, derived): theta = pi is degenerate (K(pi) = 0)

II and III have the same structure: PEN is symmetric in alpha and beta, and they are the two
connected components of {K(0) > 0}, which the line alpha = beta (where the spring length
vanishes at theta = 0, so theta = 0 is always a cusp saddle) separates. No other structure
occurs: M_s / sin(theta) increases on (0, pi), so theta_3,4 exist iff K(0) < 0 and K(pi) < 0,
and K(0) > 0, K(pi) > 0 exclude each other. The numbering I-III is this module's convention;
the paper's figure is not available in text.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from dipteran.core.numeric import evaluate_grid
from dipteran.core.params import Params
from dipteran.statics.landscape import Equilibrium, equilibria

LABELS = ("I", "II", "III", "IV", "B1", "B2")
#: |K(0)|, |K(pi)| or |cos(theta_3) -+ 1| below this in the float map: decided by `region`
AMBIGUOUS = 1e-9


@dataclass(frozen=True)
class Region:
    """The region of one parameter point and the structure it was read from.

    centers, saddles, degenerate: the equilibrium labels of Eq. (17) ("theta1" = 0,
    "theta2" = pi, "theta3", "theta4"); wells = centers. K1, K2: stiffness at 0 and pi
    (Eq. 21, derived; K1 = -inf at the cusp alpha = beta).
    """

    label: str
    centers: tuple[str, ...]
    saddles: tuple[str, ...]
    degenerate: tuple[str, ...]
    K1: float
    K2: float
    equilibria: tuple[Equilibrium, ...]


def region(p: Params) -> Region:
    """The region (I-IV, or B1/B2 on a bifurcation set) of p; see the module docstring.

    Exact for the given floats: the equilibria and their kinds are decided at 60 digits.
    """
    eqs = tuple(equilibria(p))
    centers = tuple(e.label for e in eqs if e.kind == "center")
    saddles = tuple(e.label for e in eqs if e.kind == "saddle")
    degenerate = tuple(e.label for e in eqs if e.degenerate)
    k = {e.label: e.stiffness for e in eqs}
    label = _label(frozenset(centers), frozenset(degenerate), len(eqs), p.alpha, p.beta)
    return Region(label, centers, saddles, degenerate, k["theta1"], k["theta2"], eqs)


def _label(centers: frozenset, degenerate: frozenset, count: int, alpha, beta) -> str:
    """The one rule from structure to label (used by `region` and `region_map`)."""
    if "theta1" in degenerate:
        return "B1"
    if "theta2" in degenerate:
        return "B2"
    if count == 4 and centers == {"theta3", "theta4"}:
        return "IV"
    if count == 2 and centers == {"theta2"}:
        return "I"
    if count == 2 and centers == {"theta1"}:
        return "II" if alpha > beta else "III"
    raise ValueError(f"no region for the equilibrium structure centers = {sorted(centers)}, "
                     f"{count} equilibria, degenerate = {sorted(degenerate)} "
                     f"(alpha = {alpha}, beta = {beta})")


def region_map(alpha, beta, gamma: float) -> np.ndarray:
    """Region labels over a grid: alpha, beta broadcast (e.g. from meshgrid), one gamma.

    The structure is read vectorised from the derived K(0), K(pi), cos(theta_3) and K(theta_3)
    (the same tests as `statics.equilibria`); where a float value is within AMBIGUOUS of a
    decision boundary the point is handed to `region`, which decides it at 60 digits.
    """
    A, B = np.broadcast_arrays(np.asarray(alpha, float), np.asarray(beta, float))
    kw = dict(alpha=A, beta=B, gamma=gamma)
    with np.errstate(divide="ignore", invalid="ignore"):
        k1 = evaluate_grid("K1", 0.0, **kw)
        k2 = evaluate_grid("K2", 0.0, **kw)
        c3 = evaluate_grid("cos_theta3", 0.0, **kw)
        k3 = evaluate_grid("K3", 0.0, **kw)
    k1 = np.where(A == B, -np.inf, k1)                   # the cusp: theta = 0 is a saddle
    pair = evaluate_grid("theta3_exists", 0.0, **kw) > 0      # Eq. (17), derived
    ambiguous = ((np.abs(k1) < AMBIGUOUS) | (np.abs(k2) < AMBIGUOUS)
                 | (np.abs(np.abs(c3) - 1) < AMBIGUOUS) | (pair & ~(np.abs(k3) >= AMBIGUOUS)))
    out = np.empty(A.shape, dtype="<U3")
    for i in np.ndindex(A.shape):
        if ambiguous[i]:
            out[i] = region(Params(float(A[i]), float(B[i]), gamma)).label
            continue
        centers = {"theta1"} if k1[i] > 0 else set()
        centers |= {"theta2"} if k2[i] > 0 else set()
        centers |= {"theta3", "theta4"} if pair[i] and k3[i] > 0 else set()
        out[i] = _label(frozenset(centers), frozenset(), 4 if pair[i] else 2, A[i], B[i])
    return out


# -- the region map as a chunked sweep (pipeline.chunks): item k = i_gamma * n_beta + i_beta,
#    one table row holding the labels along alpha
GRID_COLUMNS = ["index", "gamma", "beta", "labels"]


def grid_axes(cfg: dict):
    """The gammas and the alpha, beta axes of a region-map block {gammas, alpha, beta}."""
    return (list(cfg["gammas"]),
            *(np.linspace(cfg[k]["min"], cfg[k]["max"], cfg[k]["n"]) for k in ("alpha", "beta")))


def grid_rows(cfg: dict, lo: int, hi: int) -> pd.DataFrame:
    """Rows lo..hi-1 of the map (row k = i_gamma * n_beta + i_beta), each the labels along
    alpha as runs "LABEL:COUNT ..." (`region_map` of that one row)."""
    gammas, a, b = grid_axes(cfg)
    rows = []
    for k in range(lo, hi):
        g, beta = gammas[k // len(b)], b[k % len(b)]
        lab = region_map(a, beta, g)
        starts = np.flatnonzero(np.r_[True, lab[1:] != lab[:-1]])
        counts = np.diff(np.r_[starts, len(lab)])
        rows.append((k, g, beta, " ".join(f"{lab[s]}:{c}" for s, c in zip(starts, counts))))
    return pd.DataFrame(rows, columns=GRID_COLUMNS)


def grid_labels(table: pd.DataFrame, cfg: dict) -> list[np.ndarray]:
    """The (n_beta, n_alpha) label array of each gamma from the gathered rows."""
    gammas, a, b = grid_axes(cfg)
    if len(table) != len(gammas) * len(b):
        raise ValueError(f"region map table: {len(table)} rows, expected "
                         f"{len(gammas)} gammas x {len(b)} betas = {len(gammas) * len(b)}")
    out = []
    for runs in table.sort_values("index")["labels"]:
        row = [lab for run in runs.split() for lab, c in [run.split(":")] for _ in range(int(c))]
        if len(row) != len(a):
            raise ValueError(f"region map table: a row holds {len(row)} labels, expected "
                             f"{len(a)} (alpha.n)")
        out.append(row)
    return list(np.array(out, dtype="<U3").reshape(len(gammas), len(b), len(a)))
