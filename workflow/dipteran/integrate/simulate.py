"""Trajectories of system (10): `simulate` (one) and `simulate_ensemble` (many, all cores).

Both call the numba kernels of `dipteran.integrate.kernels`, whose right-hand sides are generated from
`model.derived()`.  States are rows: y[k] = (theta, omega) at t[k]; the time is the
dimensionless T of Eq. (8).  With tangent=True the tangent-linear system is carried too and
Phi[k] = dy(t[k])/dy(t0) (2 x 2, Phi(t0) = I): a monodromy matrix when t - t0 is a forcing
period, the input of Lyapunov exponents.
"""
from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Sequence

import numba
import numpy as np

from dipteran.integrate import kernels
from dipteran.core.params import NAMES, Params

METHODS = ("dop853", "rk4")
VARIABLES = ("theta", "omega")


@dataclass(frozen=True)
class Event:
    """A zero crossing y[variable] = value, located on DOP853's dense output.

    direction: +1 rising only, -1 falling only, 0 both (in the order of integration).
    terminal: stop the integration at the terminal-th crossing (0: never stop).  A start
    exactly on the surface is not a crossing.  Located to ~1e-10 at rtol = atol = 1e-12.
    """

    variable: str = "omega"
    value: float = 0.0
    direction: int = 0
    terminal: int = 0

    def __post_init__(self):
        if self.variable not in VARIABLES:
            raise ValueError(f"Event.variable = {self.variable!r}: must be one of {VARIABLES}")
        _number("Event.value", self.value)
        if self.direction not in (-1, 0, 1):
            raise ValueError(f"Event.direction = {self.direction!r}: must be -1, 0 or +1")
        if isinstance(self.terminal, bool) or not isinstance(self.terminal, int) \
                or self.terminal < 0:
            raise ValueError(f"Event.terminal = {self.terminal!r}: must be an int >= 0 "
                             f"(0: never stop)")


@dataclass(frozen=True)
class Crossings:
    """The crossings of one Event: times t (k,), states y (k, 2), Phi (k, 2, 2) or None."""

    t: np.ndarray
    y: np.ndarray
    Phi: np.ndarray | None


@dataclass(frozen=True)
class EnsembleCrossings:
    """The crossings of one Event in an ensemble, NaN-padded to max_events per run:
    t (N, max_events), y (N, max_events, 2), Phi (N, max_events, 2, 2) or None, and
    count (N,), every crossing found (may exceed max_events; those beyond are not stored)."""

    t: np.ndarray
    y: np.ndarray
    Phi: np.ndarray | None
    count: np.ndarray


@dataclass(frozen=True)
class Trajectory:
    """t (m,), y (m, 2) = (theta, omega) rows, Phi (m, 2, 2) or None, one Crossings per Event.

    nfev counts the right-hand-side evaluations (one with the tangent system counts once),
    nsteps the accepted steps; method is "dop853" or "rk4".
    """

    t: np.ndarray
    y: np.ndarray
    Phi: np.ndarray | None
    events: tuple[Crossings, ...]
    nfev: int
    nsteps: int
    method: str

    @property
    def theta(self) -> np.ndarray:
        return self.y[:, 0]

    @property
    def omega(self) -> np.ndarray:
        return self.y[:, 1]


@dataclass(frozen=True)
class Ensemble:
    """N trajectories sampled at the common times t (m,).

    y (N, m, 2), Phi (N, m, 2, 2) or None; t_final (N,), y_final (N, 2), Phi_final
    (N, 2, 2) or None where each run ended (t_end, or its terminal event; the rows of y after
    it are NaN).  events: one EnsembleCrossings per Event.  status (N,): 0 ok, else a code of
    kernels.STATUS (that run's rows are NaN).  nfev: RHS evaluations of all runs.
    """

    t: np.ndarray
    y: np.ndarray
    Phi: np.ndarray | None
    t_final: np.ndarray
    y_final: np.ndarray
    Phi_final: np.ndarray | None
    events: tuple[EnsembleCrossings, ...]
    status: np.ndarray
    nfev: int


# -- validation ------------------------------------------------------------------------------
def _number(name, value, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) \
            or not np.isfinite(value) or (positive and value <= 0):
        raise ValueError(f"{name} = {value!r}: must be a finite number{' > 0' if positive else ''}")
    return float(value)


def _method(method):
    if method not in METHODS:
        raise ValueError(f"method = {method!r}: must be one of {METHODS}")
    return method


