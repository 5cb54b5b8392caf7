"""Bench files: one CSV per measurement with a YAML sidecar (same stem), validated on load.

The CSV layout of each kind is a Frictionless Table Schema (schemas/KIND.json, canonical field
names; the sidecar's `columns:` maps them to the file's own names).  The sidecar is checked
against schemas/sidecar.schema.yaml (JSON Schema), its units against `units.UNITS`.  Tables
are checked in three stages: the raw text (empty, BOM, delimiter, decimal comma), the
Frictionless validation of the table schema (types, missing and extra cells), then the
physics (finite, increasing time, plausible angles, sweep directions, duplicates).  Every
error is a `DataError` naming the file, the line and the column (or sidecar key), what was
found and what was expected.  Validation only reads the bench files; `bench_files` records
the measurements it has validated (a stamp per content, outside results/) so that a parse of
the workflow validates a file again only when its bytes or the validator change.
"""
from __future__ import annotations

import csv
import hashlib
import io
import json
import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import jsonschema
import numpy as np
import pandas as pd
import yaml

from dipteran.experiment import units
from dipteran.pipeline import safeyaml

SCHEMAS = Path(__file__).with_name("schemas")
KINDS = ("static_moment", "free_release", "forced_sweep")
#: |theta| beyond one full turn is no plausible reading of this mechanism
MAX_ANGLE = 2 * math.pi
#: fewest rows a file of each kind must have to be processed (static: more than its 7 fit
#: parameters; release: a few cycles at a camera rate; sweep: per declared direction)
MIN_ROWS = {"static_moment": 8, "free_release": 50, "forced_sweep": 3}
#: the processed tables of a folder (experiment.bench.process), named here so that the rules
#: know them without importing model code
PROCESSED = ("static", "releases", "release_info", "cycles", "sweeps", "discarded")


class DataError(ValueError):
    """A bench file that cannot be used: file, line, column (or key), problem, expectation."""

    def __init__(self, file, line, column, problem, expected):
        self.file, self.line, self.column = str(file), line, column
        self.problem, self.expected = problem, expected
        where = f"{self.file}, line {line}" + (
            "" if not column else f", {column}" if str(column).startswith("key ")
            else f", column {column}")
        super().__init__(f"{where}: {problem}; expected {expected}")


@dataclass(frozen=True)
class Dataset:
    """One validated measurement: its kind, files, sidecar, and the table in canonical names
    and SI units (rad, s, N m, rad/s) plus `line` (its line in the CSV)."""

    kind: str
    csv: Path
    sidecar: Path
    meta: dict
    si: pd.DataFrame

    @property
    def synthetic(self) -> bool:
        return bool(self.meta["synthetic"])

    @property
    def name(self) -> str:
        return self.csv.stem

    def dimensionless(self) -> pd.DataFrame:
        """The table in the variables of system (10) (units.to_dimensionless, nominal geometry)."""
        out = self.si.copy()
        for f in table_schema(self.kind)["fields"]:
            if f["name"] in out and "quantity" in f:
                out[f["name"]] = units.to_dimensionless(f["quantity"], out[f["name"]].to_numpy(),
                                                        self.meta["geometry"])
        return out


@lru_cache(maxsize=None)
def table_schema(kind: str) -> dict:
    return json.loads((SCHEMAS / f"{kind}.json").read_text())


@lru_cache(maxsize=None)
def _sidecar_schema() -> dict:
    return safeyaml.load_file(SCHEMAS / "sidecar.schema.yaml")


# -- the sidecar -----------------------------------------------------------------------------
def _key_line(node, path) -> tuple[int, int]:
    """(line, column), 1-based, of the YAML node at `path` (as deep as it exists)."""
    for key in path:
        if isinstance(node, yaml.MappingNode):
            nxt = [v for kn, v in node.value if kn.value == str(key)]
            if not nxt:
                break
            node = nxt[0]
        elif isinstance(node, yaml.SequenceNode) and isinstance(key, int) and key < len(node.value):
            node = node.value[key]
        else:
            break
    return node.start_mark.line + 1, node.start_mark.column + 1


