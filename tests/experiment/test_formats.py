"""Bench files: a valid folder loads; each of >= 40 malformed variants is refused with the file,
the line and the column (or sidecar key) named and what was expected, and nothing is written.
The oracle of every case is the mutation itself: we know which line and column we broke."""
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from dipteran.experiment import formats, units

REPO = Path(__file__).resolve().parents[2]
GEOMETRY = {"a": 0.1, "b": 0.15, "l": 0.1, "d": 0.1, "m": 0.015, "k": 40.0, "g": 9.81}


def _static_csv():
    rows = ["theta_deg,M_Nmm,uM,uth,dir"]
    for i, a in enumerate(range(-150, 181, 30)):
        rows.append(f"{a},{100 * math.sin(math.radians(a)):.3f},5.0,0.3,{'up' if i % 2 else 'down'}")
    return "\n".join(rows) + "\n"


def _release_csv():
    t = np.arange(80) * 4.1667
    i = np.arange(80)
    th = 60 * np.cos(np.maximum(i - 20, 0) / 5.0)          # held for 20 frames, then released
    return "t_ms,theta_deg\n" + "".join(f"{a:.4f},{b:.3f}\n" for a, b in zip(t, th))


def _sweep_csv():
    rows = ["f_Hz,amp_deg,sweep"]
    rows += [f"{f},{2 + f:.2f},up" for f in (5.0, 6.0, 7.0, 8.0)]
    rows += [f"{f},{3 + f:.2f},down" for f in (8.0, 7.0, 6.0, 5.0)]
    return "\n".join(rows) + "\n"


SIDECARS = {
    "static": {"kind": "static_moment", "synthetic": True, "title": "static test",
               "units": {"angle": "deg", "moment": "N*mm"},
               "columns": {"angle": "theta_deg", "moment": "M_Nmm", "moment_uncertainty": "uM",
                           "angle_uncertainty": "uth", "direction": "dir"},
               "instrument": {"name": "dynamometer", "resolution": {"moment": 1.0}},
               "geometry": GEOMETRY},
    "release": {"kind": "free_release", "synthetic": True, "title": "release test",
                "units": {"time": "ms", "angle": "deg"},
                "columns": {"time": "t_ms", "angle": "theta_deg"},
                "instrument": {"name": "camera", "resolution": {"angle": 0.1}},
                "geometry": GEOMETRY},
    "sweep": {"kind": "forced_sweep", "synthetic": True, "title": "sweep test",
              "units": {"frequency": "Hz", "angle": "deg", "moment": "N*mm"},
              "columns": {"frequency": "f_Hz", "amplitude": "amp_deg", "direction": "sweep"},
              "instrument": {"name": "camera", "resolution": {"angle": 0.1}},
              "geometry": GEOMETRY, "forcing": {"moment_amplitude": 15.0},
              "directions": ["up", "down"]},
}
CSVS = {"static": _static_csv, "release": _release_csv, "sweep": _sweep_csv}


@pytest.fixture
def folder(tmp_path):
    for stem, make in CSVS.items():
        (tmp_path / f"{stem}.csv").write_text(make())
        (tmp_path / f"{stem}.yaml").write_text(yaml.safe_dump(SIDECARS[stem], sort_keys=False))
    return tmp_path


def _lines(path):
    return path.read_text().splitlines(keepends=True)


def set_cell(stem, line, col, value):
    def mutate(folder):
        p = folder / f"{stem}.csv"
        lines = _lines(p)
        cells = lines[line - 1].rstrip("\n").split(",")
        cells[col] = value
        lines[line - 1] = ",".join(cells) + "\n"
        p.write_text("".join(lines))
    return mutate


def edit_text(stem, suffix, fn):
    def mutate(folder):
        p = folder / f"{stem}.{suffix}"
        p.write_bytes(fn(p.read_bytes()))
    return mutate