def _times(t0, t_end, t_eval):
    """Checked t0, t_end and t_eval (sorted in the direction of integration, inside [t0, t_end])."""
    t0, t_end = _number("t0", t0), _number("t_end", t_end)
    if t_end == t0:
        raise ValueError(f"t_end = {t_end!r}: must differ from t0 = {t0!r}")
    if t_eval is None:
        return t0, t_end, None
    te = np.array(t_eval, dtype=float)          # a writable copy (numba types read-only apart)
    if te.ndim != 1 or te.size == 0 or not np.all(np.isfinite(te)):
        raise ValueError("t_eval: must be a non-empty 1-D sequence of finite times")
    sgn = np.sign(t_end - t0)
    if np.any(sgn * np.diff(te) < 0):
        raise ValueError(f"t_eval: must be sorted {'increasing' if sgn > 0 else 'decreasing'} "
                         f"(the direction from t0 to t_end)")
    if sgn * (te[0] - t0) < 0 or sgn * (te[-1] - t_end) > 0:
        raise ValueError(f"t_eval: must lie within [t0, t_end] = [{t0}, {t_end}]; "
                         f"got {te[0]} .. {te[-1]}")
    return t0, t_end, te


def _state(y0, name="y0"):
    try:
        y = np.asarray(y0, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {y0!r}: theta0 and omega0 must be numbers; "
                         f"{_not_numeric(y0)}") from None
    if y.shape[-1:] != (2,):
        raise ValueError(f"{name}: must be finite (theta, omega) pairs, shape (2,) or (N, 2); "
                         f"got shape {y.shape}")
    if not np.all(np.isfinite(y)):
        i, j = np.argwhere(~np.isfinite(np.atleast_2d(y)))[0]
        row = f" (row {i})" if y.ndim == 2 else ""
        raise ValueError(f"{name}: {('theta0', 'omega0')[j]}{row} = "
                         f"{np.atleast_2d(np.asarray(y0, dtype=object))[i, j]!r}: must be a "
                         f"finite number")
    return y


def _not_numeric(y0) -> str:
    """Which entry of an initial state is not a number, by name (theta0 or omega0)."""
    rows = [y0] if np.ndim(np.asarray(y0, dtype=object)) <= 1 else list(y0)
    for i, row in enumerate(rows):
        for name, v in zip(("theta0", "omega0"), row):
            try:
                float(v)
            except (TypeError, ValueError):
                where = "" if len(rows) == 1 else f" (row {i})"
                return f"{name}{where} = {v!r} is not"
    return "got a ragged or non-numeric sequence"


def _memory_bytes() -> int:
    """The machine's physical memory (an allocation beyond it cannot succeed)."""
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return 2**40


def _refuse_allocation(rows, width, what):
    """Refuse an output of rows x width floats that cannot fit in memory, saying why."""
    need = float(rows) * width * 8
    have = _memory_bytes()
    if need > have:
        raise ValueError(f"{what}: the output would hold {rows:.3g} states x {width} values = "
                         f"{need / 2**30:.3g} GiB, more than this machine's memory "
                         f"({have / 2**30:.3g} GiB); pass t_eval (only the times to keep), a "
                         f"larger dt or a shorter t_end")


def _refuse_cusp(pars, y):
    """alpha = beta: the spring length vanishes at theta = 0 (mod 2 pi), where the moment jumps
    and the generated RHS is 0/0; starting exactly there is refused (crossing it is fine)."""
    at_cusp = (pars[:, 0] == pars[:, 1]) & (np.mod(y[:, 0], 2 * np.pi) == 0.0)
    if np.any(at_cusp):
        i = int(np.argmax(at_cusp))
        raise ValueError(f"y0 (row {i}): theta0 = {y[i, 0]} with alpha = beta = {pars[i, 0]} "
                         f"starts where the spring length vanishes and the moment jumps from "
                         f"+beta to -beta (statics.cusp_limits); start at theta0 != 0 mod 2 pi")


def _events(events, method):
    events = tuple(events or ())
    for e in events:
        if not isinstance(e, Event):
            raise ValueError(f"events: must be a sequence of dipteran.Event, got {e!r}")
    if events and method != "dop853":
        raise ValueError(f"events: located on the dense output of method='dop853' only, "
                         f"not method={method!r}")
    return (np.array([VARIABLES.index(e.variable) for e in events], dtype=np.int64),
            np.array([e.value for e in events], dtype=float),
            np.array([e.direction for e in events], dtype=np.int64),
            np.array([e.terminal for e in events], dtype=np.int64))


def _tolerances(method, rtol, atol, dt):
    if method == "rk4":
        if dt is None:
            raise ValueError("dt: required for method='rk4' (the largest step; the steps used "
                             "are equal and hit t_end and every t_eval exactly)")
        return _number("dt", dt, positive=True)
    rtol, atol = _number("rtol", rtol, positive=True), _number("atol", atol, positive=True)
    if rtol < 1e-15:
        raise ValueError(f"rtol = {rtol!r}: must be >= 1e-15 (double precision)")
    if dt is not None:
        raise ValueError("dt: only for method='rk4'; dop853 chooses its steps from rtol, atol")
    return rtol, atol


