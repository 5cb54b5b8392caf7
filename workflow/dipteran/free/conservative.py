"""Free conservative motion of system (11): orbits, exact periods and separatrices.

Sections 3.3 and 5.1.  Along a free orbit H = kappa omega^2/2 + PEN(theta) is constant
(Eq. (14), derived), so dT = sqrt(kappa) dtheta / sqrt(2 (H - PEN(theta))) and

  * an orbit between two turning points (in one well, or across several wells) has the
    period T = 2 * integral_{theta_min}^{theta_max} sqrt(kappa) dtheta / sqrt(2 (H - PEN));
  * a rotating orbit has, for one revolution, T = integral over 2 pi of the same integrand.

Eq. (32) prints this integrand without sqrt(kappa) and with gamma (1 - cos theta) where
2 gamma (1 - cos theta) belongs, and Eqs. (37), (40), (41) take the integral between the
turning points (half a period) for the period; see `dipteran.audit.free`.

The turning points are roots of PEN(theta) = H, bracketed on the monotone pieces of PEN
between its critical points (the equilibria) and polished at DPS digits.  The quadrature is
mpmath's tanh-sinh on those pieces, with the inverse-square-root singularity at each turning
point theta_t removed by the substitution theta = theta_t -+ u^2.  Every number comes from
the derived PEN and its moment (`dipteran.core.numeric`); kappa and gamma enter exactly.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np

from dipteran.core.numeric import evaluate_mp, mpmath_fn
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria

#: working precision (decimal digits) of the energy, the turning points and the integrand
DPS = 30
#: precision (digits) the quadrature aims at (the integrand is still evaluated at DPS)
QUAD_DPS = 16
#: |H - PEN(theta_s)| <= this * max(1, |H|): on the separatrix (the resolution of double-
#: precision inputs theta0, omega0: closer levels cannot be told apart from the separatrix)
SEPARATRIX_TOL = 1e-15


@dataclass(frozen=True)
class Saddle:
    """A maximum of PEN (a saddle of system (11)) in (-pi, pi]: its angle, energy PEN(theta_s)
    and stiffness K(theta_s); degenerate: K = 0; cusp: alpha = beta at theta = 0."""

    theta: float
    energy: float
    stiffness: float
    label: str
    degenerate: bool = False
    cusp: bool = False


@dataclass(frozen=True)
class FreeOrbit:
    """The free conservative orbit through (theta0, omega0) of system (11).

    kind: "in-well" (between two turning points, around one center), "cross-well" (between
    two turning points, around several centers and the saddles between them) or "rotation";
    period: its period (rotation: one revolution); turning_points: (theta_min, theta_max),
    None for a rotation; passages: (saddle, times per period) for each saddle whose level
    bounds or is crossed by the orbit (those that set the growth of the period near a
    separatrix, `separatrix_log_slope`)."""

    theta0: float
    omega0: float
    energy: float
    kind: str
    period: float
    turning_points: tuple[float, float] | None
    passages: tuple[tuple[Saddle, int], ...]

    @property
    def frequency(self) -> float:
        """Omega = 2 pi / T (the printed Eq. (41) takes 2 pi over half the period)."""
        return 2 * np.pi / self.period

    @property
    def amplitude(self) -> float:
        """Half the peak-to-peak angle, Eq. (39); pi for a rotation (the angle, taken modulo
        2 pi, sweeps the whole circle)."""
        if self.turning_points is None:
            return float(np.pi)
        lo, hi = self.turning_points
        return (hi - lo) / 2

    def __float__(self) -> float:
        return self.period


# -- the potential at high precision --------------------------------------------------------
class _Potential:
    """PEN(theta) and M_s(theta) = PEN'(theta) of Params p at the current mpmath precision."""

    def __init__(self, p: Params):
        self.vals = [mpmath.mpf(v) for v in p.values()]
        self.kappa = mpmath.mpf(p.kappa)
        self._pen, self._moment = mpmath_fn("potential"), mpmath_fn("moment")

    def __call__(self, th):
        return self._pen(th, 0, 0, *self.vals)

    def moment(self, th):
        return self._moment(th, 0, 0, *self.vals)


