"""`make bench`: the numba kernels beside scipy's solve_ivp, on the same work at the same accuracy.

(a) one forced trajectory of 200 forcing periods at the prototype point, DOP853 both, at equal
    tolerances (so equal steps and equal error);
(b) an ensemble of 10^4 trajectories (100 x 100 initial conditions), fixed-step RK4; beside it
    the same RK4 vectorised in numpy, and solve_ivp DOP853 at the loosest tolerance that is as
    accurate as the RK4 ensemble (timed on a subset, scaled to 10^4);
(c) the cost of compiling the kernels (fresh numba cache) against loading them from the cache.
Errors are final-state errors against a tight reference (our DOP853 at rtol 1e-14, checked
against solve_ivp at the same tolerance).  Times are the best of several runs, after a warm-up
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
from dipteran import kernels, numeric

P = D.Params(alpha=1.0, beta=1.5, gamma=0.0, kappa=1.0, xi=0.05, M0=0.3, Omega=1.2)
PERIOD = 2 * np.pi / P.Omega
Y0 = (0.5, 0.0)
REF = dict(rtol=1e-14, atol=1e-14)


def best(fn, repeat):
    """(best wall time of `repeat` calls, last result)."""
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def numpy_rhs():
    """The library's numpy route: the lambdified rhs_omega of model.derived()."""
    f, v = numeric.numpy_fn("rhs_omega"), P.values()
    return lambda t, y: np.array([y[1], f(y[0], y[1], t, *v)])


@numba.njit
def _jit_rhs(t, y, par):
    d0, d1 = kernels.rhs(y[0], y[1], kernels.forcing(t, par[5], par[6], par[7])[0], par[0],
                         par[1], par[2], par[3], par[4])
    return np.array([d0, d1])


def row(name, seconds, nfev, err, base=None):
    speed = f"{base / seconds:8.1f}x" if base else " " * 9
    print(f"  {name:<44s} {seconds * 1e3:10.2f} ms {nfev:>11,d} {nfev / seconds:10.3g}/s"
          f"  err {err:8.1e} {speed}")


def single():
    T = 200 * PERIOD
    print(f"\n(a) one trajectory, 200 forcing periods (T = {T:.2f}), y0 = {Y0}, DOP853")
    ref = D.simulate(P, Y0, T, t_eval=[T], **REF).y[-1]
    fun = numpy_rhs()
    ref_scipy = solve_ivp(fun, (0, T), Y0, method="DOP853", **REF).y[:, -1]
    print(f"  reference: ours at rtol = atol = 1e-14; solve_ivp at the same tolerance differs by "
          f"{np.abs(ref - ref_scipy).max():.1e}")
    par = np.array(P.values())
    jit = lambda t, y: _jit_rhs(t, y, par)
    jit(0.0, np.array(Y0))
    print(f"  {'':<44s} {'time':>13s} {'RHS evals':>11s} {'RHS/s':>12s}  {'error':>12s} speed-up")
    for tol in (1e-8, 1e-10, 1e-12):
        ours_t, ours = best(lambda: D.simulate(P, Y0, T, t_eval=[T], rtol=tol, atol=tol), 20)
        sp_t, sp = best(lambda: solve_ivp(fun, (0, T), Y0, method="DOP853", rtol=tol, atol=tol), 2)
        jit_t, spj = best(lambda: solve_ivp(jit, (0, T), Y0, method="DOP853", rtol=tol, atol=tol), 2)
        print(f"  rtol = atol = {tol:.0e}")
        row("solve_ivp DOP853, numpy RHS (numeric.py)", sp_t, sp.nfev,
            np.abs(sp.y[:, -1] - ref).max())
        row("solve_ivp DOP853, numba-compiled RHS", jit_t, spj.nfev,
            np.abs(spj.y[:, -1] - ref).max())
        row("dipteran.simulate DOP853 (numba kernel)", ours_t, ours.nfev,
            np.abs(ours.y[-1] - ref).max(), base=sp_t)
        print(f"  {'':<44s} speed-up over solve_ivp with the numba RHS: {jit_t / ours_t:.1f}x")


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


