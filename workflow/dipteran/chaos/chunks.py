"""The heavy grids of Section 5.3 as chunk jobs: the Lyapunov map and the basins.

A job is named after the figure that draws it (its config block figures.NAME holds the
model point, `fidelity`, the grid of each fidelity and the chunk size).  Chunk i computes the
grid points [i * chunk, (i + 1) * chunk); every point's result depends only on the block and
its index, so `gather` (sorted by index, one float format) writes the same bytes whatever the
chunk size or the order in which chunks finished.
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from dipteran.chaos import basins, lyapunov_map
from dipteran.core.params import Params
from dipteran.pipeline.io import atomic_write

JOBS = ("ext_lyapunov_map", "ext_basins")
FLOAT_FORMAT = "%.10g"


def _job(name: str) -> str:
    if name not in JOBS:
        raise ValueError(f"job = {name!r}: must be one of {JOBS}")
    return name


def grid(cfg: dict) -> dict:
    """The grid of the block's fidelity ('default' or 'publication')."""
    fid = cfg["fidelity"]
    if fid not in cfg["grids"]:
        raise ValueError(f"fidelity = {fid!r}: must be one of {sorted(cfg['grids'])}")
    return cfg["grids"][fid]


def model(cfg: dict) -> Params:
    """The model point of the block (forcing set per grid point)."""
    return Params(**cfg["model"])


def size(name: str, cfg: dict) -> int:
    """Number of grid points of the job."""
    if _job(name) == "ext_lyapunov_map":
        return lyapunov_map.size(grid(cfg))
    return basins.size(grid(cfg), len(cfg["cases"]))


def count(name: str, cfg: dict) -> int:
    """Number of chunks of cfg['chunk'] points."""
    return -(-size(name, cfg) // cfg["chunk"])


def compute(name: str, cfg: dict, i: int) -> pd.DataFrame:
    """The rows of chunk i."""
    n = count(name, cfg)
    if not 0 <= i < n:
        raise ValueError(f"chunk = {i}: must be in 0..{n - 1} for job {name}")
    lo, hi = i * cfg["chunk"], min((i + 1) * cfg["chunk"], size(name, cfg))
    if name == "ext_lyapunov_map":
        return lyapunov_map.compute(model(cfg), grid(cfg), lo, hi, cfg["steps_per_period"],
                                    cfg["segments"], cfg["seed"])
    return basins.compute(model(cfg), cfg["cases"], grid(cfg), cfg["window"], lo, hi,
                          cfg["steps_per_period"])


def write_chunk(table: pd.DataFrame, path):
    """A chunk's rows, lossless (the gather fixes the final format)."""
    atomic_write(Path(path), lambda f: table.to_csv(f, index=False, float_format="%.17g"))


def gather(paths, out, expected: int):
    """Concatenate chunk files sorted by grid index into `out` (deterministic bytes)."""
    table = pd.concat([pd.read_csv(p) for p in paths], ignore_index=True)
    table = table.sort_values("index", kind="stable").reset_index(drop=True)
    if len(table) != expected or not (table["index"].to_numpy() == range(expected)).all():
        raise ValueError(f"gather: the chunks hold {len(table)} rows with indices "
                         f"{table['index'].min()}..{table['index'].max()}; expected 0..{expected - 1}")
    atomic_write(Path(out), lambda f: table.to_csv(f, index=False, float_format=FLOAT_FORMAT))
    return table
