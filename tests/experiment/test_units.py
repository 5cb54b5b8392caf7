"""Bench-sensor conversions (dipteran.experiment.units), tested by round trips and by oracles
that do not use the code: unit factors written from their definitions, harmonics sampled from
an analytic theta(t) and fitted by least squares, the base-excitation moment by finite
differences of a pseudo-potential written out by hand, the duffing base drive by integrating
the absolute-frame equation."""
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from dipteran.experiment import units

# the virtual prototype (experiment.prototype.Prototype().geometry()), written out
GEOMETRY = {"a": 0.1, "b": 0.15, "l": 0.1, "d": 0.1, "m": 0.015, "k": 40.0, "g": 9.81}

# one value in each unit and the same value in SI, from the definitions of the units
ORACLE = {
    ("angle", "rad"): (2.0, 2.0),
    ("angle", "deg"): (180.0, math.pi),
    ("time", "s"): (3.0, 3.0),
    ("time", "ms"): (1000.0, 1.0),
    ("moment", "N*m"): (0.5, 0.5),
    ("moment", "N*mm"): (1000.0, 1.0),
    ("frequency", "rad/s"): (7.0, 7.0),
    ("frequency", "Hz"): (1.0, 2 * math.pi),
    ("displacement", "m"): (0.25, 0.25),
    ("displacement", "mm"): (1000.0, 1.0),
    ("displacement", "um"): (1e6, 1.0),
    ("velocity", "m/s"): (1.5, 1.5),
    ("velocity", "mm/s"): (1000.0, 1.0),
    ("velocity", "rad/s"): (4.0, 4.0),
    ("velocity", "deg/s"): (360.0, 2 * math.pi),
    ("acceleration", "m/s^2"): (9.0, 9.0),
    ("acceleration", "mm/s^2"): (1000.0, 1.0),
    ("acceleration", "g"): (2.0, 2 * 9.80665),
    ("acceleration", "rad/s^2"): (5.0, 5.0),
    ("acceleration", "deg/s^2"): (90.0, math.pi / 2),
    ("voltage", "V"): (1.2, 1.2),
    ("voltage", "mV"): (1000.0, 1.0),
}
ANGULAR = {("angle", "rad"): True, ("angle", "deg"): True,
           ("displacement", "m"): False, ("displacement", "mm"): False,
           ("displacement", "um"): False,
           ("velocity", "m/s"): False, ("velocity", "mm/s"): False,
           ("velocity", "rad/s"): True, ("velocity", "deg/s"): True,
           ("acceleration", "m/s^2"): False, ("acceleration", "mm/s^2"): False,
           ("acceleration", "g"): False,
           ("acceleration", "rad/s^2"): True, ("acceleration", "deg/s^2"): True}
ALL_UNITS = [(q, u) for q in units.UNITS for u in units.UNITS[q]]
MOTION_UNITS = [(q, u) for q, u in ALL_UNITS if q in units.ORDER]


def _fit(t, signal, omegas):
    """Least-squares complex amplitudes z_j with signal = sum Re(z_j exp(i w_j t)):
    Re(z e^{iwt}) = Re(z) cos(wt) - Im(z) sin(wt)."""
    cols = [f(w * t) for w in omegas for f in (np.cos, np.sin)]
    coef, *_ = np.linalg.lstsq(np.column_stack(cols), signal, rcond=None)
    return [coef[2 * j] - 1j * coef[2 * j + 1] for j in range(len(omegas))]


def _wrap(phase):
    return (phase + math.pi) % (2 * math.pi) - math.pi


# -- tables ------------------------------------------------------------------------------------
def test_every_unit_has_an_oracle_and_the_old_ones_are_kept():
    assert set(ORACLE) == set(ALL_UNITS)
    assert set(ANGULAR) == set(MOTION_UNITS)
    for q, names in {"angle": {"rad", "deg"}, "time": {"s", "ms"}, "moment": {"N*m", "N*mm"},
                     "frequency": {"rad/s", "Hz"}}.items():
        assert set(units.UNITS[q]) == names


@pytest.mark.parametrize("quantity,unit", ALL_UNITS)
def test_factor_against_the_definition(quantity, unit):
    raw, si = ORACLE[(quantity, unit)]
    assert raw * units.factor(quantity, unit) == pytest.approx(si, rel=1e-15)


