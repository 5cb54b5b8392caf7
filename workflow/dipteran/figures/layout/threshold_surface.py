"""The part of a Melnikov threshold surface M0 = xi R(Omega) under the top of the M0 axis
(Figs. 17, 19, 21, panels (a) and (c)).

At fixed Omega the first-order threshold is linear in the damping, M0_crit = xi R(Omega):
the corrected Melnikov functions are -2 xi J + M0 F cos(Omega T0) (`chaos.melnikov`), the
printed R1-R3 of Eqs. (54), (59), (64) are xi_0 times a function of Omega_0, and the full
model's J/|F| does not depend on xi (`chaos.melnikov_exact`).  So the part of the surface
with M0 <= M0_max is the strip xi_min <= xi <= xi_top(Omega) = min(xi_max, M0_max/R), and
sampling xi on that strip, column by column, puts the surface's far edge exactly on
M0 = M0_max (or xi = xi_max).  Cutting a rectangular Omega-xi grid at M0_max instead leaves a
flat top with a saw-tooth edge one grid cell wide."""
from __future__ import annotations

import numpy as np


def xi_top(R, xi_max: float, M0_max: float) -> np.ndarray:
    """min(xi_max, M0_max/R) for each R, with the limits made explicit: R = 0 (no threshold)
    gives xi_max, R = +inf (the forcing integral F = 0, a pole of R) gives 0; R < 0 or NaN
    (no threshold on the M0 >= 0 axis) gives NaN."""
    R = np.asarray(R, dtype=float)
    top = np.full(R.shape, np.nan)
    ok = R >= 0                                   # False for NaN
    with np.errstate(divide="ignore"):
        top[ok] = np.minimum(xi_max, M0_max / R[ok])  # M0_max/0 = inf, M0_max/inf = 0
    return top


def strip(Omega, R, xi_min: float, xi_max: float, n: int, M0_max: float):
    """(W, X, Z), arrays of shape (n, len(Omega)): column j samples xi evenly from xi_min to
    xi_top(Omega_j) and Z = xi R(Omega_j) <= M0_max, its last row on M0 = M0_max or
    xi = xi_max.  At a pole (R = inf) the strip shrinks to the segment xi = 0, 0 <= M0 <=
    M0_max, the limit of its neighbours.  Columns with no part under M0_max (R < 0, R NaN,
    or xi_min R > M0_max) are NaN, left out of a surface plot."""
    Om, R = np.asarray(Omega, dtype=float), np.asarray(R, dtype=float)
    if Om.ndim != 1 or R.shape != Om.shape:
        raise ValueError(f"strip: Omega and R must be 1-D of one length, got shapes "
                         f"{Om.shape} and {R.shape}")
    if not 0 <= xi_min < xi_max:
        raise ValueError(f"strip: xi range [{xi_min}, {xi_max}]: need 0 <= min < max")
    if not M0_max > 0:
        raise ValueError(f"strip: M0_max = {M0_max}: must be > 0")
    if int(n) != n or n < 2:
        raise ValueError(f"strip: n = {n}: must be an integer >= 2")
    edge = xi_top(R, xi_max, M0_max)
    edge[edge < xi_min] = np.nan
    u = np.linspace(0.0, 1.0, int(n))[:, None]
    X = xi_min + u * (edge - xi_min)[None, :]
    with np.errstate(invalid="ignore"):
        Z = X * R[None, :]
    pole = np.isinf(R) & np.isfinite(edge)        # xi = 0 there: M0 = 0 * inf, take the limit
    Z[:, pole] = u * M0_max
    W = np.broadcast_to(Om[None, :], X.shape).copy()
    return W, X, Z
