"""The comparison of a rebuild with the committed results/, in its two layers
(dipteran.pipeline.diffing.compare_layered): on x86-64 Linux the session's rebuild must equal
the committed bytes; elsewhere it must pass config/diff_tolerances.yaml. Each layer is shown to
fail on what it must catch, and the tolerance layer to pass on real machine noise."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from dipteran.pipeline import machine
from dipteran.pipeline.diffing import compare_layered, layer_here, load_tolerances

ROOT = Path(__file__).resolve().parents[2]
TOLERANCES = load_tolerances(ROOT / "config" / "diff_tolerances.yaml")
#: what a second computer (AVX2, no AVX-512) wrote at 293af21, before the machine pins
NOISE = ROOT.parent / "shared" / "reference-rebuilds" / "x86-64-avx2-amd-epyc" / "results"
NOISE_COMMIT = "293af21"


@pytest.mark.rebuild
def test_rebuild_matches_committed_results(rebuild, tmp_path, record_property):
    """The layer of this machine holds; `make test` prints which one (tests/conftest.py)."""
    diff = compare_layered(ROOT / "results", rebuild / "results", tmp_path / "diff", TOLERANCES)
    record_property("comparison_layer", f"{diff.layer} ({diff.files} files, "
                    f"{len(diff.different)} with other bytes)")
    assert diff.files == len([p for p in (ROOT / "results").rglob("*")
                              if p.is_file() and "logs" not in p.relative_to(ROOT).parts])
    assert diff.ok, diff.summary()


@pytest.mark.parametrize("system, arch, switch, layer", [
    ("Linux", "x86_64", "on", "bytes"), ("Linux", "x86_64", "off", "tolerances"),
    ("Linux", "aarch64", "on", "tolerances"), ("Darwin", "x86_64", "on", "tolerances")])
def test_the_byte_layer_is_promised_on_pinned_x86_64_linux_only(monkeypatch, system, arch,
                                                                switch, layer):
    monkeypatch.setattr(machine.platform, "system", lambda: system)
    monkeypatch.setattr(machine.platform, "machine", lambda: arch)
    monkeypatch.setenv(machine.SWITCH, switch)
    assert layer_here() == layer
    bare = {machine.SWITCH: switch}                  # an environment without the pins
    assert (machine.PINS.items() <= machine.pinned_env(bare).items()) == (layer == "bytes")


def _copy(tmp_path: Path) -> Path:
    tree = tmp_path / "candidate"
    shutil.copytree(ROOT / "results", tree, ignore=shutil.ignore_patterns("logs"))
    return tree


def _nudge_last_digit(csv: Path, row: int) -> tuple[str, str]:
    """Change the last digit of the y value in `row` (a rounding-level change, ~1e-10)."""
    lines = csv.read_text().splitlines(keepends=True)
    header = lines[0].rstrip("\n").split(",")
    cells = lines[row + 1].split(",")
    i = header.index("y")
    old = cells[i]
    cells[i] = old[:-1] + ("1" if old[-1] != "1" else "2")
    lines[row + 1] = ",".join(cells)
    csv.write_text("".join(lines))
    return old, cells[i]


def test_the_byte_layer_compares_what_the_tolerances_skip(tmp_path):
    tree = _copy(tmp_path)
    svg = tree / "figures" / "fig02.svg"
    svg.write_bytes(svg.read_bytes().replace(b"<svg", b"<svg data-x='1'", 1))
    assert not compare_layered(ROOT / "results", tree, tmp_path / "b", TOLERANCES, "bytes").ok
    assert compare_layered(ROOT / "results", tree, tmp_path / "t", TOLERANCES, "tolerances").ok


def test_rounding_noise_fails_only_the_byte_layer(tmp_path):
    tree = _copy(tmp_path)
    table = pd.read_csv(tree / "data" / "fig17.csv")
    row = int(table["y"].abs().idxmax())
    old, new = _nudge_last_digit(tree / "data" / "fig17.csv", row)
    assert old != new and abs(float(new) / float(old) - 1) < 1e-8
    bytes_ = compare_layered(ROOT / "results", tree, tmp_path / "b", TOLERANCES, "bytes")
    assert not bytes_.ok and bytes_.different == ["data/fig17.csv"]
    assert compare_layered(ROOT / "results", tree, tmp_path / "t", TOLERANCES, "tolerances").ok


def test_a_real_change_fails_both_layers(tmp_path):
    tree = _copy(tmp_path)
    csv = tree / "data" / "fig02.csv"
    table = pd.read_csv(csv)
    table.loc[len(table) // 2, "y"] *= 1.001
    table.to_csv(csv, index=False, float_format="%.10g")
    for layer in ("bytes", "tolerances"):
        diff = compare_layered(ROOT / "results", tree, tmp_path / layer, TOLERANCES, layer)
        assert not diff.ok, layer
        assert "data/fig02.csv" in diff.different


def test_an_unknown_layer_is_refused(tmp_path):
    with pytest.raises(ValueError, match="layer 'pixels': allowed are bytes, tolerances"):
        compare_layered(ROOT / "results", ROOT / "results", tmp_path, TOLERANCES, "pixels")


@pytest.mark.skipif(not NOISE.is_dir(), reason="no shared/reference-rebuilds beside the clone")
def test_machine_noise_passes_the_tolerance_layer_and_fails_the_byte_layer(tmp_path):
    """A real sample of machine noise: the second computer's unpinned rebuild at 293af21 against
    the results committed at 293af21 (made on another CPU). Every file it holds differs in its
    bytes; every one passes the declared tolerances, each with its `why:`."""
    files = sorted(p.relative_to(NOISE).as_posix() for p in NOISE.rglob("*") if p.is_file())
    reference = tmp_path / "committed"
    for rel in files:
        shown = subprocess.run(["git", "show", f"{NOISE_COMMIT}:results/{rel}"], cwd=ROOT,
                               capture_output=True)
        if shown.returncode:
            pytest.skip(f"commit {NOISE_COMMIT} not in this clone's history")
        (reference / rel).parent.mkdir(parents=True, exist_ok=True)
        (reference / rel).write_bytes(shown.stdout)
    tol = compare_layered(reference, NOISE, tmp_path / "t", TOLERANCES, "tolerances")
    assert tol.ok, tol.summary()
    assert sorted(tol.different) == files            # noise in every file, and all of it passes
    assert not compare_layered(reference, NOISE, tmp_path / "b", TOLERANCES, "bytes").ok
