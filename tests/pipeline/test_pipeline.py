"""The whole pipeline: the DAG reruns exactly what an edit touches (the session's one clean
rebuild, tests/conftest.py, is compared with the committed results/ in test_comparison.py); an interrupted rebuild resumes and ends byte-identical to a
clean one, with no committed file ever missing."""
from __future__ import annotations

import contextlib
import filecmp
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from conftest import clone_env, run_make, tracked_copy
from dipteran.pipeline.config import load
from dipteran.pipeline.diffing import compare_trees, load_tolerances

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
TOLERANCES = ROOT / "config" / "diff_tolerances.yaml"


def _snakemake(cwd: Path, *args, timeout=600) -> subprocess.CompletedProcess:
    return subprocess.run([str(SNAKEMAKE), *args], cwd=cwd, env=clone_env(cwd),
                          capture_output=True, text=True, timeout=timeout)


def _files(tree: Path) -> list[str]:
    return sorted(str(p.relative_to(tree)) for p in tree.rglob("*")
                  if p.is_file() and not str(p.relative_to(tree)).startswith("logs"))


def _planned(dry: subprocess.CompletedProcess) -> set[str]:
    """Rule names of the jobs a `snakemake -n` would run (its "Job stats" table)."""
    table = dry.stdout.split("Job stats:")[1].split("total")[0] if "Job stats:" in dry.stdout \
        else ""
    return {m.group(1) for m in re.finditer(r"^(\w+)\s+\d+\s*$", table, re.M)}


@pytest.mark.rebuild
def test_up_to_date_tree_plans_nothing(rebuild):
    t0 = time.perf_counter()
    dry = _snakemake(rebuild, "-n", "--cores", "1")
    seconds = time.perf_counter() - t0
    assert dry.returncode == 0, dry.stderr[-3000:]
    assert "Nothing to be done" in dry.stdout + dry.stderr, dry.stdout[-3000:]
    print(f"no-op snakemake -n: {seconds:.2f} s")


@contextlib.contextmanager
def _edited(*paths: Path):
    """Edit files (a comment line appended: new content and a newer mtime; Snakemake skips a
    file whose mtime alone changed, by its recorded checksum), then restore them exactly."""
    saved = [(p.read_bytes(), p.stat()) for p in paths]
    for p in paths:
        p.write_bytes(p.read_bytes() + b"\n# edited\n")
        later = time.time() + 5
        os.utime(p, (later, later))
    try:
        yield
    finally:
        for p, (data, st) in zip(paths, saved):
            p.write_bytes(data)
            os.utime(p, ns=(st.st_atime_ns, st.st_mtime_ns))


#: rules that only gather the outputs of others (they rerun after any change upstream)
GATHER = {"all", "report", "manifest"}


@pytest.mark.rebuild
@pytest.mark.parametrize("edit, computed", [
    ("workflow/dipteran/figures/fig13.py", {"fig13"}),
    ("workflow/report/fig02.rst", set()),
    ("workflow/dipteran/pipeline/report.py", set()),
    ("workflow/dipteran/audit/engine.py", {"audit"}),
], ids=["figure-module", "caption", "report-code", "audit-code"])
def test_an_edit_reruns_exactly_what_uses_it(rebuild, edit, computed):
    """Editing one figure module recomputes that figure (and the report), a caption or the
    report code only the report, the audit code only the audit."""
    with _edited(rebuild / edit):
        dry = _snakemake(rebuild, "-n", "--cores", "1")
    assert dry.returncode == 0, dry.stderr[-3000:]
    assert _planned(dry) - GATHER == computed, dry.stdout[-3000:]
    assert "report" in _planned(dry)


@pytest.mark.rebuild
def test_style_edit_reruns_every_figure(rebuild):
    with _edited(rebuild / "workflow/dipteran/pipeline/matplotlibrc"):
        dry = _snakemake(rebuild, "-n", "--cores", "1")
    figures = set(load(rebuild / "config" / "config.yaml",
                       rebuild / "config" / "schema.yaml")["figures"])
    assert _planned(dry) - GATHER == figures | ({"elliptic_table"} & _planned(dry))


# --- interruption ----------------------------------------------------------------------------

#: a reduced rebuild: two cheap figures on coarse grids, and the derivation document
REDUCED = """figures:
  fig02: {alpha_surface: {min: 0.1, max: 2.5, n: 7}, theta_points: 31}
  fig04: {alpha_surface: {min: 0.1, max: 3.0, n: 7}, theta_points: 31}
"""
TARGETS = ["fig02", "fig04", "derivations"]

