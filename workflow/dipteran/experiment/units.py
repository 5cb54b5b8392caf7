"""Units of bench files, the conversions of bench sensors, and the one conversion to the
dimensionless variables of system (10).

The physical reading of dipteran.core.model: two wings, each with a mass m at radius d and a
spring (k, l); the dimensional equation is divided by 2 k l^2 and time is T = omega_n t with
omega_n = sqrt(k/m) (Eqs. 7-8, derived).  Hence, with the sidecar's nominal geometry,

    theta  [rad]                       (angles are already dimensionless)
    T      = omega_n t                  (time)
    M      = M_dim / (2 k l^2)          (a total moment about O: restoring, bias, friction,
                                         and the forcing amplitude, M0 = m0_total/(2 k l^2))
    Omega0 = omega_0 / omega_n          (excitation frequency, omega_0 = 2 pi f)
    omega  = thetadot / omega_n         (angular rate, d theta/dT)
    theta_TT = thetaddot / omega_n^2    (angular acceleration, d^2 theta/dT^2)

The unit factors and these scales are stated here once; model.MOMENT_UNIT and model.OMEGA_N
are the symbolic forms they are evaluated from.

A bench sensor channel goes to the model in four steps, one function each:

    raw --channel_si--> SI reading --to_coordinate--> SI derivative of the model coordinate
        --harmonic_to_coordinate--> (a harmonic's) coordinate amplitude --to_dimensionless-->

`channel_si` applies the unit (and a voltage channel's sensitivity), `to_coordinate` the
geometry (a linear sensor at radius `arm` on the wing reads arc length s = arm theta),
`harmonic_to_coordinate` the time-derivative order (ORDER) of a harmonic at omega, and
`to_dimensionless` the scales above.  `base_moment` and `base_forcing_duffing` turn a base
(frame) acceleration into the forcing of each model class; `relative_to_base` turns an absolute
reading into the motion relative to the frame.

Nothing here imports sympy at import time (validating a folder at parse time needs no sympy):
the symbolic scales and the base-excitation moment are lambdified on first use.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

#: standard gravity (m/s^2), the unit "g" of acceleration (CGPM 1901; exact by definition)
STANDARD_GRAVITY = 9.80665

#: quantity -> unit -> factor to SI (rad, s, N m, rad/s; m, m/s or rad/s, m/s^2 or rad/s^2, V).
#: The table is per quantity: "rad/s" of frequency (an excitation frequency omega_0) and "rad/s"
#: of velocity (an angular rate thetadot) are different quantities that share a unit name.
#: velocity and acceleration hold both linear units (m-based, and g) and angular ones
#: (rad- and deg-based); `angular` tells which.
UNITS = {
    "angle": {"rad": 1.0, "deg": math.pi / 180},
    "time": {"s": 1.0, "ms": 1e-3},
    "moment": {"N*m": 1.0, "N*mm": 1e-3},
    "frequency": {"rad/s": 1.0, "Hz": 2 * math.pi},
    "displacement": {"m": 1.0, "mm": 1e-3, "um": 1e-6},
    "velocity": {"m/s": 1.0, "mm/s": 1e-3, "rad/s": 1.0, "deg/s": math.pi / 180},
    "acceleration": {"m/s^2": 1.0, "mm/s^2": 1e-3, "g": STANDARD_GRAVITY,
                     "rad/s^2": 1.0, "deg/s^2": math.pi / 180},
    "voltage": {"V": 1.0, "mV": 1e-3},
}

#: the time-derivative order of each motion quantity (of the angle or of the displacement)
ORDER = {"angle": 0, "displacement": 0, "velocity": 1, "acceleration": 2}

#: the angular units of each motion quantity; every other unit of it is linear (m-based, g)
_ANGULAR_UNITS = {"angle": {"rad", "deg"}, "displacement": set(),
                  "velocity": {"rad/s", "deg/s"}, "acceleration": {"rad/s^2", "deg/s^2"}}

#: what a channel may read: a motion quantity, a moment (a torque sensor), or a voltage
#: (a sensor of one of those, through its sensitivity)
CHANNEL_QUANTITIES = (*ORDER, "moment", "voltage")

#: the directions of a base acceleration that base_moment knows (see there)
BASE_DIRECTIONS = ("along", "across")

#: the phase of the duffing model's forcing -a_b(t) relative to the base acceleration a_b(t)
BASE_FORCING_PHASE = math.pi


class UnitError(KeyError, ValueError):
    """An unknown or misplaced quantity or unit, with the offender named and the allowed names
    listed.  Both a KeyError (a name not in a table: `factor` always raised KeyError) and a
    ValueError (a bad entry of a channel spec), so either except clause catches it."""

    def __str__(self):                          # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


def _check(quantity: str, unit: str | None = None) -> None:
    if quantity not in UNITS:
        raise UnitError(f"unknown quantity {quantity!r}; one of {sorted(UNITS)}")
    if unit is not None and unit not in UNITS[quantity]:
        raise UnitError(f"unknown unit {unit!r} for {quantity}; one of {sorted(UNITS[quantity])}")


@lru_cache(maxsize=None)
def _scales():
    """model.MOMENT_UNIT (k, l) and model.OMEGA_N (k, m), lambdified.  Imported here, not at
    the top: validating a folder (parse time of the workflow) needs no sympy."""
    import sympy as sp

    from dipteran.core import model
    from dipteran.core.symbols import k, l, m
    return sp.lambdify((k, l), model.MOMENT_UNIT), sp.lambdify((k, m), model.OMEGA_N)


def factor(quantity: str, unit: str) -> float:
    """The factor that turns a value of `quantity` in `unit` into SI; KeyError (UnitError)
    naming the unknown quantity or unit and listing the allowed ones."""
    _check(quantity, unit)
    return UNITS[quantity][unit]


def angular(quantity: str, unit: str) -> bool:
    """True if `unit` of the motion quantity `quantity` is angular (angle; rad/s, deg/s;
    rad/s^2, deg/s^2), False if linear (displacement; m/s, mm/s; m/s^2, mm/s^2, g).  UnitError
    for an unknown unit or a quantity that is not a motion quantity (ORDER); a voltage channel
    is angular or linear by what it reads (`channel_reading`)."""
    _check(quantity, unit)
    if quantity not in ORDER:
        raise UnitError(f"{quantity!r} is not a motion quantity (angular or linear); "
                        f"one of {sorted(ORDER)}")
    return unit in _ANGULAR_UNITS[quantity]


def channel_reading(spec: dict) -> tuple[str, str]:
    """(quantity, unit) that a channel reads: its own for a motion or moment channel, its
    sensitivity's `per` for a voltage channel.  E.g. `angular(*channel_reading(spec))`."""
    for key in ("quantity", "unit"):
        if key not in spec:
            raise UnitError(f"a channel needs {key!r}: {{quantity: one of "
                            f"{list(CHANNEL_QUANTITIES)}, unit: <a unit of it>}}")
    quantity, unit = spec["quantity"], spec["unit"]
    _check(quantity, unit)
    if quantity not in CHANNEL_QUANTITIES:
        raise UnitError(f"a channel cannot read {quantity!r}; one of {list(CHANNEL_QUANTITIES)}")
    if quantity != "voltage":
        return quantity, unit
    sens = spec.get("sensitivity")
    if not isinstance(sens, dict) or "value" not in sens or not isinstance(sens.get("per"), dict):
        raise UnitError("a voltage channel needs sensitivity: {value: <V per unit>, "
                        "per: {quantity: <what the sensor reads>, unit: <its unit>}}")
    per = sens["per"]
    if "quantity" not in per or "unit" not in per:
        raise UnitError("sensitivity.per needs quantity and unit")
    pq, pu = per["quantity"], per["unit"]
    _check(pq, pu)
    if pq not in CHANNEL_QUANTITIES or pq == "voltage":
        raise UnitError(f"a sensitivity is per a motion quantity or a moment, not {pq!r}; one of "
                        f"{[q for q in CHANNEL_QUANTITIES if q != 'voltage']}")
    return pq, pu


