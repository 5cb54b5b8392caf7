"""The heavy sweeps as chunk jobs and a deterministic gather (rules/sweeps.smk).

A job is named after the figure that draws it; its config block figures.NAME holds what the
job computes and `chunk`, the number of items per chunk job.  An item is a grid point of the
Lyapunov map or the basins, a (gamma, beta) row of the region map, or a case of the forced
response.  Chunk i computes items [i * chunk, (i + 1) * chunk).  Every item's result depends
only on the block and its index, so the gather (in index order, one format) writes the same
bytes whatever the chunk size or the order in which chunks finished.

Two kinds of result: a table (one row per item, column `index`; chunk files are
lossless CSV, the gathered table is written with FLOAT_FORMAT) and records (one frozen
dataclass per item, e.g. a ForcedResponse, stored as canonical JSON by `pipeline.records`;
the gathered file is {"job": NAME, "items": [...]}, read back by `records.loads`).

To add a sweep: write its `compute(cfg, lo, hi)` in the library layer it belongs to, register
a Job below with the item count, and give the figure block `chunk` (and its schema fragment)
and `inputs: {<key>: <Job.gathered>}`; the figure reads the gathered file from there.
"""
from __future__ import annotations

import importlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from dipteran.chaos import chunks as chaos_chunks
from dipteran.pipeline import records
from dipteran.pipeline.io import atomic_write, write_text

FLOAT_FORMAT = "%.10g"


@dataclass(frozen=True)
class Job:
    """A chunked sweep: `folder` under results/, result `kind` ('table' or 'records'),
    `size(cfg)` items (cheap: the workflow calls it when it builds the DAG), `compute`
    ("module:function" of f(cfg, lo, hi) for items lo..hi-1, imported only in the chunk job),
    `minutes` per item at default fidelity on one core (measured, with a margin of 3; the
    `runtime` resource) and `mem_mb` per chunk job."""

    name: str
    folder: str
    kind: str
    size: Callable[[dict], int]
    compute: str
    minutes: float
    mem_mb: int = 600

    @property
    def ext(self) -> str:
        return "csv" if self.kind == "table" else "json"

    @property
    def gathered(self) -> str:
        """The gathered file, relative to the repository (the figure's `inputs:` entry)."""
        return f"results/{self.folder}/{self.name}.{self.ext}"

    def run(self, cfg: dict, lo: int, hi: int):
        module, _, function = self.compute.partition(":")
        return getattr(importlib.import_module(module), function)(cfg, lo, hi)


def _chaos(name: str, rows: str, minutes: float) -> Job:
    return Job(name, "chaos", "table", lambda cfg: chaos_chunks.size(name, cfg),
               f"dipteran.chaos.chunks:{rows}", minutes)


#: every chunked sweep.  Items: grid points of the Lyapunov map and starts of the basins
#: (chaos.chunks), (gamma, beta) rows of the region map (bifurcation.regions.grid_rows),
#: cases of the forced response (forced.routes.case_responses).  CPU minutes per item measured
#: on one core in the default rebuild (results/logs/*/JOB/chunk*.log): 3.5e-4 (map point),
#: 6e-6 (basin start), 4.5e-5 (region row of 241 alphas; 4e-5 for 1201), 0.06-0.09 (forced
#: case); declared with a margin of 3
JOBS = {j.name: j for j in (
    _chaos("ext_lyapunov_map", "lyapunov_rows", 1e-3),
    _chaos("ext_basins", "basin_rows", 2e-5),
    Job("ext_region_map", "bifurcation", "table",
        lambda cfg: len(cfg["gammas"]) * cfg["beta"]["n"],
        "dipteran.bifurcation.regions:grid_rows", 1.5e-4),
    Job("ext_forced_response", "forced", "records", lambda cfg: len(cfg["cases"]),
        "dipteran.forced.routes:case_responses", 0.3, mem_mb=800),
)}


def job(name: str) -> Job:
    if name not in JOBS:
        raise ValueError(f"job = {name!r}: must be one of {sorted(JOBS)}")
    return JOBS[name]


def count(name: str, cfg: dict) -> int:
    """Number of chunk jobs of cfg['chunk'] items."""
    return -(-job(name).size(cfg) // cfg["chunk"])


def bounds(name: str, cfg: dict, i: int) -> tuple[int, int]:
    """The items [lo, hi) of chunk i."""
    n = count(name, cfg)
    if not 0 <= i < n:
        raise ValueError(f"chunk = {i}: must be in 0..{n - 1} for job {name}")
    return i * cfg["chunk"], min((i + 1) * cfg["chunk"], job(name).size(cfg))


def runtime(name: str, cfg: dict) -> int:
    """Minutes to declare for one chunk job (publication grids cost ~20x the default)."""
    scale = 20 if cfg.get("fidelity", "default") == "publication" else 1
    return max(1, int(round(job(name).minutes * cfg["chunk"] * scale)) + 1)


def compute(name: str, cfg: dict, i: int):
    """The result of chunk i: a table with column `index`, or a list of records."""
    lo, hi = bounds(name, cfg, i)
    return job(name).run(cfg, lo, hi)


def write_chunk(name: str, cfg: dict, i: int, result, path):
    """Chunk i's result, lossless (the gather fixes the final format)."""
    if job(name).kind == "table":
        atomic_write(Path(path), lambda f: result.to_csv(f, index=False, float_format="%.17g"))
        return
    lo, _ = bounds(name, cfg, i)
    write_text(path, records.canonical({"lo": lo, "items": records.encode(list(result))}))


def gather(name: str, cfg: dict, paths, out):
    """The chunks in item order as one file `out` (deterministic bytes); returns the table or
    the list of records.  Refuses a set of chunks that does not hold each item exactly once."""
    expected = job(name).size(cfg)
    if job(name).kind == "table":
        import pandas as pd
        table = pd.concat([pd.read_csv(p) for p in paths], ignore_index=True)
        table = table.sort_values("index", kind="stable").reset_index(drop=True)
        _check(name, table["index"].tolist(), expected)
        atomic_write(Path(out), lambda f: table.to_csv(f, index=False, float_format=FLOAT_FORMAT))
        return table
    parts = sorted((json.loads(Path(p).read_text()) for p in paths), key=lambda c: c["lo"])
    items = [x for c in parts for x in c["items"]]
    index = [c["lo"] + k for c in parts for k in range(len(c["items"]))]
    _check(name, index, expected)
    write_text(out, records.canonical({"job": name, "items": items}))
    return records.decode(items)


def _check(name, index: list, expected: int):
    """Items in order must be exactly 0..expected-1 (none missing, none twice)."""
    if index != list(range(expected)):
        lo, hi = (min(index), max(index)) if len(index) else (None, None)
        raise ValueError(f"gather {name}: the chunks hold {len(index)} items with indices "
                         f"{lo}..{hi}; expected each of 0..{expected - 1} once")

