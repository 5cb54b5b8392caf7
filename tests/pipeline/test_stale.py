"""A failed job leaves no older output that Snakemake then counts as current, and the report
refuses to put together outputs of different bench data.

Every output carries Snakemake's `update` flag (kept(), workflow/rules/common.smk), so that an
interrupted rebuild never leaves a committed file missing (test_pipeline.py). When a job FAILS,
though, Snakemake restores the previous output from its backup with a fresh time stamp and
records the job as finished: a user saw the failed fig24 job leave the previous (SYNTHETIC)
figure, a later `--keep-going` run count it as up to date and put the new sweep statistics
beside it in the report, and a dry run say "Nothing to be done". The job marker of to_log
(workflow/scripts/_log.py) and the Snakefile's `onerror:` delete such outputs; the user's
sequence is replayed here on a copy of the session's rebuild."""
from __future__ import annotations

import importlib.util
import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from conftest import clone_env
from dipteran.pipeline import provenance
from dipteran.pipeline.machine import pinned_env
from dipteran.pipeline.provenance import check_one_data, data_hash, read_data_hash
from pipeline.test_pipeline import _kill, _planned, _wait   # tests/ is on the path (pyproject)

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
# the rule scripts' start (workflow/scripts/_log.py), loaded from its file: the scripts folder
# is not put on the path of the test session
_spec = importlib.util.spec_from_file_location("_log", ROOT / "workflow" / "scripts" / "_log.py")
_log = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_log)
MARKERS, marker_path, remove_outputs_of_failed_jobs = (
    _log.MARKERS, _log.marker_path, _log.remove_outputs_of_failed_jobs)

H1, H2 = "3f2a9c0d5e7b1a24", "91bc4e8f06d2a7c3"


# --- the data a result came from -------------------------------------------------------------

def _bench_folder(folder: Path) -> list[Path]:
    folder.mkdir()
    (folder / "static_moment.csv").write_text("theta_deg,moment\n0,0.0\n10,0.125\n")
    (folder / "static_moment.yaml").write_text("kind: static\n")
    (folder / "forced_sweep.csv").write_text("Omega,amplitude\n1.0,0.5\n")
    (folder / "README.md").write_text("what the bench was\n")
    return sorted(folder.iterdir())


def test_data_hash_names_the_bytes_not_the_listing(tmp_path):
    files = _bench_folder(tmp_path / "bench")
    h = data_hash(files)
    assert len(h) == 16 and int(h, 16) >= 0
    assert data_hash(reversed(files)) == h == data_hash(sorted(files, key=lambda f: f.suffix))
    (tmp_path / "bench" / "README.md").write_text("prose only\n")       # not data
    assert data_hash(files) == h
    csv = tmp_path / "bench" / "static_moment.csv"
    csv.write_bytes(csv.read_bytes().replace(b"0.125", b"0.126"))     # one byte of the data
    assert data_hash(files) != h


def test_outputs_of_different_data_are_refused_naming_both():
    tables = {"results/experiment/fit.csv": H1, "results/data/fig24.csv": H2}
    with pytest.raises(ValueError) as err:
        check_one_data(tables)
    msg = str(err.value)
    assert "results/experiment/fit.csv came from " + H1 in msg, msg
    assert "results/data/fig24.csv from " + H2 in msg, msg
    assert "experimental_dir" in msg


def test_an_output_without_a_data_hash_is_refused():
    with pytest.raises(ValueError, match=r"results/data/fig24\.csv records none"):
        check_one_data({"results/experiment/fit.csv": H1, "results/data/fig24.csv": None})


def test_outputs_of_the_same_data_pass():
    assert check_one_data({"results/experiment/fit.csv": H1, "results/data/fig24.csv": H1,
                           "results/experiment/meta.json": H1}) == H1


