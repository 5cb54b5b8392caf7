"""Hostile input (issue: YAML alias bombs, deep nesting, oversized values): each is refused
clearly, within a bounded time, memory and message, with no traceback and nothing written to
results/. The loader's limits (dipteran.pipeline.safeyaml) are checked at their edges, and the
project's own YAML files are shown to sit far inside them."""
from __future__ import annotations

import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from conftest import clone_env, tracked_copy
from dipteran.experiment import formats
from dipteran.pipeline import chunks, safeyaml
from dipteran.pipeline.config import ConfigError, blame, load
from dipteran.pipeline.diffing import load_tolerances

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
#: what a refusal may cost: seconds of wall time, megabytes of peak memory, characters of text
SECONDS, MEGABYTES, CHARACTERS = 30, 600, 3000
#: runs a command and prints the peak resident memory of its process tree (kB) last
PEAK = ("import resource, subprocess, sys; rc = subprocess.run(sys.argv[1:]).returncode; "
        "print('peak-kB', resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, "
        "file=sys.stderr); sys.exit(rc)")


def bomb(levels=8, width=9) -> str:
    """An alias bomb: a list of `levels` lists, each of `width` aliases of the one before (the
    last alone is 9**8 = 43 million leaves), in one line of YAML."""
    lines = ["&a0 [" + ", ".join(["x"] * width) + "]"]
    lines += [f"&a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]" for i in range(1, levels)]
    return "[" + ", ".join(lines) + "]"


def nested(depth: int) -> str:
    return "[" * depth + "]" * depth


# --- the loader at its limits -----------------------------------------------------------------

def test_every_yaml_of_the_project_is_far_inside_the_limits():
    files = [f for f in ROOT.rglob("*.yaml") if ".venv" not in f.parts and "results" not in f.parts]
    assert len(files) > 30
    for f in files:
        counted = safeyaml.size(yaml.safe_load(f.read_text()) or {})
        assert counted[1] < safeyaml.MAX_NODES / 50, f
        safeyaml.load_file(f)


@pytest.mark.parametrize("depth, refused", [(safeyaml.MAX_DEPTH, False),
                                            (safeyaml.MAX_DEPTH + 1, True), (20000, True)])
def test_the_depth_limit_is_exact(depth, refused):
    text = nested(depth)
    if refused:
        with pytest.raises(safeyaml.YAMLLimitError, match=f"deeper than {safeyaml.MAX_DEPTH}"):
            safeyaml.load(text, "x.yaml")
    else:
        assert isinstance(safeyaml.load(text, "x.yaml"), list)


def test_the_size_limit_counts_expanded_aliases():
    fits = "&a [" + ", ".join(["x"] * 999) + "]\n"          # 1000 nodes, referenced 99 times
    ok = f"- {fits}" + "".join("- *a\n" for _ in range(98))
    assert len(safeyaml.load(ok)) == 99
    with pytest.raises(safeyaml.YAMLLimitError, match="100,000 nodes"):
        safeyaml.load(ok + "".join("- *a\n" for _ in range(2)))


def test_a_bomb_is_refused_before_it_expands():
    t0 = time.perf_counter()
    with pytest.raises(safeyaml.YAMLLimitError) as err:
        safeyaml.load("notes: " + bomb(), "side.yaml")
    assert time.perf_counter() - t0 < 1
    assert str(err.value).startswith("side.yaml, line 1: more than 100,000 nodes")
    assert "64 levels of nesting" in str(err.value) and len(str(err.value)) < 300


def test_a_recursive_alias_is_refused():
    with pytest.raises(safeyaml.YAMLLimitError, match="infinite expansion"):
        safeyaml.load("a: &a [1, *a]")


# --- bounded quotes of values -------------------------------------------------------------------

def test_describe_bounds_every_kind_of_value():
    expanded = yaml.safe_load(bomb())           # shared references: cheap to build, huge to walk
    t0 = time.perf_counter()
    text = safeyaml.describe(expanded)
    assert time.perf_counter() - t0 < 1
    leaves = sum(9 ** k for k in range(1, 9))       # 9 + 81 + ... + 9**8, counted by hand
    assert len(text) < 300 and text.endswith(f"(a list of 8 items, {leaves:,} leaves)")
    assert safeyaml.describe("y" * 10**6).endswith("(a string of 1,000,000 characters)")
    loop = []
    loop.append(loop)
    assert safeyaml.describe(loop).endswith("(a list that contains itself)")
    assert safeyaml.describe(0.25) == "0.25"


