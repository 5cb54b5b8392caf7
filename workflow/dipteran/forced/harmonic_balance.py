"""Multi-harmonic balance of the full forced model (10) by alternating frequency-time (AFT).

theta(tau) = c0 + sum_{k=1..H} (a_k cos k tau + b_k sin k tau),  tau = Omega0 T,
with the constant term c0 because the wells are off-centre.  The residual

    r(tau) = kappa Omega0^2 theta'' + C(theta) Omega0 theta' + M_s(theta) - M0 sin(tau + phi)

(' = d/dtau; C the geometric damping coefficient and M_s the moment, both the derived
expressions of model.derived(), non-polynomial) is sampled at N equally spaced tau and
projected on the harmonics 0..H by an FFT.  The Jacobian is analytic: the time-domain
derivatives dC/dtheta, dM_s/dtheta (also derived) times the basis functions, projected by the
same FFT.  Newton solves R(z) = 0; `continue_hb` follows the solution in Omega0 by
pseudo-arclength.  Stability: Hill's method (Floquet exponents from the quadratic eigenvalue
problem of the linearisation in the same Fourier basis).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from dipteran.integrate import continuation
from dipteran.core.numeric import numpy_fn
from dipteran.core.params import Params


def samples(H: int) -> int:
    """Time samples per period for H harmonics: a power of 2 >= 16 (H + 1), >= 64, so that
    the products of the non-polynomial terms with harmonics up to 2H are resolved."""
    return int(2 ** np.ceil(np.log2(max(64, 16 * (H + 1)))))


def _check(p: Params, H):
    if not isinstance(p, Params):
        raise ValueError(f"p: must be a dipteran.Params, got {type(p).__name__}")
    if isinstance(H, bool) or not isinstance(H, (int, np.integer)) or not 1 <= H <= 200:
        raise ValueError(f"H = {H!r}: must be an integer number of harmonics in 1..200")


@lru_cache(maxsize=32)
def _aft(H: int, N: int | None = None) -> "_AFT":
    return _AFT(H, N)


class _AFT:
    """Basis, time samples and the derived terms for one H (build through _aft: cached)."""

    def __init__(self, H: int, N: int | None = None):
        self.H, self.N = H, N or samples(H)
        self.tau = 2 * np.pi * np.arange(self.N) / self.N
        k = np.arange(1, H + 1)
        E = np.empty((self.N, 2 * H + 1))
        dE = np.zeros_like(E)
        ddE = np.zeros_like(E)
        E[:, 0] = 1.0
        kt = np.outer(self.tau, k)
        E[:, 1::2], E[:, 2::2] = np.cos(kt), np.sin(kt)
        dE[:, 1::2], dE[:, 2::2] = -k * np.sin(kt), k * np.cos(kt)
        ddE[:, 1::2], ddE[:, 2::2] = -k**2 * np.cos(kt), -k**2 * np.sin(kt)
        self.E, self.dE, self.ddE = E, dE, ddE
        self.C, self.dC = numpy_fn("damping_coefficient"), numpy_fn("damping_coefficient@1")
        self.M, self.dM = numpy_fn("moment"), numpy_fn("moment@1")

    def project(self, r: np.ndarray) -> np.ndarray:
        """Fourier coefficients (c0, a1, b1, ..., aH, bH) of samples r (N,) or (N, m)."""
        F = np.fft.rfft(r, axis=0)[: self.H + 1] / self.N
        out = np.empty((2 * self.H + 1,) + r.shape[1:])
        out[0] = F[0].real
        out[1::2], out[2::2] = 2 * F[1:].real, -2 * F[1:].imag
        return out

    def terms(self, z, p: Params):
        th = self.E @ z
        args = p.values()
        pv = lambda f: np.broadcast_to(f(th, 0.0, 0.0, *args), th.shape)
        return th, self.dE @ z, self.ddE @ z, pv(self.C), pv(self.dC), pv(self.M), pv(self.dM)

    def residual(self, z, p: Params, jacobian=True):
        """R(z) and dR/d(z, Omega0) at Omega0 = p.Omega."""
        W = p.Omega
        th, th1, th2, C, dC, M, dM = self.terms(z, p)
        r = p.kappa * W**2 * th2 + C * W * th1 + M - p.M0 * np.sin(self.tau + p.phi)
        R = self.project(r)
        if not jacobian:
            return R, None
        dr = (dC * W * th1 + dM)[:, None] * self.E + (C * W)[:, None] * self.dE \
            + p.kappa * W**2 * self.ddE
        dr_dW = 2 * p.kappa * W * th2 + C * th1
        return R, np.column_stack([self.project(dr), self.project(dr_dW)])


@dataclass(frozen=True)
class HBSolution:
    """A harmonic-balance solution: coefficients z = (c0, a1, b1, ..., aH, bH) at Omega0."""

    H: int
    Omega: float
    z: np.ndarray
    residual: float          # max |R| of the projected residual
    iterations: int

    @property
    def fundamental(self) -> float:
        """Amplitude of the first harmonic, sqrt(a1^2 + b1^2)."""
        return float(np.hypot(self.z[1], self.z[2]))

    def theta(self, tau) -> np.ndarray:
        return theta_of(self.z, tau)

    def initial_point(self) -> np.ndarray:
        """(theta, dtheta/dT) at T = 0 (tau = 0): the shooting guess."""
        k = np.arange(1, self.H + 1)
        return np.array([self.z[0] + self.z[1::2].sum(), self.Omega * (k * self.z[2::2]).sum()])


def coefficients(theta_fn, H: int) -> np.ndarray:
    """Coefficients (c0, a1, b1, ..., aH, bH) of the 2 pi-periodic theta_fn(tau) (sampled)."""
    aft = _aft(H)
    return aft.project(np.asarray(theta_fn(aft.tau), float))


def theta_of(z: np.ndarray, tau) -> np.ndarray:
    """theta(tau) of the coefficients z."""
    tau = np.asarray(tau, float)
    H = (len(z) - 1) // 2
    k = np.arange(1, H + 1)
    kt = np.multiply.outer(tau, k)
    return z[0] + np.cos(kt) @ z[1::2] + np.sin(kt) @ z[2::2]


def pad(z: np.ndarray, H: int) -> np.ndarray:
    """Coefficients z extended with zeros (or truncated) to H harmonics."""
    out = np.zeros(2 * H + 1)
    n = min(len(z), len(out))
    out[:n] = z[:n]
    return out


def solve(p: Params, H: int, guess, tol: float = 1e-11, max_iter: int = 50) -> HBSolution:
    """Newton (with step halving) for the H-harmonic balance at Omega0 = p.Omega.

    guess: coefficients (any length; padded to H) or a previous HBSolution."""
    _check(p, H)
    z = pad(np.asarray(getattr(guess, "z", guess), float), H)
    aft = _aft(H)
    R, J = aft.residual(z, p)
    norm = np.max(np.abs(R))
    for it in range(1, max_iter + 1):
        dz = np.linalg.lstsq(J[:, :-1], -R, rcond=None)[0]
        lam = 1.0
        while lam > 1e-4:
            R_new, J_new = aft.residual(z + lam * dz, p)
            if np.max(np.abs(R_new)) < norm or norm < tol:
                break
            lam *= 0.5
        z, R, J = z + lam * dz, R_new, J_new
        norm = np.max(np.abs(R))
        if norm < tol:
            return HBSolution(H, p.Omega, z, float(norm), it)
    raise RuntimeError(f"harmonic balance (H = {H}) did not converge at Omega0 = {p.Omega}: "
                       f"max |R| = {norm:.3g} after {max_iter} iterations")


def time_residual(p: Params, z: np.ndarray, n_fine: int = 4096) -> float:
    """max |r(tau)| of the truncated series on a fine grid (the equation error, not only its
    projection on the kept harmonics): the a-posteriori check of the truncation."""
    H = (len(z) - 1) // 2
    aft = _aft(H, n_fine)
    th, th1, th2, C, _, M, _ = aft.terms(z, p)
    r = p.kappa * p.Omega**2 * th2 + C * p.Omega * th1 + M - p.M0 * np.sin(aft.tau + p.phi)
    return float(np.max(np.abs(r)))


def converged_harmonics(p: Params, guess, tol: float = 1e-6, H_max: int = 64):
    """The smallest H whose solution has time-domain residual max |r| < tol * max(M0, 1e-300);
    returns (H, solution, [(H, residual), ...]) -- the residual decay of the convergence test."""
    decay, sol, H = [], guess, 1
    while H <= H_max:
        sol = solve(p, H, sol)
        res = time_residual(p, sol.z)
        decay.append((H, res))
        if res < tol * max(p.M0, 1e-300):
            return H, sol, decay
        H += 1 if H < 8 else 4
    raise RuntimeError(f"harmonic balance: time residual {decay[-1][1]:.3g} still above "
                       f"{tol:g} x M0 at H = {H_max}")


def hill_multipliers(p: Params, z: np.ndarray, H_hill: int | None = None) -> np.ndarray:
    """Floquet multipliers of the HB orbit z by Hill's method: perturbations
    e^(lambda T) sum_k q_k e^(i k tau) of the linearisation kappa d'' + C d' + (C_theta
    theta_T + K) d = 0 give a quadratic eigenvalue problem in lambda.  Each exponent appears
    with copies shifted by i k Omega0; the two distinct ones of smallest |Im lambda| (the
    best-resolved copies, Lazarus & Thomas 2010) give mu = exp(lambda 2 pi/Omega0).
    H_hill: harmonics of the perturbation (default min(H, 12); the coefficients of the
    linearisation are resolved from the full H-harmonic orbit)."""
    H_orbit = (len(z) - 1) // 2
    H = min(H_orbit, 12) if H_hill is None else int(H_hill)
    aft = _aft(H_orbit, samples(2 * max(H, H_orbit)))
    th, th1, _, C, dC, _, dM = aft.terms(z, p)
    W = p.Omega
    g = dC * W * th1 + dM                       # coefficient of the displacement
    k = np.arange(-H, H + 1)
    n = len(k)

    def toeplitz(f):
        F = np.fft.fft(f) / aft.N               # F[m] = coefficient of e^(i m tau)
        idx = k[:, None] - k[None, :]
        return F[idx % aft.N]

    Cm, Gm = toeplitz(C), toeplitz(g)
    D = np.diag(1j * k * W)                     # d/dT on e^(i k tau)
    K1 = 2 * p.kappa * D + Cm                   # kappa lambda^2 + K1 lambda + K0 = 0
    K0 = p.kappa * D @ D + Cm @ D + Gm
    Z, I = np.zeros((n, n)), np.eye(n)          # companion linearisation
    A = np.block([[Z, I], [-K0 / p.kappa, -K1 / p.kappa]])
    lam = np.linalg.eigvals(A)
    mu = np.exp(lam * 2 * np.pi / W)
    order = np.argsort(np.abs(lam.imag))
    # the second pick must not be a copy of the first (a real negative multiplier has two
    # copies, Im lambda = +-Omega0/2, equally centred)
    second = next((j for j in order[1:] if abs(mu[j] - mu[order[0]]) > 1e-8 * (1 + abs(mu[j]))),
                  order[1])
    return mu[[order[0], second]]


@dataclass(frozen=True)
class HBBranch:
    """A continued harmonic-balance branch: per point Omega0, coefficients z (rows),
    fundamental amplitude, half peak-to-peak, mean, Hill multipliers and stability; folds:
    the Omega0 (and fundamental amplitude) where the branch turns back."""

    H: int
    Omega: np.ndarray
    z: np.ndarray
    fundamental: np.ndarray
    half_p2p: np.ndarray
    mean: np.ndarray
    multipliers: np.ndarray
    stable: np.ndarray
    folds: np.ndarray           # (k, 2): Omega0, fundamental amplitude at each turning point
    stop: str


def continue_hb(p: Params, H: int, start, Omega_range, ds: float = 0.02,
                ds_max: float = 0.05, max_points: int = 2000, tol: float = 1e-10,
                direction: float = +1.0) -> HBBranch:
    """Pseudo-arclength continuation of the H-harmonic balance in Omega0 over Omega_range,
    from `start` (an HBSolution at p.Omega, or coefficients solved there first)."""
    _check(p, H)
    lo, hi = check_range(Omega_range, "Omega_range")
    sol = start if isinstance(start, HBSolution) and start.H == H else solve(p, H, start)
    aft = _aft(H)

    def residual(y):
        if not y[-1] > 0:                  # outside the parameter's domain: a failed step
            return np.full(len(y) - 1, np.nan), np.full((len(y) - 1, len(y)), np.nan)
        return aft.residual(y[:-1], p.replace(Omega=float(y[-1])))

    y0 = np.append(sol.z, sol.Omega)
    path = continuation.continue_path(residual, y0, direction, (lo, hi), ds, 1e-6, ds_max,
                                      max_points, tol)
    Y = np.array(path.y)
    Om, Z = Y[:, -1], Y[:, :-1]
    tau = np.linspace(0, 2 * np.pi, 512, endpoint=False)
    th = np.array([theta_of(z, tau) for z in Z])
    mult = np.array([hill_multipliers(p.replace(Omega=float(w)), z) for w, z in zip(Om, Z)])
    stable = np.max(np.abs(mult), axis=1) < 1.0
    T = np.array(path.t)
    folds = []
    for i in np.nonzero(np.sign(T[1:, -1]) != np.sign(T[:-1, -1]))[0]:
        yf, _ = continuation.locate(residual, Y[i], T[i], float(T[i] @ (Y[i + 1] - Y[i])),
                                    lambda y, t: t[-1], tol)
        folds.append((yf[-1], np.hypot(yf[1], yf[2])))
    return HBBranch(H, Om, Z, np.hypot(Z[:, 1], Z[:, 2]), 0.5 * (th.max(1) - th.min(1)),
                    Z[:, 0], mult, stable, np.array(folds).reshape(-1, 2), path.stop)


def check_range(r, name):
    """(min, max) with 0 < min < max, or a ValueError naming the argument."""
    try:
        lo, hi = (float(v) for v in r)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {r!r}: must be a pair (min, max) of numbers") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise ValueError(f"{name} = {r!r}: must satisfy 0 < min < max")
    return lo, hi
