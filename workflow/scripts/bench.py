"""`make bench`: the numba kernels beside scipy's solve_ivp, on the same work at the same accuracy.

(a) one forced trajectory of 200 forcing periods at the prototype point, DOP853 both, at equal
    tolerances (so equal steps and equal error);
(b) an ensemble of 10^4 trajectories (100 x 100 initial conditions), fixed-step RK4; beside it
    the same RK4 vectorised in numpy, and solve_ivp DOP853 at the loosest tolerance that is as
    accurate as the RK4 ensemble (timed on a subset, scaled to 10^4);
(c) the cost of compiling the kernels (fresh numba cache) against loading them from the cache;
(d) the tangent-linear RK4 throughput of the Lyapunov map (`bench.py lyapunov` runs only this);
(e)-(f) what the machine pins cost: the kernels timed with and without them (`bench.py pins`).
Errors are final-state errors against a tight reference (our DOP853 at rtol 3e-14, checked
against solve_ivp at the same tolerance); for the ensemble, the median over the runs (a few runs
start near a basin boundary, where any error is amplified, and the max is printed too).  Times are the best of several runs, after a warm-up
call, so they exclude compilation.  Run on an otherwise idle machine: the load is printed.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

import numba
import numpy as np
import scipy
from scipy.integrate import solve_ivp

import dipteran as D
from dipteran.integrate import kernels
from dipteran.core import numeric

P = D.Params(alpha=1.0, beta=1.5, gamma=0.0, kappa=1.0, xi=0.05, M0=0.3, Omega=1.2)
PERIOD = 2 * np.pi / P.Omega
Y0 = (0.5, 0.0)
REF = dict(rtol=3e-14, atol=1e-14)            # scipy raises rtol below 2.2e-14 to that


def best(fn, repeat):
    """(best CPU time of this process, best wall time, last result) over `repeat` calls.

    CPU time is what the rates and speed-ups use: on a machine shared with other jobs it is
    the work done, where wall time also counts waiting for a core."""
    cpu, wall, out = [], [], None
    for _ in range(repeat):
        c0, w0 = time.process_time(), time.perf_counter()
        out = fn()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return min(cpu), min(wall), out


def numpy_rhs():
    """The library's numpy route: the lambdified rhs_omega of model.derived()."""
    f, v = numeric.numpy_fn("rhs_omega"), P.values()
    return lambda t, y: np.array([y[1], f(y[0], y[1], t, *v)])


@numba.njit
def _jit_rhs(t, y, par):
    d0, d1 = kernels.rhs(y[0], y[1], kernels.forcing(t, par[5], par[6], par[7])[0], par[0],
                         par[1], par[2], par[3], par[4])
    return np.array([d0, d1])


def row(name, cpu, wall, nfev, err, base=None):
    err = f"{err:8.1e}" if isinstance(err, float) else err
    speed = f"{base / cpu:8.1f}x" if base else ""
    print(f"  {name:<46s} {cpu * 1e3:10.2f} {wall * 1e3:10.2f} {nfev:>11,d} {nfev / cpu:9.3g}"
          f"  {err} {speed}")


HEAD = (f"  {'':<46s} {'CPU ms':>10s} {'wall ms':>10s} {'RHS evals':>11s} {'RHS/CPU s':>9s}"
        f"  {'error':>8s}")


def single():
    T = 200 * PERIOD
    print(f"\n(a) one trajectory, 200 forcing periods (T = {T:.2f}), y0 = {Y0}, DOP853")
    ref = D.simulate(P, Y0, T, t_eval=[T], **REF).y[-1]
    fun = numpy_rhs()
    ref_scipy = solve_ivp(fun, (0, T), Y0, method="DOP853", **REF).y[:, -1]
    print(f"  reference: ours at rtol 3e-14, atol 1e-14; solve_ivp at the same tolerance differs by "
          f"{np.abs(ref - ref_scipy).max():.1e}")
    par = np.array(P.values())
    jit = lambda t, y: _jit_rhs(t, y, par)
    jit(0.0, np.array(Y0))
    print(HEAD + " speed-up (CPU)")
    for tol in (1e-8, 1e-10, 1e-12):
        ours_c, ours_w, ours = best(lambda: D.simulate(P, Y0, T, t_eval=[T], rtol=tol, atol=tol),
                                    20)
        sp_c, sp_w, sp = best(lambda: solve_ivp(fun, (0, T), Y0, method="DOP853", rtol=tol,
                                                atol=tol), 3)
        jit_c, jit_w, spj = best(lambda: solve_ivp(jit, (0, T), Y0, method="DOP853", rtol=tol,
                                                   atol=tol), 3)
        print(f"  rtol = atol = {tol:.0e}")
        row("solve_ivp DOP853, numpy RHS (numeric.py)", sp_c, sp_w, sp.nfev,
            float(np.abs(sp.y[:, -1] - ref).max()))
        row("solve_ivp DOP853, numba-compiled RHS", jit_c, jit_w, spj.nfev,
            float(np.abs(spj.y[:, -1] - ref).max()))
        row("dipteran.simulate DOP853 (numba kernel)", ours_c, ours_w, ours.nfev,
            float(np.abs(ours.y[-1] - ref).max()), base=sp_c)
        print(f"  {'':<46s} speed-up over solve_ivp with the numba RHS: {jit_c / ours_c:.0f}x")