@lru_cache(maxsize=256)
def _critical(p: Params) -> tuple[tuple[object, str, object], ...]:
    """The equilibria in (-pi, pi] at DPS digits: (theta, kind, Equilibrium), sorted.

    theta1 = 0 and theta2 = pi are exact; theta3,4 = +-acos(cos_theta3), derived."""
    out = []
    with mpmath.workdps(DPS):
        for e in equilibria(p):
            if e.label == "theta1":
                th = mpmath.mpf(0)
            elif e.label == "theta2":
                th = +mpmath.pi
            else:
                th = mpmath.acos(evaluate_mp("cos_theta3", 0, p))
                th = th if e.label == "theta3" else -th
            out.append((th, e.kind, e))
    return tuple(sorted(out, key=lambda c: c[0]))


def saddles(p: Params) -> list[Saddle]:
    """Every saddle (maximum of PEN) of system (11) in (-pi, pi], with its energy."""
    with mpmath.workdps(DPS):
        pen = _Potential(p)
        return [Saddle(float(th), float(pen(th)), e.stiffness, e.label, e.degenerate, e.cusp)
                for th, kind, e in _critical(p) if kind == "saddle"]


def separatrix_energies(p: Params) -> list[float]:
    """The distinct energies H = PEN(theta_s) of the saddles, ascending: the levels of the
    separatrices, where the orbit kind changes and the period is infinite."""
    out: list[float] = []
    for e in sorted(s.energy for s in saddles(p)):
        if not out or e - out[-1] > 1e-14 * max(1.0, abs(e)):
            out.append(e)
    return out


def small_amplitude_period(p: Params, theta_c: float) -> float:
    """2 pi sqrt(kappa/K(theta_c)) at a center theta_c: the limit of `period` as the
    amplitude goes to 0 (Eq. (36): Omega_n = sqrt(K/kappa), derived)."""
    match = [e for e in equilibria(p) if abs(np.angle(np.exp(1j * (e.theta - theta_c)))) < 1e-12]
    if not match or match[0].kind != "center" or match[0].degenerate:
        raise ValueError(f"small_amplitude_period: theta_c = {theta_c} is not a non-degenerate "
                         f"center of {p}; centers: "
                         f"{[e.theta for e in equilibria(p) if e.kind == 'center']}")
    return float(2 * np.pi * np.sqrt(p.kappa / match[0].stiffness))


# -- orbits ---------------------------------------------------------------------------------
def _window(p: Params, lo, hi):
    """The critical points theta + 2 pi n that lie in [lo, hi], sorted."""
    out = []
    two_pi = 2 * mpmath.pi
    for th, kind, e in _critical(p):
        n = int(mpmath.ceil((lo - th) / two_pi))
        while th + n * two_pi <= hi:
            out.append((th + n * two_pi, kind, e))
            n += 1
    return sorted(out, key=lambda c: c[0])


def _root(f, df, a, b):
    """The root of f in [a, b], where f is monotone and f(a), f(b) differ in sign (or one is
    0): Newton steps with derivative df, kept inside a shrinking bracket (bisection when a
    step would leave it or stalls), to DPS digits."""
    fa, fb = f(a), f(b)
    if fa == 0 or fb == 0:
        return a if fa == 0 else b
    if fa * fb > 0:
        raise AssertionError(f"no sign change of PEN - H on [{a}, {b}]")
    eps = mpmath.mpf(10) ** (2 - DPS)
    x = (a + b) / 2
    for _ in range(400):
        fx = f(x)
        if fx == 0:
            return x
        if (fx < 0) == (fa < 0):
            a, fa = x, fx
        else:
            b = x
        if b - a <= eps * max(1, abs(x)):
            return (a + b) / 2
        d = df(x)
        step = fx / d if d != 0 else None
        x_new = x - step if step is not None else None
        if x_new is None or not a < x_new < b or abs(step) > (b - a) / 2:
            x_new = (a + b) / 2
        elif abs(step) <= eps * max(1, abs(x)):
            return x_new
        x = x_new
    raise ArithmeticError(f"turning point not found in [{a}, {b}]")


