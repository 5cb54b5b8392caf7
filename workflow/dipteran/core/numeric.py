"""Numeric callables generated from the symbolic model (sympy.lambdify), never re-typed.

Every function has the signature f(theta, omega, T, alpha, beta, gamma, kappa, xi, M0,
Omega, phi) so that callers pass Params.values() unchanged; `numpy_fn` broadcasts over
arrays, `mpmath_fn` evaluates at the working precision of mpmath.mp.
"""
from __future__ import annotations

from functools import lru_cache

import mpmath
import numpy as np
import sympy as sp

from dipteran.core import model
from dipteran.core.params import NAMES, Params
from dipteran.core.symbols import M0, Omega, T, alpha, beta, gamma, kappa, omega, phi, theta, xi

ARGS = (theta, omega, T, alpha, beta, gamma, kappa, xi, M0, Omega, phi)


def expression(name: str) -> sp.Expr:
    """A derived expression by name (KeyError lists the names that exist)."""
    exprs = model.derived()
    if name not in exprs:
        raise KeyError(f"no derived expression {name!r}; known: {sorted(exprs)}")
    return exprs[name]


@lru_cache(maxsize=None)
def numpy_fn(name: str):
    """numpy version of a derived expression (or its n-th theta-derivative: 'moment@3')."""
    return sp.lambdify(ARGS, _expr(name), modules="numpy")


@lru_cache(maxsize=None)
def mpmath_fn(name: str):
    """mpmath version of a derived expression, for high-precision evaluation."""
    return sp.lambdify(ARGS, _expr(name), modules="mpmath")


#: (spring length / l)^2 without cancellation near theta = 0 when alpha ~ beta
_D = alpha**2 + beta**2 - 2 * alpha * beta * sp.cos(theta)
_D_STABLE = (alpha - beta) ** 2 + 4 * alpha * beta * sp.sin(theta / 2) ** 2
assert sp.simplify(sp.expand_trig(_D_STABLE.rewrite(sp.cos)) - _D) == 0


def _expr(name: str) -> sp.Expr:
    """The expression to compile: derived, differentiated if asked, D written stably."""
    base, _, order = name.partition("@")
    expr = expression(base)
    if order:
        expr = sp.diff(expr, theta, int(order))
    return expr.subs(_D, _D_STABLE)


def evaluate(name: str, theta_values, p, omega_values=0.0, T_values=0.0) -> np.ndarray:
    """numpy evaluation of a derived expression at angles theta for Params p."""
    th = np.asarray(theta_values, dtype=float)
    out = numpy_fn(name)(th, omega_values, T_values, *p.values())
    return np.broadcast_to(np.asarray(out, dtype=float), np.broadcast(th, omega_values).shape).copy()


def evaluate_grid(name: str, theta_values, omega_values=0.0, T_values=0.0, **params) -> np.ndarray:
    """numpy evaluation broadcast over theta and over arrays of parameters (e.g. an alpha-beta
    grid); parameters not given take the defaults of Params, alpha and beta must be given."""
    unknown = sorted(set(params) - set(NAMES))
    if unknown or not {"alpha", "beta"} <= set(params):
        raise ValueError(f"evaluate_grid({name!r}): parameters {sorted(params)}: unknown "
                         f"{unknown}; alpha and beta are required; allowed: {list(NAMES)}")
    vals = [np.asarray(params.get(n, getattr(Params, n, None)), dtype=float) for n in NAMES]
    for n, v in zip(NAMES, vals):    # the rules of Params hold at the extremes of each array
        for extreme in (v.min(), v.max()):
            try:
                Params(**{**{m: 1.0 for m in NAMES}, n: float(extreme)})
            except ValueError as err:
                raise ValueError(f"evaluate_grid({name!r}): {err}") from None
    args = [np.asarray(theta_values, dtype=float), omega_values, T_values, *vals]
    out = numpy_fn(name)(*args)
    return np.broadcast_to(np.asarray(out, dtype=float), np.broadcast(*args).shape).copy()


def evaluate_mp(name: str, theta_value, p, omega_value=0, T_value=0):
    """mpmath evaluation at the current mpmath.mp precision (parameters taken exactly)."""
    vals = [mpmath.mpf(v) for v in p.values()]
    return mpmath_fn(name)(mpmath.mpf(theta_value) if not isinstance(theta_value, mpmath.mpf)
                           else theta_value, mpmath.mpf(omega_value), mpmath.mpf(T_value), *vals)