def _start(y, tangent):
    if not tangent:
        return y
    eye = np.broadcast_to(np.eye(2).ravel(), y.shape[:-1] + (4,))
    return np.concatenate([y, eye], axis=-1)


def _split(y, tangent):
    return y[..., :2], (y[..., 2:].reshape(y.shape[:-1] + (2, 2)) if tangent else None)


# -- one trajectory --------------------------------------------------------------------------
def simulate(p: Params, y0, t_end, t_eval=None, method="dop853", rtol=1e-10, atol=1e-12,
             dt=None, tangent=False, events=(), *, t0=0.0, max_steps=10**7) -> Trajectory:
    """Integrate system (10) from y(t0) = y0 = (theta0, omega0) to t_end.

    t_eval: times to sample (dense output for dop853; hit exactly by rk4's equal steps), else
    every step.  method 'dop853' (adaptive, rtol/atol) or 'rk4' (fixed, largest step dt).
    tangent: carry Phi = dy/dy0.  events: dipteran.Event zero crossings (dop853 only).
    Raises RuntimeError if the integration stops early (max_steps, step size underflow).
    """
    if not isinstance(p, Params):
        raise ValueError(f"p: must be a dipteran.Params, got {type(p).__name__}")
    method = _method(method)
    t0, t_end, te = _times(t0, t_end, t_eval)
    y = _state(y0)
    if y.shape != (2,):
        raise ValueError(f"y0: must have shape (2,), got {y.shape}; use simulate_ensemble")
    tol = _tolerances(method, rtol, atol, dt)
    ev = _events(events, method)
    par = np.array(p.values())
    _refuse_cusp(par[None], y[None])
    ys = _start(y, tangent)
    if method == "rk4":
        grid = _rk4_grid(t0, t_end, te, tol, ys.size)
        out = np.empty((grid.size, ys.size))
        steps = kernels.rk4(ys, par, grid, tol, out)
        if not np.all(np.isfinite(out)):
            raise RuntimeError(f"simulate: {kernels.STATUS[kernels.NOT_FINITE]}")
        t_out, y_out, crossings, nfev = grid, out, (), 4 * steps
        if te is not None and te[0] != t0:
            t_out, y_out = grid[1:], out[1:]
    else:
        max_steps = int(_number("max_steps", max_steps, positive=True))
        (t_out, y_out, n_out, hit_t, hit_e, hit_y, t_fin, y_fin, status, nfev,
         steps) = kernels.dop853(ys, t0, t_end, par, *tol, max_steps,
                                 np.empty(0) if te is None else te, *ev)
        if status != kernels.OK:
            raise RuntimeError(f"simulate: {kernels.STATUS[status]} at t = {t_fin} "
                               f"(after {steps} steps) of [{t0}, {t_end}]")
        t_out, y_out = t_out[:n_out], y_out[:n_out]
        crossings = tuple(Crossings(hit_t[hit_e == e], *_split(hit_y[hit_e == e], tangent))
                          for e in range(len(ev[0])))
    y2, Phi = _split(y_out, tangent)
    return Trajectory(t=np.array(t_out), y=y2, Phi=Phi, events=crossings, nfev=int(nfev),
                      nsteps=int(steps), method=method)


def _rk4_grid(t0, t_end, te, dt, width=2):
    """The points rk4 must hit: t0, then t_eval; or every equal step of size <= dt (refused
    when the states at every step, `width` values each, cannot fit in memory)."""
    if te is None:
        n = max(1.0, np.ceil(abs(t_end - t0) / dt * (1 - 1e-12)))
        _refuse_allocation(n + 1, width + 1, f"simulate(method='rk4', dt={dt!r}) over "
                           f"[t0, t_end] = [{t0!r}, {t_end!r}] keeps every step, and")
        n = int(n)
        return t0 + (t_end - t0) * np.arange(n + 1) / n
    return te if te[0] == t0 else np.concatenate([[t0], te])


# -- many trajectories -----------------------------------------------------------------------
def _param_rows(params) -> np.ndarray:
    """(N, 8) rows of Params.values() from a Params, a sequence of Params or an (N, 8) array."""
    if isinstance(params, Params):
        return np.array([params.values()])
    if isinstance(params, np.ndarray):
        if params.ndim != 2 or params.shape[1] != len(NAMES):
            raise ValueError(f"params: an array must have shape (N, {len(NAMES)}) with columns "
                             f"{NAMES}; got shape {params.shape}")
        for row in params:        # the same rules as Params (ValueError names the parameter)
            Params(*(float(v) for v in row))
        return np.ascontiguousarray(params, dtype=float)
    if isinstance(params, Sequence) and params and all(isinstance(q, Params) for q in params):
        return np.array([q.values() for q in params])
    raise ValueError("params: must be a dipteran.Params, a non-empty sequence of Params, or "
                     f"an (N, {len(NAMES)}) array with columns {NAMES}")