def test_read_data_hash_of_each_kind_of_output(tmp_path):
    table = tmp_path / "fit.csv"
    table.write_text(f"parameter,value,data_hash\nkappa,1.0,{H1}\nxi,0.1,{H1}\n")
    assert read_data_hash(table) == H1
    table.write_text(f"parameter,value,data_hash\nkappa,1.0,{H1}\nxi,0.1,{H2}\n")
    with pytest.raises(ValueError, match="several"):
        read_data_hash(table)
    table.write_text("parameter,value\nkappa,1.0\n")
    assert read_data_hash(table) is None
    tidy = tmp_path / "fig24.csv"
    tidy.write_text("panel,series,x,y,z\nb,data:up,1.0,0.5,0.01\n"
                    f"b,{provenance.DATA_HASH_SERIES}{H2},,,\n")
    assert provenance.DATA_HASH_SERIES == "provenance:data_hash="
    assert read_data_hash(tidy) == H2
    tidy.write_text("panel,series,x,y,z\nb,data:up,1.0,0.5,0.01\n")
    assert read_data_hash(tidy) is None
    meta = tmp_path / "meta.json"
    meta.write_text(json.dumps({"synthetic": True, provenance.DATA_HASH_COLUMN: H1}))
    assert read_data_hash(meta) == H1
    meta.write_text(json.dumps({"synthetic": True}))
    assert read_data_hash(meta) is None


def test_the_report_refuses_mixed_bench_data(tmp_path):
    """experiment_section checks, once meta.json records a hash (not on older results)."""
    from dipteran.pipeline.report import experiment_section
    results = tmp_path / "results"
    for d in ("experiment", "tables", "data"):
        (results / d).mkdir(parents=True)
    (results / "experiment" / "meta.json").write_text(json.dumps({"data_hash": H1}))
    (results / "experiment" / "fit.csv").write_text(f"data_set,parameter,data_hash\ns,k,{H1}\n")
    (results / "tables" / "experiment_residuals.csv").write_text(
        f"data_set,model,data_hash\ns,fit,{H1}\n")
    (results / "data" / "fig24.csv").write_text(
        f"panel,series,x,y,z\nb,{provenance.DATA_HASH_SERIES}{H2},,,\n")
    with pytest.raises(ValueError) as err:
        experiment_section(results / "tables")
    for path, h in (("experiment/fit.csv", H1), ("data/fig24.csv", H2)):
        assert f"{results / path}" in str(err.value) and h in str(err.value), str(err.value)
    (results / "experiment" / "meta.json").write_text(json.dumps({"synthetic": True}))
    assert provenance.bench_outputs(results) is None        # results built before the hashes


# --- the job marker --------------------------------------------------------------------------

#: a rule script in miniature: to_log, then the job's end (argv[2]): ok, raise, kill, half (one
#: output not written); "early-..." with the object of Snakemake's script preamble (its type),
#: so that the import of _log marks the job; early-import fails importing the library
JOB = textwrap.dedent("""
    import os, signal, sys
    from types import SimpleNamespace
    sys.path.insert(0, sys.argv[1])
    end = sys.argv[2]


    class Snakemake(SimpleNamespace):
        pass


    Snakemake.__module__ = "snakemake.iocontainers"
    job = dict(rule="fig99", output=["out/fig99.png", "out/fig99.csv"], log=["out/fig99.log"],
               threads=1)
    snakemake = (Snakemake if end.startswith("early") else SimpleNamespace)(**job)
    from _log import to_log
    if end == "early-import":
        import dipteran.no_such_module
    to_log(snakemake)
    if end == "kill":
        os.kill(os.getpid(), signal.SIGKILL)
    for f in snakemake.output[: 1 if end == "half" else 2]:
        open(f, "w").write("new")
    if end == "raise":
        raise RuntimeError("the computation failed")
""")


def _job(tmp_path: Path, end: str) -> subprocess.CompletedProcess:
    (tmp_path / "out").mkdir(exist_ok=True)
    (tmp_path / "job.py").write_text(JOB)
    env = {**pinned_env(), "PYTHONPATH": str(ROOT / "workflow")}
    return subprocess.run([sys.executable, "job.py", str(ROOT / "workflow" / "scripts"), end],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)