def channel_si(values, spec: dict) -> tuple[str, np.ndarray]:
    """A sensor channel's raw values -> (the quantity it reads, its values in SI).

    spec: {quantity, unit} (a motion quantity of ORDER, or moment), or for quantity "voltage"
    {quantity: voltage, unit: V|mV, sensitivity: {value: <V per unit of per>, per: {quantity,
    unit}}}: reading = volts / value in per.unit, e.g. 1.6 V at 0.8 V/rad is 2 rad, 0.2 V at
    0.1 V/g is 2 g = 2 x 9.80665 m/s^2.  A negative sensitivity is an inverted sensor; zero is
    refused.  Other keys (role, arm, frame) are ignored here.  UnitError naming an unknown
    quantity or unit and listing the allowed ones."""
    quantity, unit = channel_reading(spec)
    raw = np.asarray(values)
    if spec["quantity"] != "voltage":
        return quantity, raw * UNITS[quantity][unit]
    volts = raw * UNITS["voltage"][spec["unit"]]
    return quantity, volts / _sensitivity(spec, unit) * UNITS[quantity][unit]


def channel_raw(si_values, spec: dict) -> np.ndarray:
    """The inverse of channel_si: SI values of what the channel reads -> its raw values in
    spec's unit (volts in spec's voltage unit for a voltage channel); for synthetic records."""
    quantity, unit = channel_reading(spec)
    si = np.asarray(si_values)
    if spec["quantity"] != "voltage":
        return si / UNITS[quantity][unit]
    volts = si / UNITS[quantity][unit] * _sensitivity(spec, unit)
    return volts / UNITS["voltage"][spec["unit"]]