def ensemble():
    n_side, T = 100, 20 * PERIOD
    dt = PERIOD / 100
    th0, om0 = np.meshgrid(np.linspace(-np.pi, np.pi, n_side, endpoint=False) + 0.013,
                           np.linspace(-1.5, 1.5, n_side))
    y0s = np.column_stack([th0.ravel(), om0.ravel()])
    N, steps = len(y0s), int(round(T / dt))
    threads = numba.get_num_threads()
    print(f"\n(b) ensemble of {N:,d} trajectories, 20 forcing periods (T = {T:.2f}), RK4 with "
          f"dt = period/100 ({steps} steps)")
    sub = np.arange(0, N, 10)                  # errors on every 10th run (1,000 runs)
    ref = D.simulate_ensemble(P, y0s[sub], T, method="dop853", rtol=1e-13, atol=1e-13).y_final
    D.simulate_ensemble(P, y0s[:8], T, dt=dt)
    ours_t, ours = best(lambda: D.simulate_ensemble(P, y0s, T, dt=dt), 3)
    err = np.abs(ours.y_final[sub] - ref).max()
    pars = np.tile(P.values(), (N, 1))
    np_t, np_y = best(lambda: numpy_rk4(pars, y0s, T, steps), 1)
    print(f"  {'':<44s} {'time':>13s} {'RHS evals':>11s} {'RHS/s':>12s}  {'error':>12s} speed-up")
    row("numpy RK4, vectorised over the ensemble", np_t, 4 * steps * N,
        np.abs(np_y[sub] - ref).max())
    # solve_ivp: the loosest tolerance that is as accurate as RK4, on 20 runs, scaled to N
    few = sub[:: len(sub) // 20][:20]
    fun = numpy_rhs()
    for tol in (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11):
        t0 = time.perf_counter()
        sols = [solve_ivp(fun, (0, T), y0s[i], method="DOP853", rtol=tol, atol=tol) for i in few]
        sp_t = (time.perf_counter() - t0) * N / len(few)
        sp_err = max(np.abs(s.y[:, -1] - ref[list(sub).index(i)]).max() for s, i in zip(sols, few))
        if sp_err <= np.abs(ours.y_final[few] - ref[[list(sub).index(i) for i in few]]).max():
            break
    row(f"solve_ivp DOP853 rtol=atol={tol:.0e}, x{N // len(few)} of 20", sp_t,
        sum(s.nfev for s in sols) * N // len(few), sp_err)
    row(f"dipteran.simulate_ensemble RK4 ({threads} threads)", ours_t, ours.nfev, err, base=np_t)
    print(f"  {'':<44s} per core: {ours.nfev / ours_t / threads:.3g} RHS/s;"
          f" speed-up over solve_ivp: {sp_t / ours_t:.0f}x; |numba - numpy RK4| = "
          f"{np.abs(ours.y_final - np_y).max():.1e}")
    tan_t, tan = best(lambda: D.simulate_ensemble(P, y0s, T, dt=dt, tangent=True), 2)
    print(f"  with the tangent-linear system (6 components): {tan_t * 1e3:.0f} ms, "
          f"{tan.nfev / tan_t / threads:.3g} RHS+tangent evals/s per core")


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


def main():
    print("dipteran integration kernels vs scipy.integrate.solve_ivp")
    print(f"  numpy {np.__version__}, scipy {scipy.__version__}, numba {numba.__version__}; "
          f"numba threads {numba.get_num_threads()} ({os.cpu_count()} cores); "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')} (no BLAS "
          f"call is timed: the numpy baseline is elementwise, single-threaded)")
    print(f"  prototype point {P}; load average at start {os.getloadavg()[0]:.2f}")
    single()
    ensemble()
    print(f"  (threading layer: {numba.threading_layer()})")
    compile_cost()


if __name__ == "__main__":
    main()
