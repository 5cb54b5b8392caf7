"""Compare a candidate results tree with a reference tree, within declared tolerances.

CI rebuilds `results/` and checks it against the committed copy. A plain byte diff is too
strict: floating-point noise and PNG encoder details change bytes without changing the
science. This module compares each file by type:

- `.csv`: same columns and shape; text columns equal exactly; numeric columns equal within
  `numpy.isclose(candidate, reference, rtol, atol)`, NaN equal to NaN. A cell in a numeric
  column counts as NaN when it is empty or a missing-value token (`nan`, `NA`, `null`, ...).
  Rows are counted from 0, header excluded.
- `.png`: same size; RMS of the pixel difference (0-255 scale, all channels) within `rms`.
  A failing image gets `<report_dir>/<relpath>.diff.png`: reference | candidate | difference
  (per-pixel largest channel difference, amplified x10, black where identical).
- anything else: bytes, unless a rule says `mode: text` (line endings normalised) or
  `mode: skip`.

Tolerances (`config/diff_tolerances.yaml`, see `load_tolerances`) give defaults, per-file
rules (first matching glob wins, each with a mandatory `why:`) and ignore globs. Globs use
`*` and `?` (not crossing `/`) and `**` (any depth); a glob without `/` matches the file
name at any depth, as in `.gitignore`.

Two layers (`compare_layered`): on x86-64 Linux, where the machine pins
(`dipteran.pipeline.machine`) make every rebuild bit-for-bit the same, a rebuild must equal the
reference byte for byte; elsewhere it must pass the tolerances.

CLI: `python -m dipteran.pipeline.diffing REFERENCE CANDIDATE --report DIR [--tolerances FILE]
[--layer bytes|tolerances]` exits 0 when the trees agree in the layer (default: this machine's),
1 (printing the summary) when they do not, 2 on bad input.
"""
from __future__ import annotations

import argparse
import math
import os
import re
import sys
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from PIL import Image

from dipteran.pipeline import machine, safeyaml

DEFAULTS = {"csv": {"rtol": 1e-9, "atol": 1e-12}, "png": {"rms": 1.0}}
DEFAULT_IGNORE = ["logs/**"]
MODES = ("bytes", "text", "skip")
_TOP_KEYS = ("defaults", "rules", "ignore")
_RULE_KEYS = ("glob", "rtol", "atol", "rms", "mode", "why")
_MISSING_TOKENS = {"", "nan", "-nan", "na", "n/a", "null", "none", "<na>"}
_DIFF_GAIN = 10.0


# ---------------------------------------------------------------- tolerances

def load_tolerances(path: Path | str) -> dict:
    """Read and validate a tolerances YAML file; return it with every default filled in."""
    path = Path(path)
    try:
        data = safeyaml.load_file(path)
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML: {safeyaml.shorten(str(exc))}") from exc
    return validate_tolerances(data, source=str(path))


def validate_tolerances(data: dict | None, source: str = "tolerances") -> dict:
    """Check a tolerances mapping and return a normalised copy.

    Raises ValueError naming `source`, the offending key and what is allowed.
    The result is itself valid input, so validating twice is harmless.
    """
    def fail(key: str, problem: str) -> None:
        raise ValueError(f"{source}: {key}: {problem}")

    def tolerance(key: str, value) -> float:
        if isinstance(value, str):  # PyYAML reads `1e-9` (no dot) as a string
            try:
                value = float(value)
            except ValueError:
                pass
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            fail(key, f"must be a finite number >= 0, got {value!r}")
        return float(value)

    def mapping(key: str, value, allowed) -> dict:
        if not isinstance(value, dict):
            fail(key, f"must be a mapping with keys {', '.join(allowed)}, got {value!r}")
        for k in value:
            if k not in allowed:
                fail(f"{key}.{k}" if key != "top level" else str(k),
                     f"unknown key; allowed: {', '.join(allowed)}")
        return value

    data = mapping("top level", {} if data is None else data, _TOP_KEYS)

    defaults = {kind: dict(values) for kind, values in DEFAULTS.items()}
    given = mapping("defaults", {} if data.get("defaults") is None else data["defaults"], tuple(DEFAULTS))
    for kind, values in given.items():
        values = {} if values is None else values
        for k, v in mapping(f"defaults.{kind}", values, tuple(DEFAULTS[kind])).items():
            defaults[kind][k] = tolerance(f"defaults.{kind}.{k}", v)

    rules = []
    raw_rules = [] if data.get("rules") is None else data["rules"]
    if not isinstance(raw_rules, list):
        fail("rules", "must be a list of mappings with keys " + ", ".join(_RULE_KEYS))
    for i, raw in enumerate(raw_rules):
        key = f"rules[{i}]"
        raw = mapping(key, raw, _RULE_KEYS)
        if not isinstance(raw.get("glob"), str) or not raw["glob"]:
            fail(f"{key}.glob", "missing or empty; every rule needs a glob: on the relative path")
        if not isinstance(raw.get("why"), str) or not raw["why"].strip():
            fail(f"{key}.why", "missing or empty; every rule needs a why: string justifying it")
        if not any(k in raw for k in ("rtol", "atol", "rms", "mode")):
            fail(key, "changes nothing; give at least one of rtol, atol, rms, mode")
        rule = {"glob": raw["glob"], "why": raw["why"].strip()}
        for k in ("rtol", "atol", "rms"):
            if k in raw:
                rule[k] = tolerance(f"{key}.{k}", raw[k])
        if "mode" in raw:
            if raw["mode"] not in MODES:
                fail(f"{key}.mode", f"{raw['mode']!r} is not allowed; allowed: {', '.join(MODES)}")
            rule["mode"] = raw["mode"]
        rules.append(rule)

    ignore = data.get("ignore", DEFAULT_IGNORE)
    if not isinstance(ignore, list) or not all(isinstance(g, str) and g for g in ignore):
        fail("ignore", f"must be a list of non-empty glob strings, got {ignore!r}")

    return {"defaults": defaults, "rules": rules, "ignore": list(ignore)}