def _sensitivity(spec: dict, unit: str) -> float:
    value = spec["sensitivity"]["value"]
    if (isinstance(value, bool) or not isinstance(value, (int, float))
            or not math.isfinite(value) or value == 0):
        raise ValueError(f"sensitivity.value {value!r} must be a finite non-zero number "
                         f"(V per {unit})")
    return float(value)


def _kind(quantity: str, angular_: bool | None, arm) -> bool:
    """Whether SI values of `quantity` are angular: fixed for angle and displacement, given
    (`angular=`) for velocity and acceleration, whose SI units are rad- or m-based; without
    an arm only linear values are allowed, so there angular=None means linear."""
    if quantity not in ORDER:
        raise UnitError(f"{quantity!r} is not a motion quantity; one of {sorted(ORDER)}")
    fixed = {"angle": True, "displacement": False}.get(quantity)
    if fixed is None:
        if angular_ is None and arm is None:
            return False
        if angular_ is None:
            raise ValueError(f"SI {quantity} is angular (rad-based) or linear (m-based): "
                             f"pass angular=units.angular({quantity!r}, unit)")
        return bool(angular_)
    if angular_ is not None and bool(angular_) != fixed:
        raise ValueError(f"{quantity} is always {'angular' if fixed else 'linear'}")
    return fixed


def _arm_ok(arm) -> float:
    if isinstance(arm, bool) or not (isinstance(arm, (int, float)) and math.isfinite(arm)
                                     and arm > 0):
        raise ValueError(f"arm {arm!r} must be a positive finite radius (m)")
    return float(arm)


def to_coordinate(quantity: str, si_values, arm: float | None = None, *,
                  angular: bool | None = None):
    """SI motion values -> the same time derivative of the model coordinate, in SI.

    `angular` says whether velocity/acceleration values are rad- or m-based (angle is angular,
    displacement linear: there it may be omitted; with arm None it defaults to linear, the
    only kind allowed there; with an arm it is required).  The model class is set by `arm`:

      * arm (m) given: the coordinate is the angle theta of the dipteran model.  Angular values
        are theta^(n) already and pass unchanged; a linear sensor on the wing at radius arm
        reads the arc length s = arm theta, so theta^(n) = s^(n) / arm.
      * arm None: the coordinate IS the linear displacement (the cubic double-well "duffing"
        model of a bench without this geometry): linear values pass unchanged, angular ones
        are refused (ValueError: an angular channel cannot be a displacement coordinate).
    """
    ang = _kind(quantity, angular, arm)
    values = np.asarray(si_values)
    if arm is None:
        if ang:
            raise ValueError(f"an angular channel ({quantity}) cannot be a displacement "
                             "coordinate: arm=None is the duffing model (coordinate in m); "
                             "give the arm for the dipteran model")
        return values
    arm = _arm_ok(arm)
    return values if ang else values / arm


def channel_coordinate(si_values, spec: dict, model: str) -> tuple[str, np.ndarray]:
    """A channel's SI reading (channel_si) -> (its motion quantity, the same time derivative
    of the model's coordinate): model dipteran, the angle (a linear sensor at spec["arm"]);
    model duffing, the displacement (a linear reading as it is)."""
    quantity, unit = channel_reading(spec)
    ang = angular(quantity, unit)
    if model == "dipteran":
        return quantity, (np.asarray(si_values) if ang else
                          to_coordinate(quantity, si_values, spec["arm"], angular=False))
    return quantity, to_coordinate(quantity, si_values, None, angular=ang)


def from_coordinate(quantity: str, coord_values, arm: float | None = None, *,
                    angular: bool | None = None):
    """The inverse of to_coordinate: the SI values (angular, or linear at radius arm) that a
    sensor of `quantity` reads for the given derivative of the model coordinate."""
    ang = _kind(quantity, angular, arm)
    values = np.asarray(coord_values)
    if arm is None:
        if ang:
            raise ValueError(f"an angular channel ({quantity}) cannot be a displacement "
                             "coordinate: arm=None is the duffing model (coordinate in m); "
                             "give the arm for the dipteran model")
        return values
    arm = _arm_ok(arm)
    return values if ang else values * arm