def read_sidecar(path: Path) -> dict:
    """The sidecar as a dict, checked against the schema and the unit table."""
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    try:
        meta = safeyaml.load(text, source=path)       # refuses bombs and depth, first
        root = yaml.compose(text, Loader=safeyaml.LOADER)
    except safeyaml.YAMLLimitError as exc:
        raise DataError(path, exc.line, None, exc.problem, safeyaml.LIMITS) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise DataError(path, mark.line + 1 if mark else 1, None, f"not valid YAML ({exc.problem})"
                        if hasattr(exc, "problem") else "not valid YAML",
                        "a YAML mapping (see data/experimental/README.md)") from None
    if not isinstance(meta, dict):
        raise DataError(path, 1, None, "the sidecar is not a mapping of keys",
                        "a YAML mapping with keys kind, synthetic, title, units, columns, "
                        "instrument, geometry")

    def fail(key_path, problem, expected):
        line, col = _key_line(root, key_path)
        raise DataError(path, line, f"key {'.'.join(map(str, key_path)) or '(top)'}",
                        problem, expected)

    err = next(iter(sorted(jsonschema.Draft202012Validator(_sidecar_schema()).iter_errors(meta),
                           key=lambda e: list(map(str, e.absolute_path)))), None)
    if err is not None:
        at = list(err.absolute_path)
        if err.validator == "required":
            missing = [r for r in err.validator_value if r not in err.instance][0]
            fail(at + [missing], "required key missing", f"key {missing!r} ({err.schema.get('description', 'see README')})"
                 if at else f"key {missing!r}")
        if err.validator == "additionalProperties":
            extra = sorted(set(err.instance) - set(err.schema.get("properties", {})))[0]
            fail(at + [extra], f"unknown key {extra!r}",
                 f"one of {sorted(err.schema.get('properties', {}))}")
        fail(at, f"value {safeyaml.describe(err.instance)} is not allowed "
                 f"({safeyaml.shorten(err.message)})",
             f"{err.validator} {safeyaml.describe(err.validator_value)}")
    kind = meta["kind"]
    fields = {f["name"]: f for f in table_schema(kind)["fields"]}
    for canon in meta["columns"]:
        if canon not in fields:
            fail(["columns", canon], f"unknown field {canon!r} for kind {kind}",
                 f"fields of {kind}: {sorted(fields)}")
    for canon, f in fields.items():
        if canon not in meta["columns"] and not f.get("optional"):
            fail(["columns"], f"no column mapped to the required field {canon!r}",
                 f"columns.{canon}: <the CSV's column name>")
    quantities = {fields[c]["quantity"] for c in meta["columns"] if "quantity" in fields[c]}
    if kind == "forced_sweep":
        quantities.add("moment")
    for q in sorted(quantities):
        if q not in meta["units"]:
            fail(["units"], f"no unit for {q}", f"units.{q}: one of {sorted(units.UNITS[q])}")
        if meta["units"][q] not in units.UNITS[q]:
            fail(["units", q], f"unknown unit {meta['units'][q]!r} for {q}",
                 f"one of {sorted(units.UNITS[q])}")
    for q in meta["units"]:
        if q not in units.UNITS:
            fail(["units", q], f"unknown quantity {q!r}", f"one of {sorted(units.UNITS)}")
    if kind == "forced_sweep":
        for key in ("forcing", "directions"):
            if key not in meta:
                fail([key], f"a forced sweep needs {key!r}",
                     "forcing: {moment_amplitude: <total moment about O>} and directions: [up, down]")
    meta.setdefault("geometry", {}).setdefault("g", 9.81)
    meta["_root"] = root
    return meta


