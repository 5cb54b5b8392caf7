"""The virtual prototype: the dimensional mechanism of Fig. 1(c) plus what a bench adds.

Its equation is the model's own Lagrange equation (core.model: the Lagrangian, the Rayleigh
function of the two dampers, the two driving moments) with two more generalized forces on
theta, which the ideal model (10) lacks:

  * a constant bias moment Q_b (a pre-twisted hinge or a cable: it makes the wells unequal),
  * Coulomb hinge friction -M_f sgn(thetadot), regularised as -M_f tanh(thetadot/eps) with
    eps = `friction_velocity` (rad/s).  The regularisation turns sticking into a creep at
    |thetadot| < eps atanh(|M_net|/M_f); with eps = 1e-5 rad/s that is far below the camera's
    resolution over a record.  The stiff direction it adds (M_f/(I eps) ~ 1e6 /s) is why the
    integrator is LSODA.

The instruments add an angle offset (their zero is not the line OC) and the rest (noise,
quantisation, frame rate, dropped frames, drift, clipping) in `synthetic`.  Integrated with
scipy's solve_ivp in SI units; the sympy equation is lambdified, never re-typed.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from dipteran.core import model
from dipteran.core.params import Params
from dipteran.core.symbols import a, b, c, d, g, k, l, m, m0, omega0, phi
from dipteran.core.symbols import alpha, beta, gamma, kappa, xi

t = sp.Symbol("t", real=True)
Q_b, M_f, eps = sp.symbols("Q_b M_f epsilon", real=True)
_q, _qd, _qdd = sp.symbols("q qd qdd", real=True)
_DIM = (a, b, l, d, m, k, c, g, Q_b, M_f, eps, m0, omega0, phi)


@dataclass(frozen=True)
class Prototype:
    """The bench, SI units: geometry a, b, l, d (m), mass m of one wing (kg), stiffness k of
    one spring (N/m), damper c of one spring (N s/m), gravity g; friction (N m, total hinge
    Coulomb moment), bias (N m, constant moment), offset (rad, instrument zero)."""

    a: float = 0.10
    b: float = 0.15
    l: float = 0.10
    d: float = 0.10
    m: float = 0.015
    k: float = 40.0
    c: float = 0.03098387
    g: float = 9.81
    friction: float = 2.4e-3
    bias: float = 3.2e-3
    offset: float = 0.015
    friction_velocity: float = 1e-5

    def geometry(self) -> dict:
        return {n: getattr(self, n) for n in ("a", "b", "l", "d", "m", "k", "g")}

    def params(self) -> Params:
        """alpha, beta, gamma, kappa, xi of system (10) from model.GROUPS (Eq. 7, derived)."""
        vals = {s: float(e.subs(self._subs())) for s, e in model.GROUPS.items()
                if s in (alpha, beta, gamma, kappa, xi)}
        return Params(alpha=vals[alpha], beta=vals[beta], gamma=vals[gamma],
                      kappa=vals[kappa], xi=vals[xi])

    def _subs(self):
        return {a: self.a, b: self.b, l: self.l, d: self.d, m: self.m, k: self.k, c: self.c,
                g: self.g}

    def moment_unit(self) -> float:
        return float(model.MOMENT_UNIT.subs(self._subs()))

    def omega_n(self) -> float:
        return float(model.OMEGA_N.subs(self._subs()))

    def _args(self, m0_total=0.0, omega=1.0, phase=0.0):
        # the model's generalized force is N_WINGS m0 sin(...): m0 per wing
        return (self.a, self.b, self.l, self.d, self.m, self.k, self.c, self.g, self.bias,
                self.friction, self.friction_velocity, m0_total / model.N_WINGS, omega, phase)

    def replace(self, **changes) -> "Prototype":
        return Prototype(**{**asdict(self), **changes})


@lru_cache(maxsize=None)
def _equations():
    """(thetaddot(t, q, qd, *_DIM), holding moment(q, direction, *_DIM)) from the model."""
    th = model.th
    extra = Q_b - M_f * sp.tanh(th.diff(t) / eps)
    eom = model.euler_lagrange(model.lagrangian, model.rayleigh,
                               model.generalized_force + extra, th, model.t)
    eom = eom.subs(model.t, t) if model.t != t else eom
    plain = eom.subs({th.diff(model.t, 2): _qdd, th.diff(model.t): _qd}).subs(th, _q)
    plain = plain.subs(model.t, t)
    acc = -plain.subs(_qdd, 0) / plain.diff(_qdd)      # the equation is linear in thetaddot
    # at rest, pushed slowly in `direction` (+1 up, -1 down): the moment that holds the wings
    # balances the restoring and bias moments and the friction, which opposes the motion
    s = sp.Symbol("s", real=True)
    hold = (plain.subs({_qdd: 0, _qd: 0, m0: 0}) + s * M_f)
    return (sp.lambdify((t, _q, _qd) + _DIM, acc, "math", cse=True),
            sp.lambdify((_q, s) + _DIM, hold, "numpy", cse=True))


def holding_moment(proto: Prototype, theta, direction=0.0):
    """The total moment (N m) that holds the wings at true angle theta, approached in
    `direction` (+1 increasing, -1 decreasing, 0 frictionless)."""
    return _equations()[1](np.asarray(theta, float), np.asarray(direction, float),
                           *proto._args())


def simulate(proto: Prototype, theta0: float, t_eval, omega0: float = 0.0,
             m0_total: float = 0.0, omega: float = 1.0, phase: float = 0.0, t0: float = 0.0,
             rtol: float = 1e-9, atol: float = 1e-11):
    """(theta, thetadot) at t_eval (s) from rest-or-omega0 at t0; the forcing is the total
    moment m0_total sin(omega t + phase) about O (N m, rad/s)."""
    acc = _equations()[0]
    args = proto._args(m0_total, omega, phase)
    te = np.asarray(t_eval, float)
    sol = solve_ivp(lambda tt, y: (y[1], acc(tt, y[0], y[1], *args)), (t0, te[-1]),
                    (theta0, omega0), method="LSODA", t_eval=te, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"prototype.simulate: {sol.message}")
    return sol.y[0], sol.y[1]


def acceleration(proto: Prototype, t, theta, thetadot, m0_total: float = 0.0,
                 omega: float = 1.0, phase: float = 0.0) -> np.ndarray:
    """thetaddot (rad/s^2) at the states (t, theta, thetadot) (arrays alike) from the same
    equation `simulate` integrates (forcing m0_total sin(omega t + phase), N m, rad/s)."""
    acc = _equations()[0]
    args = proto._args(m0_total, omega, phase)
    t, theta, thetadot = np.broadcast_arrays(*(np.asarray(v, float) for v in (t, theta, thetadot)))
    return np.array([acc(tt, q, qd, *args) for tt, q, qd in zip(t.ravel(), theta.ravel(),
                                                                 thetadot.ravel())]
                    ).reshape(t.shape)
