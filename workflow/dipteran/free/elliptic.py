"""Exact Jacobi-elliptic solutions of the approximations of Section 5.3, and the printed
elliptic forms (33)-(35).

The approximations, with their coefficients taken from the model at a parameter point p:
  * double-well Duffing, Eq. (50) (xi_0 = M0 = 0):  kappa theta'' = -theta (theta - theta_3)
    (theta - theta_4) = theta_3^2 theta - theta^3  (theta_4 = -theta_3, Eq. (17));
  * single-well soft Duffing, Eq. (60):  kappa theta'' = -K theta (theta^2 - pi^2) with
    K = -K(0)/pi^2 < 0, so that its linear stiffness at the center 0 is the model's K(0)
    and its saddles are the model's theta_2 = +-pi (the paper leaves K unspecified);
  * pendulum, Eq. (55):  kappa theta'' = -K_1 sin(theta - theta_c), with theta_c the model's
    center (0 or pi) and K_1 = K(theta_c) (the paper: K_1 = K(theta_1)).
Both Duffing forms are kappa theta'' = a theta - b theta^3.  Their solutions, with modulus
m and time scale lambda from the energy E = kappa omega^2/2 - a theta^2/2 + b theta^4/4
(amplitude A: the largest |theta| of the orbit), are
  a, b > 0, E < 0 (in one well):  theta = A dn(lambda T + u0, m), m = 2 - 2a/(b A^2),
                                  lambda = A sqrt(b/(2 kappa)), period 2K(m)/lambda;
  a, b > 0, E > 0 (across):       theta = A cn(lambda T + u0, m), m = b A^2/(2(b A^2 - a)),
                                  lambda = sqrt((b A^2 - a)/kappa), period 4K(m)/lambda;
  a, b > 0, E = 0 (homoclinic):   theta = sqrt(2a/b) sech(sqrt(a/kappa) T + u0);
  a, b < 0 (soft), E below the saddles:  theta = A sn(lambda T + u0, m),
                                  m = b A^2/(2a - b A^2), lambda = sqrt((b A^2/2 - a)/kappa),
                                  period 4K(m)/lambda;
  a, b < 0 at the saddle level (heteroclinic):  theta = sqrt(a/b) tanh(sqrt(-a/(2 kappa)) T + u0),
and the pendulum (E = kappa omega^2/2 + K_1 (1 - cos phi), phi = theta - theta_c):
  libration E < 2 K_1: sin(phi/2) = sqrt(m) sn(lambda T + u0, m), m = E/(2 K_1),
                       lambda = sqrt(K_1/kappa), period 4K(m)/lambda;
  rotation  E > 2 K_1: phi = 2 am(nu T + u0, m), m = 2 K_1/E, nu = sqrt(E/(2 kappa)),
                       one revolution in 2K(m)/nu;
  separatrix:          phi = 2 arctan(sinh(lambda T + u0)).
u0 puts (theta(0), omega(0)) at the initial condition.  Each is checked against its ODE at
high precision in tests/free/test_elliptic.py.  Evaluation is by mpmath (mpmath.ellipfun,
ellipk, ellipf), accurate as m -> 1, where scipy.special.ellipj is not.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp

from dipteran.core import printed
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria, hamiltonian
from dipteran.core.symbols import H as H_sym, T as T_sym, alpha, beta, kmod, theta0 as theta0_sym

#: |E - E_separatrix| <= this * max(1, |E_s|): the separatrix solution (double-precision
#: inputs cannot resolve closer levels)
SEPARATRIX_TOL = 1e-15


@dataclass(frozen=True)
class EllipticSolution:
    """theta(T) = center + sign * A * f(lam T + u0 | m) for the form `kind`:
    'dn', 'cn', 'sn', 'sech', 'tanh' (Duffing), 'libration', 'rotation', 'gd' (pendulum;
    A unused: theta = center + sign * phi)."""

    kind: str
    m: object
    lam: object
    u0: object
    A: object = 1
    sign: int = 1
    center: object = 0
    period: float = float("inf")

    def theta(self, T):
        """theta at time T (mpmath, at the current precision)."""
        u = self.lam * mpmath.mpf(T) + self.u0
        A, s, m, k = self.A, self.sign, self.m, self.kind
        if k in ("dn", "cn", "sn"):
            return s * A * mpmath.ellipfun(k, u, m=m)
        if k == "libration":
            return self.center + 2 * mpmath.asin(mpmath.sqrt(m) * mpmath.ellipfun("sn", u, m=m))
        return self._eval(T)[0]

    def omega(self, T):
        """dtheta/dT at time T (mpmath)."""
        return self._eval(T)[1]

    def _eval(self, T):
        u = self.lam * mpmath.mpf(T) + self.u0
        A, s, m, lam = self.A, self.sign, self.m, self.lam
        k = self.kind
        if k in ("dn", "cn", "sn"):
            sn, cn, dn = (mpmath.ellipfun(f, u, m=m) for f in ("sn", "cn", "dn"))
            th, om = {"dn": (dn, -m * sn * cn), "cn": (cn, -sn * dn), "sn": (sn, cn * dn)}[k]
            return s * A * th, s * A * lam * om
        if k == "sech":
            return s * A * mpmath.sech(u), -s * A * lam * mpmath.sech(u) * mpmath.tanh(u)
        if k == "tanh":
            return s * A * mpmath.tanh(u), s * A * lam * mpmath.sech(u) ** 2
        if k == "libration":
            sn, cn = mpmath.ellipfun("sn", u, m=m), mpmath.ellipfun("cn", u, m=m)
            r = mpmath.sqrt(m)
            return self.center + 2 * mpmath.asin(r * sn), 2 * r * lam * cn
        if k == "rotation":
            return (self.center + s * 2 * _am(u, m),
                    s * 2 * lam * mpmath.ellipfun("dn", u, m=m))
        if k == "gd":
            return self.center + s * 2 * mpmath.atan(mpmath.sinh(u)), s * 2 * lam * mpmath.sech(u)
        raise AssertionError(k)

    def values(self, times, dps: int = 20):
        """theta(T), omega(T) as float arrays at the times T (evaluated at dps digits)."""
        with mpmath.workdps(dps):
            pairs = [self._eval(t) for t in np.asarray(times, dtype=float)]
        return (np.array([float(a) for a, _ in pairs]), np.array([float(b) for _, b in pairs]))

    def theta_values(self, times, dps: int = 20) -> np.ndarray:
        """theta(T) alone as a float array (one Jacobi function per time)."""
        with mpmath.workdps(dps):
            return np.array([float(self.theta(t)) for t in np.asarray(times, dtype=float)])


def _am(u, m):
    """Jacobi amplitude am(u | m), continuous in u: am(u + 2K) = am(u) + pi."""
    K = mpmath.ellipk(m)
    n = mpmath.floor((u + K) / (2 * K))
    r = u - 2 * K * n
    return mpmath.atan2(mpmath.ellipfun("sn", r, m=m), mpmath.ellipfun("cn", r, m=m)) + n * mpmath.pi


def _sign(x) -> int:
    return -1 if x < 0 else 1


def _clip(x, lo, hi):
    return min(max(x, lo), hi)


@dataclass(frozen=True)
class Cubic:
    """kappa theta'' = a theta - b theta^3 (a, b > 0: double well; a, b < 0: soft single well)."""

    kappa: float
    a: float
    b: float
    name: str = ""

    def __post_init__(self):
        if not self.kappa > 0 or self.a * self.b <= 0:
            raise ValueError(f"Cubic: kappa = {self.kappa} must be > 0 and a = {self.a}, "
                             f"b = {self.b} nonzero of one sign (double well a, b > 0; soft "
                             f"single well a, b < 0)")

    @property
    def double_well(self) -> bool:
        return self.a > 0

    def potential(self, th):
        return -self.a * th**2 / 2 + self.b * th**4 / 4

    def energy(self, th, om):
        return self.kappa * om**2 / 2 + self.potential(th)

    def rhs(self, th):
        """d omega/dT."""
        return (self.a * th - self.b * th**3) / self.kappa

    @property
    def saddles(self) -> tuple[float, ...]:
        return (0.0,) if self.double_well else (-np.sqrt(self.a / self.b), np.sqrt(self.a / self.b))

    @property
    def separatrix_energy(self) -> float:
        return float(self.potential(self.saddles[-1]))

    def solution(self, theta0: float, omega0: float = 0.0) -> EllipticSolution:
        """The exact solution through (theta0, omega0) (see the module docstring)."""
        with mpmath.workdps(max(mpmath.mp.dps, 30)):
            k, a, b = (mpmath.mpf(v) for v in (self.kappa, self.a, self.b))
            th0, w0 = mpmath.mpf(theta0), mpmath.mpf(omega0)
            E = k * w0**2 / 2 - a * th0**2 / 2 + b * th0**4 / 4
            E_s = mpmath.mpf(self.separatrix_energy)
            on_sep = abs(E - E_s) <= SEPARATRIX_TOL * max(1, abs(E_s))
            if self.double_well:
                return self._double_well(k, a, b, th0, w0, E, on_sep)
            return self._soft(k, a, b, th0, w0, E, on_sep)

    def _double_well(self, k, a, b, th0, w0, E, on_sep):
        if on_sep:
            if th0 == 0:
                raise ValueError("Cubic.solution: at the saddle (0, 0) on the separatrix level: an "
                                 "equilibrium")
            A, lam = mpmath.sqrt(2 * a / b), mpmath.sqrt(a / k)
            s = _sign(th0)
            if w0 == 0:                              # at the turning point of the loop
                u0 = mpmath.mpf(0)
            else:
                u0 = mpmath.acosh(_clip(A / abs(th0), 1, mpmath.inf))
                u0 = -u0 if _sign(w0) == s else u0
            return EllipticSolution("sech", 1, lam, u0, A, s)
        A = mpmath.sqrt((a + mpmath.sqrt(a**2 + 4 * b * E)) / b)
        if E < 0:                                                  # in one well: dn
            m = 2 - 2 * a / (b * A**2)
            lam = A * mpmath.sqrt(b / (2 * k))
            s = _sign(th0)
            if w0 == 0:            # at the outer (u0 = 0) or inner (u0 = K) turning point
                inner = abs(th0) < A * (1 + mpmath.sqrt(1 - m)) / 2
                u0 = mpmath.ellipk(m) if inner else mpmath.mpf(0)
            else:
                r = _clip(abs(th0) / A, mpmath.sqrt(1 - m), 1)
                u0 = mpmath.ellipf(mpmath.asin(mpmath.sqrt(_clip((1 - r**2) / m, 0, 1))), m)
                u0 = -u0 if _sign(w0) == s else u0
            return EllipticSolution("dn", m, lam, u0, A, s, 0, float(2 * mpmath.ellipk(m) / lam))
        m = b * A**2 / (2 * (b * A**2 - a))                        # across the wells: cn
        lam = mpmath.sqrt((b * A**2 - a) / k)
        if w0 == 0:                                  # theta0 = +-A: u0 = 0 or 2K
            u0 = mpmath.mpf(0) if th0 > 0 else 2 * mpmath.ellipk(m)
        else:
            u0 = mpmath.ellipf(mpmath.acos(_clip(th0 / A, -1, 1)), m)
            u0 = -u0 if w0 > 0 else u0
        return EllipticSolution("cn", m, lam, u0, A, 1, 0, float(4 * mpmath.ellipk(m) / lam))

    def _soft(self, k, a, b, th0, w0, E, on_sep):
        th_s = mpmath.sqrt(a / b)
        if on_sep:
            if w0 == 0:
                raise ValueError("Cubic.solution: at rest on the saddle level: an equilibrium "
                                 "(+-sqrt(a/b)) or outside the well")
            s = _sign(w0)
            lam = mpmath.sqrt(-a / (2 * k))
            return EllipticSolution("tanh", 1, lam, mpmath.atanh(s * th0 / th_s), th_s, s)
        if E > mpmath.mpf(self.separatrix_energy) or abs(th0) >= th_s:
            raise ValueError(f"Cubic.solution: ({float(th0)}, {float(w0)}) is not inside the "
                             f"well of the soft Duffing {self.name or self}: the motion is "
                             f"unbounded")
        c, d = -a, -b
        A = mpmath.sqrt((c - mpmath.sqrt(c**2 - 4 * d * E)) / d)
        m = b * A**2 / (2 * a - b * A**2)
        lam = mpmath.sqrt((b * A**2 / 2 - a) / k)
        if w0 == 0:                                  # theta0 = +-A: u0 = +-K
            u0 = _sign(th0) * mpmath.ellipk(m)
        else:
            u0 = mpmath.ellipf(mpmath.asin(_clip(th0 / A, -1, 1)), m)
            u0 = 2 * mpmath.ellipk(m) - u0 if w0 < 0 else u0
        return EllipticSolution("sn", m, lam, u0, A, 1, 0, float(4 * mpmath.ellipk(m) / lam))


@dataclass(frozen=True)
class Pendulum:
    """kappa theta'' = -K1 sin(theta - center), K1 > 0 (Eq. (55) centred on the model's center)."""

    kappa: float
    K1: float
    center: float = 0.0
    name: str = ""

    def __post_init__(self):
        if not (self.kappa > 0 and self.K1 > 0):
            raise ValueError(f"Pendulum: kappa = {self.kappa} and K1 = {self.K1} must be > 0")

    def potential(self, th):
        return self.K1 * (1 - np.cos(th - self.center))

    def energy(self, th, om):
        return self.kappa * om**2 / 2 + self.potential(th)

    def rhs(self, th):
        return -self.K1 * np.sin(th - self.center) / self.kappa

    @property
    def saddles(self) -> tuple[float, ...]:
        return (self.center - np.pi, self.center + np.pi)

    @property
    def separatrix_energy(self) -> float:
        return 2 * self.K1

    def solution(self, theta0: float, omega0: float = 0.0) -> EllipticSolution:
        with mpmath.workdps(max(mpmath.mp.dps, 30)):
            k, K1, c = (mpmath.mpf(v) for v in (self.kappa, self.K1, self.center))
            w0 = mpmath.mpf(omega0)
            phi0 = mpmath.mpf(theta0) - c
            phi0 -= 2 * mpmath.pi * mpmath.nint(phi0 / (2 * mpmath.pi))   # (-pi, pi]
            E = k * w0**2 / 2 + K1 * (1 - mpmath.cos(phi0))
            lam = mpmath.sqrt(K1 / k)
            c0 = mpmath.mpf(theta0) - phi0            # the center nearest theta0
            if abs(E - 2 * K1) <= SEPARATRIX_TOL * max(1, 2 * K1):
                if w0 == 0:
                    raise ValueError("Pendulum.solution: at rest on a saddle (an equilibrium)")
                s = _sign(w0)
                return EllipticSolution("gd", 1, lam, mpmath.asinh(mpmath.tan(s * phi0 / 2)),
                                        1, s, c0)
            if E < 2 * K1:
                m = E / (2 * K1)
                if m == 0:
                    return EllipticSolution("libration", 0, lam, 0, 1, 1, c0,
                                            float(2 * mpmath.pi / lam))
                if w0 == 0:                              # phi0 = +-A: u0 = +-K
                    u0 = _sign(phi0) * mpmath.ellipk(m)
                else:
                    x = _clip(mpmath.sin(phi0 / 2) / mpmath.sqrt(m), -1, 1)
                    u0 = mpmath.ellipf(mpmath.asin(x), m)
                    u0 = 2 * mpmath.ellipk(m) - u0 if w0 < 0 else u0
                return EllipticSolution("libration", m, lam, u0, 1, 1, c0,
                                        float(4 * mpmath.ellipk(m) / lam))
            m = 2 * K1 / E
            nu = mpmath.sqrt(E / (2 * k))
            s = _sign(w0)
            return EllipticSolution("rotation", m, nu, mpmath.ellipf(s * phi0 / 2, m), 1, s, c0,
                                    float(2 * mpmath.ellipk(m) / nu))


# -- the approximations at a parameter point ---------------------------------------------------
def _equilibrium(p: Params, label: str):
    match = [e for e in equilibria(p) if e.label == label]
    return match[0] if match else None


def double_well_duffing(p: Params) -> Cubic:
    """Eq. (50) as printed (unit cubic coefficient), theta_3,4 = +-theta_3 of the model."""
    e = _equilibrium(p, "theta3")
    if e is None or e.kind != "center":
        raise ValueError(f"double_well_duffing: {p} has no double well (theta_3,4 centers); "
                         f"equilibria: {[(q.label, q.kind) for q in equilibria(p)]}")
    return Cubic(p.kappa, e.theta**2, 1.0, "double-well Duffing, Eq. (50)")


def soft_duffing(p: Params) -> Cubic:
    """Eq. (60) with K = -K(0)/pi^2: center 0 with the model's stiffness, saddles +-pi."""
    e = _equilibrium(p, "theta1")
    if e is None or e.kind != "center" or e.degenerate:
        raise ValueError(f"soft_duffing: theta = 0 is not a (non-degenerate) center of {p}")
    return Cubic(p.kappa, -e.stiffness, -e.stiffness / np.pi**2,
                 "single-well soft Duffing, Eq. (60)")


def pendulum(p: Params) -> Pendulum:
    """Eq. (55) centred on the model's center theta_c in {0, pi}, K1 = K(theta_c)."""
    for label, center in (("theta1", 0.0), ("theta2", np.pi)):
        e = _equilibrium(p, label)
        if e is not None and e.kind == "center" and not e.degenerate:
            return Pendulum(p.kappa, e.stiffness, center, "pendulum, Eq. (55)")
    raise ValueError(f"pendulum: neither 0 nor pi is a (non-degenerate) center of {p}")


# -- the printed forms (33)-(35) -----------------------------------------------------------------
PRINTED_FORMS = {"33": "sn", "34": "cn", "35": "dn"}


def _jacobi(kind: str, u, k):
    """Jacobi function `kind` of modulus k, real for real k > 1 too (reciprocal-modulus
    transformation, DLMF 22.17.2-4: sn(u, k) = sn(k u, 1/k)/k, cn(u, k) = dn(k u, 1/k),
    dn(u, k) = cn(k u, 1/k))."""
    if abs(k) <= 1:
        return mpmath.ellipfun(kind, u, k=k)
    other = {"sn": "sn", "cn": "dn", "dn": "cn"}[kind]
    v = mpmath.ellipfun(other, k * u, k=1 / k)
    return v / k if kind == "sn" else v


@dataclass(frozen=True)
class PrintedForm:
    """theta = theta_0 f(T, k) of the printed Eq. (33) (f = sn), (34) (cn) or (35) (dn), as
    printed: unit time scale, theta_0 the initial angle, the printed modulus k computed from
    the model's energy H = kappa omega0^2/2 + PEN(theta0)."""

    number: str
    kind: str
    theta0: float
    k: float
    period: float

    def theta(self, times) -> np.ndarray:
        with mpmath.workdps(20):
            return np.array([float(self._f(mpmath.mpf(float(t)))) for t in np.atleast_1d(times)])

    def _f(self, T):
        return _printed_fn(self.number)(T, self.theta0, self.k)


@lru_cache(maxsize=None)
def _printed_fn(number: str):
    """theta(T, theta_0, k) of the printed part '<number>.theta', lambdified (sn, cn, dn by
    `_jacobi`)."""
    expr = printed.part(f"{number}.theta").expr.rhs
    funcs = {name: (lambda kind: lambda u, kk: _jacobi(kind, u, kk))(name)
             for name in ("sn", "cn", "dn")}
    return sp.lambdify((T_sym, theta0_sym, kmod), expr, modules=[funcs, "mpmath"])


def printed_solution(number: str, p: Params, theta0: float, omega0: float = 0.0) -> PrintedForm:
    """The printed Eq. (33), (34) or (35) for the initial condition (theta0, omega0) of the
    model at p (see PrintedForm).  A printed modulus outside the stated (0, 1) is kept."""
    if number not in PRINTED_FORMS:
        raise ValueError(f"printed_solution: number = {number!r}: must be one of "
                         f"{sorted(PRINTED_FORMS)}")
    H = float(hamiltonian(np.array(theta0), np.array(omega0), p))
    k = float(printed.part(f"{number}.k").expr.rhs.subs({H_sym: H, alpha: p.alpha,
                                                        beta: p.beta}))
    kind = PRINTED_FORMS[number]
    with mpmath.workdps(30):
        # periods in T of sn, cn (4K) and dn (2K) at modulus k <= 1; for k > 1 those of the
        # transformed functions of modulus 1/k and argument k T
        quarter = {"sn": 4, "cn": 4, "dn": 2} if k <= 1 else {"sn": 4, "cn": 2, "dn": 4}
        m = k**2 if k <= 1 else 1 / k**2
        per = quarter[kind] * mpmath.ellipk(m) / (1 if k <= 1 else k)
    return PrintedForm(number, kind, float(theta0), k, float(per))