# -- the table -------------------------------------------------------------------------------
def _raw_checks(path: Path, raw: bytes) -> str:
    """Text-level problems that a CSV parser would misread silently."""
    if not raw.strip():
        raise DataError(path, 1, None, "the file is empty", "a header line and data rows")
    if raw.startswith(b"\xef\xbb\xbf"):
        raise DataError(path, 1, 1, "a UTF-8 byte-order mark (BOM) starts the file",
                        "plain UTF-8 without a BOM (save as 'CSV UTF-8' without BOM)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise DataError(path, line, None, f"byte {raw[exc.start]:#x} is not UTF-8", "UTF-8 text") from None
    header = text.splitlines()[0]
    for delim, name in ((";", "semicolon"), ("\t", "tab")):
        if delim in header and "," not in header:
            extra = (" (and the data use a decimal comma)"
                     if any("," in ln for ln in text.splitlines()[1:3]) else "")
            raise DataError(path, 1, None, f"the columns are separated by a {name}{extra}",
                            "comma-separated columns and a decimal point (1.5, not 1,5)")
    return text


def _frictionless_check(path: Path, text: str, schema: dict):
    """Types and cell counts by the Frictionless Table Schema, errors re-worded."""
    import frictionless

    resource = frictionless.Resource(data=text.encode("utf-8"), format="csv",
                                     schema=frictionless.Schema.from_descriptor(schema),
                                     detector=frictionless.Detector(schema_sync=False),
                                     dialect=frictionless.Dialect.from_descriptor(
                                         {"header": True}))
    report = frictionless.validate(resource, limit_errors=1)
    if report.valid:
        return
    e = report.tasks[0].errors[0]
    line, field = getattr(e, "row_number", None) or 1, getattr(e, "field_name", None)
    cell = getattr(e, "cell", None)
    code = e.type
    if code == "type-error":
        decimal = isinstance(cell, str) and cell.count(",") == 1 and \
            cell.replace(",", "").replace("-", "").isdigit()
        raise DataError(path, line, repr(field), f"cell {cell!r} is not a number" +
                        (" (a decimal comma)" if decimal else ""),
                        "a number with a decimal point, e.g. 1.5")
    if code == "missing-cell" or (code == "constraint-error" and cell is None):
        raise DataError(path, line, repr(field), "the row has fewer cells than the header",
                        f"{len(schema['fields'])} cells per row")
    if code == "constraint-error":
        fdef = next(f for f in schema["fields"] if f["name"] == field)
        allowed = fdef.get("constraints", {}).get("enum")
        raise DataError(path, line, repr(field), f"cell {cell!r} is not allowed" if cell else
                        "the cell is empty", f"one of {allowed}" if allowed else "a value")
    if code == "extra-cell":
        raise DataError(path, line, None, "the row has more cells than the header",
                        f"{len(schema['fields'])} cells per row (is a decimal comma splitting a number?)")
    raise DataError(path, line, repr(field) if field else None, e.message, "a valid CSV row")


def read_table(path: Path, meta: dict) -> pd.DataFrame:
    """The CSV as a DataFrame in canonical names and SI units, plus `line`; DataError if not."""
    path = Path(path)
    kind = meta["kind"]
    text = _raw_checks(path, path.read_bytes())
    rows = list(csv.reader(io.StringIO(text)))
    header = rows[0]
    for i, row in enumerate(rows[1:], start=2):
        if row and len(row) != len(header):
            more = len(row) > len(header)
            raise DataError(path, i, None if more else repr(header[len(row)]),
                            f"the row has {'more' if more else 'fewer'} cells than the header",
                            f"{len(header)} cells per row" +
                            (" (is a decimal comma splitting a number?)" if more else ""))
    cols = meta["columns"]
    side = f"{path.with_suffix('.yaml').name}"
    seen = set()
    for j, name in enumerate(header, start=1):
        if name in seen:
            raise DataError(path, 1, j, f"column {name!r} appears twice", "unique column names")
        seen.add(name)
    for canon, name in cols.items():
        if name not in header:
            raise DataError(path, 1, None, f"no column {name!r} (mapped to {canon} by {side})",
                            f"the header to contain {sorted(cols.values())}")
    for j, name in enumerate(header, start=1):
        if name not in cols.values():
            raise DataError(path, 1, j, f"extra column {name!r}, not mapped by {side}",
                            f"only the mapped columns {sorted(cols.values())}")
    fields = {f["name"]: f for f in table_schema(kind)["fields"]}
    inverse = {v: c for c, v in cols.items()}
    user_schema = {"fields": [{k: v for k, v in fields[inverse[h]].items()
                               if k in ("type", "constraints")} | {"name": h} for h in header]}
    _frictionless_check(path, text, user_schema)
    table = pd.read_csv(io.StringIO(text), dtype={h: str for h in header
                                                  if fields[inverse[h]]["type"] == "string"})
    table = table.rename(columns=inverse)
    table["line"] = np.arange(2, len(table) + 2)
    if len(table) == 0:
        raise DataError(path, 2, None, "no data rows after the header", "data rows")
    for canon, f in fields.items():
        if canon not in table or f["type"] != "number":
            continue
        v = table[canon].to_numpy(dtype=float)
        bad = ~np.isfinite(v)
        if bad.any():
            i = int(np.argmax(bad))
            raise DataError(path, int(table["line"].iat[i]), repr(cols[canon]),
                            f"cell {v[i]!r} is not finite", "a finite number")
        table[canon] = v * units.factor(f["quantity"], meta["units"][f["quantity"]])
    _physics(path, table, meta, cols)
    return table


def _physics(path, table, meta, cols):
    """Checks that need the meaning of the columns (SI units)."""
    kind = meta["kind"]

    def at(mask, canon, problem, expected):
        if np.any(mask):
            i = int(np.argmax(mask))
            raise DataError(path, int(table["line"].iat[i]), repr(cols[canon]),
                            problem(table[canon].iat[i]), expected)

    for canon in ("angle", "amplitude"):
        if canon in table:
            unit = meta["units"]["angle"]
            lim = MAX_ANGLE / units.factor("angle", unit)
            at(np.abs(table[canon]) > MAX_ANGLE, canon,
               lambda v: f"angle {v / units.factor('angle', unit):.6g} {unit} is implausible",
               f"|angle| <= {lim:.6g} {unit} (one full turn)")
    for canon in ("moment_uncertainty", "angle_uncertainty", "amplitude_uncertainty"):
        if canon in table:
            at(table[canon].to_numpy() <= 0, canon, lambda v: f"uncertainty {v!r} is not positive",
               "a standard uncertainty > 0")
    n_min = MIN_ROWS[kind]
    if kind == "free_release":
        t = table["time"].to_numpy()
        dt = np.diff(t)
        at(np.r_[False, dt == 0], "time", lambda v: "the time repeats the previous row's",
           "strictly increasing times")
        at(np.r_[False, dt < 0], "time", lambda v: "the time decreases",
           "strictly increasing times")
    if kind == "forced_sweep":
        at(table["frequency"].to_numpy() <= 0, "frequency",
           lambda v: f"frequency {v!r} rad/s is not positive", "a frequency > 0")
        at(table["amplitude"].to_numpy() < 0, "amplitude",
           lambda v: f"amplitude {v!r} rad is negative", "an amplitude >= 0 (half peak-to-peak)")
        declared = list(meta["directions"])
        at(~table["direction"].isin(declared).to_numpy(), "direction",
           lambda v: f"direction {v!r} is not declared by the sidecar", f"one of {declared}")
        for direction in declared:
            rows = table[table["direction"] == direction]
            if len(rows) < n_min:
                raise DataError(path, int(table["line"].iat[-1]) + 1, repr(cols["direction"]),
                                f"direction {direction!r} is declared but has {len(rows)} rows",
                                f">= {n_min} rows of each declared direction {declared}")
            at(table.duplicated(["direction", "frequency"]).to_numpy(), "frequency",
               lambda v: f"frequency {v:.10g} rad/s repeats in one sweep direction",
               "one steady amplitude per frequency and direction")
        return
    if len(table) < n_min:
        raise DataError(path, int(table["line"].iat[-1]) + 1, None,
                        f"only {len(table)} data rows", f">= {n_min} rows for a {kind} file")


def read(csv_path: Path) -> Dataset:
    """One validated measurement: the CSV and its sidecar (same stem, .yaml)."""
    csv_path = Path(csv_path)
    sidecar = _sidecar_of(csv_path)
    meta = read_sidecar(sidecar)
    return Dataset(meta["kind"], csv_path, sidecar, meta, read_table(csv_path, meta))


def _sidecar_of(csv_path: Path) -> Path:
    sidecar = csv_path.with_suffix(".yaml")
    if not sidecar.exists():
        raise DataError(csv_path, 1, None, f"no sidecar {sidecar.name}",
                        "a YAML sidecar with the same stem (see data/experimental/README.md)")
    return sidecar


def _csvs(folder: Path) -> list[Path]:
    """The folder's CSV files, each sidecar checked to have one."""
    if not folder.is_dir():
        raise DataError(folder, 1, None, "not a folder", "a folder of CSV files with YAML sidecars")
    for side in sorted(folder.glob("*.yaml")):
        if not side.with_suffix(".csv").exists():
            raise DataError(side, 1, None, f"no CSV {side.with_suffix('.csv').name} for this sidecar",
                            "each sidecar beside the CSV with the same stem")
    return sorted(folder.glob("*.csv"))


def validate_folder(folder) -> list[Dataset]:
    """Every measurement in a folder (sorted by name), validated; DataError on the first bad
    file.  The folder needs at least one file of each kind and one geometry for all."""
    folder = Path(folder)
    data = [read(c) for c in _csvs(folder)]
    _folder_checks(folder, data)
    return data


def _validator_hash() -> str:
    """SHA-256 of the validator's own sources (this module, the units, the schemas)."""
    h = hashlib.sha256()
    for f in [Path(__file__), Path(units.__file__), *sorted(SCHEMAS.iterdir())]:
        h.update(f.name.encode() + b"\0" + f.read_bytes())
    return h.hexdigest()


def content_key(csv_path: Path) -> str:
    """The stamp of a measurement: SHA-256 of its CSV, its sidecar and the validator."""
    h = hashlib.sha256(_validator_hash().encode())
    for f in (csv_path, csv_path.with_suffix(".yaml")):
        with open(f, "rb") as stream:
            for block in iter(lambda: stream.read(1 << 20), b""):
                h.update(block)
        h.update(b"\0")
    return h.hexdigest()


def bench_files(folder, stamps) -> list[Path]:
    """The CSV and sidecar of every measurement of a folder, validated as `validate_folder`
    does, but a table whose bytes were validated before (a file named by its `content_key` in
    the folder `stamps`) is not read again; its sidecar is (the folder checks need it, and it
    is small). A new or changed table is validated and stamped."""
    folder, stamps = Path(folder), Path(stamps)
    data = []
    for c in _csvs(folder):
        sidecar = _sidecar_of(c)
        meta, stamp = read_sidecar(sidecar), stamps / content_key(c)
        if not stamp.exists():
            read_table(c, meta)
            stamps.mkdir(parents=True, exist_ok=True)
            stamp.touch()
        data.append(Dataset(meta["kind"], c, sidecar, meta, None))
    _folder_checks(folder, data)
    return [f for d in data for f in (d.csv, d.sidecar)]


def _folder_checks(folder: Path, data: list[Dataset]) -> None:
    """At least one file of each kind, and one geometry for all."""
    for kind in KINDS:
        if not any(d.kind == kind for d in data):
            raise DataError(folder, 1, None, f"no {kind} file",
                            f"at least one file of each kind {list(KINDS)}")
    first = data[0]
    for d in data[1:]:
        for key, value in first.meta["geometry"].items():
            if not math.isclose(d.meta["geometry"].get(key, math.nan), value, rel_tol=1e-9):
                line, _ = _key_line(d.meta["_root"], ["geometry", key])
                raise DataError(d.sidecar, line, f"key geometry.{key}",
                                f"{key} = {d.meta['geometry'].get(key)!r} differs from "
                                f"{value!r} in {first.sidecar.name}", "one mechanism per folder")
