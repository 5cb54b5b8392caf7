"""Tests of dipteran.pipeline.diffing on tiny reference/candidate trees built in tmp_path."""
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from matplotlib.figure import Figure
from PIL import Image

from dipteran.pipeline.io import known_digits
from dipteran.pipeline.diffing import (compare_trees, glob_match, load_tolerances, main,
                                       validate_tolerances)

REPO = Path(__file__).resolve().parents[2]


def plot(path: Path, slope: float = 1.0) -> None:
    """A small line plot, saved with the Agg canvas (no pyplot state)."""
    fig = Figure(figsize=(2, 1.5), dpi=80)
    ax = fig.add_subplot()
    x = np.linspace(0, 1, 50)
    ax.plot(x, slope * x, lw=2)
    ax.plot(x, np.sin(6 * x), lw=1)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)


def gradient(path: Path) -> None:
    img = np.zeros((40, 60, 3), dtype=np.uint8)
    img[..., 0] = np.arange(60, dtype=np.uint8)[None, :] * 4
    img[..., 1] = np.arange(40, dtype=np.uint8)[:, None] * 6
    Image.fromarray(img).save(path)


@pytest.fixture
def trees(tmp_path):
    """(reference, candidate, report_dir): identical trees of CSVs, PNGs, text and logs."""
    ref = tmp_path / "ref"
    (ref / "data").mkdir(parents=True)
    pd.DataFrame({"x": [0.0, 0.5, 1.0], "y": [1.0, 2.0, np.nan], "label": ["a", "b", "c"]}).to_csv(
        ref / "data" / "curve.csv", index=False)
    pd.DataFrame({"k": [1, 2], "value": [3.25, -1.0e-3]}).to_csv(ref / "data" / "table.csv", index=False)
    plot(ref / "figures" / "plot.png")
    gradient(ref / "figures" / "gradient.png")
    (ref / "report.md").write_text("# Report\n\nline two\n")
    (ref / "logs").mkdir()
    (ref / "logs" / "run.log").write_text("started at 12:00\n")
    cand = tmp_path / "cand"
    shutil.copytree(ref, cand)
    return ref, cand, tmp_path / "report"


def edit_csv(path: Path, column: str, row: int, value) -> None:
    df = pd.read_csv(path)
    df.loc[row, column] = value
    df.to_csv(path, index=False)


def only_mismatch(diff, relpath: str):
    assert not diff.ok
    assert [m.relpath for m in diff.mismatches] == [relpath]
    return diff.mismatches[0]


def test_identical_trees_ok(trees):
    ref, cand, report = trees
    diff = compare_trees(ref, cand, report)
    assert diff.ok and diff.mismatches == []
    assert diff.compared == 5  # logs/ ignored
    summary = (report / "summary.md").read_text()
    assert "**OK**" in summary and "`data/curve.csv` | csv | ok" in summary
    assert "logs/run.log" not in summary


def test_csv_change_beyond_tolerance(trees):
    ref, cand, report = trees
    edit_csv(cand / "data" / "curve.csv", "x", 1, 0.5 + 1e-6)
    m = only_mismatch(compare_trees(ref, cand, report), "data/curve.csv")
    assert m.kind == "csv"
    assert "data/curve.csv" in m.message and "column 'x'" in m.message and "row 1" in m.message
    assert "'0.5'" in m.message and "'0.500001'" in m.message
    assert "max relative error 2e-06" in m.message
    assert "MISMATCH" in (report / "summary.md").read_text()


def test_csv_change_within_tolerance(trees):
    ref, cand, report = trees
    edit_csv(cand / "data" / "curve.csv", "x", 1, 0.5 * (1 + 1e-12))
    diff = compare_trees(ref, cand, report)
    assert diff.ok
    assert "max relative error 1e-12" in (report / "summary.md").read_text()


def test_csv_text_column_compared_exactly(trees):
    ref, cand, report = trees
    edit_csv(cand / "data" / "curve.csv", "label", 2, "C")
    m = only_mismatch(compare_trees(ref, cand, report), "data/curve.csv")
    assert "column 'label' row 2: reference 'c', candidate 'C'" in m.message