def numpy_rk4(pars, y0s, T, steps):
    """The same classical RK4 (equal steps, forcing at t, t + h/2, t + h), vectorised in numpy."""
    f = numeric.numpy_fn("rhs_omega")
    v = [pars[:, j] for j in range(pars.shape[1])]
    th, om = y0s[:, 0].copy(), y0s[:, 1].copy()
    h = T / steps
    rhs = lambda t, a, b: (b, f(a, b, t, *v))
    for i in range(steps):
        t = i * h
        k1 = rhs(t, th, om)
        k2 = rhs(t + h / 2, th + h / 2 * k1[0], om + h / 2 * k1[1])
        k3 = rhs(t + h / 2, th + h / 2 * k2[0], om + h / 2 * k2[1])
        k4 = rhs(t + h, th + h * k3[0], om + h * k3[1])
        th = th + h / 6 * (k1[0] + 2 * (k2[0] + k3[0]) + k4[0])
        om = om + h / 6 * (k1[1] + 2 * (k2[1] + k3[1]) + k4[1])
    return np.column_stack([th, om])


def ensemble_starts(n_side=100) -> np.ndarray:
    """The (b) ensemble's initial conditions: an n_side x n_side grid of (theta, omega)."""
    th0, om0 = np.meshgrid(np.linspace(-np.pi, np.pi, n_side, endpoint=False) + 0.013,
                           np.linspace(-1.5, 1.5, n_side))
    return np.column_stack([th0.ravel(), om0.ravel()])


