"""Lyapunov exponents of the forced full model (10): Liouville's sum rule against a quadrature
of the model's damping along the same orbit, a periodic attractor against its Floquet
multipliers (shooting), RK4 against the adaptive kernel, two seeds and two lengths; and the
Poincare sections of ext_poincare against their own exponents."""
import numpy as np
import pytest
from scipy.integrate import simpson

import dipteran as D
from dipteran.core.numeric import evaluate
from oracles import build

PROTO = D.Params(1.0, 1.5, 0.0, 1.0, xi=0.1)
CHAOS = PROTO.replace(M0=0.4, Omega=1.2)          # a chaotic attractor (ext_poincare (b))


def _time_average_of_trace(p, strobe, samples=4001):
    """mean of -C(theta)/kappa over the periods that start at strobe[k]: each period integrated
    again from its start and integrated by Simpson's rule (C from model.derived())."""
    T = 2 * np.pi / p.Omega
    t = np.linspace(0.0, T, samples)
    total = 0.0
    for y0 in strobe[:-1]:
        th = D.simulate(p, y0, T, t_eval=t, rtol=1e-13, atol=1e-14).theta
        C = evaluate("damping_coefficient", th, p)
        kappa = float(evaluate("inertia", 0.0, p))
        total += simpson(-C / kappa, x=t)
    return total / ((len(strobe) - 1) * T)


def test_exponent_sum_equals_the_time_average_of_the_damping_trace_liouville():
    ex = D.lyapunov(CHAOS, (0.5, 0.0), 40, transient=20, method="dop853", rtol=1e-13,
                    atol=1e-14)
    assert ex.exponents[0] > 0.02                  # the orbit is chaotic: a real test
    oracle = _time_average_of_trace(CHAOS, ex.strobe)
    assert abs(ex.sum - oracle) < 1e-8, (ex.sum, oracle)
    assert abs(ex.exponents.sum() - oracle) < 1e-8


def test_periodic_attractor_exponents_equal_log_floquet_multipliers_over_period_shooting():
    """An overdamped forced orbit (real, distinct multipliers), so both exponents are sharp."""
    p = PROTO.replace(xi=1.5, M0=0.3, Omega=1.0)
    orb = D.periodic_orbit(p, (0.72, 0.0))
    assert orb.stable and np.all(np.isreal(orb.multipliers))
    floquet = np.sort(np.log(np.abs(orb.multipliers)) / orb.period)[::-1]
    ex = D.lyapunov(p, orb.y0, 200, transient=50, method="dop853")
    assert np.max(np.abs(ex.exponents - floquet)) < 1e-6, (ex.exponents, floquet)
    assert np.all(ex.errors < 1e-6)


def test_rk4_and_adaptive_kernel_agree_within_error_bars_on_a_chaotic_attractor():
    rk = D.lyapunov(CHAOS, (0.5, 0.0), 1500, transient=100)
    dop = D.lyapunov(CHAOS, (0.5, 0.0), 1500, transient=100, method="dop853")
    assert rk.exponents[0] > 0.05
    bar = 3 * np.hypot(rk.errors, dop.errors)
    assert np.all(np.abs(rk.exponents - dop.exponents) < bar), (rk.exponents, dop.exponents, bar)
    assert np.all(rk.errors > 0) and np.all(rk.errors < 0.01)


@pytest.mark.parametrize("seed", [1, 2])
def test_exponents_reproducible_over_two_seeds_and_two_lengths(seed):
    y0 = np.random.default_rng(seed).uniform([-1.0, -0.5], [1.0, 0.5])
    short = D.lyapunov(CHAOS, y0, 1000, transient=100)
    long = D.lyapunov(CHAOS, y0, 4000, transient=100)
    ref = D.lyapunov(CHAOS, (0.5, 0.0), 4000, transient=100)   # the other seed's start
    for a, b in ((short, long), (long, ref)):
        assert np.all(np.abs(a.exponents - b.exponents) < 3 * np.hypot(a.errors, b.errors))
    assert long.errors[0] < short.errors[0]        # the error bar shrinks with the length


def test_bad_arguments_name_the_parameter():
    with pytest.raises(ValueError, match="periods"):
        D.lyapunov(CHAOS, (0.5, 0.0), 1)
    with pytest.raises(ValueError, match="method"):
        D.lyapunov(CHAOS, (0.5, 0.0), 10, method="euler")
    with pytest.raises(ValueError, match="y0"):
        D.lyapunov(CHAOS, (0.5,), 10)


@pytest.fixture(scope="module")
def poincare(tmp_path_factory):
    return build(["ext_poincare"], tmp_path_factory)["ext_poincare"]


@pytest.mark.rebuild
def test_ext_poincare_sections_are_chaotic_with_the_kaplan_yorke_dimension_of_their_exponents(poincare):
    cfg, table = poincare
    for letter, pt in zip("abc", cfg["points"]):
        ex = table[(table.panel == letter) & (table.series == "exponents")]
        l1, l2 = ex.y.to_numpy()
        assert l1 > 0 > l2 and l1 > 5 * ex.z.iloc[0]          # chaotic beyond its error bar
        dky = table[(table.panel == letter) & (table.series == "kaplan_yorke")].y.iloc[0]
        assert abs(dky - (1 + l1 / abs(l2))) < 1e-9 and 1 < dky < 2
        pts = table[(table.panel == letter) & (table.series == "section")]
        assert len(pts) == cfg["periods"] + 1 and np.all(np.abs(pts.x) <= np.pi)