def test_order():
    assert units.ORDER == {"angle": 0, "displacement": 0, "velocity": 1, "acceleration": 2}


@pytest.mark.parametrize("quantity,unit", MOTION_UNITS)
def test_angular(quantity, unit):
    assert units.angular(quantity, unit) is ANGULAR[(quantity, unit)]


def test_frequency_and_velocity_rad_per_s_are_different_quantities():
    assert units.factor("frequency", "rad/s") == units.factor("velocity", "rad/s") == 1.0
    assert units.factor("frequency", "Hz") == pytest.approx(2 * math.pi)
    with pytest.raises(KeyError, match="'Hz' for velocity"):
        units.factor("velocity", "Hz")
    with pytest.raises(ValueError, match="not a motion quantity"):
        units.angular("frequency", "rad/s")


# -- round trips -------------------------------------------------------------------------------
@pytest.mark.parametrize("quantity,unit", ALL_UNITS)
def test_raw_si_raw(quantity, unit):
    raw = np.random.default_rng(1).normal(0, 50, 200)
    if quantity in units.CHANNEL_QUANTITIES:
        spec = {"quantity": quantity, "unit": unit}
        if quantity == "voltage":
            spec["sensitivity"] = {"value": 0.37, "per": {"quantity": "acceleration",
                                                         "unit": "g"}}
        read, si = units.channel_si(raw, spec)
        assert read == ("acceleration" if quantity == "voltage" else quantity)
        np.testing.assert_allclose(si, raw * ORACLE[(quantity, unit)][1]
                                   / ORACLE[(quantity, unit)][0]
                                   * (9.80665 / 0.37 if quantity == "voltage" else 1),
                                   rtol=1e-13)
        np.testing.assert_allclose(units.channel_raw(si, spec), raw, rtol=1e-13)
    else:                                          # time, frequency: not a channel
        with pytest.raises(ValueError, match=f"cannot read '{quantity}'"):
            units.channel_si(raw, {"quantity": quantity, "unit": unit})
    np.testing.assert_allclose(raw * units.factor(quantity, unit) / units.factor(quantity, unit),
                               raw, rtol=1e-15)


@pytest.mark.parametrize("quantity,unit", MOTION_UNITS)
def test_si_coordinate_si_with_an_arm(quantity, unit):
    rng = np.random.default_rng(2)
    si, arm = rng.normal(0, 3, 100), rng.uniform(0.01, 0.5)
    ang = units.angular(quantity, unit)
    coord = units.to_coordinate(quantity, si, arm, angular=ang)
    # oracle: theta^(n) = s^(n) / arm for a linear sensor, unchanged for an angular one
    np.testing.assert_allclose(coord, si if ang else si / arm, rtol=1e-15)
    np.testing.assert_allclose(units.from_coordinate(quantity, coord, arm, angular=ang), si,
                               rtol=1e-14)
    if not ang:                                    # duffing: the coordinate is the displacement
        for kw in ({"angular": False}, {}):        # without an arm, linear is the default
            np.testing.assert_array_equal(units.to_coordinate(quantity, si, **kw), si)
            np.testing.assert_array_equal(units.from_coordinate(quantity, si, **kw), si)
    elif quantity != "angle":                      # an angular rate has no displacement
        with pytest.raises(ValueError, match="cannot be a displacement coordinate"):
            units.to_coordinate(quantity, si, angular=True)


@pytest.mark.parametrize("order", [0, 1, 2, 3])
def test_harmonic_round_trip(order):
    rng = np.random.default_rng(3)
    z = rng.normal(size=50) + 1j * rng.normal(size=50)
    omega = rng.uniform(0.1, 300, 50)
    coord = units.harmonic_to_coordinate(z, order, omega)
    np.testing.assert_allclose(coord * (1j * omega) ** order, z, rtol=1e-13)   # the definition
    np.testing.assert_allclose(units.coordinate_to_harmonic(coord, order, omega), z, rtol=1e-13)


@pytest.mark.parametrize("quantity", ["angle", "time", "moment", "frequency", "velocity",
                                      "acceleration"])