def test_csv_number_becoming_text(trees):
    ref, cand, report = trees
    (cand / "data" / "table.csv").write_text("k,value\n1,3.25\n2,oops\n")
    m = only_mismatch(compare_trees(ref, cand, report), "data/table.csv")
    assert "column 'value' is numeric on one side only: candidate row 1 is 'oops'" in m.message


def test_nan_on_one_side(trees):
    ref, cand, report = trees
    edit_csv(cand / "data" / "curve.csv", "y", 0, np.nan)
    m = only_mismatch(compare_trees(ref, cand, report), "data/curve.csv")
    assert "column 'y' row 0" in m.message and "NaN on one side only" in m.message


def test_renamed_column(trees):
    ref, cand, report = trees
    df = pd.read_csv(cand / "data" / "table.csv").rename(columns={"value": "val"})
    df.to_csv(cand / "data" / "table.csv", index=False)
    m = only_mismatch(compare_trees(ref, cand, report), "data/table.csv")
    assert "columns differ" in m.message and "'val'" in m.message


def test_extra_row(trees):
    ref, cand, report = trees
    with open(cand / "data" / "table.csv", "a") as f:
        f.write("3,4.0\n")
    m = only_mismatch(compare_trees(ref, cand, report), "data/table.csv")
    assert "reference 2 rows, candidate 3 rows" in m.message


def test_missing_and_extra_files(trees):
    ref, cand, report = trees
    (cand / "report.md").unlink()
    (cand / "data" / "new.csv").write_text("a\n1\n")
    diff = compare_trees(ref, cand, report)
    assert not diff.ok
    assert {(m.relpath, m.kind) for m in diff.mismatches} == {("report.md", "missing"), ("data/new.csv", "extra")}


def test_png_resaved_same_figure_ok(trees):
    ref, cand, report = trees
    plot(cand / "figures" / "plot.png")
    assert compare_trees(ref, cand, report).ok


def test_png_different_line(trees):
    ref, cand, report = trees
    plot(cand / "figures" / "plot.png", slope=-1.0)
    m = only_mismatch(compare_trees(ref, cand, report), "figures/plot.png")
    assert m.kind == "png" and "RMS" in m.message
    assert m.diff_image == report / "figures" / "plot.png.diff.png"
    with Image.open(m.diff_image) as img:
        img.verify()
    with Image.open(m.diff_image) as img, Image.open(ref / "figures" / "plot.png") as orig:
        assert img.format == "PNG" and img.size == (3 * orig.width, orig.height)
    assert "plot.png.diff.png" in (report / "summary.md").read_text()


def test_png_changed_block(trees):
    ref, cand, report = trees
    path = cand / "figures" / "gradient.png"
    img = np.asarray(Image.open(path)).copy()
    img[10:30, 20:40] = 255
    Image.fromarray(img).save(path)
    m = only_mismatch(compare_trees(ref, cand, report), "figures/gradient.png")
    assert m.diff_image.is_file()


def test_png_size_change(trees):
    ref, cand, report = trees
    Image.open(ref / "figures" / "gradient.png").resize((30, 20)).save(cand / "figures" / "gradient.png")
    m = only_mismatch(compare_trees(ref, cand, report), "figures/gradient.png")
    assert "size differs: reference 60x40, candidate 30x20" in m.message


def test_override_loosens_only_matching_file(trees):
    ref, cand, report = trees
    edit_csv(cand / "data" / "curve.csv", "x", 1, 0.5 + 1e-6)
    edit_csv(cand / "data" / "table.csv", "value", 0, 3.25 + 1e-5)
    tol = {"rules": [{"glob": "data/curve.csv", "rtol": 1e-4, "why": "integrator noise"}]}
    diff = compare_trees(ref, cand, report, tol)
    assert [m.relpath for m in diff.mismatches] == ["data/table.csv"]
    assert "[rule: integrator noise]" in (report / "summary.md").read_text()


def test_first_matching_rule_wins(trees):
    ref, cand, report = trees
    edit_csv(cand / "data" / "curve.csv", "x", 1, 0.5 + 1e-6)
    tol = {"rules": [{"glob": "curve.csv", "rtol": 1e-12, "why": "strict first"},
                     {"glob": "data/**", "rtol": 1e-3, "why": "loose"}]}
    assert not compare_trees(ref, cand, report, tol).ok


