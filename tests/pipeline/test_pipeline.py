"""The whole pipeline: rebuilt from nothing in scratch copies of the repo, compared with the
committed results/ (numbers with tolerances, images by pixel RMS), and byte-identical twice."""
from __future__ import annotations

import filecmp
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from dipteran.pipeline.config import load
from dipteran.pipeline.diffing import compare_trees, load_tolerances

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
TOLERANCES = ROOT / "config" / "diff_tolerances.yaml"


def _tracked_copy(dest: Path) -> Path:
    """The repo's tracked files (results/ left out) copied to dest: a clean clone."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, check=True,
                           capture_output=True, text=True).stdout.split()
    for rel in files:
        if rel.startswith("results/") or not (ROOT / rel).is_file():
            continue
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / rel, dest / rel)
    return dest


def _snakemake(cwd: Path, *args) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(cwd / "workflow")}   # the copy's own library
    return subprocess.run([str(SNAKEMAKE), *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=3000)


@pytest.fixture(scope="module")
def rebuilds(tmp_path_factory):
    """Two clean rebuilds of the whole pipeline, each in its own scratch clone."""
    out = []
    for i in range(2):
        repo = _tracked_copy(tmp_path_factory.mktemp(f"clone{i}"))
        run = _snakemake(repo, "--cores", "2")
        assert run.returncode == 0, run.stderr[-4000:]
        out.append(repo / "results")
    return out


def _files(tree: Path) -> list[str]:
    return sorted(str(p.relative_to(tree)) for p in tree.rglob("*")
                  if p.is_file() and not str(p.relative_to(tree)).startswith("logs"))


@pytest.mark.slow
def test_rebuild_matches_committed_results(rebuilds, tmp_path):
    diff = compare_trees(ROOT / "results", rebuilds[0], tmp_path / "diff",
                         load_tolerances(TOLERANCES))
    assert diff.compared > 0
    assert diff.ok, (tmp_path / "diff" / "summary.md").read_text()


@pytest.mark.slow
def test_two_clean_rebuilds_are_byte_identical(rebuilds):
    a, b = rebuilds
    assert _files(a) == _files(b)
    different = [f for f in _files(a) if not filecmp.cmp(a / f, b / f, shallow=False)]
    assert not different, f"not byte-identical between two rebuilds: {different}"


def test_every_committed_figure_table_is_tidy():
    """The figure contract: results/data/NAME.csv holds the plotted numbers as (panel, series,
    x, y, z), one per configured figure, none of them empty."""
    config = load(ROOT / "config" / "config.yaml", ROOT / "config" / "schema.yaml")
    tables = sorted(p.stem for p in (ROOT / "results" / "data").glob("*.csv"))
    assert tables == sorted(config["figures"])
    for name in tables:
        table = pd.read_csv(ROOT / "results" / "data" / f"{name}.csv")
        assert list(table.columns) == ["panel", "series", "x", "y", "z"], name
        assert len(table) > 100, name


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


def test_dry_run_and_lint():
    """`snakemake -n` plans the whole DAG; `--lint` asks only for conda/container directives
    (the pinned lock file manages the environment instead)."""
    dry = _snakemake(ROOT, "-n", "--cores", "1", "--forceall")
    assert dry.returncode == 0, dry.stderr[-3000:]
    for target in ("fig02", "fig04", "audit", "derivations", "report"):
        assert target in dry.stdout
    lint = _snakemake(ROOT, "--lint")
    lints = [ln.strip() for ln in (lint.stdout + lint.stderr).splitlines()
             if ln.strip().startswith("* ")]
    assert lints and all("conda environment or container" in ln for ln in lints), lints


def test_snakemake_report(tmp_path):
    """`snakemake --report` gathers the figures and their captions into one HTML file."""
    out = tmp_path / "report.html"
    run = _snakemake(ROOT, "--report", str(out))
    assert run.returncode == 0, run.stderr[-3000:]
    text = out.read_text(errors="replace")
    assert "fig02" in text and "fig04" in text