def _derivative_factor(order, omega):
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
        raise ValueError(f"order {order!r} must be a non-negative integer (units.ORDER)")
    omega = np.asarray(omega)
    if order > 0 and np.any(omega == 0):
        raise ValueError("omega = 0: a derivative of a constant carries no amplitude")
    return (1j * omega) ** int(order)


def harmonic_to_coordinate(z, order: int, omega):
    """The complex amplitude z of the order-th time derivative of a harmonic at angular
    frequency omega (rad/s) -> the complex amplitude of the coordinate itself:
    z / (i omega)^order.

    Convention: signal(t) = Re(z exp(i omega t)), so d/dt multiplies z by i omega (a phase lead
    of pi/2 per order, a gain of omega).  Phases are relative (to the excitation, or to any
    common time origin): only the factor (i omega)^order matters, not where t = 0 is.  Harmonic
    k of a drive at omega_0 has angular frequency k omega_0: the caller passes that.  order is
    ORDER[quantity]; z and omega may be arrays (broadcast)."""
    return np.asarray(z) / _derivative_factor(order, omega)


def coordinate_to_harmonic(z, order: int, omega):
    """The inverse of harmonic_to_coordinate: coordinate amplitude z -> the complex amplitude
    z (i omega)^order of its order-th time derivative (same convention)."""
    return np.asarray(z) * _derivative_factor(order, omega)


def moment_unit(geometry: dict) -> float:
    """2 k l^2 (N m): the moment that is 1 in system (10)."""
    return float(_scales()[0](geometry["k"], geometry["l"]))


def omega_n(geometry: dict) -> float:
    """sqrt(k/m) (rad/s): the time unit of system (10) is 1/omega_n."""
    return float(_scales()[1](geometry["k"], geometry["m"]))


def to_dimensionless(quantity: str, si_values, geometry: dict):
    """SI values of `quantity` -> the dimensionless variable of system (10) (see module doc).

    velocity and acceleration are ANGULAR rates of the coordinate theta (rad/s, rad/s^2, i.e.
    after to_coordinate with an arm): omega = thetadot / omega_n, theta_TT = thetaddot /
    omega_n^2.  Values may be complex amplitudes."""
    if quantity == "angle":
        return si_values
    if quantity == "time":
        return si_values * omega_n(geometry)
    if quantity == "moment":
        return si_values / moment_unit(geometry)
    if quantity == "frequency":
        return si_values / omega_n(geometry)
    if quantity == "velocity":
        return si_values / omega_n(geometry)
    if quantity == "acceleration":
        return si_values / omega_n(geometry) ** 2
    raise UnitError(f"no dimensionless form of {quantity!r}; one of "
                    "['acceleration', 'angle', 'frequency', 'moment', 'time', 'velocity']")


def from_dimensionless(quantity: str, values, geometry: dict):
    """The inverse of to_dimensionless (for captions and the physical reading of a fit)."""
    unit = to_dimensionless(quantity, 1.0, geometry)
    return values / unit


# -- base (frame) excitation ------------------------------------------------------------------
@lru_cache(maxsize=None)
def _base():
    """The generalized force on theta of a base acceleration a_b, derived from the model.

    The mass positions of the two mirrored wings (O at the origin, y up, the line OC pointing
    down; OA turns clockwise, OB counter-clockwise by theta) are checked against the model's
    own energies: their kinetic energy must be model.kinetic and their weight
    model.potential_gravity.  In the frame accelerating with a_b (a translation) each mass
    feels the d'Alembert force -m a_b, whose potential is m a_b . r; the generalized force is
    Q = -dV_b/dtheta.  Returns {direction: (sympy Q, lambdified Q(m, d, a_b, theta))}."""
    import sympy as sp

    from dipteran.core import model
    from dipteran.core.symbols import d, g, m, t, theta

    a_b = sp.Symbol("a_b", real=True)
    th = model.th
    wings = [(-d * sp.sin(th), -d * sp.cos(th)),    # OA, clockwise by theta from OC
             (d * sp.sin(th), -d * sp.cos(th))]     # OB, counter-clockwise
    if len(wings) != model.N_WINGS:
        raise AssertionError("one mass position per wing")
    kinetic = sum(m * (x.diff(t) ** 2 + y.diff(t) ** 2) / 2 for x, y in wings)
    gravity = sum(m * g * (y - y.subs(th, 0)) for _, y in wings)
    if sp.simplify(kinetic - model.kinetic) != 0:
        raise AssertionError("mass positions disagree with model.kinetic")
    if sp.simplify(gravity - model.potential_gravity) != 0:
        raise AssertionError("mass positions disagree with model.potential_gravity")
    # a_b > 0: "along" = the frame accelerates up (from C towards O, against gravity);
    # "across" = perpendicular to OC, in the plane of the wings
    unit = {"along": (0, 1), "across": (1, 0)}
    out = {}
    for name, (ex, ey) in unit.items():
        V_b = sum(m * a_b * (ex * x + ey * y) for x, y in wings).subs(th, theta)
        Q = sp.simplify(-sp.diff(V_b, theta))
        out[name] = (Q, sp.lambdify((m, d, a_b, theta), Q))
    return out