def test_png_rms_override(trees):
    ref, cand, report = trees
    plot(cand / "figures" / "plot.png", slope=-1.0)
    tol = {"rules": [{"glob": "figures/plot.png", "rms": 255, "why": "test"}]}
    assert compare_trees(ref, cand, report, tol).ok


def test_text_and_skip_modes(trees):
    ref, cand, report = trees
    (cand / "report.md").write_bytes(b"# Report\r\n\r\nline two\r\n")
    assert not compare_trees(ref, cand, report).ok  # bytes by default
    text = {"rules": [{"glob": "*.md", "mode": "text", "why": "CRLF on Windows"}]}
    assert compare_trees(ref, cand, report, text).ok
    (cand / "report.md").write_text("# Report\n\nline 2\n")
    m = only_mismatch(compare_trees(ref, cand, report, text), "report.md")
    assert "line 3: reference 'line two', candidate 'line 2'" in m.message
    skip = {"rules": [{"glob": "report.md", "mode": "skip", "why": "timestamped"}]}
    diff = compare_trees(ref, cand, report, skip)
    assert diff.ok and diff.compared == 4


def test_ignore_glob(trees):
    ref, cand, report = trees
    (cand / "logs" / "run.log").write_text("started at 12:01\n")
    (cand / "scratch").mkdir()
    (cand / "scratch" / "tmp.txt").write_text("x")
    assert not compare_trees(ref, cand, report).ok
    assert compare_trees(ref, cand, report, {"ignore": ["logs/**", "scratch/**"]}).ok


def test_report_dir_inside_candidate_is_not_compared(trees):
    ref, cand, _ = trees
    assert compare_trees(ref, cand, cand / "diff").ok
    assert compare_trees(ref, cand, cand / "diff").ok  # earlier summary.md not seen as extra


def test_shipped_tolerances_file():
    """The shipped defaults are the strict ones; every rule (the tolerance layer's) names a
    committed file it applies to, and none is looser than a per-cent unless it skips a file."""
    tol = load_tolerances(REPO / "config" / "diff_tolerances.yaml")
    assert tol["defaults"] == {"csv": {"rtol": 1e-9, "atol": 1e-12}, "png": {"rms": 1.0}}
    assert tol["ignore"] == ["logs/**"]
    committed = [p.relative_to(REPO / "results").as_posix()
                 for p in (REPO / "results").rglob("*") if p.is_file()]
    for rule in tol["rules"]:
        assert any(glob_match(f, rule["glob"]) for f in committed), rule["glob"]
        assert rule.get("mode") == "skip" or rule.get("rtol", 0) <= 5e-2, rule


@pytest.mark.parametrize("text, key, allowed", [
    ("colour: red\n", "colour", "allowed: defaults, rules, ignore"),
    ("defaults:\n  svg: {}\n", "defaults.svg", "allowed: csv, png"),
    ("defaults:\n  csv: {rtol: 1.0e-9, rel: 1}\n", "defaults.csv.rel", "allowed: rtol, atol"),
    ("defaults:\n  csv: {atol: -1.0}\n", "defaults.csv.atol", "finite number >= 0"),
    ("defaults:\n  png: {rms: lots}\n", "defaults.png.rms", "finite number >= 0"),
    ("rules:\n  - {glob: a.csv, rtol: 1.0e-6}\n", "rules[0].why", "why: string"),
    ("rules:\n  - {glob: a.csv, rtol: 1.0e-6, why: '  '}\n", "rules[0].why", "why: string"),
    ("rules:\n  - {rtol: 1.0e-6, why: x}\n", "rules[0].glob", "glob:"),
    ("rules:\n  - {glob: a.csv, rtol: -1.0e-6, why: x}\n", "rules[0].rtol", "finite number >= 0"),
    ("rules:\n  - {glob: a.csv, mode: fuzzy, why: x}\n", "rules[0].mode", "allowed: bytes, text, skip"),
    ("rules:\n  - {glob: a.csv, tol: 1, why: x}\n", "rules[0].tol", "allowed: glob, rtol"),
    ("rules:\n  - {glob: a.csv, why: x}\n", "rules[0]", "at least one of rtol, atol, rms, mode"),
    ("rules: {glob: a.csv}\n", "rules", "must be a list"),
    ("ignore: logs/**\n", "ignore", "list of non-empty glob strings"),
    ("defaults: [\n", "not valid YAML", ""),
])
def test_malformed_tolerances_rejected(tmp_path, text, key, allowed):
    path = tmp_path / "tol.yaml"
    path.write_text(text)
    with pytest.raises(ValueError) as err:
        load_tolerances(path)
    message = str(err.value)
    assert message.startswith(f"{path}: {key}") and allowed in message