def edit_sidecar(stem, fn):
    def mutate(folder):
        p = folder / f"{stem}.yaml"
        meta = yaml.safe_load(p.read_text())
        fn(meta)
        p.write_text(yaml.safe_dump(meta, sort_keys=False))
    return mutate


def _del(path):
    def fn(meta):
        node = meta
        for k in path[:-1]:
            node = node[k]
        del node[path[-1]]
    return fn


def _set(path, value):
    def fn(meta):
        node = meta
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
    return fn


def drop_rows(stem, keep):
    def mutate(folder):
        p = folder / f"{stem}.csv"
        lines = _lines(p)
        p.write_text("".join(lines[:keep]))
    return mutate


def swap_rows(stem, i, j):
    def mutate(folder):
        p = folder / f"{stem}.csv"
        lines = _lines(p)
        lines[i - 1], lines[j - 1] = lines[j - 1], lines[i - 1]
        p.write_text("".join(lines))
    return mutate


def remove(name):
    return lambda folder: (folder / name).unlink()


def _duffing_release_beside(folder):
    """A second release of another model class (a duffing bench's displacement record)."""
    shutil.copy(folder / "release.csv", folder / "r2.csv")
    meta = {**SIDECARS["release"], "model": "duffing", "columns": {"time": "t_ms"},
            "units": {"time": "ms"},
            "channels": {"theta_deg": {"role": "response", "quantity": "displacement",
                                       "unit": "mm"}}}
    del meta["geometry"]
    (folder / "r2.yaml").write_text(yaml.safe_dump(meta, sort_keys=False))


def add_column(stem):
    def mutate(folder):
        p = folder / f"{stem}.csv"
        lines = _lines(p)
        p.write_text("".join([lines[0].rstrip("\n") + ",temp\n"] +
                             [ln.rstrip("\n") + ",20\n" for ln in lines[1:]]))
    return mutate


def drop_column(stem, col):
    def mutate(folder):
        p = folder / f"{stem}.csv"
        out = []
        for ln in _lines(p):
            cells = ln.rstrip("\n").split(",")
            del cells[col]
            out.append(",".join(cells) + "\n")
        p.write_text("".join(out))
    return mutate


def keep_direction(stem, direction):
    def mutate(folder):
        p = folder / f"{stem}.csv"
        lines = _lines(p)
        p.write_text("".join([lines[0]] + [ln for ln in lines[1:] if ln.rstrip().endswith(direction)]))
    return mutate


