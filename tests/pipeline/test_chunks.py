"""The chunked sweeps (dipteran.pipeline.chunks): for every registered job the gathered file
has the same bytes for three chunk sizes and any completion order, and equals the sweep
computed in one piece without the chunk machinery; the gather refuses a missing or doubled
chunk; the records codec is lossless; every job is wired to its figure's `inputs:`."""
import random
from pathlib import Path

import numpy as np
import pytest

import dipteran as D
from dipteran.bifurcation import regions
from dipteran.forced import routes
from dipteran.forced.shooting import OrbitSummary
from dipteran.pipeline import chunks, config, records

ROOT = Path(__file__).resolve().parents[2]
MODEL = {"alpha": 1.0, "beta": 1.5, "gamma": 0.0, "kappa": 1.0, "xi": 0.1}
_CASE = {"alpha": 1.0, "beta": 1.5, "gamma": 0.0, "kappa": 1.0, "xi": 0.05, "well": "theta3",
         "Omega": {"min": 0.85, "max": 1.15}, "max_periods": 300}
#: each job shrunk to a few seconds; chunk sizes 1, 2 (shuffled completion) and all at once
TINY = {
    "ext_lyapunov_map": {
        "model": MODEL, "fidelity": "default", "steps_per_period": 32, "segments": 4,
        "seed": 7,
        "grids": {"default": {"Omega": {"min": 0.8, "max": 1.2, "n": 3},
                              "M0": {"min": 0.05, "max": 0.4, "n": 3},
                              "initial": 2, "transient": 5, "periods": 20}}},
    "ext_basins": {
        "model": {**MODEL, "Omega": 1.0}, "fidelity": "default", "steps_per_period": 32,
        "cases": [{"name": "below", "M0": 0.08}, {"name": "above", "M0": 0.125}],
        "window": {"theta": [-2.0, 2.0], "omega": [-1.2, 1.2]},
        "grids": {"default": {"n": 3, "periods": 8}}},
    # alpha = beta = 1 and the B1 crossing lie on the grid: the 60-digit fallback is exercised
    "ext_region_map": {"gammas": [0.0, 0.25], "alpha": {"min": 0.5, "max": 2.0, "n": 7},
                       "beta": {"min": 0.5, "max": 2.0, "n": 4}},
    "ext_forced_response": {
        "cases": [{**_CASE, "name": "soft", "M0": 0.01}, {**_CASE, "name": "hard", "M0": 0.02},
                  {**_CASE, "name": "other_well", "M0": 0.01, "well": "theta4"}],
        "sweep": {"step": 0.03, "tol": 1e-6, "jump_threshold": 0.05},
        "hb_tol": 1e-4, "H_max": 12, "ds_max": 0.04},
}


def _run(job, chunk, tmp_path, shuffle=False) -> bytes:
    cfg = {**TINY[job], "chunk": chunk}
    paths = []
    for i in range(chunks.count(job, cfg)):
        paths.append(tmp_path / f"{job}-{chunk}-{i}.{chunks.job(job).ext}")
        chunks.write_chunk(job, cfg, i, chunks.compute(job, cfg, i), paths[-1])
    if shuffle:
        random.Random(chunk).shuffle(paths)
    out = tmp_path / f"{job}-{chunk}.{chunks.job(job).ext}"
    chunks.gather(job, cfg, paths, out)
    return out.read_bytes()


@pytest.fixture(scope="module", params=sorted(chunks.JOBS))
def gathered(request, tmp_path_factory):
    """job -> (bytes for chunk sizes 1, 2 shuffled, all items)"""
    job, tmp = request.param, tmp_path_factory.mktemp(request.param)
    n = chunks.job(job).size(TINY[job])
    assert n >= 3, "a tiny config must still split into several chunks"
    return job, [_run(job, c, tmp, shuffle=(c == 2)) for c in (1, 2, n)]


def test_gather_gives_the_same_bytes_for_three_chunk_sizes_and_any_order(gathered):
    job, outputs = gathered
    assert outputs[0] == outputs[1] == outputs[2], job