class _SeparatrixError(ValueError):
    pass


def _barrier(p, pen, th0, H, tol, direction):
    """Walk from th0 in `direction` (+1 or -1) to the first saddle above H: return (the
    turning point, that saddle), or (None, None) if there is none within 2 pi."""
    two_pi = 2 * mpmath.pi
    lo, hi = (th0, th0 + two_pi) if direction > 0 else (th0 - two_pi, th0)
    crit = _window(p, lo, hi)
    crit = [c for c in crit if (c[0] > th0 if direction > 0 else c[0] < th0)]
    if direction < 0:
        crit = crit[::-1]
    passed = []
    for c in crit:
        th, kind, e = c
        if kind == "saddle":
            level = pen(th)
            if abs(level - H) <= tol:
                raise _SeparatrixError(th, e)
            if level > H:
                near = passed[-1][0] if passed else th0          # the monotone piece's end
                a, b = (near, th) if direction > 0 else (th, near)
                return _root(lambda x: pen(x) - H, pen.moment, a, b), c
        passed.append(c)
    return None, None


def orbit(p: Params, theta0: float, omega0: float = 0.0) -> FreeOrbit:
    """The free conservative orbit of system (11) through (theta0, omega0) and its period.

    H = kappa omega0^2/2 + PEN(theta0) (Eq. (14), derived).  ValueError on a separatrix
    (H within SEPARATRIX_TOL of the level of a saddle that the orbit reaches: the period is
    infinite) and at a degenerate center.  At a center (omega0 = 0) the period is the
    small-amplitude limit 2 pi sqrt(kappa/K)."""
    for name, value in (("theta0", theta0), ("omega0", omega0)):
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) \
                or not np.isfinite(value):
            raise ValueError(f"orbit: {name} = {value!r}: must be a finite real number")
    with mpmath.workdps(DPS):
        pen = _Potential(p)
        th0, w0 = mpmath.mpf(theta0), mpmath.mpf(omega0)
        kinetic = pen.kappa * w0**2 / 2
        H = kinetic + pen(th0)
        tol = SEPARATRIX_TOL * max(1, abs(H))
        try:
            return _orbit(p, pen, theta0, omega0, th0, H, kinetic, tol)
        except _SeparatrixError as err:
            th_s, e = err.args
            raise ValueError(
                f"orbit through (theta0, omega0) = ({theta0}, {omega0}) of {p} lies on the "
                f"separatrix of the saddle {e.label} at theta = {float(th_s):.12g} (H = "
                f"PEN(theta_s) = {float(H):.15g}): its period is infinite"
                + (" (a cusp: the motion there is not unique)" if e.cusp else "")) from None


def _orbit(p, pen, theta0, omega0, th0, H, kinetic, tol):
    at_rest = kinetic <= tol
    rising = None
    if at_rest:
        here = _window(p, th0 - mpmath.mpf(1e-12), th0 + mpmath.mpf(1e-12))
        if here:                                                    # at an equilibrium
            th_e, kind, e = here[0]
            if kind == "saddle":
                raise _SeparatrixError(th_e, e)
            if e.degenerate:
                raise ValueError(f"orbit: theta0 = {theta0} is a degenerate center of {p} "
                                 f"(K = 0): the period grows without bound as the amplitude -> 0")
            return FreeOrbit(theta0, omega0, float(H), "in-well",
                             float(2 * mpmath.pi * mpmath.sqrt(pen.kappa / e.stiffness)),
                             (theta0, theta0), ())
        rising = pen.moment(th0) > 0        # th0 is a turning point: the motion goes downhill
    ends = {}
    for direction in (+1, -1):
        if at_rest and (direction > 0) == rising:
            ends[direction] = (th0, _next_saddle(p, pen, th0, H, direction))
        else:
            ends[direction] = _barrier(p, pen, th0, H, tol, direction)
    (hi, bar_hi), (lo, bar_lo) = ends[+1], ends[-1]
    if hi is None or lo is None:                                  # no barrier: a rotation
        return _rotation(p, pen, theta0, omega0, th0, H)
    inside = [c for c in _window(p, lo, hi) if lo < c[0] < hi]
    inner_saddles = [c for c in inside if c[1] == "saddle"]
    kind = "cross-well" if inner_saddles else "in-well"
    T = 2 * travel_time(pen, H, lo, hi, [c[0] for c in inside], ends=(True, True))
    passages = [(_saddle(pen, c), 1) for c in (bar_lo, bar_hi)]
    passages += [(_saddle(pen, c), 2) for c in inner_saddles]
    return FreeOrbit(theta0, omega0, float(H), kind, float(T), (float(lo), float(hi)),
                     _merge(passages))