#: id -> (mutation, file named, line, column text or None, words the message must contain)
CASES = {
    "empty file": (edit_text("static", "csv", lambda b: b""), "static.csv", 1, None, "empty"),
    "header only": (drop_rows("static", 1), "static.csv", 2, None, "no data rows"),
    "byte-order mark": (edit_text("static", "csv", lambda b: b"\xef\xbb\xbf" + b),
                        "static.csv", 1, "1", "BOM"),
    "semicolon delimiter": (edit_text("static", "csv", lambda b: b.replace(b",", b";")),
                            "static.csv", 1, None, "semicolon"),
    "tab delimiter": (edit_text("release", "csv", lambda b: b.replace(b",", b"\t")),
                      "release.csv", 1, None, "tab"),
    "decimal comma with semicolons": (
        edit_text("release", "csv", lambda b: b.replace(b",", b";").replace(b".", b",")),
        "release.csv", 1, None, "decimal comma"),
    "decimal comma quoted": (set_cell("static", 3, 1, '"12,5"'), "static.csv", 3, "M_Nmm",
                             "decimal comma"),
    "decimal comma splits a row": (set_cell("release", 5, 1, "12,5"), "release.csv", 5, None,
                                   "more cells"),
    "missing angle column": (drop_column("static", 0), "static.csv", 1, None, "theta_deg"),
    "missing moment column": (drop_column("static", 1), "static.csv", 1, None, "M_Nmm"),
    "missing uncertainty column": (drop_column("static", 2), "static.csv", 1, None, "uM"),
    "missing time column": (drop_column("release", 0), "release.csv", 1, None, "t_ms"),
    "missing direction column": (drop_column("sweep", 2), "sweep.csv", 1, None, "sweep"),
    "extra column": (add_column("static"), "static.csv", 1, "6", "extra column 'temp'"),
    "duplicated column": (edit_text("release", "csv",
                                    lambda b: b.replace(b"t_ms,theta_deg", b"t_ms,t_ms", 1)),
                          "release.csv", 1, "2", "twice"),
    "non-numeric moment": (set_cell("static", 4, 1, "abc"), "static.csv", 4, "M_Nmm", "not a number"),
    "non-numeric time": (set_cell("release", 7, 0, "12:00"), "release.csv", 7, "t_ms", "not a number"),
    "empty cell": (set_cell("static", 5, 1, ""), "static.csv", 5, "M_Nmm", "empty"),
    "NaN angle": (set_cell("static", 6, 0, "nan"), "static.csv", 6, "theta_deg", "not finite"),
    "inf moment": (set_cell("static", 2, 1, "inf"), "static.csv", 2, "M_Nmm", "not finite"),
    "-inf angle in release": (set_cell("release", 9, 1, "-inf"), "release.csv", 9, "theta_deg",
                              "not finite"),
    "row too short": (edit_text("static", "csv",
                                lambda b: b.replace(b",5.0,0.3,up\n", b",5.0,0.3\n", 1)),
                      "static.csv", 3, "dir", "fewer cells"),
    "time decreases": (swap_rows("release", 10, 11), "release.csv", 11, "t_ms", "decreases"),
    "time repeats": (set_cell("release", 12, 0, "37.5003"), "release.csv", 12, "t_ms", "repeats"),
    "negative uncertainty": (set_cell("static", 4, 2, "-1"), "static.csv", 4, "uM", "not positive"),
    "zero angle uncertainty": (set_cell("static", 7, 3, "0"), "static.csv", 7, "uth", "not positive"),
    "static angle beyond a turn": (set_cell("static", 8, 0, "400"), "static.csv", 8, "theta_deg",
                                   "implausible"),
    "release angle beyond a turn": (set_cell("release", 20, 1, "-720.5"), "release.csv", 20,
                                    "theta_deg", "implausible"),
    "sweep amplitude beyond a turn": (set_cell("sweep", 3, 1, "1000"), "sweep.csv", 3, "amp_deg",
                                      "implausible"),
    "negative frequency": (set_cell("sweep", 2, 0, "-5"), "sweep.csv", 2, "f_Hz", "not positive"),
    "negative amplitude": (set_cell("sweep", 4, 1, "-2"), "sweep.csv", 4, "amp_deg", "negative"),
    "unknown sweep direction": (set_cell("sweep", 5, 2, "sideways"), "sweep.csv", 5, "sweep",
                                "not allowed"),
    "one direction only where both declared": (keep_direction("sweep", "up"), "sweep.csv", 6,
                                               "sweep", "'down' is declared"),
    "undeclared direction": (edit_sidecar("sweep", _set(["directions"], ["up"])), "sweep.csv", 6,
                             "sweep", "not declared"),
    "duplicated frequency": (set_cell("sweep", 3, 0, "5.0"), "sweep.csv", 3, "f_Hz", "repeats"),
    "invalid static direction": (set_cell("static", 2, 4, "left"), "static.csv", 2, "dir",
                                 "not allowed"),
    "too few release samples": (drop_rows("release", 30), "release.csv", 31, None, ">= 50"),
    "too few static rows": (drop_rows("static", 6), "static.csv", 7, None, ">= 8"),
    "sidecar missing": (remove("static.yaml"), "static.csv", 1, None, "no sidecar"),
    "CSV missing for a sidecar": (remove("release.csv"), "release.yaml", 1, None, "no CSV"),
    "sidecar not YAML": (edit_text("static", "yaml", lambda b: b + b"\n  : - ]["), "static.yaml",
                         None, None, "not valid YAML"),
    "sidecar not a mapping": (edit_text("static", "yaml", lambda b: b"- 1\n- 2\n"), "static.yaml",
                              1, None, "not a mapping"),
    "units missing": (edit_sidecar("static", _del(["units"])), "static.yaml", 1, "key units",
                      "required"),
    "unit of angle missing": (edit_sidecar("static", _del(["units", "angle"])), "static.yaml", None,
                              "key units", "no unit for angle"),
    "unknown angle unit": (edit_sidecar("static", _set(["units", "angle"], "grad")), "static.yaml",
                           None, "key units.angle", "unknown unit 'grad'"),
    "unknown time unit": (edit_sidecar("release", _set(["units", "time"], "min")), "release.yaml",
                          None, "key units.time", "unknown unit 'min'"),
    "unknown moment unit": (edit_sidecar("static", _set(["units", "moment"], "kgf*cm")),
                            "static.yaml", None, "key units.moment", "unknown unit"),
    "unknown frequency unit": (edit_sidecar("sweep", _set(["units", "frequency"], "rpm")),
                               "sweep.yaml", None, "key units.frequency", "unknown unit 'rpm'"),
    "unknown quantity in units": (edit_sidecar("release", _set(["units", "force"], "N")),
                                  "release.yaml", None, "key units.force", "unknown quantity"),
    "unknown kind": (edit_sidecar("static", _set(["kind"], "dynamic")), "static.yaml", 1,
                     "key kind", "not allowed"),
    "synthetic missing": (edit_sidecar("static", _del(["synthetic"])), "static.yaml", 1,
                          "key synthetic", "required"),
    "synthetic not a boolean": (edit_sidecar("static", _set(["synthetic"], "yes")), "static.yaml",
                                None, "key synthetic", "not allowed"),
    "unknown sidecar key": (edit_sidecar("static", _set(["operator"], "me")), "static.yaml", None,
                            "key operator", "unknown key"),
    "mapping names an absent column": (edit_sidecar("static", _set(["columns", "moment"], "M")),
                                       "static.csv", 1, None, "no column 'M'"),
    "mapping of an unknown field": (edit_sidecar("static", _set(["columns", "torque"], "M_Nmm")),
                                    "static.yaml", None, "key columns.torque", "unknown field"),
    "required field not mapped": (edit_sidecar("release", _del(["columns", "time"])),
                                  "release.yaml", None, "key columns", "time"),
    "geometry without k": (edit_sidecar("static", _del(["geometry", "k"])), "static.yaml", None,
                           "key geometry.k", "required"),
    "negative free length": (edit_sidecar("static", _set(["geometry", "l"], -0.1)), "static.yaml",
                             None, "key geometry.l", "not allowed"),
    "geometry differs between files": (edit_sidecar("sweep", _set(["geometry", "k"], 41.0)),
                                       "sweep.yaml", None, "key geometry.k", "differs"),
    "forcing missing for a sweep": (edit_sidecar("sweep", _del(["forcing"])), "sweep.yaml", None,
                                    "key forcing", "required key missing"),
    "an empty folder": (lambda f: [p.unlink() for p in list(f.iterdir())], None, 1, None,
                        "no bench file"),
    "two model classes in one folder": (_duffing_release_beside, "release.yaml", None,
                                        "key model", "differs"),
    "a duffing release in angle": (edit_sidecar("release", _set(["model"], "duffing")),
                                   "release.yaml", None, "key model", "displacement"),
    "not UTF-8": (edit_text("static", "csv", lambda b: b.replace(b"dir", b"r\xe9p", 1)),
                  "static.csv", 1, None, "not UTF-8"),
}