def ensemble():
    T, dt = 20 * PERIOD, PERIOD / 100
    y0s = ensemble_starts()
    N, steps = len(y0s), int(round(T / dt))
    threads = numba.get_num_threads()
    print(f"\n(b) ensemble of {N:,d} trajectories, 20 forcing periods (T = {T:.2f}), RK4 with "
          f"dt = period/100 ({steps} steps); error = median (max) over every 10th run")
    sub = np.arange(0, N, 10)
    ref = D.simulate_ensemble(P, y0s[sub], T, method="dop853", rtol=1e-13, atol=1e-13).y_final
    errors = lambda y: np.abs(y - ref).max(axis=1)
    err_text = lambda e: f"{np.median(e):8.1e} ({e.max():.0e})"
    D.simulate_ensemble(P, y0s[:8], T, dt=dt)
    ours_c, ours_w, ours = best(lambda: D.simulate_ensemble(P, y0s, T, dt=dt), 3)
    numba.set_num_threads(1)
    one_c, one_w, _ = best(lambda: D.simulate_ensemble(P, y0s, T, dt=dt), 2)
    numba.set_num_threads(threads)
    ours_err = errors(ours.y_final[sub])
    pars = np.tile(P.values(), (N, 1))
    np_c, np_w, np_y = best(lambda: numpy_rk4(pars, y0s, T, steps), 1)
    print(HEAD + " median (max)  speed-up (CPU)")
    row("numpy RK4, vectorised over the ensemble", np_c, np_w, 4 * steps * N,
        err_text(errors(np_y[sub])))
    # solve_ivp: the loosest tolerance whose median error is no larger than RK4's, on 20 runs
    few = np.arange(0, len(sub), len(sub) // 20)[:20]
    fun = numpy_rhs()
    for tol in (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11):
        c0, w0 = time.process_time(), time.perf_counter()
        sols = [solve_ivp(fun, (0, T), y0s[sub[i]], method="DOP853", rtol=tol, atol=tol)
                for i in few]
        sp_c = (time.process_time() - c0) * N / len(few)
        sp_w = (time.perf_counter() - w0) * N / len(few)
        sp_err = np.array([np.abs(s.y[:, -1] - ref[i]).max() for s, i in zip(sols, few)])
        if np.median(sp_err) <= np.median(ours_err[few]):
            break
    row(f"solve_ivp DOP853 rtol=atol={tol:.0e} (20 runs x{N // len(few)})", sp_c, sp_w,
        sum(s.nfev for s in sols) * N // len(few),
        f"{np.median(sp_err):8.1e} ({sp_err.max():.0e}); RK4 on these: "
        f"{np.median(ours_err[few]):.1e}")
    row("dipteran.simulate_ensemble RK4, 1 thread", one_c, one_w, ours.nfev, err_text(ours_err),
        base=np_c)
    row(f"dipteran.simulate_ensemble RK4, {threads} threads", ours_c, ours_w, ours.nfev,
        err_text(ours_err), base=np_c)
    print(f"  per core (RHS evals per CPU second): {ours.nfev / one_c:.3g} on 1 thread, "
          f"{ours.nfev / ours_c:.3g} on {threads} (wall: {ours.nfev / ours_w:.3g}/s in all); "
          f"over solve_ivp: {sp_c / ours_c:.0f}x; |numba - numpy RK4| median "
          f"{np.median(np.abs(ours.y_final - np_y)):.0e}")
    tan_c, tan_w, tan = best(lambda: D.simulate_ensemble(P, y0s, T, dt=dt, tangent=True), 2)
    print(f"  with the tangent-linear system (6 components): {tan_w * 1e3:.0f} ms wall, "
          f"{tan.nfev / tan_c:.3g} evaluations per CPU second")


_PROBE = """
import time
t0 = time.perf_counter()
import numpy as np, dipteran as D
t1 = time.perf_counter()
p = D.Params(alpha=1.0, beta=1.5, M0=0.3, xi=0.05, Omega=1.2)
D.simulate(p, (0.5, 0.0), 10.0, events=[D.Event()], t_eval=[5.0]); t2 = time.perf_counter()
D.simulate(p, (0.5, 0.0), 10.0, tangent=True); t3 = time.perf_counter()
D.simulate_ensemble(p, np.zeros((4, 2)) + 0.5, 10.0, dt=0.1); t4 = time.perf_counter()
D.simulate_ensemble(p, np.zeros((4, 2)) + 0.5, 10.0, method="dop853"); t5 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4)
"""


def compile_cost():
    print("\n(c) compilation: a fresh numba cache (NUMBA_CACHE_DIR empty), then the same cache "
          "again")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for label in ("first call, compiles", "next process, cached"):
            out = subprocess.run([sys.executable, "-c", _PROBE], env=env, check=True,
                                 capture_output=True, text=True).stdout.split()
            imp, dop, tan, rk, dope = map(float, out)
            print(f"  {label:<22s} import {imp:5.2f} s; simulate dop853 {dop:5.2f} s, +tangent "
                  f"{tan:5.2f} s; ensemble rk4 {rk:5.2f} s, ensemble dop853 {dope:5.2f} s")


def lyapunov_work(n=256, periods=200):
    """Part (d)'s work: (parameter rows, starts, RK4 step, periods): n orbits of one grid
    column of the Lyapunov map, M0 from 0.05 to 0.6."""
    from dipteran.chaos.lyapunov import rk4_step
    pars = np.tile(P.replace(xi=0.1, M0=0.4).values(), (n, 1))
    pars[:, 5] = np.linspace(0.05, 0.6, n)
    y0s = np.column_stack([np.linspace(-1.0, 1.0, n), np.zeros(n)])
    return pars, y0s, rk4_step(PERIOD, 64), periods


def lyapunov_throughput():
    """(d) the tangent-linear RK4 of the Lyapunov map (chaos.lyapunov.spectrum_rows): 256 orbits
    of one grid column, 200 forcing periods, renormalised every period, on 1 thread."""
    from dipteran.chaos.lyapunov import spectrum_rows
    pars, y0s, dt, periods = lyapunov_work()
    n, steps = len(y0s), int(round(PERIOD / dt))
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    spectrum_rows(pars[:4], y0s[:4], 2, 0, dt)                    # warm-up
    cpu, wall, _ = best(lambda: spectrum_rows(pars, y0s, periods, 0, dt), 3)
    numba.set_num_threads(threads)
    nfev = 4 * steps * periods * n
    print(f"\n(d) tangent-linear RK4 for Lyapunov exponents: {n} orbits x {periods} periods x "
          f"{steps} steps (renormalised every period), 1 thread")
    print(f"  {nfev:,d} RHS evaluations (6 components) in {cpu:.2f} CPU s ({wall:.2f} s wall): "
          f"{nfev / cpu:.3g} per CPU second (target 2e7)")


def kernel_times():
    """(e), one process: the kernels' best CPU times, as `name seconds final-state` lines for
    `pins()`: DOP853 over 200 periods at 1e-10, the 10^4-run RK4 ensemble, part (d)'s work."""
    from dipteran.chaos.lyapunov import spectrum_rows
    T = 200 * PERIOD
    D.simulate(P, Y0, T, t_eval=[T], rtol=1e-10, atol=1e-10)
    c, _, tr = best(lambda: D.simulate(P, Y0, T, t_eval=[T], rtol=1e-10, atol=1e-10), 20)
    print(f"dop853 {c:.6f} {float(tr.y[-1][0])!r}")
    y0s = ensemble_starts()
    D.simulate_ensemble(P, y0s[:8], 20 * PERIOD, dt=PERIOD / 100)
    c, _, ens = best(lambda: D.simulate_ensemble(P, y0s, 20 * PERIOD, dt=PERIOD / 100), 3)
    print(f"rk4_ensemble {c:.6f} {float(ens.y_final[0][0])!r}")
    pars, y0, dt, periods = lyapunov_work()
    numba.set_num_threads(1)
    spectrum_rows(pars[:4], y0[:4], 2, 0, dt)
    c, _, rows = best(lambda: spectrum_rows(pars, y0, periods, 0, dt), 3)
    print(f"rk4_tangent {c:.6f} {float(rows[1][0][0])!r}")


def pins():
    """(f) what the machine pins (dipteran.pipeline.machine) cost: part (e) in a process with
    the pins and in one without, side by side; the same work, and results equal to the last
    bits or within them."""
    from dipteran.pipeline import machine
    off = {k: v for k, v in os.environ.items() if k not in machine.PINS}
    runs = {}
    for mode, env in (("pinned", machine.pinned_env()), ("unpinned", {**off, machine.SWITCH: "off"})):
        out = subprocess.run([sys.executable, __file__, "kernel-times"], env=env, check=True,
                             capture_output=True, text=True).stdout.split("\n")
        runs[mode] = {ln.split()[0]: ln.split()[1:] for ln in out if ln}
    print("\n(f) the machine pins' cost (best CPU s; first final-state component of each run)")
    print(f"  {'kernel':<14s} {'pinned':>10s} {'unpinned':>10s} {'cost':>7s}  results")
    for name, (t_on, y_on) in runs["pinned"].items():
        t_off, y_off = runs["unpinned"][name]
        same = "bit-identical" if y_on == y_off else f"differ by {abs(float(y_on) - float(y_off)):.1e}"
        print(f"  {name:<14s} {float(t_on):10.4f} {float(t_off):10.4f} "
              f"{float(t_on) / float(t_off) - 1:+7.1%}  {same}")


def main():
    if sys.argv[1:] == ["lyapunov"]:              # only part (d)
        lyapunov_throughput()
        return
    if sys.argv[1:] == ["kernel-times"]:
        kernel_times()
        return
    if sys.argv[1:] == ["pins"]:                  # only part (f)
        pins()
        return
    print("dipteran integration kernels vs scipy.integrate.solve_ivp")
    print(f"  numpy {np.__version__}, scipy {scipy.__version__}, numba {numba.__version__}; "
          f"numba threads {numba.get_num_threads()} ({os.cpu_count()} cores); "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')} (no BLAS "
          f"call is timed: the numpy baseline is elementwise, single-threaded)")
    print(f"  prototype point {P}; load average at start {os.getloadavg()[0]:.2f}")
    single()
    ensemble()
    print(f"  (threading layer: {numba.threading_layer()})")
    lyapunov_throughput()
    compile_cost()
    pins()


if __name__ == "__main__":
    main()