def test_a_config_error_quotes_an_oversized_value_boundedly(tmp_path):
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    cfg["figures"]["fig02"]["theta_points"] = "z" * 10**6
    path = tmp_path / "big.yaml"
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError) as err:
        load(path, ROOT / "config" / "schema.yaml")
    text = str(err.value)
    assert "figures.fig02.theta_points" in text and "(a string of 1,000,000 characters)" in text
    assert len(text) < CHARACTERS


def test_a_job_error_quotes_an_oversized_value_boundedly():
    block = {"beta": list(range(10**6)), "title": "t" * 10**6}
    err = blame(ValueError("beta = " + repr(block["beta"]) + " and title " + block["title"]),
                block, "figures.fig02", files=["config/config.yaml"])
    assert "key figures.fig02.title" in str(err) and len(str(err)) < CHARACTERS


def test_a_bench_error_quotes_an_oversized_value_boundedly(tmp_path):
    side = tmp_path / "forced_sweep.yaml"
    meta = yaml.safe_load((ROOT / "data" / "experimental" / "forced_sweep.yaml").read_text())
    meta["kind"] = "k" * 10**6
    side.write_text(yaml.safe_dump(meta))
    with pytest.raises(formats.DataError) as err:
        formats.read_sidecar(side)
    assert "key kind" in str(err.value) and "(a string of 1,000,000 characters)" in str(err.value)
    assert len(str(err.value)) < CHARACTERS


def test_a_bombed_tolerances_file_is_refused(tmp_path):
    path = tmp_path / "tolerances.yaml"
    path.write_text("ignore: " + bomb() + "\n")
    with pytest.raises(ValueError, match="tolerances.yaml, line 1: more than 100,000 nodes"):
        load_tolerances(path)


def test_a_deeply_nested_sidecar_names_its_file_and_line(tmp_path):
    side = tmp_path / "forced_sweep.yaml"
    side.write_text((ROOT / "data" / "experimental" / "forced_sweep.yaml").read_text()
                    + "notes: " + nested(20000) + "\n")
    with pytest.raises(formats.DataError) as err:
        formats.read_sidecar(side)
    line = len(side.read_text().splitlines())
    assert str(err.value).startswith(f"{side}, line {line}: nested deeper than 64 levels")


# --- through Snakemake, as a user meets them -------------------------------------------------------

@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    """A clean copy of the tracked files, results/ included (to see that nothing is written)."""
    return tracked_copy(tmp_path_factory.mktemp("hostile"), with_results=True)


def _state(tree: Path) -> dict:
    return {p: p.stat().st_mtime_ns for p in tree.rglob("*") if p.is_file()}


def _refused(clone: Path, *args, names=()):
    """`snakemake -n ARGS` in the clone is refused: non-zero, naming `names`, no traceback,
    within SECONDS, MEGABYTES (the largest child) and CHARACTERS, results/ untouched."""
    before = _state(clone / "results")
    t0 = time.perf_counter()
    # the peak memory of this run's own process tree: measured by a wrapper process (this
    # worker's RUSAGE_CHILDREN keeps the peak of every child it ever had, the rebuild's jobs)
    run = subprocess.run([sys.executable, "-c", PEAK, str(SNAKEMAKE), "-n", "--cores", "1",
                          *args], cwd=clone, env=clone_env(clone), capture_output=True,
                         text=True, timeout=300)
    seconds = time.perf_counter() - t0
    out, _, peak = (run.stdout + run.stderr).rpartition("peak-kB ")
    megabytes = int(peak) / 1024
    assert run.returncode != 0, out[-3000:]
    assert "Traceback" not in out, out[-3000:]
    for name in names:
        assert name in out, out[-3000:]
    assert len(out) < CHARACTERS + 2000, len(out)
    assert seconds < SECONDS and megabytes < MEGABYTES, (seconds, megabytes)
    assert _state(clone / "results") == before


def test_a_bombed_configfile_is_refused_by_snakemake(clone, tmp_path):
    path = tmp_path / "bomb.yaml"
    path.write_text("figures:\n  fig02:\n    beta: " + bomb() + "\n")
    _refused(clone, "--configfile", str(path), names=[f"{path}, line 3: more than 100,000 nodes"])


def test_a_bombed_sidecar_is_refused_by_snakemake(clone, tmp_path):
    data = tmp_path / "bench"
    shutil.copytree(ROOT / "data" / "experimental", data)
    side = data / "forced_sweep.yaml"
    side.write_text(side.read_text() + "notes: " + bomb() + "\n")
    _refused(clone, "--config", f"experimental_dir={data}",
             names=[f"{side}, line", "more than 100,000 nodes"])


