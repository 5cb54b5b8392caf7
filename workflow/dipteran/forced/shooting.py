"""Periodic orbits of the forced full model (10) by shooting, their continuation and stability.

The stroboscopic map P(y0) = y(nu 2 pi/Omega0) of an orbit started at T = 0 in y0 = (theta,
omega) (forcing M0 sin(Omega0 T + phi)) is integrated by the adaptive DOP853 kernel with the
tangent-linear system, which gives the monodromy matrix Phi = dP/dy0 from the variational
equations.  An nu T-periodic orbit is a zero of G(y0) = P(y0) - y0, found by Newton with
Phi - I.  Its Floquet multipliers are the eigenvalues of Phi: the orbit is stable when both lie
inside the unit circle; a real multiplier through +1 is a fold (saddle-node), through -1 a
period doubling.  (det Phi = exp(-int C/kappa dT) < 1 by Liouville, so no Neimark-Sacker.)
`continue_orbits` follows orbits in Omega0 or M0 by pseudo-arclength; the column dP/dlambda
of the extended Jacobian is a central difference (only the monodromy enters stability).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dipteran.integrate import continuation
from dipteran.integrate.simulate import simulate
from dipteran.core.params import Params

PARAMETERS = ("Omega", "M0")
#: integration tolerances of the shooting (periodic to ~1e-11 after Newton)
RTOL, ATOL = 1e-12, 1e-13
SAMPLES = 256                 # time samples per forcing period for amplitudes


def _check_params(p):
    if not isinstance(p, Params):
        raise ValueError(f"p: must be a dipteran.Params, got {type(p).__name__}")
    if p.M0 == 0:
        raise ValueError("p.M0 = 0: the forced orbits need M0 > 0 (the forcing fixes the phase)")


def _check_multiple(nu):
    if isinstance(nu, bool) or not isinstance(nu, (int, np.integer)) or not 1 <= nu <= 16:
        raise ValueError(f"period_multiple = {nu!r}: must be an integer in 1..16 "
                         f"(the orbit's period in forcing periods)")
    return int(nu)


def _guess(guess) -> np.ndarray:
    if hasattr(guess, "initial_point"):          # an HBSolution
        guess = guess.initial_point()
    elif hasattr(guess, "y0"):                   # a PeriodicOrbit
        guess = guess.y0
    y = np.asarray(guess, dtype=float)
    if y.shape != (2,) or not np.all(np.isfinite(y)):
        raise ValueError(f"guess: must be a finite (theta, omega) pair, a PeriodicOrbit or an "
                         f"HBSolution; got {guess!r}")
    return y


def strobe(p: Params, y0, nu: int = 1, tangent: bool = True):
    """P(y0) and (if tangent) Phi = dP/dy0 after nu forcing periods from T = 0."""
    T = nu * 2 * np.pi / p.Omega
    tr = simulate(p, y0, T, t_eval=[T], rtol=RTOL, atol=ATOL, tangent=tangent)
    return tr.y[-1], (tr.Phi[-1] if tangent else None)


@dataclass(frozen=True)
class OrbitSummary:
    """Amplitudes of one orbit from SAMPLES points per forcing period: half peak-to-peak of
    theta, the amplitude of its component at the forcing frequency, the mean, min and max."""

    half_p2p: float
    fundamental: float
    mean: float
    theta_min: float
    theta_max: float


def summarize(p: Params, y0, nu: int = 1) -> OrbitSummary:
    """Sample the orbit from y0 over nu forcing periods and measure it."""
    T = nu * 2 * np.pi / p.Omega
    n = SAMPLES * nu
    t = np.linspace(0.0, T, n + 1)            # ends exactly at T
    th = simulate(p, y0, T, t_eval=t, rtol=RTOL, atol=ATOL).theta[:-1]
    F = np.fft.rfft(th) / n
    return OrbitSummary(0.5 * float(th.max() - th.min()), float(2 * abs(F[nu])), float(F[0].real),
                        float(th.min()), float(th.max()))


@dataclass(frozen=True)
class PeriodicOrbit:
    """An nu T-periodic orbit (T = 2 pi/Omega0) of system (10) at parameters p.

    y0: (theta, omega) at T = 0; monodromy Phi over nu T; multipliers its eigenvalues;
    residual |P(y0) - y0|; amplitudes as in OrbitSummary."""

    p: Params
    period_multiple: int
    y0: np.ndarray
    monodromy: np.ndarray
    multipliers: np.ndarray
    stable: bool
    residual: float
    iterations: int
    half_p2p: float
    fundamental: float
    mean: float

    @property
    def period(self) -> float:
        return self.period_multiple * 2 * np.pi / self.p.Omega


def _orbit(p, y0, nu, Phi, residual, iterations) -> PeriodicOrbit:
    mult = np.linalg.eigvals(Phi)
    mult = mult[np.argsort(-np.abs(mult))]
    s = summarize(p, y0, nu)
    return PeriodicOrbit(p, nu, np.array(y0, float), Phi, mult, bool(np.max(np.abs(mult)) < 1),
                         float(residual), iterations, s.half_p2p, s.fundamental, s.mean)


def periodic_orbit(p: Params, guess, period_multiple: int = 1, tol: float = 1e-11,
                   max_iter: int = 40) -> PeriodicOrbit:
    """A period_multiple x T periodic orbit near `guess` ((theta, omega) at T = 0, an
    HBSolution or a PeriodicOrbit) by Newton on the stroboscopic map, with step halving.
    Raises RuntimeError if Newton does not reach |P(y0) - y0| < tol."""
    _check_params(p)
    nu = _check_multiple(period_multiple)
    if not (isinstance(tol, float) and 0 < tol < 1e-3):
        raise ValueError(f"tol = {tol!r}: must be a float in (0, 1e-3)")
    y = _guess(guess)
    P, Phi = strobe(p, y, nu)
    G = P - y
    for it in range(1, max_iter + 1):
        dy = np.linalg.solve(Phi - np.eye(2), -G)
        lam = 1.0
        while True:
            try:
                P_new, Phi_new = strobe(p, y + lam * dy, nu)
                G_new = P_new - (y + lam * dy)
                if np.linalg.norm(G_new) < np.linalg.norm(G) or lam < 1e-3:
                    break
            except RuntimeError:
                if lam < 1e-3:
                    raise
            lam *= 0.5
        y, G, Phi = y + lam * dy, G_new, Phi_new
        if np.linalg.norm(G) < tol:
            return _orbit(p, y, nu, Phi, np.linalg.norm(G), it)
    raise RuntimeError(f"periodic_orbit: Newton did not converge at {p} (period multiple "
                       f"{nu}): |P(y0) - y0| = {np.linalg.norm(G):.3g} after {max_iter} "
                       f"iterations from {_guess(guess)}")


@dataclass(frozen=True)
class BifurcationPoint:
    """A fold ('fold': a multiplier through +1, the branch turns back in the parameter) or a
    period doubling ('period_doubling': a multiplier through -1), located on a branch."""

    kind: str
    value: float
    y0: np.ndarray
    half_p2p: float
    fundamental: float
    multipliers: np.ndarray


@dataclass(frozen=True)
class OrbitBranch:
    """A continued branch of period_multiple x T periodic orbits, one row per point.

    parameter: 'Omega' or 'M0'; values: its values; y0 (n, 2) the orbits' initial points;
    half_p2p, fundamental, mean (n,); multipliers (n, 2) complex; stable (n,); folds and
    period_doublings: the located BifurcationPoints; stop: why the continuation ended."""

    p: Params
    parameter: str
    period_multiple: int
    values: np.ndarray
    y0: np.ndarray
    half_p2p: np.ndarray
    fundamental: np.ndarray
    mean: np.ndarray
    multipliers: np.ndarray
    stable: np.ndarray
    folds: tuple[BifurcationPoint, ...]
    period_doublings: tuple[BifurcationPoint, ...]
    stop: str

    def params_at(self, i: int) -> Params:
        return self.p.replace(**{self.parameter: float(self.values[i])})

    def orbit(self, i: int) -> PeriodicOrbit:
        """The orbit at branch point i (Newton-polished)."""
        return periodic_orbit(self.params_at(i), self.y0[i], self.period_multiple)


def _extended_residual(p: Params, parameter: str, nu: int):
    """y = (theta0, omega0, lambda) -> (G, [Phi - I, dP/dlambda])."""
    def residual(y):
        lam = float(y[-1])
        h = 1e-6 * max(1.0, abs(lam))
        if lam - h <= 0:                   # outside the parameter's domain: a failed step
            return np.full(2, np.nan), np.full((2, 3), np.nan)
        q = p.replace(**{parameter: lam})
        try:
            P, Phi = strobe(q, y[:2], nu)
            Pp, _ = strobe(q.replace(**{parameter: lam + h}), y[:2], nu, tangent=False)
            Pm, _ = strobe(q.replace(**{parameter: lam - h}), y[:2], nu, tangent=False)
        except RuntimeError:               # the kernel gave up (a step far off the branch)
            return np.full(2, np.nan), np.full((2, 3), np.nan)
        dP = (Pp - Pm) / (2 * h)
        return P - y[:2], np.column_stack([Phi - np.eye(2), dP])
    return residual


def _monodromy(p, parameter, nu, y):
    return strobe(p.replace(**{parameter: float(y[-1])}), y[:2], nu)[1]


def continue_orbits(p: Params, parameter: str, range, guess, period_multiple: int = 1,
                    ds: float = 0.01, ds_max: float = 0.02, max_points: int = 3000,
                    tol: float = 1e-10, direction: float = +1.0) -> OrbitBranch:
    """Continue period_multiple x T orbits of system (10) in `parameter` ('Omega' or 'M0')
    over `range` = (min, max), from the orbit near `guess` at p (whose parameter value must
    lie in range), by pseudo-arclength; direction +1/-1 is the initial sense of the parameter.
    Folds and period doublings are located on the branch (secant on the step length)."""
    _check_params(p)
    if parameter not in PARAMETERS:
        raise ValueError(f"parameter = {parameter!r}: must be one of {PARAMETERS}")
    nu = _check_multiple(period_multiple)
    try:
        lo, hi = (float(v) for v in range)
    except (TypeError, ValueError):
        raise ValueError(f"range = {range!r}: must be a pair (min, max) of numbers") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise ValueError(f"range = {range!r}: must satisfy 0 < min < max")
    start = getattr(p, parameter)
    if not lo <= start <= hi:
        raise ValueError(f"range = {range!r}: must contain the start value p.{parameter} = {start}")
    if not (0 < ds <= ds_max):
        raise ValueError(f"ds = {ds!r}, ds_max = {ds_max!r}: must satisfy 0 < ds <= ds_max")
    if direction not in (-1, 1, -1.0, 1.0):
        raise ValueError(f"direction = {direction!r}: must be +1 or -1")
    orb0 = periodic_orbit(p, guess, nu)
    residual = _extended_residual(p, parameter, nu)
    path = continuation.continue_path(residual, np.append(orb0.y0, start), direction,
                                      (lo, hi), ds, 1e-7, ds_max, max_points, tol)
    Y, Tg = np.array(path.y), np.array(path.t)
    phis = [_monodromy(p, parameter, nu, y) for y in Y]
    mult = np.array([sorted(np.linalg.eigvals(F), key=lambda m: -abs(m)) for F in phis])
    summ = [summarize(p.replace(**{parameter: float(y[-1])}), y[:2], nu) for y in Y]

    def located(kind, test):
        vals = np.array([test(F, t) for F, t in zip(phis, Tg)])
        out = []
        for i in np.nonzero(np.sign(vals[1:]) * np.sign(vals[:-1]) < 0)[0]:
            ds_i = float(Tg[i] @ (Y[i + 1] - Y[i]))
            yb, _ = continuation.locate(
                residual, Y[i], Tg[i], ds_i,
                lambda y, t: test(_monodromy(p, parameter, nu, y), t), tol)
            F = _monodromy(p, parameter, nu, yb)
            sb = summarize(p.replace(**{parameter: float(yb[-1])}), yb[:2], nu)
            out.append(BifurcationPoint(kind, float(yb[-1]), yb[:2].copy(), sb.half_p2p,
                                        sb.fundamental, np.linalg.eigvals(F)))
        return tuple(out)

    folds = located("fold", lambda F, t: t[-1])
    pds = located("period_doubling", lambda F, t: np.linalg.det(F + np.eye(2)))
    return OrbitBranch(p, parameter, nu, Y[:, -1], Y[:, :2],
                       np.array([s.half_p2p for s in summ]),
                       np.array([s.fundamental for s in summ]),
                       np.array([s.mean for s in summ]), mult,
                       np.max(np.abs(mult), axis=1) < 1, folds, pds, path.stop)
