"""`make lab` opens JupyterLab on notebooks/ with the project's environment: started headless on
a free port, its server lists the section notebooks, opens a jupytext py:percent source as a
notebook (cells, not text), offers the venv's kernel, and has the py files' default viewer set
to the notebook view."""
from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOKEN = "dipteran-test"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(port: int, path: str):
    req = urllib.request.Request(f"http://127.0.0.1:{port}/{path}",
                                 headers={"Authorization": f"token {TOKEN}"})
    with urllib.request.urlopen(req, timeout=10) as r:
        return json.load(r)


@pytest.fixture(scope="module")
def lab():
    port = _free_port()
    args = f"--no-browser --ip=127.0.0.1 --port={port} --IdentityProvider.token={TOKEN}"
    proc = subprocess.Popen(["make", "-s", "lab", f"LAB_ARGS={args}"], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            start_new_session=True)
    try:
        # wait for the event (the server answers); the deadline only guards against a hang,
        # generous so that a loaded machine's slow start-up is not a failure
        deadline = time.monotonic() + 600
        while True:
            try:
                _get(port, "api/status")
                break
            except OSError:
                if proc.poll() is not None:
                    pytest.fail(f"make lab exited: {proc.stdout.read().decode()[-2000:]}")
                if time.monotonic() > deadline:
                    pytest.fail("JupyterLab did not answer within 600 s")
                time.sleep(0.5)
        yield port
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=30)


def test_lab_serves_the_section_notebooks(lab):
    names = {c["name"] for c in _get(lab, "api/contents/")["content"]}
    assert {p.name for p in (ROOT / "notebooks").glob("*.py")} <= names


def test_a_jupytext_source_opens_as_a_notebook(lab):
    nb = _get(lab, "api/contents/statics.py?type=notebook&content=1")
    assert nb["type"] == "notebook"
    cells = nb["content"]["cells"]
    assert len(cells) > 5 and {c["cell_type"] for c in cells} == {"markdown", "code"}


def test_the_kernel_is_the_projects_environment(lab):
    specs = _get(lab, "api/kernelspecs")["kernelspecs"]
    python3 = Path(specs["python3"]["spec"]["argv"][0])    # the notebooks' kernelspec name
    assert python3 == ROOT / ".venv" / "bin" / "python", python3


def test_python_files_open_in_the_notebook_view_by_default(lab):
    overrides = ROOT / ".venv" / "share" / "jupyter" / "lab" / "settings" / "overrides.json"
    viewers = json.loads(overrides.read_text())["@jupyterlab/docmanager-extension:plugin"]
    assert viewers["defaultViewers"]["python"] == "Jupytext Notebook"
