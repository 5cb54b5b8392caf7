"""The public API `import dipteran as D`: importing it is cheap (no sympy, scipy or numba work
until a name is used), every public name resolves, and bad input gets an error naming the
argument: a non-numeric theta0/omega0, an RK4 output that cannot fit in memory, a free period
asked of a damped or forced point."""
import math
import os
import subprocess
import sys

import pytest

import dipteran as D

P = D.Params(alpha=1.0, beta=1.5)


def _fresh(code: str) -> str:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True).stdout


def test_import_loads_no_heavy_dependency():
    """The cost of `import dipteran` is that of its __init__ alone: none of sympy, scipy,
    numba (seconds of import and compile work) is loaded until a public name is used."""
    out = _fresh("import sys, dipteran; print(sorted({m.split('.')[0] for m in sys.modules} & "
                 "{'sympy', 'scipy', 'numba', 'matplotlib', 'mpmath'}))")
    assert out.strip() == "[]"


def test_every_public_name_resolves_to_its_module():
    for name in D.__all__:
        obj = getattr(D, name)
        assert obj.__name__ == name and obj.__module__.startswith("dipteran."), name
    assert D.figures.__name__ == "dipteran.figures"          # subpackages still resolve
    with pytest.raises(AttributeError, match="no attribute 'nonsense'"):
        D.nonsense  # noqa: B018


@pytest.mark.parametrize("y0, name", [(("a", 0.0), "theta0"), ((0.5, "fast"), "omega0"),
                                      ((None, 0.0), "theta0")])
def test_non_numeric_initial_state_is_named(y0, name):
    with pytest.raises(ValueError, match=name) as info:
        D.simulate(P, y0, 1.0)
    assert repr(y0[0] if name == "theta0" else y0[1]) in str(info.value)


def test_non_numeric_ensemble_row_is_named():
    with pytest.raises(ValueError, match=r"omega0 \(row 1\) = 'x'"):
        D.simulate_ensemble(P, [[0.1, 0.0], [0.2, "x"]], 1.0, dt=0.1)


def test_rk4_output_that_cannot_fit_is_refused_naming_dt_and_t_end():
    """The issue's call: every one of 1e12 steps kept, 3 floats each (t, theta, omega); the
    size in the message is checked against that arithmetic, done here."""
    with pytest.raises(ValueError) as info:
        D.simulate(P, (0.5, 0.0), 1e9, method="rk4", dt=1e-3)
    msg = str(info.value)
    assert "dt=0.001" in msg and "1000000000.0" in msg and "t_eval" in msg, msg
    gib = (1e9 / 1e-3 + 1) * 3 * 8 / 2**30
    assert f"{gib:.3g} GiB" in msg, msg


def test_rk4_that_fits_still_runs():
    tr = D.simulate(P, (0.5, 0.0), 10.0, method="rk4", dt=0.01)
    assert len(tr.t) == 1001 and math.isfinite(tr.y[-1, 0])


def test_ensemble_output_that_cannot_fit_is_refused():
    with pytest.raises(ValueError, match="simulate_ensemble: 1000000 runs x"):
        D.simulate_ensemble(P, [[0.5, 0.0]] * 10**6, 10.0, dt=0.1,
                            t_eval=[10.0 * k / 200000 for k in range(1, 200001)])


def test_period_refuses_a_damped_or_forced_point():
    with pytest.raises(ValueError, match=r"xi = 0\.05.*conservative orbit"):
        D.period(P.replace(xi=0.05), 0.5)
    with pytest.raises(ValueError, match=r"M0 = 0\.1"):
        D.period(P.replace(M0=0.1), 0.5)


def test_period_of_the_conservative_point_near_the_well_bottom_is_the_linear_one():
    """Oracle: the small-amplitude limit T = 2 pi sqrt(kappa / K) at the center theta_3, with
    K = dM/dtheta by finite differences of the hand-typed moment (tests/oracles.py)."""
    from oracles import M, theta3
    th3 = theta3(1.0, 1.5)
    h = 1e-5
    K = (M(th3 + h, 1.0, 1.5, 0.0) - M(th3 - h, 1.0, 1.5, 0.0)) / (2 * h)
    T = float(D.period(P.replace(xi=0.05).replace(xi=0.0), th3 + 1e-4))
    assert T == pytest.approx(2 * math.pi / math.sqrt(K), rel=1e-6)