#: The test's hold on a run, so that a kill lands where it is meant to by construction, never by
#: timing: written as sitecustomize.py into a folder put first on the run's PYTHONPATH, it is
#: run by every Python process of the run as the interpreter starts. A process whose command
#: line matches $DIPTERAN_TEST_HOLD announces itself as $DIPTERAN_TEST_GATE/held-PID and waits
#: until the test writes release-PID there (or gives up once its parent is gone or after 15
#: minutes, so that a failed test leaks nothing). A Ctrl-C ends it as it ends a Python program.
GATE = r'''
import os, re, signal, time


def _hold():
    pattern, gate = os.environ.get("DIPTERAN_TEST_HOLD"), os.environ.get("DIPTERAN_TEST_GATE")
    if not (pattern and gate):
        return
    with open("/proc/self/cmdline", "rb") as f:
        cmd = f.read().replace(b"\0", b" ").decode(errors="replace")
    if not re.search(pattern, cmd):
        return
    pid, parent, deadline = os.getpid(), os.getppid(), time.monotonic() + 900
    with open(os.path.join(gate, f".held-{pid}"), "w") as f:
        f.write(cmd)
    os.replace(os.path.join(gate, f".held-{pid}"), os.path.join(gate, f"held-{pid}"))
    try:
        while not os.path.exists(os.path.join(gate, f"release-{pid}")):
            if os.getppid() != parent or time.monotonic() > deadline:
                os._exit(70)
            time.sleep(0.02)
    except KeyboardInterrupt:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        os.kill(pid, signal.SIGINT)


_hold()
'''
#: a job of the run: Snakemake runs a rule's script as .snakemake/scripts/tmpXXXX.NAME.py
JOB = r"\.snakemake/scripts/tmp\w+\.\w+\.py"
#: rebuild.py's first step, the codegen check, while rebuild.py waits for it (start-up)
CODEGEN = r" -m dipteran\.core\.codegen --check"


def _start(repo: Path, log: Path, gate: Path | None = None,
           hold: str | None = None) -> subprocess.Popen:
    """`make` of the reduced targets in its own process group (as a terminal would run it);
    with `hold`, each of its processes whose command line matches it waits in `gate`."""
    env = clone_env(repo)
    if hold:
        (gate / "site").mkdir(parents=True)
        (gate / "site" / "sitecustomize.py").write_text(GATE)
        env.update(DIPTERAN_TEST_HOLD=hold, DIPTERAN_TEST_GATE=str(gate),
                   PYTHONPATH=os.pathsep.join([str(gate / "site"), env["PYTHONPATH"]]))
    with log.open("w") as out:
        return subprocess.Popen([sys.executable, "workflow/scripts/rebuild.py", "--cores", "1",
                                 *TARGETS, "--configfile", "reduced.yaml"], cwd=repo, env=env,
                                stdout=out, stderr=subprocess.STDOUT, start_new_session=True)


def _wait(what: str, found, proc, log: Path, timeout=600):
    """Poll `found()` until it returns something true, and return that: an event wait (the
    timeout only guards against a hang). The run ending before is a failure."""
    t0 = time.monotonic()
    while not (hit := found()):
        assert proc.poll() is None, f"the run ended before {what}:\n{log.read_text()[-3000:]}"
        assert time.monotonic() - t0 < timeout, f"no {what} in {timeout} s:\n" \
            + log.read_text()[-3000:]
        time.sleep(0.05)
    return hit


def _wait_for(log: Path, text: str, proc, timeout=600):
    _wait(repr(text), lambda: text in log.read_text(), proc, log, timeout)


def _stat(pid) -> tuple[str, int, int] | None:
    """(state, parent pid, process group) of `pid` from /proc; None once it is gone."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    return fields[0], int(fields[1]), int(fields[2])


def _held(gate: Path, proc, log: Path, known=()) -> int:
    """Wait until a process of the run `proc` (not one of `known`) is held in `gate`; its pid,
    once /proc shows it alive in the run's process group (held, it cannot go on)."""
    def new():
        return sorted(int(f.name.split("-")[1]) for f in gate.glob("held-*")
                      if int(f.name.split("-")[1]) not in known)
    pid = _wait("a held process", new, proc, log)[0]
    stat = _stat(pid)
    assert stat and stat[0] not in "ZX" and stat[2] == proc.pid, (pid, stat)
    return pid


def _in_first_job(proc, log: Path, gate: Path):
    """The first job runs, held at its start: Snakemake has started it and finished none."""
    _held(gate, proc, log)
    _wait_for(log, "\nJob ", proc)
    assert "Finished jobid" not in log.read_text(), log.read_text()[-3000:]


