"""The report's "Theory against experiment" section: read from the tables the bench rules
write, it keeps saying SYNTHETIC for synthetic data and carries every data set's statistics."""
import json

import pandas as pd

from dipteran.pipeline import report


def _tables(tmp_path, synthetic):
    (tmp_path / "tables").mkdir()
    (tmp_path / "experiment").mkdir()
    pd.DataFrame({"data_set": ["static moment", "sweep up"], "fit": ["fitted", "fitted"],
                  "n": [48, 41], "rmse": [0.0068, 0.016], "r2": [0.9998, 0.96],
                  "chi2_dof": [1.38, 10.7], "runs_z": [0.9, -6.1], "quality": ["good", "poor"],
                  "flags": ["", "chi2/dof 10.7 > 3"], "synthetic": synthetic}).to_csv(
        tmp_path / "tables" / "experiment_residuals.csv", index=False)
    pd.DataFrame({"data_set": ["static"], "parameter": ["alpha"], "value": [1.005],
                  "stderr_covariance": [0.008], "stderr_bootstrap": [0.0084], "truth": [1.0],
                  "determined": ["yes"], "correlation": ["sigma -0.98"],
                  "synthetic": synthetic}).to_csv(tmp_path / "experiment" / "fit.csv", index=False)
    files = ["static_moment.csv", "forced_sweep.csv"]
    (tmp_path / "experiment" / "meta.json").write_text(json.dumps({
        "folder": "data/bench", "model": "dipteran", "files": files,
        "synthetic": files if synthetic else [], "data_hash": None,
        "kinds": {"static_moment": 1, "forced_sweep": 1}}))
    return tmp_path / "tables"


def test_synthetic_data_are_labelled_in_html_and_markdown(tmp_path):
    anchor, title, body, md = report.experiment_section(_tables(tmp_path, True))
    assert "SYNTHETIC" in title and "SYNTHETIC" in body and "SYNTHETIC" in "\n".join(md)
    assert "static moment" in body and "sweep up" in body and "1.38" in body and "0.9998" in body
    assert "sweep up against fitted: poor (chi2/dof 10.7 > 3)." in "\n".join(md)   # said


def test_bench_data_are_not_called_synthetic(tmp_path):
    _, title, body, md = report.experiment_section(_tables(tmp_path, False))
    assert "SYNTHETIC" not in title + body + "\n".join(md)


def test_no_section_without_the_tables(tmp_path):
    assert report.experiment_section(tmp_path) is None
