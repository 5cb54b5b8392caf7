"""The cubic double-well (Duffing) model of a bench WITHOUT the robot's geometry, e.g. a
magnetically bistable cantilever under base excitation: simulation, periodic orbits by
shooting with Floquet multipliers, their harmonics, and response curves by natural-parameter
stepping.

Per unit mass, SI units, coordinate x (m) relative to the base:

    x'' + c x' + k1 x + k3 x^3 = f(t),   f(t) = F sin(phi(t)),
    phi(t) = omega t + chirp t^2/2 + phase

k1 (1/s^2), k3 (1/(m^2 s^2)), c (1/s); t is absolute time (s): the forcing's phase is read at
t, never at t - t_start.  k1 < 0 < k3: two wells at +-sqrt(-k1/k3) with barrier k1^2/(4 k3)
(J/kg) and in-well angular frequency sqrt(-2 k1); k1 > 0: one well at 0 (k3 = 0: linear).  Base
excitation with base acceleration a_b(t) enters as f = -a_b (the caller's sign; F may be
negative, which is the phase shift pi).

Where the equations live.  `equation` below is the ONE place the model is written (a sympy
residual, like `dipteran.forced.duffing.equation`); the acceleration, the restoring force, the
potential, the stiffness, the Jacobian and the tangent-linear (variational) system are derived
from it by sympy and lambdified, never re-typed.  Why lambdify into scipy's solve_ivp and not a
generated numba kernel as `dipteran.integrate.kernels` does for system (10): those kernels are
bound to the robot's parameter vector, and a second jitted DOP853 would duplicate an
integrator.  This 2-D polynomial ODE costs ~1 us per lambdified call (cse'd `math` code), so
solve_ivp's own per-step overhead (~0.1 ms) dominates: one strobe map with the variational
equations ~10 ms (~60 DOP853 steps per forcing period at rtol 1e-12), one periodic orbit
50-150 ms (2-4 Newton steps and the sampling), 100 forcing periods of `simulate` 0.4-0.8 s
in a well, 1-2 s across the wells (more steps), plus ~1 s of sympy once per process.  Enough
for fits to bench sweeps of tens of frequencies.

Conventions.  Time is absolute everywhere: `simulate` starts at t_eval[0] and the forcing's
phase is phi(t); a periodic orbit's y0 is the state at the strobe time t = 0, where the forcing
is F sin(phase); `Orbit.harmonics` measures phases against the forcing's own angle
omega t + phase, so that the linear oscillator's fundamental is z_1 = F/(k1 - omega^2 + i c omega).

Numerics.  `simulate`: solve_ivp DOP853 (8th order, dense output of order 7 for t_eval),
rtol = 1e-10 and atol = 1e-12 by default (absolute, m and m/s: 1e-9 of a 1 mm bench
amplitude; pass atol for much smaller motions).  Shooting: the strobe map P(y0) = y(nu 2 pi/omega)
from t = 0 with the variational equations (monodromy Phi = dP/dy0), tighter rtol = 1e-12 and an
atol scaled to the problem's length L (1e-14 L for x, 1e-14 L omega for v), Newton on
G(y0) = P(y0) - y0 with Phi - I and step halving, as `dipteran.forced.shooting` does for system
(10).  Residuals are measured in the norm |(dx, dv)|_w = sqrt(dx^2 + (dv/omega)^2) (metres)
and `tol` is relative: |G|_w <= tol max(|y0|_w, L), L = max(|wells|, |F|/(|k1| + omega^2)).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

# -- the model, written once ----------------------------------------------------------------
t_, x_, v_, a_ = sp.symbols("t x v a", real=True)
k1_, k3_, c_ = sp.symbols("k_1 k_3 c", real=True)
F_, w_, ph_, ch_ = sp.symbols("F omega phase chirp", real=True)
_P = sp.symbols("p00 p01 p10 p11", real=True)      # Phi = [[p00, p01], [p10, p11]]
_PARS = (k1_, k3_, c_, F_, w_, ph_, ch_)


def forcing_expr(t) -> sp.Expr:
    """f(t) = F sin(omega t + chirp t^2/2 + phase) (sympy)."""
    return F_ * sp.sin(w_ * t + ch_ * t**2 / 2 + ph_)


def equation(x, v, acc, t) -> sp.Expr:
    """The model as a residual (= 0): x'' + c x' + k1 x + k3 x^3 - f(t).  The one place it is
    written (module docstring)."""
    return acc + c_ * v + k1_ * x + k3_ * x**3 - forcing_expr(t)


@lru_cache(maxsize=None)
def derived() -> dict[str, sp.Expr]:
    """Everything derived from `equation` (sympy): acceleration, restoring force (the residual
    at rest, unforced), potential (its integral from 0), stiffness, the flow's Jacobian and
    the tangent-linear right-hand side dPhi/dt = J Phi (row-major)."""
    acc = sp.solve(equation(x_, v_, a_, t_), a_)[0]
    restoring = sp.expand(equation(x_, 0, 0, t_).subs(F_, 0))
    potential = sp.integrate(restoring, (x_, 0, x_))
    jac = sp.Matrix([v_, acc]).jacobian([x_, v_])
    if sp.simplify(jac.trace() + c_) != 0:          # Liouville: det Phi = exp(-c t)
        raise AssertionError(f"double_well: trace of the Jacobian is {jac.trace()}, not -c")
    tangent = list(jac * sp.Matrix(2, 2, _P))
    return {"acceleration": acc, "restoring": restoring, "potential": potential,
            "stiffness": sp.diff(restoring, x_), "jacobian": jac, "tangent": tangent,
            "forcing": forcing_expr(t_)}


@lru_cache(maxsize=None)
def _fns():
    d = derived()
    rhs = sp.lambdify((t_, x_, v_) + _PARS, (v_, d["acceleration"]), "math", cse=True)
    tan = sp.lambdify((t_, x_, v_) + _P + _PARS, (v_, d["acceleration"], *d["tangent"]),
                      "math", cse=True)
    np_fn = lambda e, args: sp.lambdify(args, e, "numpy")
    coeffs = [np_fn(cf, (k1_, k3_)) for cf in sp.Poly(d["restoring"], x_).all_coeffs()]
    return {"rhs": rhs, "tangent": tan,
            "restoring": np_fn(d["restoring"], (x_, k1_, k3_)),
            "potential": np_fn(d["potential"], (x_, k1_, k3_)),
            "stiffness": np_fn(d["stiffness"], (x_, k1_, k3_)),
            "forcing": np_fn(d["forcing"], (t_, F_, w_, ph_, ch_)),
            "coeffs": coeffs}


def _finite(name, value) -> float:
    if isinstance(value, bool):
        raise ValueError(f"{name} = {value!r}: must be a finite real number")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r}: must be a finite real number") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} = {value!r}: must be a finite real number")
    return v


# -- the model's parameters ------------------------------------------------------------------
@dataclass(frozen=True)
class DoubleWell:
    """x'' + c x' + k1 x + k3 x^3 = f(t) per unit mass: k1 (1/s^2), k3 (1/(m^2 s^2)), c (1/s).

    Refused: non-finite values, k3 < 0 (a potential unbounded below: escape to infinity),
    k3 = 0 with k1 <= 0 (no bounded motion), c < 0."""

    k1: float
    k3: float
    c: float

    def __post_init__(self):
        for name in ("k1", "k3", "c"):
            object.__setattr__(self, name, _finite(f"DoubleWell.{name}", getattr(self, name)))
        if self.k3 < 0:
            raise ValueError(f"DoubleWell.k3 = {self.k3!r}: must be >= 0 (k3 < 0 is a "
                             f"potential unbounded below)")
        if self.k3 == 0 and self.k1 <= 0:
            raise ValueError(f"DoubleWell: k3 = 0 needs k1 > 0 (linear oscillator), "
                             f"got k1 = {self.k1!r}")
        if self.c < 0:
            raise ValueError(f"DoubleWell.c = {self.c!r}: must be >= 0")

    @classmethod
    def from_wells(cls, well: float, frequency: float, c: float) -> "DoubleWell":
        """The double well with wells at +-well (m) and in-well small-oscillation angular
        frequency `frequency` (rad/s): k1 = -frequency^2/2, k3 = -k1/well^2."""
        well, frequency = _finite("well", well), _finite("frequency", frequency)
        if well == 0 or frequency <= 0:
            raise ValueError(f"from_wells: well = {well!r} must be != 0 and frequency = "
                             f"{frequency!r} > 0")
        k1 = -frequency**2 / 2
        return cls(k1, -k1 / well**2, c)

    def restoring(self, x) -> np.ndarray:
        """k1 x + k3 x^3 (m/s^2), derived."""
        return np.asarray(_fns()["restoring"](np.asarray(x, float), self.k1, self.k3), float)

    def potential(self, x) -> np.ndarray:
        """V(x) = k1 x^2/2 + k3 x^4/4 (J/kg), the restoring force's integral from 0."""
        return np.asarray(_fns()["potential"](np.asarray(x, float), self.k1, self.k3), float)

    def _equilibria(self) -> np.ndarray:
        cf = np.trim_zeros([float(f(self.k1, self.k3)) for f in _fns()["coeffs"]], "f")
        r = np.roots(cf)
        r = r[np.abs(r.imag) <= 1e-12 * np.maximum(1.0, np.abs(r))].real
        return np.unique(np.append(r, 0.0))     # x = 0 is always one (restoring is odd)

    def wells(self) -> tuple[float, ...]:
        """The stable equilibria x* (m), sorted: local minima of V (V'' > 0; k1 = 0 < k3:
        the quartic minimum at 0)."""
        stiff = _fns()["stiffness"]
        out = [float(x) for x in self._equilibria()
               if stiff(x, self.k1, self.k3) > 0 or (self.k1 == 0 and x == 0)]
        if not out:
            raise AssertionError(f"{self}: no stable equilibrium")
        return tuple(sorted(out))

    def barrier(self) -> float:
        """Potential barrier per unit mass (J/kg): V at the saddle minus V at a well, 0 if
        monostable (the double well's is k1^2/(4 k3), the wells being equally deep)."""
        wells = self.wells()
        saddles = [x for x in self._equilibria() if x not in wells]
        if not saddles:
            return 0.0
        V = self.potential
        return float(max(V(s) for s in saddles) - min(V(w) for w in wells))

    def well_frequency(self) -> float:
        """Small-oscillation angular frequency in a well, sqrt(V''(x*)) (rad/s): sqrt(-2 k1)
        for a double well, sqrt(k1) for a single one (0 for k1 = 0: no linear frequency)."""
        x = self.wells()[-1]
        return float(math.sqrt(max(float(_fns()["stiffness"](x, self.k1, self.k3)), 0.0)))