def _in_start_up(proc, log: Path, gate: Path):
    """rebuild.py waits for its codegen check, held: Snakemake has not started."""
    pid = _held(gate, proc, log)
    assert _stat(pid)[1] == proc.pid
    assert b"rebuild.py" in Path(f"/proc/{proc.pid}/cmdline").read_bytes()
    assert "\nJob " not in log.read_text(), log.read_text()[-3000:]


def _between_jobs(proc, log: Path, gate: Path):
    """One job finished, and the run cannot finish: the first job is released, every later
    one is held at its start (the kill lands before the next job starts or while it is held)."""
    first = _held(gate, proc, log)
    (gate / f"release-{first}").touch()
    _wait_for(log, "Finished jobid", proc)
    assert log.read_text().count("Finished jobid") == 1, log.read_text()[-3000:]


def _alive(pgid: int) -> list[int]:
    """The processes of group `pgid` still running (a zombie waiting for its reaper is gone)."""
    return [int(d.name) for d in Path("/proc").iterdir() if d.name.isdigit()
            and (st := _stat(d.name)) and st[2] == pgid and st[0] not in "ZX"]


def _wait_gone(pgid: int, timeout=120):
    """Until no process of the group `pgid` is left."""
    t0 = time.monotonic()
    while True:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return
        if not _alive(pgid):
            return
        assert time.monotonic() - t0 < timeout, f"group {pgid} still runs: {_alive(pgid)}"
        time.sleep(0.05)


def _kill(proc, sig):
    """`sig` to the run's process group, then what a closed terminal does; returns once every
    process of the run is gone."""
    os.killpg(proc.pid, sig)
    proc.wait(timeout=120)
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)
    _wait_gone(proc.pid)


class _Watcher(threading.Thread):
    """Polls that every committed file exists, all the time (a deleted one is recorded)."""

    def __init__(self, files):
        super().__init__(daemon=True)
        self.files, self.missing, self.stop = files, set(), threading.Event()

    def run(self):
        while not self.stop.is_set():
            self.missing |= {str(f) for f in self.files if not f.exists()}
            time.sleep(0.01)


@pytest.mark.rebuild
@pytest.mark.slow
def test_interrupted_rebuild_resumes_byte_identical(tmp_path):
    clean = tracked_copy(tmp_path / "clean")
    (clean / "reduced.yaml").write_text(REDUCED)
    run = run_make(clean, "--cores", "1", *TARGETS, "--configfile", "reduced.yaml")
    assert run.returncode == 0, run.stderr[-3000:]
    reference = {f: (clean / "results" / f).read_bytes() for f in _files(clean / "results")}
    assert len(reference) == 7

    repo = tracked_copy(tmp_path / "interrupted")
    (repo / "reduced.yaml").write_text(REDUCED)
    shutil.copytree(clean / "results", repo / "results")     # the "committed" results
    for module in ("figures/fig02.py", "figures/fig04.py", "pipeline/derivations.py"):
        f = repo / "workflow" / "dipteran" / module           # an edit: everything reruns
        f.write_bytes(f.read_bytes() + b"\n# edited\n")
        os.utime(f, (time.time() + 10, time.time() + 10))
    committed = [repo / "results" / f for f in reference]
    watcher = _Watcher(committed)
    watcher.start()
    # (the state to kill the run in, the processes held there, signal): inside the first job,
    # kill -9 and Ctrl-C; during start-up (the codegen check); between two jobs. Each run is
    # held where it is to be killed (GATE), so no kill depends on how fast anything runs.
    interruptions = [(_in_first_job, JOB, signal.SIGKILL), (_in_first_job, JOB, signal.SIGINT),
                     (_in_start_up, CODEGEN, signal.SIGKILL),
                     (_between_jobs, JOB, signal.SIGKILL)]
    proc = None
    try:
        for i, (state, hold, sig) in enumerate(interruptions):
            log, gate = tmp_path / f"make{i}.log", tmp_path / f"gate{i}"
            proc = _start(repo, log, gate, hold)
            state(proc, log, gate)
            _kill(proc, sig)
            for f in committed:                              # old or new bytes, never partial
                assert f.read_bytes() == reference[str(f.relative_to(repo / "results"))], f
            if i == 0:      # kill -9 of a job Snakemake had started: what a plain run then sees
                plain = _snakemake(repo, "-n", "--cores", "1", *TARGETS, "--configfile",
                                   "reduced.yaml")
                assert plain.returncode != 0, plain.stdout[-2000:]
        log = tmp_path / "make.log"
        proc = _start(repo, log)
        assert proc.wait(timeout=900) == 0, log.read_text()[-3000:]
    finally:                                                 # a failed test leaves no run
        if proc is not None and (proc.poll() is None or _alive(proc.pid)):
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=120)
        watcher.stop.set()
        watcher.join()
    assert not watcher.missing, f"committed results went missing: {sorted(watcher.missing)}"
    assert _files(repo / "results") == sorted(reference)
    for f, data in reference.items():
        assert (repo / "results" / f).read_bytes() == data, f
    assert not list((repo / "results").rglob(".*.tmp*")) and not list(
        p for p in (repo / "results").rglob(".*") if p.is_file())   # no temporary left over


