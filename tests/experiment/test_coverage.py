"""The release fit against the truth over SYNTHETIC data sets of the shipped design
(experiment.coverage): the oracle is the virtual prototype's known parameters; 68 % intervals
must cover them about 68 % of the time, and no parameter may be off by many sigmas.  The
slow test also shows the cause that the bias refinement removed."""
import numpy as np
import pandas as pd
import pytest

from dipteran.experiment import coverage, identify

SEEDS = range(16)         # ~2 s each


def _errors(seeds, **kw):
    cfg, window = coverage.design()
    return pd.concat([coverage.release_errors(s, cfg, window, **kw) for s in seeds],
                     ignore_index=True)


def test_summary_by_hand():
    e = pd.DataFrame({"parameter": ["kappa", "kappa", "xi", "alpha"], "z": [0.5, -2.0, 1.0, 9.0]})
    s = coverage.summary(e)
    assert s.loc["kappa", "coverage"] == 0.5 and s.loc["xi", "coverage"] == 1.0
    assert s.loc["kappa", "rms_z"] == pytest.approx(np.sqrt((0.25 + 4.0) / 2))
    assert s.loc["all", "n"] == 3 and s.loc["all", "coverage"] == pytest.approx(2 / 3)


def test_static_from_truth_refuses_an_unknown_name():
    cfg, window = coverage.design()
    with pytest.raises(ValueError, match="static_from_truth: 'kappa'"):
        coverage.release_errors(0, cfg, window, static_from_truth=("kappa",))


def test_release_68_percent_intervals_cover_the_truth_over_seeds_of_the_shipped_design():
    s = coverage.summary(_errors(SEEDS))
    assert 0.50 <= s.loc["all", "coverage"] <= 0.85, s
    for name in identify.DYNAMIC_NAMES:
        assert s.loc[name, "rms_z"] < 2.0, s


@pytest.mark.slow
def test_holding_the_static_bias_fixed_was_the_cause():
    """The fit before the fix (only alpha, beta refined) puts delta_cam many sigmas off; the
    same fit with the bias alone taken from the truth does not."""
    seeds = range(6)
    before = coverage.summary(_errors(seeds, refined=("alpha", "beta")))
    bias_known = coverage.summary(_errors(seeds, refined=("alpha", "beta"),
                                          static_from_truth=("bias",)))
    assert before.loc["delta_cam", "rms_z"] > 4.0, before
    assert bias_known.loc["delta_cam", "rms_z"] < 2.0, bias_known
    assert before.loc["all", "coverage"] < 0.5 <= bias_known.loc["all", "coverage"]
