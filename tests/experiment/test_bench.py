"""The bench fit of the shipped SYNTHETIC data set (bench.fit_parameters) against the virtual
prototype's truth, read from the sidecars; and the propagation of the static fit's error into
the release fit.  Oracle of the latter: for a Gaussian prior and a linearised model, moving
the prior's centre by a step of Mahalanobis length 1 moves every posterior mean by at most one
posterior standard deviation (Sigma = (H + Lambda)^-1 <= Lambda^-1, so Lambda Sigma Lambda
<= Lambda)."""
from pathlib import Path

import numpy as np
import pytest

from dipteran.experiment import bench, formats, identify
from dipteran.pipeline import config

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "data" / "experimental"


@pytest.fixture(scope="module")
def fitted(tmp_path_factory):
    """The shipped data processed and fitted as the bench rule does (no bootstrap)."""
    tmp = tmp_path_factory.mktemp("bench_fit")
    processed = {n: tmp / f"{n}.csv" for n in formats.PROCESSED} | {"meta": tmp / "meta.json"}
    bench.process(DATA, processed)
    cfg = config.load(REPO / "config" / "config.yaml", REPO / "config" / "schema.yaml")
    cfg = {**cfg["experiment"], "static_bootstrap": 0, "release_bootstrap": 0}
    return bench.fit_parameters(processed, cfg)


def test_shipped_release_fit_is_within_two_sigma_of_the_sidecar_truth(fitted):
    meta, _, _, _, fd = fitted
    truth = meta["truth"]                   # the sidecars' truth: the virtual prototype's
    assert meta["synthetic"] and truth
    for name in identify.DYNAMIC_NAMES:
        value, err = fd.values[name], fd.stderr[name]
        assert abs(value - truth[name]) <= 2 * err, (name, value, truth[name], err)


def test_release_fit_refines_every_static_parameter_its_model_depends_on(fitted):
    """The release fit reports the refined static values, and gamma = gamma_g / sigma with
    gamma_g = m g d / (k l^2)_nominal from the sidecar geometry (by hand)."""
    meta, _, fs, _, fd = fitted
    g = meta["geometry"]
    gamma_g = g["m"] * g["g"] * g["d"] / (g["k"] * g["l"] ** 2)
    assert fd.values["gamma"] == pytest.approx(gamma_g / fd.values["sigma"], rel=1e-12)
    for name in identify.REFINED:           # the releases sharpen the static estimate
        assert fd.stderr[name] <= fs.stderr[name] * 1.05, name


@pytest.mark.parametrize("column", [2, 3])
def test_one_sigma_shift_of_the_static_prior_moves_the_release_fit_by_at_most_one_sigma(
        fitted, column):
    """Columns of the Cholesky factor of the static covariance (order identify.REFINED:
    alpha, beta, sigma, bias) are steps of Mahalanobis length 1; column 3 moves the bias
    alone, column 2 sigma (hence gamma) and the bias.  A static value held without its error
    would move delta_cam by many of its (too small) sigmas."""
    meta, _, fs, rels, fd = fitted
    cov = identify.static_covariance(fs)
    step = np.linalg.cholesky(cov)[:, column]
    shifted = dict(fs.values)
    for name, d in zip(identify.REFINED, step):
        shifted[name] += d
    shifted["gamma"] = fs.values["gamma"] * fs.values["sigma"] / shifted["sigma"]  # m g d fixed
    moved = identify.fit_releases(rels, shifted, cov, kappa0=meta["nominal"]["kappa"])
    for name in identify.DYNAMIC_NAMES:
        shift = abs(moved.values[name] - fd.values[name])
        assert shift <= 1.1 * fd.stderr[name], (name, shift, fd.stderr[name])


def test_release_fit_refuses_a_prior_of_the_wrong_shape(fitted):
    _, _, fs, rels, _ = fitted
    with pytest.raises(ValueError, match="prior_cov must be the 4 x 4 covariance"):
        identify.fit_releases(rels, fs.values, identify.static_covariance(fs, ("alpha", "beta")))


def test_holding_the_bias_fixed_a_one_sigma_static_error_moves_delta_cam_by_many_sigmas(fitted):
    """The cause of the old bias, on the shipped data: with only alpha and beta refined (the
    bias held at the static value), a static bias one static sigma off moves delta_cam by
    many of the release fit's sigmas, which therefore do not describe its error."""
    meta, _, fs, rels, _ = fitted
    refined = ("alpha", "beta")
    cov = identify.static_covariance(fs, refined)
    held = identify.fit_releases(rels, fs.values, cov, kappa0=meta["nominal"]["kappa"],
                                 refined=refined)
    off = {**fs.values, "bias": fs.values["bias"] + fs.stderr["bias"]}
    moved = identify.fit_releases(rels, off, cov, kappa0=meta["nominal"]["kappa"],
                                  refined=refined)
    shift = abs(moved.values["delta_cam"] - held.values["delta_cam"])
    assert shift > 5 * held.stderr["delta_cam"], (shift, held.stderr["delta_cam"])
