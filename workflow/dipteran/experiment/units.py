"""Units of bench files, and the one conversion to the dimensionless variables of system (10).

The physical reading of dipteran.core.model: two wings, each with a mass m at radius d and a
spring (k, l); the dimensional equation is divided by 2 k l^2 and time is T = omega_n t with
omega_n = sqrt(k/m) (Eqs. 7-8, derived).  Hence, with the sidecar's nominal geometry,

    theta  [rad]                       (angles are already dimensionless)
    T      = omega_n t                  (time)
    M      = M_dim / (2 k l^2)          (a total moment about O: restoring, bias, friction,
                                         and the forcing amplitude, M0 = m0_total/(2 k l^2))
    Omega0 = omega_0 / omega_n          (excitation frequency, omega_0 = 2 pi f)

The unit factors and these scales are stated here once; model.MOMENT_UNIT and model.OMEGA_N
are the symbolic forms they are evaluated from.
"""
from __future__ import annotations

import math
from functools import lru_cache

#: quantity -> unit -> factor to SI (rad, s, N m, rad/s)
UNITS = {
    "angle": {"rad": 1.0, "deg": math.pi / 180},
    "time": {"s": 1.0, "ms": 1e-3},
    "moment": {"N*m": 1.0, "N*mm": 1e-3},
    "frequency": {"rad/s": 1.0, "Hz": 2 * math.pi},
}



@lru_cache(maxsize=None)
def _scales():
    """model.MOMENT_UNIT (k, l) and model.OMEGA_N (k, m), lambdified.  Imported here, not at
    the top: validating a folder (parse time of the workflow) needs no sympy."""
    import sympy as sp

    from dipteran.core import model
    from dipteran.core.symbols import k, l, m
    return sp.lambdify((k, l), model.MOMENT_UNIT), sp.lambdify((k, m), model.OMEGA_N)


def factor(quantity: str, unit: str) -> float:
    """The factor that turns a value of `quantity` in `unit` into SI; KeyError if unknown."""
    return UNITS[quantity][unit]


def moment_unit(geometry: dict) -> float:
    """2 k l^2 (N m): the moment that is 1 in system (10)."""
    return float(_scales()[0](geometry["k"], geometry["l"]))


def omega_n(geometry: dict) -> float:
    """sqrt(k/m) (rad/s): the time unit of system (10) is 1/omega_n."""
    return float(_scales()[1](geometry["k"], geometry["m"]))


def to_dimensionless(quantity: str, si_values, geometry: dict):
    """SI values of `quantity` -> the dimensionless variable of system (10) (see module doc)."""
    if quantity == "angle":
        return si_values
    if quantity == "time":
        return si_values * omega_n(geometry)
    if quantity == "moment":
        return si_values / moment_unit(geometry)
    if quantity == "frequency":
        return si_values / omega_n(geometry)
    raise KeyError(quantity)


def from_dimensionless(quantity: str, values, geometry: dict):
    """The inverse of to_dimensionless (for captions and the physical reading of a fit)."""
    unit = to_dimensionless(quantity, 1.0, geometry)
    return values / unit