@lru_cache(maxsize=None)
def _glob_regex(pattern: str) -> re.Pattern:
    """Translate a glob (`*`, `?`, `**`) into a regex over a posix relative path."""
    if "/" not in pattern:
        pattern = "**/" + pattern
    out, i = [], 0
    while i < len(pattern):
        if pattern.startswith("**/", i):
            out.append("(?:.*/)?")
            i += 3
        elif pattern.startswith("**", i):
            out.append(".*")
            i += 2
        else:
            out.append({"*": "[^/]*", "?": "[^/]"}.get(pattern[i], re.escape(pattern[i])))
            i += 1
    return re.compile("".join(out) + r"\Z")


def glob_match(relpath: str, pattern: str) -> bool:
    """Whether a posix relative path matches a glob (see the module docstring)."""
    return _glob_regex(pattern).match(relpath) is not None


# ---------------------------------------------------------------- results

@dataclass
class Mismatch:
    """One file that differs; `diff_image` is set for PNG mismatches."""
    relpath: str
    kind: str  # "missing", "extra", or the method that failed: csv, png, bytes, text
    message: str
    diff_image: Path | None = None


@dataclass
class FileResult:
    """One row of the summary: how a path was compared and what came out."""
    relpath: str
    method: str  # csv, png, bytes, text, skip, presence
    result: str  # ok, MISMATCH, skipped
    detail: str
    diff_image: Path | None = None