# --- the committed tree and the tools ---------------------------------------------------------

def test_every_committed_figure_table_is_tidy():
    """The figure contract: results/data/NAME.csv holds the plotted numbers as (panel, series,
    x, y, z), one per configured figure, none of them empty (a schematic may hold few)."""
    config = load(ROOT / "config" / "config.yaml", ROOT / "config" / "schema.yaml")
    tables = sorted(p.stem for p in (ROOT / "results" / "data").glob("*.csv"))
    assert tables == sorted(config["figures"])
    for name in tables:
        table = pd.read_csv(ROOT / "results" / "data" / f"{name}.csv")
        assert list(table.columns) == ["panel", "series", "x", "y", "z"], name
        assert len(table) > 0 and table[["x", "y"]].notna().any().all(), name


def test_altered_committed_results_fail_the_comparison(tmp_path):
    """A changed number in a committed CSV and a changed block of pixels are both caught."""
    altered = tmp_path / "altered"
    shutil.copytree(ROOT / "results", altered, ignore=shutil.ignore_patterns("logs"))
    csv = altered / "data" / "fig02.csv"
    table = pd.read_csv(csv)
    table.loc[len(table) // 2, "y"] *= 1.001
    table.to_csv(csv, index=False, float_format="%.17g")
    png = altered / "figures" / "fig04.png"
    img = np.array(Image.open(png).convert("RGB"))
    img[100:160, 200:300] = [255, 0, 0]
    Image.fromarray(img).save(png)
    diff = compare_trees(ROOT / "results", altered, tmp_path / "diff", load_tolerances(TOLERANCES))
    bad = {m.relpath for m in diff.mismatches}
    assert bad == {"data/fig02.csv", "figures/fig04.png"}, diff.summary()
    assert (tmp_path / "diff" / "figures" / "fig04.png.diff.png").exists()


@pytest.fixture(scope="module")
def clean_clone(tmp_path_factory):
    """A copy of the tracked files, results/ left out (nothing else runs in it)."""
    return tracked_copy(tmp_path_factory.mktemp("clean-clone"))


def test_lint(clean_clone):
    """`--lint` asks only for conda/container directives (the pinned lock file manages the
    environment instead); the dry run of the shipped config is tests/pipeline/test_config.py's."""
    lint = _snakemake(clean_clone, "--lint")
    lints = [ln.strip() for ln in (lint.stdout + lint.stderr).splitlines()
             if ln.strip().startswith("* ")]
    assert lints and all("conda environment or container" in ln for ln in lints), lints


@pytest.mark.rebuild
def test_snakemake_report(rebuild, tmp_path):
    """`snakemake --report` gathers the figures and their captions into one HTML file."""
    out = tmp_path / "report.html"
    run = _snakemake(rebuild, "--report", str(out))
    assert run.returncode == 0, run.stderr[-3000:]
    text = out.read_text(errors="replace")
    assert "fig02" in text and "fig04" in text


@pytest.mark.parametrize("module", ["dipteran.figures.fig13", "dipteran.pipeline.report"])
def test_rule_inputs_cover_what_python_loads(module):
    """The computed import closure (workflow/scripts/_deps.py, read from the sources) against
    an independent route: the dipteran modules Python actually loads when importing it."""
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    from _deps import import_closure
    probe = (f"import sys, {module}; print('\\n'.join(sorted(m.__file__ for n, m in "
             "sys.modules.items() if n.startswith('dipteran') and getattr(m, '__file__', None))))")
    run = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True, env={**os.environ, "PYTHONPATH": str(ROOT / "workflow")})
    loaded = {os.path.relpath(f, ROOT) for f in run.stdout.split()}
    closure = set(import_closure(module))
    assert loaded and loaded <= closure, sorted(loaded - closure)
    if module.endswith("fig13"):
        assert "workflow/dipteran/figures/fig02.py" not in closure
        assert not any(f.endswith(".rst") for f in closure)