def test_there_are_at_least_40_malformed_cases():
    assert len(CASES) >= 40


def test_valid_folder_loads_in_si_units(folder):
    data = {d.name: d for d in formats.validate_folder(folder)}
    st = data["static"].si
    # oracle: the unit factors by hand (deg -> rad, N mm -> N m, ms -> s, Hz -> rad/s)
    assert st["angle"].iloc[0] == pytest.approx(-150 * math.pi / 180)
    assert st["moment"].iloc[1] == pytest.approx(100 * math.sin(math.radians(-120)) * 1e-3, abs=1e-6)
    assert data["release"].si["time"].iloc[1] == pytest.approx(4.1667e-3)
    assert data["sweep"].si["frequency"].iloc[0] == pytest.approx(2 * math.pi * 5.0)
    assert list(st["line"][:2]) == [2, 3]


def test_dimensionless_conversion_matches_hand_scales(folder):
    d = {d.name: d for d in formats.validate_folder(folder)}
    x = d["static"].dimensionless()
    # oracle: 2 k l^2 = 2 * 40 * 0.01 = 0.8 N m; omega_n = sqrt(40 / 0.015)
    assert x["moment"].iloc[1] == pytest.approx(d["static"].si["moment"].iloc[1] / 0.8)
    T = d["release"].dimensionless()["time"]
    assert T.iloc[1] == pytest.approx(4.1667e-3 * math.sqrt(40 / 0.015))
    assert units.from_dimensionless("time", T.iloc[1], GEOMETRY) == pytest.approx(4.1667e-3)