def _next_saddle(p, pen, th0, H, direction):
    """The first saddle above H beyond th0 in `direction` (the barrier past a turning point)."""
    two_pi = 2 * mpmath.pi
    crit = _window(p, *((th0, th0 + two_pi) if direction > 0 else (th0 - two_pi, th0)))
    crit = [c for c in crit if c[1] == "saddle" and (c[0] - th0) * direction > 0]
    crit = crit if direction > 0 else crit[::-1]
    return next(c for c in crit if pen(c[0]) > H)


def _rotation(p, pen, theta0, omega0, th0, H):
    """One revolution: start at the highest saddle so that every near-peak of the integrand
    (at a saddle just below H) sits at a breakpoint."""
    crit = _window(p, th0, th0 + 2 * mpmath.pi)
    start = max((c for c in crit if c[1] == "saddle"), key=lambda c: pen(c[0]), default=crit[0])
    inside = [c for c in _window(p, start[0], start[0] + 2 * mpmath.pi)]
    inside = [c for c in inside if start[0] < c[0] < start[0] + 2 * mpmath.pi]
    pts = [start[0]] + [c[0] for c in inside] + [start[0] + 2 * mpmath.pi]
    T = travel_time(pen, H, pts[0], pts[-1], pts[1:-1], ends=(False, False))
    passages = [(_saddle(pen, start), 1)] + [(_saddle(pen, c), 1) for c in inside
                                            if c[1] == "saddle"]
    return FreeOrbit(theta0, omega0, float(H), "rotation", float(T), None, _merge(passages))


def _saddle(pen, c) -> Saddle:
    th, _, e = c
    return Saddle(float(th), float(pen(th)), e.stiffness, e.label, e.degenerate, e.cusp)


def _merge(passages):
    """One entry per saddle (the same saddle may bound both ends: a libration over 2 pi)."""
    out: dict[str, list] = {}
    for s, n in passages:
        key = s.label
        out[key] = [s, out[key][1] + n] if key in out else [s, n]
    return tuple((s, n) for s, n in out.values())


