"""What a results tree was built from, in a form that is the same for every clone of the same
code: a SHA-256 over the source files (everything the pipeline reads: code, config, data,
captions, notebooks, the lock file; results/ and caches excluded), the hash of the merged
config, and the pinned package versions.

Why not the git commit: results/ is committed after it is built, so the commit that holds a
report is never the commit it was built from; a tree hash names the code exactly and a
scratch copy without .git computes the same one. `python -m dipteran.pipeline.provenance`
prints the hash of the working tree, to compare with a report's.
"""
from __future__ import annotations

import hashlib
import json
import re
import sys
from pathlib import Path

#: what the pipeline reads; everything else (results/, .snakemake/, caches) is output or state
SOURCES = ("Snakefile", "Makefile", "pyproject.toml", "requirements.lock", "config", "workflow",
           "notebooks", "data", "profiles")
SKIP = re.compile(r"(__pycache__|\.pyc$|\.egg-info|\.ipynb_checkpoints|/\.|^\.)")


def source_files(root: Path) -> list[Path]:
    """The source files under root, sorted by their path relative to root."""
    root = Path(root)
    out = []
    for name in SOURCES:
        p = root / name
        candidates = [p] if p.is_file() else sorted(p.rglob("*")) if p.is_dir() else []
        out += [f for f in candidates if f.is_file() and not SKIP.search(str(f.relative_to(root)))]
    return sorted(out, key=lambda f: str(f.relative_to(root)))


def source_hash(root: Path) -> str:
    """SHA-256 over (relative path, content) of every source file."""
    h = hashlib.sha256()
    for f in source_files(root):
        h.update(str(f.relative_to(root)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def config_hash(config: dict) -> str:
    """SHA-256 of the merged config in canonical JSON (key order does not matter)."""
    return hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()


def pinned_versions(lock: Path, names=("numpy", "scipy", "mpmath", "sympy", "pandas",
                                       "matplotlib", "numba", "snakemake")) -> dict[str, str]:
    """name -> version of the packages `names`, as pinned in the lock file."""
    pins = dict(re.findall(r"^([A-Za-z0-9_.-]+)==(\S+)", Path(lock).read_text(), flags=re.M))
    return {n: pins[n] for n in names if n in pins}



# -- the bench data a result came from -------------------------------------------------------

#: the column (of a CSV) or key (of a JSON file) that names the bench data an output came from
DATA_HASH_COLUMN = "data_hash"
#: in a figure's tidy table (panel, series, x, y, z): the series that carries it
DATA_HASH_SERIES = f"provenance:{DATA_HASH_COLUMN}="
#: ... and the series that says a figure could not be drawn from the folder's data (and why)
NOT_DRAWN_SERIES = "status:not drawn: "
#: the figures drawn from the bench folder
BENCH_FIGURES = ("fig22", "fig23", "fig24", "ext_bench_records")
TIDY_COLUMNS = ["panel", "series", "x", "y", "z"]
#: what a bench folder's data are (its README and the like are not)
DATA_SUFFIXES = (".csv", ".yaml", ".yml")


def data_hash(files) -> str:
    """The bench data's name: SHA-256 over (file name, bytes) of the CSV and YAML files among
    `files` (a bench folder's files, in any order), sorted by name; its first 16 hex digits."""
    h = hashlib.sha256()
    for name, data in sorted((Path(f).name, Path(f).read_bytes()) for f in files
                             if Path(f).suffix.lower() in DATA_SUFFIXES):
        h.update(name.encode() + b"\0" + str(len(data)).encode() + b"\0" + data)
    return h.hexdigest()[:16]


def read_data_hash(path) -> str | None:
    """The data hash an output records, or None: a CSV's `data_hash` column (one value for
    all rows), the `provenance:data_hash=H` series of a figure's tidy table, a JSON file's
    top-level key `data_hash`. ValueError when a file records several."""
    import csv
    path = Path(path)
    if path.suffix == ".json":
        value = json.loads(path.read_text()).get(DATA_HASH_COLUMN)
        return None if value is None else str(value)
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        columns = reader.fieldnames or []
        if DATA_HASH_COLUMN in columns:
            values = {row[DATA_HASH_COLUMN] or "" for row in reader}
        elif columns == TIDY_COLUMNS:
            values = {row["series"][len(DATA_HASH_SERIES):] for row in reader
                      if (row["series"] or "").startswith(DATA_HASH_SERIES)}
        else:
            return None
    if len(values) > 1:
        shown = ", ".join(sorted(v or "(empty)" for v in values))
        raise ValueError(f"{path}: its rows come from several bench data sets ({shown})")
    value = values.pop() if values else ""
    return value or None


def check_one_data(tables: dict[str, str | None]) -> str:
    """The one data hash of the outputs `tables` ({path: the hash read from it, or None if it
    records none}); ValueError naming every path and its hash when they differ or one that
    should record a hash records none."""
    hashes = {h for h in tables.values()}
    if len(hashes) == 1 and None not in hashes:
        return hashes.pop()
    if not tables:
        raise ValueError("check_one_data: no outputs to check")
    parts, seen = [], False
    for path, h in tables.items():
        if h is None:
            parts.append(f"{path} records none")
        else:
            parts.append(f"{path} {'from' if seen else 'came from'} {h}")
            seen = True
    raise ValueError("the report refuses to put together outputs of different bench data: "
                     + ", ".join(parts) + "; rebuild them with the same experimental_dir")


def bench_outputs(results) -> dict[str, str | None] | None:
    """{path: data hash} of the bench outputs under `results` that the report puts together
    (experiment/*.csv and meta.json, tables/experiment_residuals.csv, the tables of the bench
    figures fig22-fig24), those that exist; None while meta.json records no data hash (results
    built before the bench pipeline wrote them)."""
    results = Path(results)
    meta = results / "experiment" / "meta.json"
    if not meta.exists() or read_data_hash(meta) is None:
        return None
    files = [*sorted((results / "experiment").glob("*.csv")), meta,
             results / "tables" / "experiment_residuals.csv",
             *(results / "data" / f"{n}.csv" for n in BENCH_FIGURES)]
    # a table with a header and no rows (a kind the folder lacks) holds nothing to put together
    return {str(f): read_data_hash(f) for f in files
            if f.exists() and (f.suffix == ".json" or len(f.read_text().splitlines()) > 1)}


if __name__ == "__main__":
    print(source_hash(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")))
