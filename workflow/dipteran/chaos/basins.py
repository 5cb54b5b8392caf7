"""Basins of attraction of the double well of system (10) at the stroboscopic phase T = 0, and
how fractal their boundaries are.

Each start (theta0, omega0) of an n x n grid is run for `periods` forcing periods by the RK4
ensemble kernel; over the last TAIL periods theta (wrapped into (-pi, pi]) is sampled SAMPLES
times per period.  The start belongs to the right well's attractor (label 1) if every sample has
theta > 0, to the left well's (0) if every sample has theta < 0, else to 'cross' (2): an orbit
around both wells or over the saddles, periodic or chaotic.

Fractalisation, from the labelled grid alone (no extra integration):
  * uncertainty exponent (Grebogi, McDonald, Ott & Yorke 1983): the fraction f(eps) of starts
    whose label differs from that of a neighbour eps = k cells away (k = 1, 2, 4, ...) scales as
    eps^a; a = 1 for a smooth boundary, a < 1 for a fractal one of dimension 2 - a;
  * basin entropy (Daza et al. 2016): the mean Gibbs entropy S_b of the labels in boxes of
    BOX x BOX cells, and S_bb over the boxes that straddle a boundary; S_bb > ln 2 is a
    sufficient condition for a fractal boundary.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from dipteran.chaos.lyapunov import rk4_step
from dipteran.core.params import Params
from dipteran.integrate import kernels

TAIL, SAMPLES = 4, 8
LABELS = {0: "left well", 1: "right well", 2: "cross"}
BOX = 5


def axes(grid: dict, window: dict):
    """theta0 and omega0 axes of the n x n start grid over the window (cell centres)."""
    n = grid["n"]
    out = []
    for key in ("theta", "omega"):
        lo, hi = window[key]
        out.append(lo + (hi - lo) * (np.arange(n) + 0.5) / n)
    return tuple(out)


def labels(p: Params, y0s: np.ndarray, periods: int, steps_per_period: int) -> np.ndarray:
    """The attractor label (0 left, 1 right, 2 cross) of each start y0s (N, 2) at p."""
    if periods <= TAIL:
        raise ValueError(f"periods = {periods}: must be > {TAIL} (the classified tail)")
    T = 2 * np.pi / p.Omega
    t = np.concatenate([[0.0, (periods - TAIL) * T],
                        (periods - TAIL) * T + T * np.arange(1, TAIL * SAMPLES + 1) / SAMPLES])
    n = len(y0s)
    out = np.empty((n, t.size, 2))
    pars = np.tile(p.values(), (n, 1))
    kernels.rk4_ensemble(np.ascontiguousarray(y0s, dtype=float), pars, t,
                         rk4_step(T, steps_per_period), out)
    th = np.angle(np.exp(1j * out[:, 2:, 0]))            # wrapped into (-pi, pi]
    lab = np.full(n, 2, dtype=np.int64)
    lab[np.all(th > 0, axis=1)] = 1
    lab[np.all(th < 0, axis=1)] = 0
    return lab


def compute(p: Params, cases: list, grid: dict, window: dict, lo: int, hi: int,
            steps_per_period: int) -> pd.DataFrame:
    """Rows lo..hi-1 (case-major, then omega0, then theta0) of every case's basin grid."""
    th, om = axes(grid, window)
    n2 = len(th) * len(om)
    ks = np.arange(lo, hi)
    frames = []
    for c in np.unique(ks // n2):
        kk = ks[ks // n2 == c]
        r = kk % n2
        y0 = np.column_stack([th[r % len(th)], om[r // len(th)]])
        case = cases[c]
        lab = labels(p.replace(M0=case["M0"]), y0, grid["periods"], steps_per_period)
        frames.append(pd.DataFrame({"index": kk, "case": case["name"], "theta0": y0[:, 0],
                                    "omega0": y0[:, 1], "label": lab}))
    return pd.concat(frames, ignore_index=True)


def uncertainty(lab: np.ndarray, ks=(1, 2, 4, 8)):
    """(k, f(k), exponent a): the fraction of cells whose label differs from a neighbour k
    cells away along theta or omega (both directions), and the slope of log f against log k."""
    lab = np.asarray(lab)
    f = []
    for k in ks:
        diff = np.zeros(lab.shape, dtype=bool)
        diff[:, :-k] |= lab[:, :-k] != lab[:, k:]
        diff[:, k:] |= lab[:, k:] != lab[:, :-k]
        diff[:-k, :] |= lab[:-k, :] != lab[k:, :]
        diff[k:, :] |= lab[k:, :] != lab[:-k, :]
        f.append(diff[max(ks):-max(ks), max(ks):-max(ks)].mean())
    f = np.array(f)
    a = np.polyfit(np.log(ks), np.log(f), 1)[0] if np.all(f > 0) else np.nan
    return np.array(ks), f, float(a)


def basin_entropy(lab: np.ndarray, box: int = BOX):
    """(S_b, S_bb): basin entropy and boundary basin entropy of a labelled grid."""
    lab = np.asarray(lab)
    m = (lab.shape[0] // box) * box, (lab.shape[1] // box) * box
    boxes = lab[:m[0], :m[1]].reshape(m[0] // box, box, m[1] // box, box).swapaxes(1, 2)
    boxes = boxes.reshape(-1, box * box)
    S, boundary = [], []
    for b in boxes:
        _, counts = np.unique(b, return_counts=True)
        q = counts / counts.sum()
        S.append(float(-(q * np.log(q)).sum()))
        boundary.append(len(counts) > 1)
    S, boundary = np.array(S), np.array(boundary)
    return float(S.mean()), float(S[boundary].mean()) if boundary.any() else 0.0
