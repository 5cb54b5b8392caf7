"""Any bench folder runs end to end to a report section: raw forced records alone, releases
alone (SYNTHETIC examples of data/examples/) and, the session's rebuild itself, the shipped
set.  (The base-excited double well of data/examples/duffing_base is not run here: its fit
inside the pinned pipeline took over 5 minutes, against 19 s outside it; see issue 18.)  Each run is `snakemake --config experimental_dir=FOLDER` on a copy of the
rebuild (time stamps kept: only the bench jobs and the report rerun).  Oracles: the folder's
own kinds (what each figure must draw or say it cannot), the sidecars' truth for the fitted
parameters, the data hash of the folder (provenance.data_hash) in every output."""
from __future__ import annotations

import json

import pandas as pd
import pytest

from dipteran.pipeline import provenance
from pipeline.test_stale import ROOT, _run, _scratch_copy   # tests/ is on the path (pyproject)

#: folder -> (the bench figures it cannot give, the fits it gives)
FOLDERS = {"forced_records": ({"fig22", "fig23"}, {"forced"}),
           "releases": ({"fig22", "fig24", "ext_bench_records"}, {"releases"})}


@pytest.mark.rebuild
@pytest.mark.parametrize("folder", list(FOLDERS))
def test_a_folder_of_one_kind_runs_to_its_report_section(folder, rebuild, tmp_path):
    repo = _scratch_copy(rebuild, tmp_path / "repo")
    data = f"data/examples/{folder}"
    run = _run(repo, "results/report/index.html", "--config", f"experimental_dir={data}")
    assert run.returncode == 0, run.text[-3000:]
    results = repo / "results"
    meta = json.loads((results / "experiment" / "meta.json").read_text())
    expected = provenance.data_hash(sorted((ROOT / data).iterdir()))
    assert meta["data_hash"] == expected and meta["folder"] == data
    # every bench output records this folder's data, and the report put them together
    outputs = provenance.bench_outputs(results)
    assert set(outputs.values()) == {expected}, outputs
    page = (results / "report" / "index.html").read_text()
    assert f"Folder {data} (data hash {expected})" in page
    # what the folder cannot give is said, not drawn from another data set
    missing, fits = FOLDERS[folder]
    for name in provenance.BENCH_FIGURES:
        series = pd.read_csv(results / "data" / f"{name}.csv")["series"]
        not_drawn = any(s.startswith(provenance.NOT_DRAWN_SERIES) for s in series)
        assert not_drawn == (name in missing), (name, list(series[:3]))
        assert (name in missing) == (f"{name} is not drawn" in page)
    fit = pd.read_csv(results / "experiment" / "fit.csv")
    assert set(fit["data_set"]) == fits
    held = fit[fit["determined"].str.startswith("held")]
    # no static curve: the mechanism's static parameters are held, and said to be
    assert set(held["parameter"]) == (set() if meta["model"] == "duffing" else
                                      {"alpha", "beta", "gamma"})
    if folder != "forced_records":      # the sidecars' truth within 3 standard errors (the
        free = fit[fit["determined"] == "yes"]     # ideal model (10) lacks the bench's friction)
        assert (abs(free["value"] - free["truth"]) <= 3 * free["stderr_covariance"]).all(), free