def _markers(root: Path) -> list[Path]:
    return sorted((root / MARKERS).glob("*"))


@pytest.mark.parametrize("end", ["ok", "early-ok"])
def test_a_job_that_ends_normally_leaves_no_marker(tmp_path, end):
    run = _job(tmp_path, end)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / MARKERS).is_dir() and _markers(tmp_path) == []


@pytest.mark.parametrize("end", ["raise", "kill", "half", "early-import"])
def test_a_failed_job_leaves_a_marker_of_its_outputs(tmp_path, end):
    run = _job(tmp_path, end)
    assert (run.returncode == 0) == (end == "half"), run.stderr     # "half": Snakemake fails it
    markers = _markers(tmp_path)
    assert markers == [marker_path(["out/fig99.png", "out/fig99.csv"], tmp_path)], markers
    record = json.loads(markers[0].read_text())
    assert record["rule"] == "fig99" and record["outputs"] == ["out/fig99.png", "out/fig99.csv"]
    assert record["pid"] > 0 and abs(record["start"] - time.time()) < 120
    if end == "raise":                    # recorded, and still reported by the previous hook
        assert record["failed"] == "RuntimeError: the computation failed"
        assert "Traceback" in run.stderr and "the computation failed" in run.stderr
    elif end == "kill":
        assert run.returncode == -signal.SIGKILL and "failed" not in record
    elif end == "early-import":           # before to_log: marked when _log was imported
        assert record["failed"].startswith("ModuleNotFoundError: No module named "
                                           "'dipteran.no_such_module'"), record
    else:
        assert record["failed"] == "ended without writing out/fig99.csv"


def test_onerror_removes_the_outputs_of_a_failed_job_only(tmp_path):
    run = _job(tmp_path, "raise")
    assert run.returncode != 0
    (tmp_path / "out" / "fig99.csv").write_text("old, restored by Snakemake")
    said = []
    # Snakemake still marks the outputs incomplete (the run was killed): left alone
    kept = remove_outputs_of_failed_jobs(lambda paths: set(paths), tmp_path, said.append)
    assert kept == [] and said == [] and len(_markers(tmp_path)) == 1
    assert (tmp_path / "out" / "fig99.png").exists()
    # Snakemake finished the failed job (restored its outputs): they go, and so does the marker
    removed = remove_outputs_of_failed_jobs(lambda paths: set(), tmp_path, said.append)
    assert removed == ["out/fig99.png", "out/fig99.csv"] and _markers(tmp_path) == []
    assert not (tmp_path / "out" / "fig99.png").exists()
    assert not (tmp_path / "out" / "fig99.csv").exists()
    assert said == [f"removed out/fig99.{ext}: its job failed; the previous version is not "
                    "current (git checkout restores the committed one)" for ext in ("png", "csv")]


# --- the user's sequence, on a copy of the session's rebuild -----------------------------------

#: The test's failure gate: written as sitecustomize.py into a folder put first on the run's
#: PYTHONPATH, it runs in every Python process of the run as the interpreter starts. Where
#: $DIPTERAN_TEST_FAIL names a module (dipteran.figures.fig24), that module's run() is replaced
#: as soon as it is imported: it raises, or with $DIPTERAN_TEST_GATE set it announces itself
#: there (held-PID) and waits, inside the job's script, until it is interrupted (or its parent
#: is gone, or 15 minutes passed: a failed test leaks nothing). Only the job of that figure
#: imports it (the Snakefile reads the figure sources without importing them).
FAIL_GATE = r'''
import importlib.abc, importlib.util, os, sys, time


def _failing_run(name):
    def run(*args, **kwargs):
        gate = os.environ.get("DIPTERAN_TEST_GATE")
        if not gate:
            raise RuntimeError(f"test gate: {name}.run fails")
        pid, parent, deadline = os.getpid(), os.getppid(), time.monotonic() + 900
        with open(os.path.join(gate, f".held-{pid}"), "w"):
            pass
        os.replace(os.path.join(gate, f".held-{pid}"), os.path.join(gate, f"held-{pid}"))
        while os.getppid() == parent and time.monotonic() < deadline:
            time.sleep(0.02)
        os._exit(70)
    return run


class _Failing(importlib.abc.MetaPathFinder):
    def __init__(self, name):
        self.name = name

    def find_spec(self, name, path=None, target=None):
        if name != self.name:
            return None
        sys.meta_path.remove(self)
        spec = importlib.util.find_spec(name)
        execute = spec.loader.exec_module

        def exec_module(module):
            execute(module)
            module.run = _failing_run(name)
        spec.loader.exec_module = exec_module
        return spec


if os.environ.get("DIPTERAN_TEST_FAIL"):
    sys.meta_path.insert(0, _Failing(os.environ["DIPTERAN_TEST_FAIL"]))
'''
FIG24 = ["results/figures/fig24.png", "results/figures/fig24.svg", "results/data/fig24.csv"]
REPORT = ["results/report/index.html", "results/report/README.md", "results/report/erratum.html"]