def travel_time(pen, H, lo, hi, breaks=(), ends=(True, True)):
    """integral_lo^hi sqrt(kappa) dtheta / sqrt(2 (H - V(theta))) at DPS digits (mpmath), split
    at `breaks` (put the critical points of V there); ends[i]: lo (hi) is a turning point,
    V = H, where theta = lo + u^2 (hi - u^2) removes the inverse-square-root singularity.
    pen: V(theta) callable with .moment(theta) = V'(theta) and .kappa (see _Potential)."""
    pts = [lo] + sorted(breaks) + [hi]
    tiny = mpmath.mpf(10) ** (-DPS // 2)
    total = mpmath.mpf(0)
    plain = lambda th: 1 / mpmath.sqrt(2 * (H - pen(th)))
    for i, (a, b) in enumerate(zip(pts[:-1], pts[1:])):
        if i == 0 and ends[0]:
            total += _end_piece(pen, a, b - a, +1, tiny)
        elif i == len(pts) - 2 and ends[1]:
            total += _end_piece(pen, b, b - a, -1, tiny)
        else:
            total += _quad(plain, a, b)
    return pen.kappa ** mpmath.mpf(0.5) * total


def _end_piece(pen, th_t, length, sign, tiny):
    """integral over theta in [th_t, th_t + sign*length] of dtheta/sqrt(2 (PEN(th_t) - PEN)),
    by theta = th_t + sign u^2; near u = 0 the integrand tends to 2/sqrt(2 |PEN'(th_t)|)."""
    H_t = pen(th_t)
    slope = abs(pen.moment(th_t))
    limit = 2 / mpmath.sqrt(2 * slope) if slope > 0 else None

    def f(u):
        if u * u < tiny and limit is not None:
            return limit
        return 2 * u / mpmath.sqrt(2 * (H_t - pen(th_t + sign * u * u)))

    return _quad(f, 0, mpmath.sqrt(length))


def _quad(f, a, b):
    """tanh-sinh at QUAD_DPS digits of f (evaluated at DPS digits) over [a, b]."""
    g = lambda x: _at_dps(f, x)
    with mpmath.workdps(QUAD_DPS):
        value, err = mpmath.quad(g, [a, b], error=True)
        if not err <= mpmath.mpf(10) ** (-13) * max(1, abs(value)):
            value, err = mpmath.quad(g, mpmath.linspace(a, b, 9), error=True, maxdegree=10)
    if not err <= mpmath.mpf(10) ** (-12) * max(1, abs(value)):
        raise ArithmeticError(f"period quadrature did not converge on [{a}, {b}] "
                              f"(error estimate {mpmath.nstr(err, 3)})")
    return value


def _at_dps(f, x):
    with mpmath.workdps(DPS):
        return f(x)


def period(p: Params, theta0: float, omega0: float = 0.0) -> FreeOrbit:
    """The period of the free conservative motion through (theta0, omega0): `orbit`, whose
    `.period` is T and `.kind` the orbit kind (float(result) is T).  Only the conservative
    system (xi = M0 = 0) has a free period; a damped or forced p is refused, not silently
    treated as conservative."""
    if isinstance(p, Params) and (p.xi > 0 or p.M0 > 0):
        raise ValueError(f"period: p has xi = {p.xi!r}, M0 = {p.M0!r}; the free period is that "
                         f"of the conservative orbit (xi = M0 = 0), where a damped or forced "
                         f"motion has none; pass p.replace(xi=0.0, M0=0.0) to compute the "
                         f"conservative orbit through the same point")
    return orbit(p, theta0, omega0)


def separatrix_log_slope(p: Params, orb: FreeOrbit) -> tuple[float, float]:
    """(H_s, c): near the separatrix level H_s closest to the orbit's energy, the period grows
    as T = -c log|H - H_s| + const with c = sum over the passages at that level of
    (times per period) * sqrt(kappa/|K_s|): near a hyperbolic saddle, kappa theta'' = |K_s|
    theta, and each pass takes sqrt(kappa/|K_s|) log(1/|H - H_s|) + O(1)."""
    if not orb.passages:
        raise ValueError("separatrix_log_slope: the orbit passes no saddle")
    H_s = min((s.energy for s, _ in orb.passages), key=lambda e: abs(e - orb.energy))
    near = [(s, n) for s, n in orb.passages if abs(s.energy - H_s) <= 1e-12 * max(1, abs(H_s))]
    bad = [s.label for s, _ in near if s.degenerate or s.cusp]
    if bad:
        raise ValueError(f"separatrix_log_slope: saddle(s) {bad} of {p} are degenerate or a "
                         f"cusp: the period does not grow logarithmically there")
    return H_s, float(sum(n * np.sqrt(p.kappa / abs(s.stiffness)) for s, n in near))


# -- backbones ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Branch:
    """One branch of the free-vibration backbone: orbits of one kind over an energy band
    (lo, hi) between the bottom of a well / separatrix levels; `limit` is the small-amplitude
    point (amplitude 0, Omega_n = sqrt(K/kappa)) of an in-well branch, else None."""

    kind: str
    band: tuple[float, float]
    orbits: tuple[FreeOrbit, ...]
    limit: tuple[float, float] | None = None

    @property
    def energy(self) -> np.ndarray:
        return np.array([o.energy for o in self.orbits])

    @property
    def amplitude(self) -> np.ndarray:
        return np.array([o.amplitude for o in self.orbits])

    @property
    def frequency(self) -> np.ndarray:
        return np.array([o.frequency for o in self.orbits])


def _fractions(n: int, closest: float, low: bool, high: bool) -> np.ndarray:
    """n fractions in (0, 1), evenly spread, plus logarithmic clusters towards the ends at a
    separatrix (low / high), down to `closest`."""
    k = max(2, int(np.ceil(-np.log10(closest))))
    t = list(np.linspace(0, 1, n + 2)[1:-1])
    cluster = list(np.logspace(-k, -1, k))
    t += cluster if low else [1e-3, 1e-2]
    t += [1 - c for c in cluster] if high else []
    return np.unique(np.clip(t, closest, 1 - closest))


def backbones(p: Params, points: int = 12, closest: float = 1e-6,
              rotation_span: float = 1.0) -> list[Branch]:
    """Every branch of the amplitude-frequency backbone of the free motion of p, each from the
    exact period: in-well for each center (one of a symmetric pair) up to the lowest separatrix
    level above it; cross-well between two separatrix levels; rotation above the highest,
    up to rotation_span * (H_top - H_min) above it.  Energies cluster logarithmically at the
    separatrix ends, down to the relative distance `closest`."""
    with mpmath.workdps(DPS):
        pen = _Potential(p)
        crit = _critical(p)
        levels = separatrix_energies(p)
        out = []
        centers = [(th, e) for th, kind, e in crit if kind == "center" and th >= 0]
        E_min = min(float(pen(th)) for th, _ in centers)
        for th_c, e in centers:
            E_c = float(pen(th_c))
            top = min(L for L in levels if L > E_c)
            orbits = tuple(orbit(p, float(th_c), _speed(p, t * (top - E_c)))
                           for t in _fractions(points, closest, False, True))
            limit = None if e.degenerate else (0.0, float(np.sqrt(e.stiffness / p.kappa)))
            out.append(Branch("in-well", (E_c, top), orbits, limit))
        saddle_at = {round(s.energy, 12): s.theta for s in saddles(p)}
        for lo, hi in zip(levels[:-1], levels[1:]):
            th_s = saddle_at[round(lo, 12)]
            orbits = tuple(orbit(p, th_s, _speed(p, t * (hi - lo)))
                           for t in _fractions(points, closest, True, True))
            out.append(Branch("cross-well", (lo, hi), orbits))
        top = levels[-1]
        span = rotation_span * (top - E_min)
        orbits = tuple(orbit(p, saddle_at[round(top, 12)], _speed(p, t * span))
                       for t in _fractions(points, closest, True, False))
        out.append(Branch("rotation", (top, top + span), orbits))
    return out


def _speed(p: Params, kinetic: float) -> float:
    """omega with kappa omega^2/2 = kinetic."""
    return float(np.sqrt(2 * kinetic / p.kappa))


# -- trajectories ---------------------------------------------------------------------------
def trajectory(p: Params, theta0: float, omega0: float, times, rtol: float = 1e-12):
    """theta(T), omega(T) of the free conservative system (11) at `times` (ascending, from 0),
    by `dipteran.simulate` (DOP853; xi and M0 of p are set to 0: the free motion)."""
    from dipteran.integrate.simulate import simulate

    times = np.asarray(times, dtype=float)
    traj = simulate(p.replace(xi=0.0, M0=0.0), (theta0, omega0), float(times[-1]),
                    t_eval=times, rtol=rtol, atol=rtol * 1e-2)
    return traj.theta, traj.omega