def _snapshot(folder):
    return {p.name: (p.stat().st_mtime_ns, p.read_bytes()) for p in sorted(folder.iterdir())}


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_malformed_file_is_refused_naming_file_line_column(case, folder):
    mutate, name, line, column, words = CASES[case]
    mutate(folder)
    before = _snapshot(folder)
    with pytest.raises(formats.DataError) as info:
        formats.validate_folder(folder)
    err = info.value
    msg = str(err)
    assert Path(err.file).name == (name or folder.name), msg
    if line is not None:
        assert err.line == line, msg
    assert isinstance(err.line, int) and f"line {err.line}" in msg
    if column is not None:
        assert column in str(err.column), msg
    assert words in msg, msg
    assert "expected" in msg
    assert _snapshot(folder) == before           # validation wrote nothing


def test_shipped_data_set_is_valid_and_synthetic():
    data = formats.validate_folder(REPO / "data" / "experimental")
    assert {d.kind for d in data} >= {"static_moment", "free_release", "forced_sweep"}
    assert all(d.synthetic for d in data)
    total = sum(p.stat().st_size for p in (REPO / "data" / "experimental").iterdir())
    assert total < 400_000


def test_users_copy_with_renamed_columns_and_other_units_converts_equally(tmp_path):
    """The README's example: the shipped static file with renamed columns, angles in rad and
    moments in N m, gives the same dimensionless table (oracle: the shipped file)."""
    src = REPO / "data" / "experimental"
    dst = tmp_path / "mine"
    shutil.copytree(src, dst)
    meta = yaml.safe_load((dst / "static_moment.yaml").read_text())
    import pandas as pd
    t = pd.read_csv(dst / "static_moment.csv")
    t2 = pd.DataFrame({"Winkel": np.radians(t["angle_deg"]), "Moment": t["moment_Nmm"] / 1e3,
                       "dM": t["u_moment_Nmm"] / 1e3, "dW": np.radians(t["u_angle_deg"]),
                       "Richtung": t["approach"]})
    t2.to_csv(dst / "static_moment.csv", index=False, float_format="%.12g")
    meta["units"] = {"angle": "rad", "moment": "N*m"}
    meta["columns"] = {"angle": "Winkel", "moment": "Moment", "moment_uncertainty": "dM",
                       "angle_uncertainty": "dW", "direction": "Richtung"}
    (dst / "static_moment.yaml").write_text(yaml.safe_dump(meta))
    a = [d for d in formats.validate_folder(src) if d.kind == "static_moment"][0].dimensionless()
    b = [d for d in formats.validate_folder(dst) if d.kind == "static_moment"][0].dimensionless()
    for col in ("angle", "moment", "moment_uncertainty", "angle_uncertainty"):
        np.testing.assert_allclose(b[col], a[col], rtol=1e-9)
    assert list(b["direction"]) == list(a["direction"])
