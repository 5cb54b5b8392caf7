"""The parameter point of the dimensionless model (10), validated on construction."""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass

#: name -> (test, what is allowed); the order is the signature of every generated function
_RULES = {
    "alpha": (lambda v: v > 0, "a finite number > 0 (alpha = a/l, a length ratio)"),
    "beta": (lambda v: v > 0, "a finite number > 0 (beta = b/l, a length ratio)"),
    "gamma": (lambda v: True, "a finite real number (gamma = m g d/(k l^2))"),
    "kappa": (lambda v: v > 0, "a finite number > 0 (kappa = I/(2 m l^2))"),
    "xi": (lambda v: v >= 0, "a finite number >= 0 (damping ratio)"),
    "M0": (lambda v: v >= 0, "a finite number >= 0 (forcing amplitude)"),
    "Omega": (lambda v: v > 0, "a finite number > 0 (forcing frequency Omega_0)"),
    "phi": (lambda v: True, "a finite real number (forcing phase)"),
}
NAMES = tuple(_RULES)


@dataclass(frozen=True)
class Params:
    """alpha = a/l, beta = b/l, gamma (gravity), kappa (inertia), xi (damping ratio),
    M0 and Omega (forcing amplitude and frequency Omega_0), phi (forcing phase); Eq. (7)."""

    alpha: float
    beta: float
    gamma: float = 0.0
    kappa: float = 1.0
    xi: float = 0.0
    M0: float = 0.0
    Omega: float = 1.0
    phi: float = 0.0

    def __post_init__(self):
        for name, (ok, allowed) in _RULES.items():
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"Params.{name} = {value!r}: must be {allowed}")
            if not math.isfinite(value) or not ok(value):
                raise ValueError(f"Params.{name} = {value!r}: must be {allowed}")
            object.__setattr__(self, name, float(value))

    def values(self) -> tuple[float, ...]:
        """The parameters in the order of NAMES (the generated functions' signature)."""
        return tuple(getattr(self, n) for n in NAMES)

    def replace(self, **changes) -> "Params":
        """A copy with some parameters changed (validated again)."""
        return Params(**{**asdict(self), **changes})

    def as_dict(self) -> dict[str, float]:
        return asdict(self)
