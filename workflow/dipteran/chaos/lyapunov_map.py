"""The largest Lyapunov exponent of system (10) over an (Omega0, M0) grid at fixed xi.

Point k of the grid (Omega-major: k = i_Omega * n_M0 + i_M0) is started from `initial`
states drawn uniformly from |theta| < pi, |omega| < 1 by a generator seeded with (seed, k),
so a point's result depends only on the configuration and k, never on the chunk it is computed
in.  Each start is run through `transient` forcing periods and measured over `periods`
(`chaos.lyapunov.spectrum_rows`, RK4); the point keeps the start with the largest lambda_1.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from dipteran.chaos.lyapunov import batch_means, rk4_step, spectrum_rows
from dipteran.core.params import Params
from dipteran.pipeline.io import known_digits

COLUMNS = ["index", "Omega", "M0", "lambda1", "lambda2", "error1", "error2", "start"]


def axes(grid: dict):
    """The Omega0 and M0 axes of a grid block {Omega: {min, max, n}, M0: {min, max, n}}."""
    return tuple(np.linspace(grid[k]["min"], grid[k]["max"], grid[k]["n"])
                 for k in ("Omega", "M0"))


def starts(k: int, initial: int, seed: int) -> np.ndarray:
    """The `initial` start states of grid point k (reproducible, independent of chunking)."""
    rng = np.random.default_rng([seed, k])
    return np.column_stack([rng.uniform(-np.pi, np.pi, initial), rng.uniform(-1, 1, initial)])


def compute(p: Params, grid: dict, lo: int, hi: int, steps_per_period: int,
            segments: int, seed: int) -> pd.DataFrame:
    """Rows lo..hi-1 of the map at p (alpha, beta, gamma, kappa, xi; M0, Omega from the grid)."""
    Om, M0 = axes(grid)
    ks = np.arange(lo, hi)
    n_ic = grid["initial"]
    rows = []
    for iO in np.unique(ks // len(M0)):              # one ensemble call per forcing period
        kk = ks[ks // len(M0) == iO]
        pars = np.tile(p.replace(Omega=float(Om[iO])).values(), (len(kk) * n_ic, 1))
        pars[:, 5] = np.repeat(M0[kk % len(M0)], n_ic)
        y0 = np.concatenate([starts(int(k), n_ic, seed) for k in kk])
        T = 2 * np.pi / Om[iO]
        inc, _, _ = spectrum_rows(pars, y0, grid["periods"], grid["transient"],
                                  rk4_step(T, steps_per_period))
        lam, err = batch_means(inc, T, segments)          # (N, 2) each
        lam, err = lam.reshape(len(kk), n_ic, 2), err.reshape(len(kk), n_ic, 2)
        for j, k in enumerate(kk):
            lam_k = np.where(np.isfinite(lam[j, :, 0]), lam[j, :, 0], -np.inf)
            b = int(np.argmax(lam_k))
            rows.append((int(k), Om[iO], M0[k % len(M0)], *lam[j, b], *err[j, b], b))
    table = pd.DataFrame(rows, columns=COLUMNS)
    for k in ("1", "2"):                  # a chaotic exponent is known to its batch-means error
        table[f"lambda{k}"], table[f"error{k}"] = known_digits(table[f"lambda{k}"],
                                                               table[f"error{k}"])
    return table
