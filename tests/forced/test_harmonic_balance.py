"""Multi-harmonic balance of the full model (AFT): projection, Jacobian, convergence to the
shooting orbit, Hill multipliers against the monodromy of the tangent-linear kernel."""
import numpy as np
import pytest

import dipteran as D
from dipteran.forced import harmonic_balance as HB
from dipteran.forced.routes import shooting_coefficients

PROTO = D.Params(1.0, 1.5, 0.0, 1.0, xi=0.02, M0=0.015, Omega=0.9)


def test_projection_is_exact_on_trigonometric_polynomials():
    z = np.array([0.3, 0.1, -0.2, 0.05, 0.04, -0.01, 0.02])
    assert np.allclose(HB.coefficients(lambda tau: HB.theta_of(z, tau), 3), z, atol=1e-15)
    assert np.allclose(HB.coefficients(lambda tau: HB.theta_of(z, tau), 5)[:7], z, atol=1e-15)


def test_analytic_jacobian_matches_finite_differences():
    z = HB.pad(np.array([0.7, 0.1, 0.2, 0.02, -0.01]), 4)
    aft = HB._aft(4)
    R, J = aft.residual(z, PROTO)
    h = 1e-7
    for i in range(len(z)):
        dz = np.zeros_like(z)
        dz[i] = h
        fd = (aft.residual(z + dz, PROTO, False)[0] - aft.residual(z - dz, PROTO, False)[0]) / (2 * h)
        assert np.allclose(J[:, i], fd, atol=1e-7)
    fd_W = (aft.residual(z, PROTO.replace(Omega=0.9 + h), False)[0]
            - aft.residual(z, PROTO.replace(Omega=0.9 - h), False)[0]) / (2 * h)
    assert np.allclose(J[:, -1], fd_W, atol=1e-7)


def test_hb_converges_geometrically_to_the_shooting_orbit():
    """Strongly nonlinear orbit (upper branch near the top): the coefficient error against
    the shooting orbit falls by orders of magnitude as H grows."""
    q = PROTO.replace(Omega=0.88)
    orb = D.periodic_orbit(q, [0.3, 0.0])
    assert orb.fundamental > 0.4 and orb.stable
    ref = shooting_coefficients(q, orb.y0, 40)
    errs = []
    sol = ref[:3]
    for H in (2, 4, 8, 16):
        sol = HB.solve(q, H, sol)
        errs.append(np.max(np.abs(HB.pad(sol.z, 40) - ref)))
    assert all(b < 0.3 * a for a, b in zip(errs, errs[1:])), errs
    assert errs[-1] < 1e-7
    assert sol.initial_point() == pytest.approx(orb.y0, abs=1e-7)


def test_time_residual_decays_and_the_chosen_H_passes_the_test():
    q = PROTO.replace(Omega=0.88)
    orb = D.periodic_orbit(q, [0.3, 0.0])
    H, sol, decay = HB.converged_harmonics(q, shooting_coefficients(q, orb.y0, 1), 1e-6)
    res = [r for _, r in decay]
    assert res[-1] < 1e-6 * q.M0 <= res[-2]
    assert res[-1] < 1e-3 * res[0]
    assert HB.time_residual(q, sol.z) == pytest.approx(res[-1])
    assert sol.H == H


@pytest.mark.parametrize("Omega", [0.7, 0.88, 0.92, 1.1])
def test_hill_multipliers_match_the_monodromy_of_the_tangent_linear_kernel(Omega):
    q = PROTO.replace(Omega=Omega)
    guess = [0.3, 0.0] if Omega == 0.88 else [0.72, 0.0]
    orb = D.periodic_orbit(q, guess)
    sol = HB.solve(q, 16, shooting_coefficients(q, orb.y0, 16))
    mu = HB.hill_multipliers(q, sol.z)
    for m in orb.multipliers:
        assert np.min(np.abs(mu - m)) < 1e-8


def test_continued_hb_branch_folds_match_shooting_folds():
    q = PROTO.replace(Omega=0.8)
    sol = HB.solve(q, 12, [0.72, 0.0, 0.02])
    br = HB.continue_hb(q, 12, sol, (0.8, 1.0), ds=0.01, ds_max=0.02)
    sb = D.continue_orbits(q, "Omega", (0.8, 1.0), D.periodic_orbit(q, [0.72, 0.0]))
    assert len(br.folds) == 2 == len(sb.folds)
    for (w, a), f in zip(sorted(map(tuple, br.folds)), sorted(sb.folds, key=lambda f: f.value)):
        assert w == pytest.approx(f.value, abs=1e-7)
        assert a == pytest.approx(f.fundamental, abs=1e-6)
    # Hill stability: unstable exactly between the folds (the middle branch)
    lo, hi = sorted(br.folds[:, 0])
    mid = (br.Omega > lo + 1e-3) & (br.Omega < hi - 1e-3)
    assert not np.all(br.stable[mid])
    assert np.all(br.stable[(br.Omega < lo - 1e-3) | (br.Omega > hi + 1e-3)])


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="H = 0"):
        HB.solve(PROTO, 0, [0.7])
    with pytest.raises(ValueError, match="Params"):
        HB.solve({"alpha": 1}, 3, [0.7])
    with pytest.raises(ValueError, match="Omega_range"):
        HB.continue_hb(PROTO, 3, [0.7], (1.0, 0.5))