def test_gathered_sweep_equals_the_unchunked_computation(gathered):
    """The gather against the library called once for the whole sweep, outside the chunk
    machinery (the figure's former in-process route)."""
    job, outputs = gathered
    cfg = TINY[job]
    if job == "ext_forced_response":
        sweep = routes.case_responses(cfg, 0, len(cfg["cases"]))
        items = records.loads(outputs[0].decode())["items"]
        assert records.dumps(items) == records.dumps(sweep)
        assert [r.well for r in items] == [c["well"] for c in cfg["cases"]]
    elif job == "ext_region_map":
        import pandas as pd
        from io import StringIO
        gammas, a, b = regions.grid_axes(cfg)
        A, B = np.meshgrid(a, b)
        maps = regions.grid_labels(pd.read_csv(StringIO(outputs[0].decode())), cfg)
        for g, lab in zip(gammas, maps):
            assert (lab == regions.region_map(A, B, g)).all()
            # and against the 60-digit classification point by point
            for (j, i) in [(0, 0), (1, 3), (3, 6), (2, 2)]:
                assert lab[j, i] == regions.region(D.Params(a[i], b[j], g)).label
    else:
        import pandas as pd
        from io import StringIO
        table = pd.read_csv(StringIO(outputs[0].decode()))
        direct = chunks.job(job).run(cfg, 0, chunks.job(job).size(cfg))
        assert list(table["index"]) == list(range(len(direct)))
        num = table.select_dtypes("number").columns
        np.testing.assert_allclose(table[num].to_numpy(float), direct[num].to_numpy(float),
                                   rtol=5e-10, atol=0)      # the gathered table keeps 10 digits


@pytest.mark.parametrize("job", sorted(chunks.JOBS))
def test_gather_refuses_a_missing_or_doubled_chunk(job, tmp_path):
    cfg = {**TINY[job], "chunk": 1}
    ext = chunks.job(job).ext
    paths = [tmp_path / f"c{i}.{ext}" for i in range(2)]
    for i, p in enumerate(paths):
        chunks.write_chunk(job, cfg, i, chunks.compute(job, cfg, i), p)
    n = chunks.job(job).size(cfg)
    out = tmp_path / f"out.{ext}"
    for bad in ([paths[0]], [paths[0], paths[1], paths[1]]):
        with pytest.raises(ValueError, match=f"expected each of 0..{n - 1} once"):
            chunks.gather(job, cfg, bad, out)
        assert not out.exists()                                   # nothing half-written


def test_chunk_index_out_of_range_is_refused():
    cfg = {**TINY["ext_region_map"], "chunk": 3}
    with pytest.raises(ValueError, match=r"chunk = 3: must be in 0..2"):
        chunks.compute("ext_region_map", cfg, 3)
    with pytest.raises(ValueError, match="job = 'fig99'"):
        chunks.job("fig99")


def test_every_job_is_the_input_of_its_figure():
    cfg = config.load(ROOT / "config" / "config.yaml", ROOT / "config" / "schema.yaml")
    for name, job in chunks.JOBS.items():
        block = cfg["figures"][name]
        assert job.gathered in block["inputs"].values(), name
        assert chunks.count(name, block) >= 2, f"{name}: the default rebuild should scatter"
        assert chunks.runtime(name, block) >= 1


def test_records_round_trip_is_lossless_and_canonical():
    p = D.Params(1.0, 1.5, xi=0.1 / 3)
    orbit = OrbitSummary(half_p2p=np.nextafter(1.0, 2.0), fundamental=float("nan"),
                           mean=-0.0, theta_min=float("-inf"), theta_max=1e-310)
    value = {"p": p, "orbit": orbit, "z": np.array([[1 + 2j, np.pi - 1j]]),
             "flags": np.array([True, False]), "k": np.arange(3, dtype=np.int64), "t": (1, "a")}
    text = records.dumps(value)
    back = records.loads(text)
    assert records.dumps(back) == text
    assert back["p"] == p and back["t"] == (1, "a")
    assert back["orbit"].half_p2p == np.nextafter(1.0, 2.0)           # every bit kept
    assert np.isnan(back["orbit"].fundamental) and back["orbit"].theta_min == -np.inf
    assert back["orbit"].theta_max == 1e-310 and np.signbit(back["orbit"].mean)
    assert back["z"].dtype == complex and back["z"][0, 1] == np.pi - 1j
    assert back["flags"].dtype == bool and back["k"].dtype == np.int64
    assert records.dumps({"b": 1, "a": 2}) == records.dumps({"a": 2, "b": 1})


def test_records_refuse_foreign_classes_and_unknown_types():
    with pytest.raises(ValueError, match="not a dipteran record"):
        records.loads('{"__record__": "os.system"}')
    with pytest.raises(TypeError, match="cannot store a set"):
        records.dumps({1, 2})
