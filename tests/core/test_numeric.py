"""numeric.evaluate_grid: broadcasting over parameter arrays, against point-wise evaluation."""
import numpy as np
import pytest

import dipteran as D
from dipteran.core.numeric import evaluate, evaluate_grid


def test_grid_evaluation_matches_pointwise_evaluation():
    a = np.linspace(0.1, 2.5, 7)
    b = np.linspace(0.2, 3.0, 5)
    A, B = np.meshgrid(a, b)
    th = 0.7
    for name in ["moment", "stiffness", "K3", "jacobian_det", "gamma_B0"]:
        got = evaluate_grid(name, th, alpha=A, beta=B, gamma=0.3, kappa=1.7, xi=0.2)
        assert got.shape == A.shape
        for i in np.ndindex(A.shape):
            p = D.Params(A[i], B[i], 0.3, 1.7, 0.2)
            assert got[i] == pytest.approx(float(evaluate(name, th, p)), rel=1e-14, abs=1e-15)


def test_theta_and_omega_broadcast_with_parameters():
    th = np.linspace(-3, 3, 11)
    om = np.linspace(-1, 1, 11)
    v = evaluate_grid("rhs_omega", th[:, None], om[None, :], alpha=1.0, beta=1.5, xi=0.1)
    assert v.shape == (11, 11)
    p = D.Params(1.0, 1.5, xi=0.1)
    assert v[3, 8] == pytest.approx(float(evaluate("rhs_omega", th[3], p, omega_values=om[8])))


@pytest.mark.parametrize("kwargs, match", [
    (dict(alpha=1.0), "alpha and beta are required"),
    (dict(alpha=1.0, beta=1.0, gama=0.1), "unknown \\['gama'\\]"),
    (dict(alpha=np.array([1.0, -0.5]), beta=1.0), "alpha = -0.5"),
    (dict(alpha=1.0, beta=1.0, xi=np.array([0.1, np.nan])), "xi = nan"),
])
def test_bad_parameters_are_named(kwargs, match):
    with pytest.raises(ValueError, match=match):
        evaluate_grid("moment", 0.3, **kwargs)