@dataclass(frozen=True)
class Forcing:
    """f(t) = amplitude sin(omega t + chirp t^2/2 + phase): amplitude (m/s^2; any sign),
    omega (rad/s, >= 0), phase (rad), chirp (rad/s^2; the instantaneous angular frequency is
    omega + chirp t), t absolute."""

    amplitude: float
    omega: float
    phase: float = 0.0
    chirp: float = 0.0

    def __post_init__(self):
        for name in ("amplitude", "omega", "phase", "chirp"):
            object.__setattr__(self, name, _finite(f"Forcing.{name}", getattr(self, name)))
        if self.omega < 0:
            raise ValueError(f"Forcing.omega = {self.omega!r}: must be >= 0")

    def value(self, t) -> np.ndarray:
        """f(t), derived from the same expression as the equations of motion."""
        return np.asarray(_fns()["forcing"](np.asarray(t, float), self.amplitude, self.omega,
                                            self.phase, self.chirp), float)


_NO_FORCING = Forcing(0.0, 0.0)


def _pars(dw, forcing):
    if not isinstance(dw, DoubleWell):
        raise ValueError(f"dw: must be a DoubleWell, got {type(dw).__name__}")
    if forcing is None:
        forcing = _NO_FORCING
    if not isinstance(forcing, Forcing):
        raise ValueError(f"forcing: must be a Forcing or None, got {type(forcing).__name__}")
    return forcing, (dw.k1, dw.k3, dw.c, forcing.amplitude, forcing.omega, forcing.phase,
                     forcing.chirp)