def test_dimensionless_round_trip(quantity):
    rng = np.random.default_rng(4)
    values = rng.normal(0, 10, 100)
    geo = dict(GEOMETRY, k=rng.uniform(5, 80), m=rng.uniform(0.005, 0.05),
               l=rng.uniform(0.05, 0.2))
    x = units.to_dimensionless(quantity, values, geo)
    np.testing.assert_allclose(units.from_dimensionless(quantity, x, geo), values, rtol=1e-13)
    wn, mu = math.sqrt(geo["k"] / geo["m"]), 2 * geo["k"] * geo["l"] ** 2   # by hand
    scale = {"angle": 1, "time": 1 / wn, "moment": mu, "frequency": wn, "velocity": wn,
             "acceleration": wn ** 2}[quantity]
    np.testing.assert_allclose(x, values / scale, rtol=1e-13)


def test_dimensionless_rates_are_derivatives_in_T():
    """theta = A sin(w t) = A sin(Omega0 T): d theta/dT = A Omega0 cos, d2/dT2 = -A Omega0^2
    sin, with Omega0 the dimensionless frequency: the rate scales follow from the time scale."""
    A, w = 0.4, 37.0
    Om = units.to_dimensionless("frequency", w, GEOMETRY)
    assert units.to_dimensionless("velocity", A * w, GEOMETRY) == pytest.approx(A * Om)
    assert units.to_dimensionless("acceleration", A * w**2, GEOMETRY) == pytest.approx(A * Om**2)
    T = units.to_dimensionless("time", 0.3, GEOMETRY)
    assert Om * T == pytest.approx(w * 0.3)


# -- the physical oracle of the derivative orders ----------------------------------------------
def test_derivative_orders_from_sampled_signals():
    """theta(t) = A sin(w t + p) sampled; its velocity and acceleration formed analytically;
    their complex amplitudes fitted by least squares; harmonic_to_coordinate returns
    A and p (theta = Re(A e^{i(p - pi/2)} e^{iwt}))."""
    rng = np.random.default_rng(5)
    for _ in range(5):
        A, w, p = rng.uniform(0.1, 1.0), rng.uniform(5, 60), rng.uniform(-math.pi, math.pi)
        t = np.sort(rng.uniform(0, 2.0, 800))
        signals = {"angle": A * np.sin(w * t + p),
                   "velocity": A * w * np.cos(w * t + p),
                   "acceleration": -A * w**2 * np.sin(w * t + p)}
        for q, s in signals.items():
            (z,) = _fit(t, s, [w])
            c = units.harmonic_to_coordinate(z, units.ORDER[q], w)
            assert abs(c) == pytest.approx(A, rel=1e-10), q
            assert _wrap(np.angle(c) + math.pi / 2 - p) == pytest.approx(0, abs=1e-10), q


def test_harmonic_k_of_a_drive_through_the_whole_chain():
    """A linear accelerometer at radius arm on the wing, in mm/s^2, read as volts (0.1 V per
    g); theta has harmonics 1 and 3 of the drive w: each is recovered at its own k w."""
    arm, w = 0.08, 20.0
    (A1, p1), (A3, p3) = (0.5, 0.3), (0.05, -2.0)
    t = np.linspace(0, 3, 3001)
    acc = arm * (-A1 * w**2 * np.sin(w * t + p1) - A3 * (3 * w) ** 2 * np.sin(3 * w * t + p3))
    spec = {"quantity": "voltage", "unit": "mV",
            "sensitivity": {"value": 0.1, "per": {"quantity": "acceleration", "unit": "g"}}}
    raw_mV = acc / 9.80665 * 0.1 * 1000            # the sensor, from its definition
    q, si = units.channel_si(raw_mV, spec)
    assert q == "acceleration"
    ang = units.angular(*units.channel_reading(spec))
    assert ang is False
    theta_dd = units.to_coordinate(q, si, arm, angular=ang)
    z1, z3 = _fit(t, theta_dd, [w, 3 * w])
    for z, k, A, p in ((z1, 1, A1, p1), (z3, 3, A3, p3)):
        c = units.harmonic_to_coordinate(z, units.ORDER[q], k * w)
        assert abs(c) == pytest.approx(A, rel=1e-9)
        assert _wrap(np.angle(c) + math.pi / 2 - p) == pytest.approx(0, abs=1e-9)


def test_arc_length_of_a_point_on_the_wing():
    """Independent of the arm formula: the speed of a point at radius r on a wing turning by
    theta(t), by finite differences of its position (r sin theta, -r cos theta), is r |thetadot|."""
    r, A, w = 0.07, 0.8, 9.0
    t = np.linspace(0, 1, 20001)
    th = A * np.sin(w * t)
    x, y = r * np.sin(th), -r * np.cos(th)
    speed = np.hypot(np.gradient(x, t), np.gradient(y, t))
    thd = units.to_coordinate("velocity", speed, r, angular=False)
    np.testing.assert_allclose(thd[10:-10], np.abs(A * w * np.cos(w * t))[10:-10], atol=1e-5)