def simulate_ensemble(params, y0s, t_end, t_eval=None, method="rk4", rtol=1e-10, atol=1e-12,
                      dt=None, tangent=False, events=(), *, t0=0.0, max_events=64,
                      max_steps=10**7) -> Ensemble:
    """Integrate N copies of system (10) at once, over all cores.

    rk4 runs in a numba prange loop; dop853 in row chunks on numba.get_num_threads() threads
    (a nogil kernel: numba's parallel loop around it took ~10 s longer to compile).

    params: one Params for all, a sequence of N Params, or an (N, 8) array in Params.NAMES
    order; y0s: (2,) for all or (N, 2).  t_eval: common sample times (default: t_end only).
    Other arguments as for `simulate`; each row equals `simulate` of that row.
    """
    method = _method(method)
    t0, t_end, te = _times(t0, t_end, t_eval)
    pars, y = _param_rows(params), _state(y0s, "y0s")
    y = y.reshape(-1, 2)
    n = max(len(pars), len(y))
    if len(pars) not in (1, n) or len(y) not in (1, n):
        raise ValueError(f"params ({len(pars)} rows) and y0s ({len(y)} rows): must have the "
                         f"same number of rows, or one of them a single row")
    _refuse_cusp(pars if len(pars) == n else np.broadcast_to(pars, (n, len(NAMES))),
                 y if len(y) == n else np.broadcast_to(y, (n, 2)))
    # writable copies: numba types read-only arrays apart and would compile the kernels again
    pars = np.array(np.broadcast_to(pars, (n, len(NAMES))))
    ys = np.array(np.broadcast_to(_start(y, tangent), (n, 6 if tangent else 2)))
    tol = _tolerances(method, rtol, atol, dt)
    ev = _events(events, method)
    te = np.array([t_end]) if te is None else te
    if method == "rk4":
        grid = te if te[0] == t0 else np.concatenate([[t0], te])
        _refuse_allocation(n * grid.size, ys.shape[1], f"simulate_ensemble: {n} runs x "
                           f"{grid.size} sample times")
        out = np.empty((n, grid.size, ys.shape[1]))
        steps = kernels.rk4_ensemble(ys, pars, grid, tol, out)
        out = out if te[0] == t0 else out[:, 1:]
        finite = np.isfinite(out).all(axis=(1, 2))
        out[~finite] = np.nan
        status = np.where(finite, kernels.OK, kernels.NOT_FINITE)
        y_out, Phi = _split(out, tangent)
        y_fin, Phi_fin = _split(out[:, -1], tangent)
        return Ensemble(t=te, y=y_out, Phi=Phi, t_final=np.full(n, t_end), y_final=y_fin,
                        Phi_final=Phi_fin, events=(), status=status, nfev=int(4 * steps))
    max_events = int(_number("max_events", max_events, positive=True))
    max_steps = int(_number("max_steps", max_steps, positive=True))
    n_ev, dim = len(ev[0]), ys.shape[1]
    out = np.full((n, te.size, dim), np.nan)
    t_fin, y_fin = np.full(n, np.nan), np.full((n, dim), np.nan)
    ev_t, ev_y = np.full((n, n_ev, max_events), np.nan), np.full((n, n_ev, max_events, dim), np.nan)
    ev_n, status, nfev = np.zeros((n, n_ev), np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64)
    args = (ys, t0, t_end, pars, *tol, max_steps, te, *ev, out, t_fin, y_fin, ev_t, ev_y, ev_n,
            status, nfev)
    _threaded(kernels.dop853_rows, n, args)
    y_out, Phi = _split(out, tangent)
    y_fin, Phi_fin = _split(y_fin, tangent)
    crossings = tuple(EnsembleCrossings(ev_t[:, e], *_split(ev_y[:, e], tangent), ev_n[:, e])
                      for e in range(len(ev[0])))
    return Ensemble(t=te, y=y_out, Phi=Phi, t_final=t_fin, y_final=y_fin, Phi_final=Phi_fin,
                    events=crossings, status=status, nfev=int(nfev.sum()))


def _threaded(rows_kernel, n, args):
    """rows_kernel(lo, hi, *args) over numba.get_num_threads() threads (it releases the GIL),
    in chunks small enough to balance runs of unequal length."""
    threads = numba.get_num_threads()
    bounds = np.linspace(0, n, min(n, 8 * threads) + 1).astype(int)
    with ThreadPoolExecutor(threads) as pool:
        list(pool.map(lambda lh: rows_kernel(lh[0], lh[1], *args), zip(bounds[:-1], bounds[1:])))