def test_tolerances_accept_yaml_exponent_without_dot(tmp_path):
    path = tmp_path / "tol.yaml"
    path.write_text("defaults:\n  csv: {rtol: 1e-6}\n")
    assert load_tolerances(path)["defaults"]["csv"] == {"rtol": 1e-6, "atol": 1e-12}


def test_validated_tolerances_revalidate_unchanged():
    tol = validate_tolerances({"rules": [{"glob": "*.svg", "mode": "text", "why": "w"}]})
    assert validate_tolerances(tol) == tol


def test_cli_exit_codes(trees, tmp_path, capsys):
    ref, cand, report = trees
    assert main([str(ref), str(cand), "--report", str(report),
                 "--tolerances", str(REPO / "config" / "diff_tolerances.yaml")]) == 0
    assert capsys.readouterr().out.startswith("OK: 5 files compared")
    edit_csv(cand / "data" / "table.csv", "value", 0, 99.0)
    assert main([str(ref), str(cand), "--report", str(report)]) == 1
    out = capsys.readouterr().out
    assert "# Results diff" in out and "column 'value' row 0" in out
    (tmp_path / "bad.yaml").write_text("rules:\n  - {glob: x, rtol: 1}\n")
    assert main([str(ref), str(cand), "--report", str(report), "--tolerances", str(tmp_path / "bad.yaml")]) == 2
    assert "rules[0].why" in capsys.readouterr().err
    assert main([str(ref), str(tmp_path / "nowhere"), "--report", str(report)]) == 2


def test_cli_as_module(trees):
    """`python -m dipteran.pipeline.diffing` propagates the exit status."""
    ref, cand, report = trees
    (cand / "report.md").unlink()
    run = subprocess.run([sys.executable, "-m", "dipteran.pipeline.diffing", str(ref), str(cand), "--report", str(report)],
                         capture_output=True, text=True)
    assert run.returncode == 1 and "report.md: missing" in run.stdout


@pytest.mark.parametrize("value, error", [(1.23456789, 0.00345678), (-0.09841787115, 1.1586e-05),
                                          (0.47146701234, 5.64e-07), (1234.5678, 25.0),
                                          (1.23456e-9, 9.96e-10), (0.3333, 0.0996),
                                          (0.125, 0.0125)])
def test_known_digits_agrees_with_exact_decimal_rounding(value, error):
    """Oracle: the error formatted to 2 significant digits by Python's own formatter, and the
    value quantized in exact decimal arithmetic to that error's last place (half to even)."""
    import decimal
    v, e = known_digits(value, error)
    assert e == float(f"{error:.2g}")
    place = decimal.Decimal(f"{error:.1e}").as_tuple().exponent
    exact = decimal.Decimal(value).quantize(decimal.Decimal(1).scaleb(place),
                                            rounding=decimal.ROUND_HALF_EVEN)
    assert v == float(exact)
    assert abs(v - value) <= 0.5 * 10.0 ** place * (1 + 1e-12)


def test_known_digits_leaves_values_without_an_error_and_broadcasts():
    v, e = known_digits([0.123456, 2.0, 3.0], [float("nan"), 0.0, 0.01234])
    assert list(v) == [0.123456, 2.0, 3.0] and e[1] == 0.0 and e[2] == 0.012
    v, e = known_digits([0.123456, 0.654321], 0.0012)
    assert list(v) == [0.1235, 0.6543] and list(e) == [0.0012, 0.0012]