# -- voltage channels --------------------------------------------------------------------------
@pytest.mark.parametrize("raw,vunit,value,per,expect_q,expect_si", [
    (1.6, "V", 0.8, ("angle", "rad"), "angle", 1.6 / 0.8),                    # 2 rad
    (1600.0, "mV", 0.8, ("angle", "rad"), "angle", 1.6 / 0.8),
    (-1.6, "V", -0.8, ("angle", "rad"), "angle", 2.0),                        # inverted sensor
    (0.9, "V", 0.05, ("angle", "deg"), "angle", 0.9 / 0.05 * math.pi / 180),  # 18 deg
    (0.2, "V", 0.1, ("acceleration", "g"), "acceleration", 0.2 / 0.1 * 9.80665),  # 2 g
    (250.0, "mV", 0.1, ("acceleration", "g"), "acceleration", 0.25 / 0.1 * 9.80665),
    (0.5, "V", 0.05, ("displacement", "mm"), "displacement", 0.5 / 0.05 * 1e-3),   # 10 mm
    (0.9, "V", 0.3, ("velocity", "deg/s"), "velocity", 0.9 / 0.3 * math.pi / 180),
    (2.0, "V", 0.5, ("moment", "N*m"), "moment", 2.0 / 0.5),                 # a torque sensor
])
def test_voltage_with_sensitivity(raw, vunit, value, per, expect_q, expect_si):
    spec = {"quantity": "voltage", "unit": vunit, "role": "response",
            "sensitivity": {"value": value, "per": {"quantity": per[0], "unit": per[1]}}}
    q, si = units.channel_si(np.array([raw]), spec)
    assert q == expect_q
    assert si[0] == pytest.approx(expect_si, rel=1e-14)
    assert units.channel_raw(si, spec)[0] == pytest.approx(raw, rel=1e-14)


# -- errors ------------------------------------------------------------------------------------
@pytest.mark.parametrize("call,match", [
    (lambda: units.factor("force", "N"), r"unknown quantity 'force'; one of \['acceleration'"),
    (lambda: units.factor("angle", "grad"),
     r"unknown unit 'grad' for angle; one of \['deg', 'rad'\]"),
    (lambda: units.channel_si([1.0], {"quantity": "force", "unit": "N"}), "'force'.*'angle'"),
    (lambda: units.channel_si([1.0], {"quantity": "acceleration", "unit": "gee"}),
     r"'gee' for acceleration; one of \['deg/s\^2', 'g', 'm/s\^2'"),
    (lambda: units.channel_si([1.0], {"quantity": "voltage", "unit": "kV",
                                      "sensitivity": {"value": 1, "per": {"quantity": "angle",
                                                                          "unit": "rad"}}}),
     r"'kV' for voltage; one of \['V', 'mV'\]"),
    (lambda: units.channel_si([1.0], {"quantity": "voltage", "unit": "V"}),
     "needs sensitivity"),
    (lambda: units.channel_si([1.0], {"quantity": "voltage", "unit": "V", "sensitivity": {
        "value": 1, "per": {"quantity": "angle", "unit": "grad"}}}), "'grad' for angle"),
    (lambda: units.channel_si([1.0], {"quantity": "voltage", "unit": "V", "sensitivity": {
        "value": 1, "per": {"quantity": "voltage", "unit": "V"}}}), "not 'voltage'"),
    (lambda: units.channel_si([1.0], {"quantity": "voltage", "unit": "V", "sensitivity": {
        "value": 1, "per": {"quantity": "time", "unit": "s"}}}), "not 'time'.*'moment'"),
    (lambda: units.channel_si([1.0], {"quantity": "time", "unit": "s"}),
     r"cannot read 'time'; one of \['angle', 'displacement'"),
    (lambda: units.channel_si([1.0], {"unit": "V"}), "needs 'quantity'"),
    (lambda: units.angular("voltage", "V"), "not a motion quantity"),
    (lambda: units.to_dimensionless("displacement", 1.0, GEOMETRY),
     r"no dimensionless form of 'displacement'; one of \['acceleration', 'angle'"),
    (lambda: units.to_coordinate("moment", 1.0, 0.1), "'moment' is not a motion quantity"),
])
def test_unknown_names_are_named_and_the_allowed_listed(call, match):
    with pytest.raises(KeyError, match=match) as err:
        call()
    assert isinstance(err.value, ValueError)       # either except clause catches it