def _scratch_copy(rebuild: Path, dest: Path) -> Path:
    """The rebuild with its Snakemake records, time stamps kept: only what a test changes
    reruns."""
    shutil.copytree(rebuild, dest, symlinks=True, ignore=shutil.ignore_patterns(
        ".git", "locks", "backups", "dipteran-jobs", "log"))
    return dest


def _gated(repo: Path, site: Path | None, gate: Path | None = None) -> dict:
    """The run's environment (the clone's library); with `site`, the failure gate on for
    fig24 (it raises; with `gate`, it waits there instead)."""
    env = clone_env(repo)
    if site:
        env.update(DIPTERAN_TEST_FAIL="dipteran.figures.fig24",
                   PYTHONPATH=os.pathsep.join([str(site), env["PYTHONPATH"]]))
    if gate:
        env.update(DIPTERAN_TEST_GATE=str(gate))
    return env


def _run(repo: Path, *args, site: Path | None = None):
    t0 = time.perf_counter()
    run = subprocess.run([str(SNAKEMAKE), "--cores", "2", *args], cwd=repo,
                         env=_gated(repo, site), capture_output=True, text=True, timeout=900)
    run.seconds = time.perf_counter() - t0
    run.text = run.stdout + run.stderr
    return run


def _one_amplitude_changed(table: Path) -> Path:
    """`table` with the amplitude of its first row 5 % larger, every other byte kept."""
    lines = table.read_text().splitlines(keepends=True)
    column = lines[0].rstrip("\n").split(",").index("amplitude")
    cells = lines[1].rstrip("\n").split(",")
    cells[column] = repr(float(cells[column]) * 1.05)
    lines[1] = ",".join(cells) + "\n"
    table.write_text("".join(lines))
    return table


def _mtimes(repo: Path, files) -> dict[str, int]:
    return {f: (repo / f).stat().st_mtime_ns for f in files}


@pytest.fixture
def scratch(rebuild, tmp_path):
    """(a copy of the rebuild in which fig24 must rerun, the folder of the failure gate)."""
    t0 = time.perf_counter()
    repo = _scratch_copy(rebuild, tmp_path / "repo")
    site = tmp_path / "site"
    site.mkdir()
    (site / "sitecustomize.py").write_text(FAIL_GATE)
    assert all((repo / f).exists() for f in FIG24 + REPORT)
    assert _markers(repo) == []
    # the user's new results: one amplitude of the forced response changed, an input of fig24
    # only (sweeps.csv, the bench data, would also rerun experiment_fit, fig22 and fig23)
    _one_amplitude_changed(repo / "results" / "experiment" / "theory_forced.csv")
    print(f"scratch copy {time.perf_counter() - t0:.1f} s")
    return repo, site