def base_moment(a_base_si: float, geometry: dict, theta_well: float = 0.0, *,
                direction: str) -> float:
    """The moment amplitude (N m, total about O) that a harmonic base acceleration of
    amplitude a_base_si (m/s^2, >= 0) exerts on the coordinate theta of the dipteran model,
    for a small swing about theta_well (rad); M0 = base_moment(...) / moment_unit(geometry).

    Derived (sympy, `_base`) from the mass positions that reproduce the model's kinetic and
    gravity energies: in the frame accelerating with a_b each wing mass m at radius d feels
    -m a_b, the pseudo-potential is V_b = sum_wings m a_b . r and Q = -dV_b/dtheta.

      * direction "along" (along OC, vertical; a_b > 0 upward): a_b adds to g, and
        Q = -N_WINGS m d a_b(t) sin(theta).  About a well, theta = theta_well + delta:
        Q = -N_WINGS m d a_b(t) (sin theta_well + delta cos theta_well + O(delta^2)).  The
        returned amplitude N_WINGS m d a_b |sin theta_well| is the additive forcing; the
        neglected part is a parametric (stiffness-modulating) term of relative size
        |delta cot theta_well|, first order in the swing: valid for a swing small against
        |tan theta_well|.  At theta_well = 0 the additive forcing vanishes (returned 0.0: the
        excitation is purely parametric there).  Phase: Q is opposite to a_b (pi) for
        sin theta_well > 0 and in phase (0) for sin theta_well < 0.
      * direction "across" (perpendicular to OC): the mirrored wings move oppositely
        (x_A = -x_B), so the pseudo-potential and Q vanish identically for the symmetric
        coordinate theta (derived: the two moments are equal and opposite; they drive only
        the antisymmetric mode, which this one-coordinate model does not have).  Refused with
        ValueError, not returned as 0.
    """
    if direction not in BASE_DIRECTIONS:
        raise UnitError(f"unknown base direction {direction!r}; one of {list(BASE_DIRECTIONS)}")
    if not (math.isfinite(a_base_si) and a_base_si >= 0):
        raise ValueError(f"a_base_si {a_base_si!r} is an amplitude: finite and >= 0 "
                         "(put a sign into the phase)")
    Q, fn = _base()[direction]
    if Q == 0:
        raise ValueError(f"a base acceleration {direction} OC exerts no generalized force on "
                         "the symmetric coordinate theta (derived: Q = 0; the mirrored wings "
                         "get equal and opposite moments): use direction='along', or a "
                         "two-coordinate model")
    return float(abs(fn(geometry["m"], geometry["d"], a_base_si, theta_well)))


def base_forcing_duffing(a_base_si: float) -> float:
    """The forcing amplitude (m/s^2) of the cubic double-well ("duffing") model of a base-driven
    bench, written per unit mass in the coordinate x relative to the base:

        x'' + c x' + k1 x + k3 x^3 = -a_b(t),

    so the forcing amplitude equals the base acceleration amplitude a_base_si (>= 0), and the
    forcing is shifted by BASE_FORCING_PHASE = pi from the base acceleration: a response phase
    measured against the excitation (base accelerometer) channel must add pi to be the phase
    against the forcing."""
    if not (math.isfinite(a_base_si) and a_base_si >= 0):
        raise ValueError(f"a_base_si {a_base_si!r} is an amplitude: finite and >= 0 "
                         "(put a sign into the phase)")
    return float(a_base_si)


def relative_to_base(z_abs, z_base):
    """Motion relative to the frame = absolute motion of the moving mass (e.g. an accelerometer
    on it) - the base's motion; same derivative order and units, complex amplitudes or
    samples."""
    return np.asarray(z_abs) - np.asarray(z_base)