@pytest.mark.parametrize("call,match", [
    (lambda: units.channel_si([1.0], {"quantity": "voltage", "unit": "V", "sensitivity": {
        "value": 0, "per": {"quantity": "angle", "unit": "rad"}}}), "finite non-zero"),
    (lambda: units.to_coordinate("angle", 1.0), "angular channel.*cannot be a displacement"),
    (lambda: units.from_coordinate("velocity", 1.0, angular=True),
     "cannot be a displacement coordinate"),
    (lambda: units.to_coordinate("velocity", 1.0, 0.1), r"pass angular=units.angular"),
    (lambda: units.to_coordinate("angle", 1.0, 0.1, angular=False), "always angular"),
    (lambda: units.to_coordinate("displacement", 1.0, 0.1, angular=True), "always linear"),
    (lambda: units.to_coordinate("displacement", 1.0, 0.0), "positive finite radius"),
    (lambda: units.harmonic_to_coordinate(1.0, 1, 0.0), "omega = 0"),
    (lambda: units.harmonic_to_coordinate(1.0, -1, 2.0), "non-negative integer"),
    (lambda: units.harmonic_to_coordinate(1.0, 1.5, 2.0), "non-negative integer"),
    (lambda: units.base_forcing_duffing(-1.0), "amplitude"),
    (lambda: units.base_moment(-1.0, GEOMETRY, 0.5, direction="along"), "amplitude"),
])
def test_bad_values(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_importing_units_needs_no_sympy():
    code = ("import sys; import dipteran.experiment.units as u; u.channel_si([1.0], "
            "{'quantity': 'angle', 'unit': 'deg'}); assert 'sympy' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True)


# -- base excitation ---------------------------------------------------------------------------
def _pseudo_force(theta, a_b, geo, direction, h=1e-6):
    """-dV_b/dtheta by central differences of V_b = sum over the two mirrored wings of
    m a_b . r, r_A = (-d sin th, -d cos th), r_B = (d sin th, -d cos th); a_b along (up) or
    across OC.  (Wings turning the same way would give 2 m d a_b cos th across: not the
    model, whose OA turns clockwise and OB counter-clockwise.)"""
    m, d = geo["m"], geo["d"]
    ex, ey = {"along": (0.0, 1.0), "across": (1.0, 0.0)}[direction]

    def V(th):
        wings = [(-d * np.sin(th), -d * np.cos(th)), (d * np.sin(th), -d * np.cos(th))]
        return sum(m * a_b * (ex * x + ey * y) for x, y in wings)
    return -(V(theta + h) - V(theta - h)) / (2 * h)


def _well(geo):
    """The well theta_3 of the virtual prototype: minimum on (0, pi) of the potential written
    by hand, 2 (1/2) k (L - l)^2 + 2 m g d (1 - cos theta)."""
    a, b, l, d, m, k, g = (geo[n] for n in "abldmkg")

    def V(th):
        L = np.sqrt(a * a + b * b - 2 * a * b * np.cos(th))
        return k * (L - l) ** 2 + 2 * m * g * d * (1 - np.cos(th))
    return minimize_scalar(V, bounds=(1e-3, math.pi - 1e-3), method="bounded",
                           options={"xatol": 1e-12}).x


def test_base_moment_against_finite_differences():
    th_w = _well(GEOMETRY)
    assert 0.3 < th_w < 1.5
    a_b = 3.7
    for th in (0.0, th_w, -th_w, 0.3):
        expect = abs(_pseudo_force(th, a_b, GEOMETRY, "along"))
        got = units.base_moment(a_b, GEOMETRY, th, direction="along")
        assert got == pytest.approx(expect, rel=1e-8, abs=1e-12)
    assert units.base_moment(a_b, GEOMETRY, 0.0, direction="along") == 0.0   # parametric only


def test_base_moment_across_oc_is_refused():
    """Across OC the mirrored wings' moments cancel: the hand pseudo-potential gives 0, and
    base_moment refuses rather than return a forcing the model does not have."""
    th_w = _well(GEOMETRY)
    for th in (0.0, th_w):
        assert _pseudo_force(th, 5.0, GEOMETRY, "across") == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match="across OC exerts no generalized force.*'along'"):
        units.base_moment(5.0, GEOMETRY, th_w, direction="across")
    with pytest.raises(KeyError, match=r"'sideways'; one of \['along', 'across'\]"):
        units.base_moment(5.0, GEOMETRY, th_w, direction="sideways")


def test_base_moment_small_swing_error_is_first_order():
    """The docstring: at theta_w + delta the moment differs from the returned amplitude by
    the relative amount delta cot(theta_w) (the parametric term)."""
    th_w, a_b = _well(GEOMETRY), 2.0
    M = units.base_moment(a_b, GEOMETRY, th_w, direction="along")
    for delta in (1e-2, 1e-3):
        rel = abs(_pseudo_force(th_w + delta, a_b, GEOMETRY, "along")) / M - 1
        assert rel == pytest.approx(delta / math.tan(th_w), rel=5 * delta)


def test_base_moment_dimensionless_sanity():
    """M0 = base_moment / moment_unit: with the model's gamma = m g d/(k l^2), a base
    acceleration along OC is a modulation of g, so M0 = gamma (a_b/g) |sin theta_w|."""
    geo, th_w, a_b = GEOMETRY, _well(GEOMETRY), 9.81       # 1 g (the geometry's g) upward
    mu = units.moment_unit(geo)
    assert mu == pytest.approx(2 * 40.0 * 0.1**2)          # 0.8 N m
    M0 = units.base_moment(a_b, geo, th_w, direction="along") / mu
    gamma = 0.015 * 9.81 * 0.1 / (40.0 * 0.1**2)          # 0.0367875
    assert M0 == pytest.approx(gamma * (a_b / 9.81) * abs(math.sin(th_w)), rel=1e-12)
    assert 0.01 < M0 < 0.04                                # O(gamma): a sizeable drive
    assert units.base_moment(a_b, geo, th_w, direction="along") == pytest.approx(
        2 * 0.015 * 0.1 * 9.81 * abs(math.sin(th_w)), rel=1e-12)


def test_duffing_base_drive_against_the_absolute_frame():
    """The absolute frame: mass at y, base at u (u'' = a_b = A cos w t), spring and damper on
    y - u.  Integrated, the steady relative motion x = y - u is that of the relative model
    driven by base_forcing_duffing(A) at phase BASE_FORCING_PHASE (linear k1, k3 = 0, solved
    analytically); relative_to_base of the absolute fits gives the same."""
    c, k1, A, w = 0.6, 4.0, 1.3, 1.5

    def rhs(t, s):
        y, yd = s
        u, ud = -A * np.cos(w * t) / w**2, A * np.sin(w * t) / w
        return [yd, -c * (yd - ud) - k1 * (y - u)]
    t = np.linspace(60, 90, 3001)
    sol = solve_ivp(rhs, (0, 90), [0.0, 0.0], t_eval=t, rtol=1e-11, atol=1e-12)
    y, u = sol.y[0], -A * np.cos(w * t) / w**2
    (zx,) = _fit(t, y - u, [w])
    F = units.base_forcing_duffing(A) * np.exp(1j * units.BASE_FORCING_PHASE)
    expect = F / (k1 - w**2 + 1j * c * w)
    assert abs(zx - expect) < 1e-7 * abs(expect)
    (zy,), (zu,) = _fit(t, y, [w]), _fit(t, u, [w])
    assert abs(units.relative_to_base(zy, zu) - expect) < 1e-7 * abs(expect)
    # the response phase against the excitation channel (base acceleration, phase 0) is that
    # against the forcing plus pi
    za = units.coordinate_to_harmonic(zu, 2, w)
    assert za == pytest.approx(A, rel=1e-9)
    phase_vs_channel = np.angle(zx / za)
    phase_vs_forcing = np.angle(zx / F)
    assert _wrap(phase_vs_channel - phase_vs_forcing - math.pi) == pytest.approx(0, abs=1e-9)


def test_relative_to_base():
    assert units.relative_to_base(3 + 4j, 1 + 1j) == 2 + 3j
    np.testing.assert_array_equal(units.relative_to_base([1.0, 2.0], [0.5, 3.0]), [0.5, -1.0])