@pytest.mark.rebuild
def test_a_failed_figure_is_not_taken_for_current(scratch):
    repo, site = scratch
    changed = repo / "results" / "experiment" / "theory_forced.csv"
    report_before = _mtimes(repo, REPORT)
    timings = {}
    # a. the fig24 job raises
    run = _run(repo, FIG24[0], site=site)
    timings["a: fig24, failing"] = run.seconds
    # b. the run fails; the previous figure (restored by Snakemake) is gone, and so is the marker
    assert run.returncode != 0, run.text[-3000:]
    assert "test gate: dipteran.figures.fig24.run fails" in run.text, run.text[-3000:]
    # what Snakemake (9.27) does with a failed job's `update` outputs: the user's report
    assert "Restored previous version of" in run.text, run.text[-3000:]
    for f in FIG24:
        assert not (repo / f).exists(), f"{f}: the previous version, restored\n{run.text[-3000:]}"
        assert f"removed {f}: its job failed; the previous version is not current (git " \
               "checkout restores the committed one)" in run.text, run.text[-3000:]
    assert _markers(repo) == []
    # c. --keep-going on the report: fig24 fails again; the report is not rebuilt beside it
    run = _run(repo, "--keep-going", *REPORT, site=site)
    timings["c: report --keep-going, failing"] = run.seconds
    assert run.returncode != 0, run.text[-3000:]
    assert "test gate: dipteran.figures.fig24.run fails" in run.text, run.text[-3000:]
    assert _mtimes(repo, REPORT) == report_before, run.text[-3000:]
    assert not any((repo / f).exists() for f in FIG24) and _markers(repo) == []
    # d. a dry run plans fig24
    dry = _run(repo, "-n", *REPORT)
    timings["d: dry run"] = dry.seconds
    assert dry.returncode == 0, dry.text[-3000:]
    assert "Nothing to be done" not in dry.text
    assert {"fig24", "report"} <= _planned(dry), dry.stdout[-3000:]
    # e. without the gate: fig24 is rebuilt from the new results, then the report
    run = _run(repo, *REPORT)
    timings["e: report"] = run.seconds
    assert run.returncode == 0, run.text[-3000:]
    for f in FIG24:
        assert (repo / f).stat().st_mtime_ns > changed.stat().st_mtime_ns, f
    assert all(_mtimes(repo, REPORT)[f] > report_before[f] for f in REPORT)
    assert (repo / MARKERS).is_dir() and _markers(repo) == []
    print("; ".join(f"{k} {v:.1f} s" for k, v in timings.items()))


@pytest.mark.rebuild
def test_ctrl_c_inside_a_job_keeps_its_outputs(scratch, tmp_path):
    """An interruption is not a failure: Ctrl-C while the fig24 script runs (its marker
    written, the KeyboardInterrupt recorded) leaves the committed outputs in place, byte for
    byte; Snakemake, which also calls `onerror:` after a Ctrl-C, marks them incomplete."""
    repo, site = scratch
    before = {f: (repo / f).read_bytes() for f in FIG24}
    gate = tmp_path / "gate"
    gate.mkdir()
    log = tmp_path / "snakemake.log"
    with log.open("w") as out:
        proc = subprocess.Popen([str(SNAKEMAKE), "--cores", "2", FIG24[0]], cwd=repo,
                                env=_gated(repo, site, gate), stdout=out,
                                stderr=subprocess.STDOUT, start_new_session=True)
    try:
        _wait("the fig24 script held", lambda: list(gate.glob("held-*")), proc, log)
        assert len(_markers(repo)) == 1
        _kill(proc, signal.SIGINT)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=120)
    text = log.read_text()
    assert proc.returncode != 0 and "Terminating processes on user request" in text, text[-3000:]
    assert {f: (repo / f).read_bytes() for f in FIG24} == before, text[-3000:]
    assert "removed " not in text, text[-3000:]
    record = json.loads(_markers(repo)[0].read_text())
    assert record["rule"] == "fig24" and record["failed"].startswith("KeyboardInterrupt")
    plain = _run(repo, "-n", FIG24[0])            # incomplete: refused until rerun
    assert plain.returncode != 0 and "incomplete" in plain.text.lower(), plain.text[-3000:]
