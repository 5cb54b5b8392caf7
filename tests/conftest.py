"""Session-wide test plumbing: ONE rebuild of the whole pipeline per test run, into a scratch
clone, shared by every test that needs results (the figure-oracle tests, the comparison with the
committed results/).

The rebuild runs the way `make` does (workflow/scripts/rebuild.py) in a copy of the tracked
files.  Under pytest-xdist the workers share it: the first to ask builds while holding a file
lock, then writes a done-marker; the others wait on the lock and read the marker.  Set
DIPTERAN_REBUILD=<repo root of a finished rebuild> to reuse one.  Tests that need it carry the
`rebuild` marker (every test in tests/figures/ gets it here), so `make test-fast`
(`-m "not rebuild"`) runs everything else."""
from __future__ import annotations

import fcntl
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
REBUILD_ENV = "DIPTERAN_REBUILD"


def pytest_configure(config):
    config.addinivalue_line("markers", "rebuild: needs the session's one rebuild of the "
                            "pipeline (deselected by make test-fast)")


def pytest_terminal_summary(terminalreporter):
    """Say which layer of the comparison with the committed results/ held (or failed)."""
    for outcome in ("passed", "failed"):
        for report in terminalreporter.stats.get(outcome, []):
            for key, value in getattr(report, "user_properties", ()):
                if key == "comparison_layer":
                    terminalreporter.write_line(f"comparison with the committed results/: layer "
                                                f"{value} {'held' if outcome == 'passed' else 'FAILED'}")


def machine_profile(repo: Path) -> dict:
    """The machine profile of a process started as the pipeline's jobs are (with the pins)."""
    out = subprocess.run([sys.executable, "-m", "dipteran.pipeline.machine", "--profile"],
                         cwd=repo, env=clone_env(repo), check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def pytest_collection_modifyitems(config, items):
    figures = ROOT / "tests" / "figures"
    for item in items:
        if figures in Path(item.path).parents or "rebuild" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.rebuild)


def tracked_copy(dest: Path, with_results: bool = False) -> Path:
    """The repo's tracked (and not ignored) files copied to dest, results/ left out unless
    `with_results`: a clean clone of the working tree."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT,
                           check=True, capture_output=True, text=True).stdout.split()
    for rel in files:
        if (rel.startswith("results/") and not with_results) or not (ROOT / rel).is_file():
            continue
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / rel, dest / rel)
    return dest


def clone_env(repo: Path) -> dict:
    """Environment for running the pipeline of the clone `repo` with the clone's own library."""
    return {**os.environ, "PYTHONPATH": str(repo / "workflow")}


def run_make(repo: Path, *args, timeout=3000, **kwargs):
    """`make`'s rebuild (workflow/scripts/rebuild.py) in the clone `repo`."""
    return subprocess.run([sys.executable, str(repo / "workflow" / "scripts" / "rebuild.py"),
                           *args], cwd=repo, env=clone_env(repo), capture_output=True, text=True,
                          timeout=timeout, **kwargs)


def _shared_dir(tmp_path_factory) -> Path:
    """A scratch folder of this test run shared by all xdist workers."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def rebuild_root(tmp_path_factory) -> Path:
    """The repo root of this run's one clean rebuild (made on first use, see the module)."""
    if os.environ.get(REBUILD_ENV):
        return Path(os.environ[REBUILD_ENV])
    shared = _shared_dir(tmp_path_factory)
    repo, done = shared / "rebuild", shared / "rebuild.done.json"
    with open(shared / "rebuild.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            if repo.exists():
                shutil.rmtree(repo)
            tracked_copy(repo)
            t0 = time.perf_counter()
            run = run_make(repo, "--cores", "2")
            done.write_text(json.dumps({"returncode": run.returncode,
                                        "seconds": round(time.perf_counter() - t0, 1),
                                        "machine": machine_profile(repo),
                                        "log": (run.stdout + run.stderr)[-6000:]}))
    state = json.loads(done.read_text())
    if state["returncode"] != 0:
        pytest.fail(f"the session's rebuild in {repo} failed:\n{state['log']}")
    return repo


@pytest.fixture(scope="session")
def rebuild(tmp_path_factory) -> Path:
    """Repo root of the session's one clean rebuild (its results/ beside its config/)."""
    return rebuild_root(tmp_path_factory)
