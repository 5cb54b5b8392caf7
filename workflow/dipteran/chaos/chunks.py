"""The heavy grids of Section 5.3 as chunked sweeps (pipeline.chunks): the Lyapunov map and
the basins.

A job is named after the figure that draws it; its config block figures.NAME holds the model
point, `fidelity` and the grid of each fidelity.  Every grid point's result depends only on the
block and its index (lyapunov_map, basins), never on the chunk it is computed in.  Light to
import (the workflow reads the grid sizes when it builds the DAG): the integrators are
imported by `compute`.
"""
from __future__ import annotations

from dipteran.core.params import Params

JOBS = ("ext_lyapunov_map", "ext_basins")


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
    """Number of grid points of the job: Omega0 x M0 points (Omega-major) of the map, or
    cases x n x n starts of the basins."""
    g = grid(cfg)
    if _job(name) == "ext_lyapunov_map":
        return g["Omega"]["n"] * g["M0"]["n"]
    return len(cfg["cases"]) * g["n"] ** 2


def work(name: str, cfg: dict) -> int:
    """RK4 steps of one grid point: starts x (transient + periods) x steps per period for the
    map (with the tangent system), periods x steps per period for a basin start."""
    g = grid(cfg)
    if _job(name) == "ext_lyapunov_map":
        return g["initial"] * (g["transient"] + g["periods"]) * cfg["steps_per_period"]
    return g["periods"] * cfg["steps_per_period"]


def lyapunov_rows(cfg: dict, lo: int, hi: int):
    """The rows (DataFrame, column `index`) of Lyapunov-map points lo..hi-1."""
    from dipteran.chaos import lyapunov_map
    return lyapunov_map.compute(model(cfg), grid(cfg), lo, hi, cfg["steps_per_period"],
                                cfg["segments"], cfg["seed"])


def basin_rows(cfg: dict, lo: int, hi: int):
    """The rows (DataFrame, column `index`) of basin starts lo..hi-1."""
    from dipteran.chaos import basins
    return basins.compute(model(cfg), cfg["cases"], grid(cfg), cfg["window"], lo, hi,
                          cfg["steps_per_period"])