# --- large recordings: validated once per content ----------------------------------------------

def test_a_table_is_validated_once_per_content(tmp_path, monkeypatch):
    data, stamps = tmp_path / "bench", tmp_path / "stamps"
    shutil.copytree(ROOT / "data" / "experimental", data)
    reads = []
    real = formats.read_table
    monkeypatch.setattr(formats, "read_table", lambda p, m: reads.append(p.name) or real(p, m))
    n = len(list(data.glob("*.csv")))                                         # the measurements
    files = formats.bench_files(data, stamps)
    assert len(reads) == n and len(files) == 2 * n and len(list(stamps.iterdir())) == n
    assert formats.bench_files(data, stamps) == files and len(reads) == n    # nothing read again
    csv = data / "release_p060deg.csv"
    csv.write_text(csv.read_text().replace("60.8", "60.7", 1))                # one cell changed
    formats.bench_files(data, stamps)
    assert reads[n:] == ["release_p060deg.csv"]


def test_a_bad_table_is_never_stamped(tmp_path):
    data, stamps = tmp_path / "bench", tmp_path / "stamps"
    shutil.copytree(ROOT / "data" / "experimental", data)
    csv = data / "release_p060deg.csv"
    csv.write_text(csv.read_text().replace("60.8", "abc", 1))
    for _ in range(2):                             # refused at every parse, not only the first
        with pytest.raises(formats.DataError, match="release_p060deg.csv, line 2"):
            formats.bench_files(data, stamps)
    assert formats.content_key(csv) not in {p.name for p in stamps.glob("*")}


def test_a_changed_validator_validates_again(tmp_path, monkeypatch):
    data, stamps = tmp_path / "bench", tmp_path / "stamps"
    shutil.copytree(ROOT / "data" / "experimental", data)
    formats.bench_files(data, stamps)
    before = {formats.content_key(c) for c in data.glob("*.csv")}
    monkeypatch.setattr(formats, "_validator_hash", lambda: "another validator")
    assert {formats.content_key(c) for c in data.glob("*.csv")}.isdisjoint(before)


# --- large sweeps: estimated before the run ---------------------------------------------------------

def _config():
    return load(ROOT / "config" / "config.yaml", ROOT / "config" / "schema.yaml")


@pytest.mark.parametrize("name", sorted(chunks.JOBS))
def test_the_shipped_sweeps_fit_the_budget_and_scale_with_their_work(name):
    cfg = _config()
    block = cfg["figures"][name]
    chunks.check_budget(name, block, cfg["budget"])
    total, chunk = chunks.cost(name, block)
    assert 0 < chunk <= total
    grown = yaml.safe_load(yaml.safe_dump(block))          # every sizing key doubled in turn
    if name in ("ext_lyapunov_map", "ext_basins"):
        grown["grids"][grown["fidelity"]]["periods"] *= 2
        grown["grids"][grown["fidelity"]]["transient"] = \
            2 * grown["grids"][grown["fidelity"]].get("transient", 0)
    elif name == "ext_region_map":
        grown["alpha"]["n"] *= 2
    else:
        grown["sweep"]["step"] /= 2
    assert chunks.cost(name, grown)[0] == pytest.approx(2 * total)


def test_a_sweep_beyond_the_budget_is_refused_by_snakemake(clone, tmp_path):
    path = tmp_path / "huge.yaml"
    path.write_text("figures:\n  ext_lyapunov_map:\n    grids:\n      default:\n"
                    "        Omega: {min: 0.4, max: 2.0, n: 1001}\n"
                    "        M0: {min: 0.01, max: 0.6, n: 1001}\n"
                    "        initial: 16\n        transient: 100000\n        periods: 100000\n")
    _refused(clone, "--configfile", str(path), names=[
        "figures.ext_lyapunov_map: the sweep would take about", "budget.cpu_hours = 200",
        "figures.ext_lyapunov_map.grids.default.Omega.n", "raise budget.cpu_hours"])


def test_a_chunk_job_beyond_the_budget_names_the_chunk_that_fits():
    cfg = _config()
    block = cfg["figures"]["ext_lyapunov_map"]
    total, chunk = chunks.cost("ext_lyapunov_map", block)
    budget = {"cpu_hours": 10 * total / 3600, "job_hours": chunk / 3600 / 4}
    with pytest.raises(ValueError, match=r"lower figures.ext_lyapunov_map.chunk \(now 164\) "
                                         r"to at most 41$"):
        chunks.check_budget("ext_lyapunov_map", block, budget)
