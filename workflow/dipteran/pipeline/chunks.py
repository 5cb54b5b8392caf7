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
import math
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
    `work(cfg)` units of work per item (RK4 steps, grid points, forcing periods), `seconds`
    of one core per unit (measured), `keys` the block's keys that set the size (for the
    refusal of a sweep beyond the budget) and `mem_mb` per chunk job."""

    name: str
    folder: str
    kind: str
    size: Callable[[dict], int]
    compute: str
    work: Callable[[dict], float]
    seconds: float
    keys: tuple[str, ...]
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


def _chaos(name: str, rows: str, seconds: float, keys) -> Job:
    return Job(name, "chaos", "table", lambda cfg: chaos_chunks.size(name, cfg),
               f"dipteran.chaos.chunks:{rows}", lambda cfg: chaos_chunks.work(name, cfg),
               seconds, keys)


def _forced_work(cfg: dict) -> float:
    """Forcing periods of the costliest case: its periods per sweep point x sweep points."""
    return max(c["max_periods"] * (c["Omega"]["max"] - c["Omega"]["min"]) / cfg["sweep"]["step"]
               for c in cfg["cases"])


#: every chunked sweep.  Items: grid points of the Lyapunov map and starts of the basins
#: (chaos.chunks), (gamma, beta) rows of the region map (bifurcation.regions.grid_rows),
#: cases of the forced response (forced.routes.case_responses).  CPU seconds per unit of work,
#: from the minutes per item measured on one core in the default rebuild
#: (results/logs/*/JOB/chunk*.log): 3.5e-4 min per map point of 57 600 tangent RK4 steps,
#: 6e-6 min per basin start of 2 560 steps, 4.5e-5 min per region row of 241 alphas, 0.1 min
#: per forced case of 120 000 forcing periods
_GRID = ("grids.FIDELITY.Omega.n", "grids.FIDELITY.M0.n", "grids.FIDELITY.initial",
         "grids.FIDELITY.transient", "grids.FIDELITY.periods", "steps_per_period")
JOBS = {j.name: j for j in (
    _chaos("ext_lyapunov_map", "lyapunov_rows", 3.6e-7, _GRID),
    _chaos("ext_basins", "basin_rows", 1.6e-7,
           ("cases", "grids.FIDELITY.n", "grids.FIDELITY.periods", "steps_per_period")),
    Job("ext_region_map", "bifurcation", "table",
        lambda cfg: len(cfg["gammas"]) * cfg["beta"]["n"],
        "dipteran.bifurcation.regions:grid_rows", lambda cfg: cfg["alpha"]["n"], 1.2e-5,
        ("gammas", "alpha.n", "beta.n")),
    Job("ext_forced_response", "forced", "records", lambda cfg: len(cfg["cases"]),
        "dipteran.forced.routes:case_responses", _forced_work, 5e-5,
        ("cases", "cases[].max_periods", "cases[].Omega", "sweep.step"), mem_mb=800),
)}
#: the margin of a chunk job's declared runtime over its estimate
MARGIN = 3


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


def cost(name: str, cfg: dict) -> tuple[float, float]:
    """(CPU seconds of the whole sweep, of its largest chunk job), estimated from the block."""
    j = job(name)
    per_item = j.work(cfg) * j.seconds
    return j.size(cfg) * per_item, min(cfg["chunk"], j.size(cfg)) * per_item


def runtime(name: str, cfg: dict) -> int:
    """Minutes to declare for one chunk job: its estimate with the MARGIN."""
    return max(1, int(round(MARGIN * cost(name, cfg)[1] / 60)) + 1)


def check_budget(name: str, cfg: dict, budget: dict) -> None:
    """Refuse, before any job, a sweep whose estimate is beyond `budget` (config `budget`:
    cpu_hours for the sweep, job_hours for one chunk job), with the estimate and the keys to
    change."""
    total, chunk = cost(name, cfg)
    where = f"figures.{name}"
    fid = cfg.get("fidelity", "default")
    keys = ", ".join(f"{where}.{k.replace('FIDELITY', fid)}" for k in job(name).keys)
    if total > budget["cpu_hours"] * 3600:
        raise ValueError(f"{where}: the sweep would take about {total / 3600:.3g} CPU hours "
                         f"({job(name).size(cfg):,} items of {job(name).work(cfg):.3g} units "
                         f"each), more than budget.cpu_hours = {budget['cpu_hours']:g}; lower "
                         f"{keys}, or raise budget.cpu_hours to run it (e.g. on a cluster)")
    if chunk > budget["job_hours"] * 3600:
        per_item = chunk / min(cfg["chunk"], job(name).size(cfg))
        fit = max(1, math.floor(budget["job_hours"] * 3600 / per_item * (1 + 1e-12)))
        raise ValueError(f"{where}: one chunk job would take about {chunk / 3600:.3g} hours, "
                         f"more than budget.job_hours = {budget['job_hours']:g}; lower "
                         f"{where}.chunk (now {cfg['chunk']}) to at most {fit}")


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