def _state(y0, name="y0") -> np.ndarray:
    try:
        y = np.asarray(y0, dtype=float)
    except (TypeError, ValueError):
        y = None
    if y is None or y.shape != (2,) or not np.all(np.isfinite(y)):
        raise ValueError(f"{name} = {y0!r}: must be a finite pair (x, v) in m, m/s")
    return y


def _solve(pars, y, t0, t1, t_eval, tangent, rtol, atol):
    """solve_ivp DOP853 of the lambdified RHS (6 components with the tangent system)."""
    if tangent:
        f = _fns()["tangent"]
        fun = lambda t, y: f(t, *y, *pars)
        y = np.concatenate([y, [1.0, 0.0, 0.0, 1.0]])
    else:
        f = _fns()["rhs"]
        fun = lambda t, y: f(t, y[0], y[1], *pars)
    sol = solve_ivp(fun, (t0, t1), y, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
    if sol.status != 0 or not np.all(np.isfinite(sol.y)):
        raise RuntimeError(f"double_well: DOP853 failed on [{t0}, {t1}]: {sol.message}")
    return sol.y


def simulate(dw: DoubleWell, y0, t_eval, forcing: Forcing | None = None,
             rtol: float = 1e-10, atol=1e-12) -> np.ndarray:
    """The trajectory from y0 = (x, v) (m, m/s) at t_eval[0], sampled at t_eval (s, strictly
    increasing, absolute: the forcing's phase is phi(t) at these t).  Returns shape
    (2, len(t_eval)): rows x and v.  forcing None: free motion.  scipy DOP853 at rtol, atol
    (module docstring).  RuntimeError if the integrator fails."""
    forcing, pars = _pars(dw, forcing)
    y = _state(y0)
    try:
        te = np.asarray(t_eval, dtype=float)
    except (TypeError, ValueError):
        te = None
    if te is None or te.ndim != 1 or te.size == 0 or not np.all(np.isfinite(te)) \
            or np.any(np.diff(te) <= 0):
        raise ValueError(f"t_eval: must be a non-empty 1-D array of finite, strictly "
                         f"increasing times (s); got {t_eval!r}")
    rtol = _finite("rtol", rtol)
    if te.size == 1:
        return y[:, None].copy()
    return _solve(pars, y, te[0], te[-1], te, False, rtol, atol)


# -- periodic orbits --------------------------------------------------------------------------
RTOL_SHOOT = 1e-12          # the strobe map's integration (residual floor ~1e-12 relative)
ATOL_SHOOT = 1e-14          # times the length scale L (x) and L omega (v)
SAMPLES = 256               # time samples per forcing period of an orbit (harmonics, extrema)
STALL = 3                   # Newton gives up after this many steps without any decrease
UPSAMPLE = 16               # trigonometric interpolation for the extrema (half_p2p)


@dataclass(frozen=True, eq=False)
class Orbit:
    """A periodic orbit of period `period` = period_multiple 2 pi/omega (s) at `forcing`.

    y0: (x, v) at the strobe time t = 0 (the forcing there is F sin(phase)); multipliers: the
    Floquet multipliers (eigenvalues of the monodromy over `period`), largest modulus first;
    stable: all inside the unit circle; iterations: Newton steps taken; half_p2p: (max - min)/2
    of x over the orbit (m: the trigonometric interpolant of the N = SAMPLES x period_multiple
    samples, upsampled UPSAMPLE times, its extrema refined by a parabola: ~1e-12 relative);
    dw, forcing, period_multiple: what it is an orbit of; residual: |P(y0) - y0|_w (m) at
    convergence; monodromy: Phi over `period`; samples: x at t_j = j period/N, j = 0..N-1."""

    y0: np.ndarray
    period: float
    multipliers: np.ndarray
    stable: bool
    iterations: int
    half_p2p: float
    dw: DoubleWell
    forcing: Forcing
    period_multiple: int
    residual: float
    monodromy: np.ndarray = field(repr=False)
    samples: np.ndarray = field(repr=False)

    def harmonics(self, n: int = 5) -> np.ndarray:
        """Complex amplitudes z_k, k = 0..n (m), with, exactly,

            x(t) = z_0.real + sum_{k=1..n} |z_k| sin(k psi(t) + arg z_k),
            psi(t) = (omega t + phase)/period_multiple,

        t measured from the strobe time 0 of y0: i.e. arg z_k is the phase lead of harmonic k
        over the forcing's own angle, and z_k does not change when the forcing's phase does
        (the orbit just shifts in time).  For period_multiple = 1, z_1 is the fundamental as a
        frequency response: the linear oscillator has z_1 = F/(k1 - omega^2 + i c omega).
        For period_multiple nu > 1, k counts multiples of omega/nu (the forcing frequency
        is k = nu).  z_0 is the mean (imaginary part 0).  From the FFT of `samples`."""
        N = self.samples.size
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 0 <= n < N // 2:
            raise ValueError(f"n = {n!r}: must be an integer in 0..{N // 2 - 1}")
        X = np.fft.rfft(self.samples)[: n + 1] / N
        k = np.arange(n + 1)
        z = 2j * X * np.exp(-1j * k * self.forcing.phase / self.period_multiple)
        z[0] = X[0].real
        return z


def _wnorm(d, omega) -> float:
    return float(math.hypot(d[0], d[1] / omega))


def _length(dw, forcing) -> float:
    return max(max(abs(w) for w in dw.wells()),
               abs(forcing.amplitude) / (abs(dw.k1) + forcing.omega**2))


def _check_periodic(dw, forcing, period_multiple, tol):
    forcing, pars = _pars(dw, forcing)
    if forcing is _NO_FORCING:
        raise ValueError("forcing: a Forcing is needed (its omega fixes the period)")
    if forcing.chirp != 0:
        raise ValueError(f"Forcing.chirp = {forcing.chirp!r}: a chirped forcing has no "
                         f"periodic orbits; use chirp = 0")
    if forcing.omega <= 0:
        raise ValueError(f"Forcing.omega = {forcing.omega!r}: must be > 0 for a periodic orbit")
    if isinstance(period_multiple, bool) or not isinstance(period_multiple, (int, np.integer)) \
            or not 1 <= period_multiple <= 16:
        raise ValueError(f"period_multiple = {period_multiple!r}: must be an integer in 1..16")
    tol = _finite("tol", tol)
    if not 0 < tol < 1e-2:
        raise ValueError(f"tol = {tol!r}: must lie in (0, 1e-2) (relative)")
    return forcing, pars, int(period_multiple), tol


def _strobe(pars, y, T, L, omega):
    L = max(L, 1e-12)                   # L = 0 only at rest, unforced, at a well at 0
    atol = ATOL_SHOOT * np.array([L, L * omega, 1.0, 1.0 / omega, omega, 1.0])
    Y = _solve(pars, y, 0.0, T, [T], True, RTOL_SHOOT, atol)[:, -1]
    return Y[:2], Y[2:].reshape(2, 2)


def _guess(guess):
    return _state(guess.y0 if isinstance(guess, Orbit) else guess, "guess")


def _extremum(x, sign) -> float:
    """max (sign +1) or min (-1) of a periodic sampled signal, refined by the parabola through
    the extreme sample and its neighbours (error O(h^4) on a smooth signal)."""
    y = sign * x
    i = int(np.argmax(y))
    a, b, c = y[i - 1], y[i], y[(i + 1) % y.size]
    den = a - 2 * b + c
    return sign * float(b - (c - a)**2 / (8 * den) if den < 0 else b)


def _make_orbit(dw, forcing, pars, nu, y, Phi, residual, iterations, L) -> Orbit:
    T = nu * 2 * np.pi / forcing.omega
    N = SAMPLES * nu
    atol = ATOL_SHOOT * max(L, 1e-12) * np.array([1.0, forcing.omega])
    t = np.arange(N + 1) * (T / N)
    x = _solve(pars, y, 0.0, T, t, False, RTOL_SHOOT, atol)[0, :-1]
    fine = np.fft.irfft(np.fft.rfft(x), n=UPSAMPLE * N) * UPSAMPLE
    half_p2p = 0.5 * (_extremum(fine, +1) - _extremum(fine, -1))
    mult = np.linalg.eigvals(Phi)
    mult = mult[np.argsort(-np.abs(mult), kind="stable")]
    return Orbit(y.copy(), T, mult, bool(np.max(np.abs(mult)) < 1), iterations,
                 half_p2p, dw, forcing, nu, float(residual),
                 Phi.copy(), x)


def periodic_orbit(dw: DoubleWell, forcing: Forcing, guess, period_multiple: int = 1,
                   tol: float = 1e-10, max_iter: int = 40) -> Orbit:
    """The periodic orbit of period period_multiple x 2 pi/omega near `guess` ((x, v) at the
    strobe time t = 0, or an Orbit): Newton on the strobe map G(y0) = P(y0) - y0 with the
    monodromy from the variational equations, and step halving.  Converged when
    |G|_w <= tol max(|y0|_w, L) (module docstring).  ValueError if Newton does not converge in
    max_iter iterations or stalls (STALL successive steps along which halving down to 1/1024
    finds no decrease); the message gives the iterations and the residual.  ValueError also
    for a chirped or missing forcing, omega <= 0, or a singular Phi - I (a multiplier at +1)."""
    forcing, pars, nu, tol = _check_periodic(dw, forcing, period_multiple, tol)
    if isinstance(max_iter, bool) or not isinstance(max_iter, (int, np.integer)) \
            or max_iter < 1:
        raise ValueError(f"max_iter = {max_iter!r}: must be an integer >= 1")
    y = y_start = _guess(guess)
    om = forcing.omega
    T, Lref = nu * 2 * np.pi / om, _length(dw, forcing)
    scale = lambda y: max(_wnorm(y, om), Lref)
    try:
        P, Phi = _strobe(pars, y, T, scale(y), om)
    except RuntimeError as e:
        raise ValueError(f"periodic_orbit: the strobe map failed at the guess {y_start}: "
                         f"{e}") from None
    G = P - y
    it = stalled = 0
    while _wnorm(G, om) > tol * scale(y):
        if it == max_iter or stalled == STALL:
            r = _wnorm(G, om)
            why = (f" (stalled: no decrease along {STALL} successive Newton directions)"
                   if stalled == STALL else "")
            raise ValueError(
                f"periodic_orbit: Newton did not converge after {it} iterations{why}: residual "
                f"|P(y0) - y0|_w = {r:.3g} m (relative {r / scale(y):.3g} > tol = {tol:g}) at "
                f"y0 = {y}, {dw}, {forcing}, period multiple {nu}, from guess {y_start}")
        it += 1
        try:
            dy = np.linalg.solve(Phi - np.eye(2), -G)
        except np.linalg.LinAlgError:
            raise ValueError(f"periodic_orbit: Phi - I is singular at y0 = {y} after {it - 1} "
                             f"iterations (a multiplier at +1: a fold or an undamped "
                             f"resonance), {dw}, {forcing}") from None
        lam, best = 1.0, None
        while True:
            y_try = y + lam * dy
            try:
                P_t, Phi_t = _strobe(pars, y_try, T, scale(y_try), om)
                G_t = P_t - y_try
                if best is None or _wnorm(G_t, om) < _wnorm(best[1], om):
                    best = (y_try, G_t, Phi_t)
                if _wnorm(G_t, om) < _wnorm(G, om):
                    break
            except RuntimeError:
                pass
            if lam < 1e-3:
                break
            lam *= 0.5
        if best is None:
            raise ValueError(f"periodic_orbit: the strobe map failed along the Newton step "
                             f"from y0 = {y} (iteration {it}), {dw}, {forcing}")
        stalled = stalled + 1 if _wnorm(best[1], om) >= _wnorm(G, om) else 0
        y, G, Phi = best
    return _make_orbit(dw, forcing, pars, nu, y, Phi, _wnorm(G, om), it, scale(y))


class ResponseCurve(list):
    """A list of Orbits (one per converged frequency, in stepping order) with `omegas` (rad/s)
    of the converged orbits and `stop`: 'completed', or why and where the stepping stopped."""

    def __init__(self, orbits, omegas, stop):
        super().__init__(orbits)
        self.omegas = np.asarray(omegas, float)
        self.stop = stop


def response_curve(dw: DoubleWell, F: float, omegas, guess, phase: float = 0.0,
                   period_multiple: int = 1, tol: float = 1e-10, max_iter: int = 40,
                   max_jump: float = 1.0) -> ResponseCurve:
    """Periodic orbits at forcing F sin(omega t + phase) over the frequencies `omegas` (rad/s,
    strictly monotone) by natural-parameter stepping: the first from `guess` ((x, v) or an
    Orbit), each next one from the secant extrapolation of the last two orbits' y0 (the last
    one alone at the second frequency).  Not arclength continuation: a fold ENDS the branch.
    The stepping stops (returning what converged before; `stop` says where and why) when
      * Newton fails (ValueError) at the next frequency;
      * a real multiplier crosses +1 (det(Phi - I) changes sign): a fold, or the symmetry-
        breaking branch point of a cross-well orbit, lies between the last two frequencies
        (the orbit beyond is dropped: it may be on the middle, unstable branch);
      * Newton's correction |y0 - prediction|_w exceeds max_jump times the last step
        |y0_k - y0_(k-1)|_w: on a smooth branch the secant's error is second order in the
        step, so a correction larger than the step itself means that Newton jumped to another
        branch past a fold (checked from the third frequency on: the second has no secant).
        max_jump = inf follows such jumps, like a swept experiment (then the multiplier
        criterion above still ends the curve where Newton lands on a middle branch).
    Near a fold the secant's error grows, so the curve may end a step or two before it: step
    finely there.  A ValueError from the FIRST orbit is raised, not caught."""
    try:
        om = np.asarray(omegas, dtype=float)
    except (TypeError, ValueError):
        om = None
    if om is None or om.ndim != 1 or om.size == 0 or not np.all(np.isfinite(om)) \
            or np.any(om <= 0) or (om.size > 1 and not (np.all(np.diff(om) > 0)
                                                      or np.all(np.diff(om) < 0))):
        raise ValueError(f"omegas = {omegas!r}: must be a non-empty 1-D array of finite, "
                         f"positive, strictly monotone angular frequencies (rad/s)")
    try:
        max_jump = float(max_jump)
    except (TypeError, ValueError):
        max_jump = float("nan")
    if not max_jump > 0:
        raise ValueError(f"max_jump = {max_jump!r}: must be > 0 (inf: never stop on a jump)")
    forcing = lambda w: Forcing(F, float(w), phase)
    first = periodic_orbit(dw, forcing(om[0]), guess, period_multiple, tol, max_iter)
    orbits, done = [first], [float(om[0])]
    sign = lambda o: np.sign(np.linalg.det(o.monodromy - np.eye(2)))
    for k in range(1, om.size):
        prev = orbits[-1]
        if len(orbits) >= 2:
            q = (om[k] - done[-1]) / (done[-1] - done[-2])
            pred = prev.y0 + q * (prev.y0 - orbits[-2].y0)
        else:
            pred = prev.y0
        try:
            orb = periodic_orbit(dw, forcing(om[k]), pred, period_multiple, tol, max_iter)
        except ValueError as e:
            return ResponseCurve(orbits, done, f"stopped at omega = {om[k]:.10g} rad/s (index "
                                 f"{k}), after omega = {done[-1]:.10g}: {e}")
        if sign(orb) != sign(prev):
            return ResponseCurve(orbits, done, f"stopped at omega = {om[k]:.10g} rad/s (index "
                                 f"{k}): a real multiplier crossed +1 after omega = "
                                 f"{done[-1]:.10g} (a fold or branch point between them)")
        if len(orbits) >= 2:
            step = max(_wnorm(prev.y0 - orbits[-2].y0, om[k]),
                       1e-9 * max(_wnorm(prev.y0, om[k]), _length(dw, orb.forcing)))
            jump = _wnorm(orb.y0 - pred, om[k]) / step
            if jump > max_jump:
                return ResponseCurve(orbits, done, f"stopped at omega = {om[k]:.10g} rad/s "
                                     f"(index {k}): Newton's correction is {jump:.3g} x the "
                                     f"last step > max_jump = {max_jump:g}: a jump to another "
                                     f"branch past a fold, or a fold just ahead, after "
                                     f"omega = {done[-1]:.10g}")
        orbits.append(orb)
        done.append(float(om[k]))
    return ResponseCurve(orbits, done, "completed")