@dataclass
class TreeDiff:
    """Outcome of `compare_trees`; `compared` counts files compared on both sides."""
    reference: Path
    candidate: Path
    results: list[FileResult] = field(default_factory=list)
    mismatches: list[Mismatch] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.mismatches

    @property
    def compared(self) -> int:
        return sum(r.method not in ("skip", "presence") for r in self.results)

    def summary(self, base: Path | None = None) -> str:
        """Markdown summary; diff-image links are relative to `base` when given."""
        skipped = sum(r.result == "skipped" for r in self.results)
        lines = [
            "# Results diff",
            "",
            f"- reference: `{self.reference}`",
            f"- candidate: `{self.candidate}`",
            f"- **{'OK' if self.ok else 'MISMATCH'}**: {self.compared} compared, "
            f"{len(self.mismatches)} mismatched, {skipped} skipped",
            "",
            "| path | method | result | detail |",
            "|---|---|---|---|",
        ]
        for r in self.results:
            detail = r.detail
            if r.diff_image is not None:
                link = os.path.relpath(r.diff_image, base) if base else str(r.diff_image)
                detail += f" ([diff]({Path(link).as_posix()}))"
            cells = [f"`{r.relpath}`", r.method, r.result, detail]
            lines.append("| " + " | ".join(c.replace("|", "\\|").replace("\n", " ") for c in cells) + " |")
        return "\n".join(lines) + "\n"

    def write_summary(self, path: Path | str) -> Path:
        """Write the Markdown summary to `path` (parents created)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.summary(base=path.parent), encoding="utf-8")
        return path


# ---------------------------------------------------------------- comparisons

def _fmt(x: float) -> str:
    return f"{x:.3g}"


def _read_csv(path: Path) -> pd.DataFrame:
    """All cells as raw text, so text columns compare exactly as written."""
    return pd.read_csv(path, dtype=str, keep_default_na=False)


def _as_numbers(cells: pd.Series) -> tuple[np.ndarray, np.ndarray]:
    """Cells as float64 (missing tokens -> NaN) and a mask of the cells that are not numbers."""
    missing = cells.str.strip().str.lower().isin(_MISSING_TOKENS)
    values = pd.to_numeric(cells.where(~missing), errors="coerce")
    return values.to_numpy(dtype=float), (values.isna() & ~missing).to_numpy()


def _compare_csv(ref: Path, cand: Path, rtol: float, atol: float) -> tuple[bool, str]:
    tol = f"rtol={rtol:g}, atol={atol:g}"
    frames = {}
    for side, path in (("reference", ref), ("candidate", cand)):
        try:
            frames[side] = _read_csv(path)
        except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
            return False, f"cannot parse {side} CSV: {exc}"
    r, c = frames["reference"], frames["candidate"]
    if list(r.columns) != list(c.columns):
        return False, f"columns differ: reference {list(r.columns)}, candidate {list(c.columns)}"
    if r.shape != c.shape:
        return False, f"shape differs: reference {r.shape[0]} rows, candidate {c.shape[0]} rows"

    problems, worst = [], 0.0
    for col in r.columns:
        (rv, r_text), (cv, c_text) = _as_numbers(r[col]), _as_numbers(c[col])
        if r_text.any() != c_text.any():
            side, cells, text = ("candidate", c[col], c_text) if c_text.any() else ("reference", r[col], r_text)
            i = np.flatnonzero(text)[0]
            problems.append(f"column {col!r} is numeric on one side only: {side} row {i} is {cells.iloc[i]!r}")
            continue
        if r_text.any():
            bad = np.flatnonzero(r[col].to_numpy() != c[col].to_numpy())
            if bad.size:
                i = bad[0]
                problems.append(f"column {col!r} row {i}: reference {r[col].iloc[i]!r}, "
                                f"candidate {c[col].iloc[i]!r} ({bad.size} text cells differ)")
            continue
        close = np.isclose(cv, rv, rtol=rtol, atol=atol, equal_nan=True)
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = np.where(rv == cv, 0.0, np.abs(cv - rv) / np.abs(rv))
        both = ~np.isnan(rv) & ~np.isnan(cv)
        col_max = float(np.max(rel[both])) if both.any() else 0.0
        worst = max(worst, col_max)
        bad = np.flatnonzero(~close)
        if bad.size:
            i = bad[0]
            nan_note = "NaN on one side only; " if np.isnan(rv[i]) != np.isnan(cv[i]) else ""
            problems.append(f"column {col!r} row {i}: reference {r[col].iloc[i]!r}, candidate {c[col].iloc[i]!r} "
                            f"({nan_note}{bad.size} of {len(rv)} values beyond {tol}; max relative error {_fmt(col_max)})")
    if problems:
        return False, "; ".join(problems)
    return True, f"{r.shape[0]} rows x {r.shape[1]} columns within {tol}; max relative error {_fmt(worst)}"


def _load_rgb_a(ref: Path, cand: Path) -> tuple[np.ndarray, np.ndarray]:
    """Both images as float arrays in [0, 255]: RGBA if either has transparency, else RGB."""
    images = [Image.open(p) for p in (ref, cand)]
    alpha = any(im.mode in ("RGBA", "LA", "PA") or "transparency" in im.info for im in images)
    mode = "RGBA" if alpha else "RGB"
    return tuple(np.asarray(im.convert(mode), dtype=np.float64) for im in images)


def _write_diff_image(path: Path, ref: np.ndarray, cand: np.ndarray) -> None:
    """Side by side: reference | candidate | difference (only when the sizes agree)."""
    def on_white(a: np.ndarray) -> np.ndarray:
        if a.shape[2] == 3:
            return a
        alpha = a[..., 3:] / 255.0
        return a[..., :3] * alpha + 255.0 * (1.0 - alpha)

    panels = [on_white(ref), on_white(cand)]
    if ref.shape == cand.shape:
        amplified = np.clip(np.abs(ref - cand).max(axis=2) * _DIFF_GAIN, 0, 255)
        panels.append(np.repeat(amplified[..., None], 3, axis=2))
    height = max(p.shape[0] for p in panels)
    canvas = np.full((height, sum(p.shape[1] for p in panels), 3), 255, dtype=np.uint8)
    x = 0
    for p in panels:
        canvas[: p.shape[0], x : x + p.shape[1]] = np.round(p).astype(np.uint8)
        x += p.shape[1]
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(canvas, "RGB").save(path)


def _compare_png(ref: Path, cand: Path, rms_tol: float, diff_path: Path) -> tuple[bool, str, Path | None]:
    try:
        r, c = _load_rgb_a(ref, cand)
    except (OSError, SyntaxError, ValueError) as exc:
        return False, f"cannot read image: {exc}", None
    if r.shape[:2] != c.shape[:2]:
        _write_diff_image(diff_path, r, c)
        return False, (f"size differs: reference {r.shape[1]}x{r.shape[0]}, "
                       f"candidate {c.shape[1]}x{c.shape[0]}"), diff_path
    rms = float(np.sqrt(np.mean((r - c) ** 2)))
    detail = f"RMS {rms:.4g} (tolerance {rms_tol:g})"
    if rms <= rms_tol:
        return True, detail, None
    _write_diff_image(diff_path, r, c)
    return False, detail, diff_path


def _compare_bytes(ref: bytes, cand: bytes) -> tuple[bool, str]:
    if ref == cand:
        return True, f"identical ({len(ref)} bytes)"
    offset = next((i for i, (a, b) in enumerate(zip(ref, cand)) if a != b), min(len(ref), len(cand)))
    return False, f"first difference at byte {offset}; sizes {len(ref)} and {len(cand)} bytes"


def _compare_text(ref: bytes, cand: bytes) -> tuple[bool, str]:
    def lines(b: bytes) -> list[bytes]:
        return b.replace(b"\r\n", b"\n").replace(b"\r", b"\n").split(b"\n")

    r, c = lines(ref), lines(cand)
    if r == c:
        return True, f"same text ({len(r)} lines, line endings normalised)"
    i = next((i for i, (a, b) in enumerate(zip(r, c)) if a != b), min(len(r), len(c)))
    def show(ls: list[bytes]) -> str:
        return repr(ls[i].decode("utf-8", "replace")[:80]) if i < len(ls) else "end of file"
    return False, f"line {i + 1}: reference {show(r)}, candidate {show(c)}"


# ---------------------------------------------------------------- tree walk

def _files(root: Path, ignore: list[str], exclude: Path | None) -> set[str]:
    """Relative posix paths of the files under root, minus ignored ones and `exclude`."""
    found = set()
    for p in root.rglob("*"):
        if not p.is_file() or (exclude is not None and p.resolve().is_relative_to(exclude)):
            continue
        rel = p.relative_to(root).as_posix()
        if not any(glob_match(rel, g) for g in ignore):
            found.add(rel)
    return found


def _settings(relpath: str, tol: dict) -> tuple[str, dict, str | None]:
    """Method, numeric tolerances and the `why` of the first matching rule (if any)."""
    suffix = Path(relpath).suffix.lower()
    method = {".csv": "csv", ".png": "png"}.get(suffix, "bytes")
    values = {**tol["defaults"]["csv"], **tol["defaults"]["png"]}
    for rule in tol["rules"]:
        if glob_match(relpath, rule["glob"]):
            values.update({k: rule[k] for k in ("rtol", "atol", "rms") if k in rule})
            return rule.get("mode", method), values, rule["why"]
    return method, values, None


def compare_trees(reference: Path, candidate: Path, report_dir: Path, tolerances: dict | None = None) -> TreeDiff:
    """Compare every file of two trees; write `report_dir/summary.md` and diff images.

    `tolerances` is a mapping as read by `load_tolerances` (validated again here);
    None means the built-in defaults. A report_dir inside either tree is left out of it.
    """
    reference, candidate, report_dir = Path(reference), Path(candidate), Path(report_dir)
    for root in (reference, candidate):
        if not root.is_dir():
            raise NotADirectoryError(f"not a directory: {root}")
    tol = validate_tolerances(tolerances, source="tolerances argument")
    exclude = report_dir.resolve()
    ref_files = _files(reference, tol["ignore"], exclude)
    cand_files = _files(candidate, tol["ignore"], exclude)

    diff = TreeDiff(reference, candidate)
    for rel in sorted(ref_files | cand_files):
        if rel not in cand_files or rel not in ref_files:
            kind, where = ("missing", "candidate") if rel not in cand_files else ("extra", "reference")
            message = f"{rel}: {kind} (absent from {where})"
            diff.results.append(FileResult(rel, "presence", "MISMATCH", message))
            diff.mismatches.append(Mismatch(rel, kind, message))
            continue
        method, values, why = _settings(rel, tol)
        if method == "skip":
            diff.results.append(FileResult(rel, "skip", "skipped", why))
            continue
        ref_path, cand_path = reference / rel, candidate / rel
        ref_bytes, cand_bytes = ref_path.read_bytes(), cand_path.read_bytes()
        image = None
        if method == "bytes":
            ok, detail = _compare_bytes(ref_bytes, cand_bytes)
        elif method == "text":
            ok, detail = _compare_text(ref_bytes, cand_bytes)
        elif ref_bytes == cand_bytes:
            ok, detail = True, "identical bytes"
        elif method == "csv":
            ok, detail = _compare_csv(ref_path, cand_path, values["rtol"], values["atol"])
        else:
            ok, detail, image = _compare_png(ref_path, cand_path, values["rms"], report_dir / f"{rel}.diff.png")
        if why is not None:
            detail += f" [rule: {why}]"
        diff.results.append(FileResult(rel, method, "ok" if ok else "MISMATCH", detail, image))
        if not ok:
            diff.mismatches.append(Mismatch(rel, method, f"{rel}: {detail}", image))

    diff.write_summary(report_dir / "summary.md")
    return diff


# ---------------------------------------------------------------- the two layers

#: the comparison's layers: equal bytes where the machine pins make that the promise (x86-64
#: Linux, `machine.BYTE_IDENTICAL`), the declared tolerances everywhere else
LAYERS = ("bytes", "tolerances")


def layer_here() -> str:
    """The layer a rebuild on this machine must pass."""
    return "bytes" if machine.byte_identical_here() else "tolerances"


@dataclass
class LayeredDiff:
    """Outcome of `compare_layered`: the layer applied, the files whose bytes differ (or exist
    on one side only), and the tolerance comparison of every file (always made: it says how
    far a differing file is off)."""
    layer: str
    different: list[str]
    tree: TreeDiff

    @property
    def ok(self) -> bool:
        return not self.different if self.layer == "bytes" else self.tree.ok

    @property
    def files(self) -> int:
        """Files on both sides (every one of them compared byte for byte)."""
        return sum(r.method != "presence" for r in self.tree.results)

    def summary(self) -> str:
        held = "held" if self.ok else "FAILED"
        head = f"layer {self.layer!r} {held}: {len(self.different)} of {self.files} " \
               "files differ in their bytes"
        return head + ("" if self.ok and self.layer == "bytes" else "\n" + self.tree.summary())


def compare_layered(reference: Path, candidate: Path, report_dir: Path,
                    tolerances: dict | None = None, layer: str | None = None) -> LayeredDiff:
    """Compare two trees in `layer` ("bytes" or "tolerances"; default `layer_here()`). In the
    bytes layer every file counts, those the tolerances skip included."""
    layer = layer or layer_here()
    if layer not in LAYERS:
        raise ValueError(f"layer {layer!r}: allowed are {', '.join(LAYERS)}")
    tree = compare_trees(reference, candidate, report_dir, tolerances)
    different = [r.relpath for r in tree.results if r.method == "presence"
                 or Path(reference, r.relpath).read_bytes() != Path(candidate, r.relpath).read_bytes()]
    return LayeredDiff(layer, different, tree)


def main(argv: list[str] | None = None) -> int:
    """CLI entry point; returns the exit status (0 ok, 1 mismatch, 2 bad input)."""
    parser = argparse.ArgumentParser(prog="python -m dipteran.pipeline.diffing", description=__doc__.splitlines()[0])
    parser.add_argument("reference", type=Path)
    parser.add_argument("candidate", type=Path)
    parser.add_argument("--report", type=Path, required=True, help="directory for summary.md and diff images")
    parser.add_argument("--tolerances", type=Path, help="YAML tolerances file (default: built-in defaults)")
    parser.add_argument("--layer", choices=LAYERS, help="bytes (x86-64 Linux) or tolerances "
                        "(elsewhere); default: this machine's")
    args = parser.parse_args(argv)
    try:
        tol = load_tolerances(args.tolerances) if args.tolerances else None
        diff = compare_layered(args.reference, args.candidate, args.report, tol, args.layer)
    except (ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if diff.ok:
        print(f"OK: {diff.tree.compared} files compared, {diff.summary()}; summary in "
              f"{args.report / 'summary.md'}")
        return 0
    print(diff.summary(), end="")
    return 1


if __name__ == "__main__":
    sys.exit(main())
