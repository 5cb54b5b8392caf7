"""Bench files: one CSV per measurement with a YAML sidecar (same stem), validated on load.

The CSV layout of each kind is a Frictionless Table Schema (schemas/KIND.json, canonical field
names; the sidecar's `columns:` maps them to the file's own names); a raw record (forced_record,
or a free_release in a sensor channel) declares its other columns under `channels:`, each
with its quantity and unit (units.channel_si turns them into SI).  The sidecar is checked
against schemas/sidecar.schema.yaml (JSON Schema), its units against `units.UNITS`.  Tables
are checked in three stages: the raw text (empty, BOM, delimiter, decimal comma), the
Frictionless validation of the table schema (types, missing and extra cells), then the
physics (finite, increasing time, plausible angles, sweep directions, duplicates; a release
that starts held; a forced record's sampling against its drive, and its drive against the
excitation channel: the frequency and its unit, the level and peak-to-peak).  Every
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

from dipteran.experiment import processing, recordings, units
from dipteran.pipeline import safeyaml

SCHEMAS = Path(__file__).with_name("schemas")
KINDS = ("static_moment", "free_release", "forced_sweep", "forced_record")
#: |theta| beyond one full turn is no plausible reading of this mechanism
MAX_ANGLE = 2 * math.pi
#: fewest rows a file of each kind must have to be processed (static: more than its 7 fit
#: parameters; release: a few cycles at a camera rate; sweep: per declared direction)
MIN_ROWS = {"static_moment": 8, "free_release": 50, "forced_sweep": 3, "forced_record": 50}
#: a forced record: the times' rate may differ from the declared one by this much (clock
#: drift, jitter), and it must hold this many drive periods (a transient, a steady window)
SAMPLE_RATE_TOLERANCE, MIN_PERIODS = 0.05, 8
#: the fundamental at the declared frequency explains at least this share of the excitation
#: channel's variance (a pure drive: ~1; a drive at another frequency: ~0)
DRIVE_EXPLAINED = 0.5
#: the excitation's amplitude may differ from the declared level by this factor (a shaker's
#: amplitude control); a factor 2 is the peak-to-peak slip, 2 pi +- UNIT_SLIP the Hz/rad/s one
LEVEL_TOLERANCE, UNIT_SLIP = 0.25, 0.05
#: the processed tables of a folder (experiment.bench.process), named here so that the rules
#: know them without importing model code
PROCESSED = ("static", "releases", "release_info", "cycles", "sweeps", "discarded", "records",
             "strobe", "traces", "frf")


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


def fields_of(meta: dict) -> dict:
    """Canonical field name -> its definition: the kind's table schema, plus one number field
    per declared channel (named by its CSV column, `channel` its sidecar entry)."""
    fields = {f["name"]: f for f in table_schema(meta["kind"])["fields"]}
    return fields | {name: {"name": name, "type": "number", "constraints": {"required": True},
                            "channel": ch} for name, ch in meta.get("channels", {}).items()}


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
    meta.setdefault("model", "dipteran")
    fields = {f["name"]: f for f in table_schema(kind)["fields"]}
    for canon in meta["columns"]:
        if canon not in fields:
            fail(["columns", canon], f"unknown field {canon!r} for kind {kind}",
                 f"fields of {kind}: {sorted(fields)}")
    for canon, f in fields.items():
        if canon not in meta["columns"] and not f.get("optional"):
            fail(["columns"], f"no column mapped to the required field {canon!r}",
                 f"columns.{canon}: <the CSV's column name>")
    if kind == "free_release" and ("angle" in meta["columns"]) == ("channels" in meta):
        fail(["channels" if "channels" in meta else "columns"],
             "a free release needs exactly one of columns.angle and channels:",
             "columns: {time, angle} with units.angle, or columns: {time} and one response "
             "channel under channels:")
    quantities = {fields[c]["quantity"] for c in meta["columns"] if "quantity" in fields[c]}
    if kind == "forced_sweep":
        quantities.add("moment")
    if kind == "forced_record":
        quantities |= {"frequency",
                       "moment" if meta["forcing"]["type"] == "moment" else "acceleration"}
    for q in sorted(quantities):
        if q not in meta["units"]:
            fail(["units"], f"no unit for {q}", f"units.{q}: one of {sorted(units.UNITS[q])}")
        if meta["units"][q] not in units.UNITS[q]:
            fail(["units", q], f"unknown unit {meta['units'][q]!r} for {q}",
                 f"one of {sorted(units.UNITS[q])}")
    for q in meta["units"]:
        if q not in units.UNITS:
            fail(["units", q], f"unknown quantity {q!r}", f"one of {sorted(units.UNITS)}")
    if "channels" in meta:
        _channel_checks(meta, fail)
    if meta["model"] == "duffing" and kind in ("static_moment", "forced_sweep"):
        fail(["model"], f"a {kind} file needs the mechanism (model dipteran)",
             "model duffing with free_release or forced_record files")
    if meta["model"] == "duffing" and "angle" in meta["columns"]:
        fail(["model"], "model duffing has a displacement coordinate, the file an angle column",
             "a displacement (or voltage) channel under channels:, or model dipteran")
    if meta["model"] == "duffing" and meta.get("forcing", {}).get("type") == "moment":
        fail(["forcing", "type"], "model duffing is driven through its base",
             "forcing type base (level in units.acceleration)")
    if "geometry" in meta:
        meta["geometry"].setdefault("g", 9.81)
    meta["_root"] = root
    return meta


#: the motion quantities a free release may be recorded in (its processing finds turning
#: points of the position; a rate or an acceleration has none at the same instants)
POSITIONS = ("angle", "displacement")


def primary_channel(meta: dict) -> str:
    """The response channel a record is read from: the first position channel (angle,
    displacement, or a voltage of one), else the first response channel."""
    resp = [n for n, ch in meta["channels"].items() if ch["role"] == "response"]
    pos = [n for n in resp if units.channel_reading(meta["channels"][n])[0] in POSITIONS]
    return (pos or resp)[0]


def _channel_checks(meta, fail):
    """The channels of a raw record: known quantities and units, a sensitivity for a voltage,
    an arm for a linear sensor on the mechanism, one response at least, one excitation at
    most, and what each kind and model allows."""
    kind, model = meta["kind"], meta["model"]
    chans = meta["channels"]
    for name, ch in chans.items():
        q, unit = ch["quantity"], ch["unit"]
        if unit not in units.UNITS[q]:
            fail(["channels", name, "unit"], f"unknown unit {unit!r} for {q}",
                 f"one of {sorted(units.UNITS[q])}")
        if (q == "voltage") != ("sensitivity" in ch):
            fail(["channels", name], "a voltage channel needs a sensitivity, and only a voltage "
                 "channel has one", "sensitivity: {value: <volts per unit>, per: {quantity, unit}}")
        measured = ch["sensitivity"]["per"] if q == "voltage" else ch
        mq, munit = measured["quantity"], measured["unit"]
        if munit not in units.UNITS[mq]:
            fail(["channels", name, "sensitivity", "per", "unit"],
                 f"unknown unit {munit!r} for {mq}", f"one of {sorted(units.UNITS[mq])}")
        if mq == "moment" and ch["role"] != "excitation":
            fail(["channels", name, "role"], "a moment channel measures the drive",
                 "role excitation")
        if ch["role"] == "response":
            angular = units.angular(mq, munit)
            if model == "duffing" and angular:
                fail(["channels", name], f"model duffing has a displacement coordinate, the "
                     f"channel reads {mq} in {munit}", "linear units (m, m/s, g, ...)")
            if model == "dipteran" and not angular and "arm" not in ch:
                fail(["channels", name], f"a linear {mq} sensor on the mechanism needs its "
                     "radius", "arm: <m, the sensor's distance from the hinge O>")
            if kind == "free_release" and mq not in POSITIONS:
                fail(["channels", name, "quantity"], f"a free release recorded in {mq}",
                     f"a position channel ({', '.join(POSITIONS)}, or a voltage of one)")
    roles = [ch["role"] for ch in chans.values()]
    if roles.count("response") < 1:
        fail(["channels"], "no response channel", "at least one channel with role response")
    if kind == "free_release" and len(roles) > 1:
        fail(["channels"], f"{len(roles)} channels", "one response channel")
    if roles.count("excitation") > 1:
        fail(["channels"], f"{roles.count('excitation')} excitation channels",
             "at most one excitation channel")
    for name, ch in chans.items():
        if ch.get("frame") == "absolute" and model == "dipteran":
            fail(["channels", name, "frame"], "absolute motion on the mechanism (its channels "
                 "read the wings' motion about the hinge)", "frame relative (the default)")
        if ch.get("frame") == "absolute" and "excitation" not in roles:
            fail(["channels", name, "frame"], "absolute motion with no excitation channel to "
                 "subtract", "an excitation channel of the base's motion, or frame relative")
    if kind == "forced_record" and "sweep" in meta["forcing"] and "excitation" not in roles:
        fail(["channels"], "a swept-sine record with no excitation channel (its FRF needs one)",
             "a channel with role excitation")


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
    cols = {**meta["columns"], **{c: c for c in meta.get("channels", {})}}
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
    fields = fields_of(meta)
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
        table[canon] = (units.channel_si(v, f["channel"])[1] if "channel" in f else
                        v * units.factor(f["quantity"], meta["units"][f["quantity"]]))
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
    if kind in ("free_release", "forced_record"):
        t = table["time"].to_numpy()
        dt = np.diff(t)
        at(np.r_[False, dt == 0], "time", lambda v: "the time repeats the previous row's",
           "strictly increasing times")
        at(np.r_[False, dt < 0], "time", lambda v: "the time decreases",
           "strictly increasing times")
        for name, ch in meta.get("channels", {}).items():
            to_angle = _angle_factor(ch, meta["model"])
            if to_angle:
                at(np.abs(table[name].to_numpy() * to_angle) > MAX_ANGLE, name,
                   lambda v: f"a reading that means an angle of {v * to_angle:.3g} rad is "
                             "implausible", f"|angle| <= {MAX_ANGLE:.6g} rad (one full turn)")
    if len(table) < n_min:
        raise DataError(path, int(table["line"].iat[-1]) + 1, None,
                        f"only {len(table)} data rows", f">= {n_min} rows for a {kind} file")
    if kind == "free_release":
        _hold_check(path, table, meta, cols)
    if kind == "forced_record":
        _drive_checks(path, table, meta, cols)


def resolution_si(meta: dict, canon: str) -> float:
    """The instrument's resolution of a field in SI (0 if not declared): by channel name for
    a channel (in its unit), else by quantity (in the sidecar's unit of that quantity)."""
    res = meta["instrument"]["resolution"]
    if canon in meta.get("channels", {}):
        return float(units.channel_si(np.array([res.get(canon, 0.0)]),
                                      meta["channels"][canon])[1][0])
    quantity = fields_of(meta)[canon]["quantity"]
    return res.get(quantity, 0.0) * units.factor(quantity, meta["units"][quantity])


def _angle_factor(ch: dict, model: str) -> float | None:
    """The factor from a channel's SI reading to the angle of the mechanism, for a position
    channel of model dipteran (an angle, or an arc length at the sensor's arm); else None."""
    if model != "dipteran" or ch["role"] != "response" or \
            units.channel_reading(ch)[0] not in POSITIONS:
        return None
    return float(units.channel_coordinate(1.0, ch, model)[1])


def _hold_check(path, table, meta, cols):
    """A free release starts held at rest (the processing finds the release as the end of
    the hold): a record that moves from its first sample is refused here, by name."""
    name = "angle" if "angle" in table else next(iter(meta["channels"]))
    y = table[name].to_numpy()
    try:
        processing.hold(path.name, y, resolution_si(meta, name))
    except ValueError as err:
        raise DataError(path, 2, repr(cols[name]), str(err).split(": ", 1)[-1],
                        f">= {processing.HOLD_MIN} samples held at rest before the release "
                        "(a record driven throughout is a forced_record)") from None


def _drive_checks(path, table, meta, cols):
    """The sampling of a forced record against its drive, and the drive against the
    excitation channel: the frequency (Nyquist, samples per period, the unit) and the level
    (zero-to-peak, not peak-to-peak)."""
    forcing, side = meta["forcing"], path.with_suffix(".yaml")
    root = meta["_root"]
    fu = meta["units"]["frequency"]
    to_rad_s = units.factor("frequency", fu)
    drive = forcing.get("frequency") or max(forcing["sweep"].values())
    omega = drive * to_rad_s
    t = table["time"].to_numpy()
    rate = 1.0 / float(np.median(np.diff(t)))
    declared = meta["instrument"].get("sample_rate")
    key = "frequency" if "frequency" in forcing else "sweep"

    def refuse(key_path, problem, expected):
        line, _ = _key_line(root, key_path)
        raise DataError(side, line, f"key {'.'.join(key_path)}", problem, expected)

    if declared and abs(rate / declared - 1) > SAMPLE_RATE_TOLERANCE:
        refuse(["instrument", "sample_rate"], f"the times of {path.name} say {rate:.4g} "
               f"samples/s, the sidecar {declared:.4g}", "the rate the times were recorded at")
    per_period = 2 * np.pi * rate / omega
    if per_period <= 2:
        refuse(["forcing", key], f"the drive {drive:g} {fu} is at or above the Nyquist "
               f"frequency of {rate:.4g} samples/s ({rate / 2:.4g} Hz)",
               f"a drive below {rate / 2 * 2 * np.pi / to_rad_s:.4g} {fu}")
    if per_period < recordings.MIN_SAMPLES_PER_PERIOD:
        refuse(["forcing", key], f"{per_period:.3g} samples per drive period",
               f">= {recordings.MIN_SAMPLES_PER_PERIOD} samples per period (record faster)")
    if "frequency" not in forcing:
        return
    exc = [n for n, ch in meta["channels"].items() if ch["role"] == "excitation"]
    response = primary_channel(meta)
    source = exc[0] if exc else response
    y = table[source].to_numpy()
    fit = recordings.harmonics(t, y, omega, 1, name=path.name)
    seen = processing.fourier_frequency(t, y)
    slip = min(abs(seen / omega / (2 * np.pi) - 1), abs(seen / omega * 2 * np.pi - 1)) < UNIT_SLIP
    # the drive's frequency: the excitation must be at it; without one, only a slip of the
    # unit by 2 pi is told (a response may hold subharmonics or chaos)
    if (exc and fit.fraction_explained < DRIVE_EXPLAINED) or (not exc and slip):
        role = "excitation" if exc else "response"
        refuse(["units", "frequency"] if slip else ["forcing", "frequency"],
               f"the {role} {source!r} oscillates at {seen / to_rad_s:.4g} {fu}, "
               f"{seen / omega:.3g} x the declared drive {drive:g} {fu}" +
               (" (is the unit Hz, not rad/s, or the reverse?)" if slip else ""),
               "the drive frequency of this record, in units.frequency")
    periods = (t[-1] - t[0]) * omega / (2 * np.pi)
    if periods < MIN_PERIODS:
        refuse(["forcing", key], f"the record holds {periods:.3g} drive periods",
               f">= {MIN_PERIODS} periods (a transient and a steady window)")
    if exc:
        _level_check(meta, exc[0], fit, omega, refuse)
    try:                # a record that never settles is refused here, by name
        recordings.steady_start(path.name, t, table[response].to_numpy(), omega)
    except ValueError as err:
        raise DataError(path, 2, repr(response), str(err), "a record whose response settles "
                        "(record longer, or leave the file out)") from None


def _level_check(meta, name, fit, omega, refuse):
    """The declared drive level against the excitation channel's fundamental (`fit`)."""
    forcing, ch = meta["forcing"], meta["channels"][name]
    quantity = "moment" if forcing["type"] == "moment" else "acceleration"
    measured = units.channel_reading(ch)[0]
    if (forcing["type"] == "moment") != (measured == "moment") or measured == "angle":
        refuse(["channels", name, "quantity"], f"a {measured} channel cannot measure a "
               f"{forcing['type']} drive", "a moment channel (type moment) or a motion "
               "channel of the base (type base)")
    # the excitation's fundamental as the drive's quantity (a base motion read as a
    # displacement or a velocity: times omega^(2 - order))
    amp = abs(fit.z[0]) * (omega ** (2 - units.ORDER[measured]) if quantity == "acceleration"
                           else 1.0)
    unit = meta["units"][quantity]
    level = forcing["level"] * units.factor(quantity, unit)
    ratio = amp / level
    if abs(np.log(ratio)) > np.log(1 + LEVEL_TOLERANCE):
        hint = (" (is the level peak-to-peak? it is zero-to-peak)" if abs(ratio * 2 - 1) < 0.1
                else " (is the level half the amplitude?)" if abs(ratio / 2 - 1) < 0.1 else "")
        refuse(["forcing", "level"], f"the excitation {name!r} has an amplitude of "
               f"{amp / units.factor(quantity, unit):.4g} {unit}, {ratio:.3g} x the declared "
               f"level{hint}", f"the drive's zero-to-peak amplitude, within {LEVEL_TOLERANCE:.0%} "
               "of the excitation channel's")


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
    file.  Any kinds may be present (the fits use what the data determine); one model class
    and, for the mechanism, one geometry for all."""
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
    """At least one measurement (of any kinds), one model class for all, and, for the
    mechanism, one geometry for all."""
    if not data:
        raise DataError(folder, 1, None, "no bench file (CSV with a YAML sidecar)",
                        f"at least one measurement of a kind in {list(KINDS)}")
    first = data[0]
    for d in data[1:]:
        if d.meta["model"] != first.meta["model"]:
            line, _ = _key_line(d.meta["_root"], ["model"])
            raise DataError(d.sidecar, line, "key model", f"model {d.meta['model']} differs "
                            f"from {first.meta['model']} in {first.sidecar.name}",
                            "one model class per folder")
        for key, value in first.meta.get("geometry", {}).items():
            if not math.isclose(d.meta["geometry"].get(key, math.nan), value, rel_tol=1e-9):
                line, _ = _key_line(d.meta["_root"], ["geometry", key])
                raise DataError(d.sidecar, line, f"key geometry.{key}",
                                f"{key} = {d.meta['geometry'].get(key)!r} differs from "
                                f"{value!r} in {first.sidecar.name}", "one mechanism per folder")
