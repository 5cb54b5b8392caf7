"""The forced response of one well of the full model (10) by four routes, and the sweep jumps
explained by the continuation (the theory side of Fig. 24; Section 5.2).

  1. one-harmonic balance of the Duffing fit of the well (dipteran.forced.duffing.well_fit),
  2. H-harmonic balance of the full model, H from the convergence test (harmonic_balance),
  3. shooting + pseudo-arclength continuation with Floquet multipliers (forced), with the
     2T branches switched onto at each period doubling where the 1T orbit loses stability,
  4. brute-force up and down sweeps (sweep).

Each sweep jump is classified from the continuation: 'fold' (a fold of a shooting branch lies
within one sweep step of the jump's step), 'escape after period doubling' (the orbit the sweep followed lost
stability at a period doubling before the jump, and after the jump the sweep is in the other
well or moves across the saddle), or 'unexplained'.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dipteran.forced import duffing

from dipteran.forced import shooting as forced

from dipteran.forced import harmonic_balance

from dipteran.forced import sweep
from dipteran.integrate.simulate import simulate
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria


@dataclass(frozen=True)
class ClassifiedJump:
    """A sweep jump and its explanation: kind 'fold', 'escape after period doubling' or
    'unexplained'; at: the Omega0 of the fold or of the first period doubling that explains
    it; detail: one sentence."""

    direction: str
    jump: sweep.Jump
    kind: str
    at: float
    detail: str


@dataclass(frozen=True)
class ForcedResponse:
    """Everything the comparison figure draws, for parameters p and one well."""

    p: Params
    well: str
    fit: duffing.DuffingFit
    hb1_amplitude: np.ndarray        # the 1-HB curve of the fit: amplitudes ...
    hb1_Omega: np.ndarray            # ... their Omega0 (NaN: no solution) ...
    hb1_stable: np.ndarray           # ... and slow-flow stability
    H: int
    hb_decay: tuple                  # ((H, max |r(tau)|), ...) of the convergence test
    hb: tuple                        # harmonic_balance.HBBranch along each 1T branch
    branches: tuple                  # forced.OrbitBranch: 1T branches, then 2T branches
    sweeps: tuple                    # (up, down)
    jumps: tuple                     # ClassifiedJump
    saddle: float                    # the saddle between this well and the next (theta)


def _saddle(p: Params, center: float) -> float:
    """The saddle nearest to the well's center (the escape route)."""
    saddles = [e.theta for e in equilibria(p) if e.kind == "saddle"]
    saddles += [-np.pi] if any(abs(s - np.pi) < 1e-12 for s in saddles) else []
    return float(min(saddles, key=lambda s: abs(s - center)))


def _continue_from(p, y0, lo, hi, direction, ds_max):
    q = p.replace(Omega=hi if direction < 0 else lo)
    return forced.continue_orbits(q, "Omega", (lo, hi), y0, direction=direction, ds=ds_max / 2,
                                  ds_max=ds_max)


def _period_doubled(branch: forced.OrbitBranch, lo, hi, ds_max):
    """The 2T branches born at the period doublings where the 1T orbit loses stability (the
    other multiplier inside the unit circle), continued away from the bifurcation."""
    out = []
    for pd in branch.period_doublings:
        if np.min(np.abs(pd.multipliers)) >= 1:
            continue
        q0 = branch.p.replace(Omega=pd.value)
        w, v = np.linalg.eig(forced.strobe(q0, pd.y0)[1])
        vec = v[:, np.argmin(w.real)].real
        for side in (-1.0, 1.0):
            q = q0.replace(Omega=pd.value + side * 2e-3)
            try:
                orb = forced.periodic_orbit(q, pd.y0 + 0.05 * vec, period_multiple=2)
            except RuntimeError:
                continue
            one_T = forced.strobe(q, orb.y0, 1, tangent=False)[0]
            if np.max(np.abs(one_T - orb.y0)) < 1e-6 or not lo < q.Omega < hi:
                continue                     # converged back onto the 1T orbit
            out.append(forced.continue_orbits(q, "Omega", (lo, hi), orb, period_multiple=2,
                                              direction=side, ds=ds_max / 2, ds_max=ds_max))
            break
    return out


def classify(sw: sweep.Sweep, branches, step: float, saddle: float, center: float):
    """Explain each jump of sweep sw by the shooting branches (module docstring)."""
    folds = [f for b in branches for f in b.folds]
    pd1 = [d for b in branches if b.period_multiple == 1 for d in b.period_doublings
           if np.min(np.abs(d.multipliers)) < 1]             # where the 1T orbit loses stability
    pd2 = [d for b in branches if b.period_multiple == 2 for d in b.period_doublings]
    sense = 1.0 if sw.direction == "up" else -1.0
    side = np.sign(center - saddle)
    out = []
    for j in sw.jumps:
        lo, hi = sorted((j.Omega_before, j.Omega_after))
        near = [f for f in folds if lo - step - 1e-12 <= f.value <= hi + step + 1e-12]
        if near:
            f = min(near, key=lambda f: abs(f.value - 0.5 * (lo + hi)))
            where = ("lies in the step" if lo - 1e-12 <= f.value <= hi + 1e-12 else
                     "lies one step beyond (an early jump: the last state is outside the "
                     "basin of the orbit, which shrinks towards the fold)")
            out.append(ClassifiedJump(sw.direction, j, "fold", f.value,
                                      f"fold of the 1T branch at Omega0 = {f.value:.5f} {where} "
                                      f"{j.Omega_before:.4f} -> {j.Omega_after:.4f}"))
            continue
        i = j.index
        across = np.sign(sw.mean[i] - saddle) != side or \
            sw.theta_min[i] < saddle < sw.theta_max[i]
        passed = [d for d in pd1 if 0 < sense * (j.Omega_after - d.value) <= 11 * step]
        if passed and across:
            d = min(passed, key=lambda d: abs(d.value - j.Omega_after))
            cascade = [x.value for x in pd2 if 0 < sense * (j.Omega_after - x.value)
                       and sense * (x.value - d.value) > 0]
            extra = f", its 2T orbit period-doubles at {cascade[0]:.5f}" if cascade else ""
            out.append(ClassifiedJump(
                sw.direction, j, "escape after period doubling", d.value,
                f"the 1T orbit period-doubles at Omega0 = {d.value:.5f}{extra}; in the step "
                f"{j.Omega_before:.4f} -> {j.Omega_after:.4f} the response escapes over the "
                f"saddle theta = {saddle:.4g} (mean {j.mean_before:.3f} -> {j.mean_after:.3f})"))
            continue
        out.append(ClassifiedJump(sw.direction, j, "unexplained", float("nan"),
                                  "no fold in the step and no period doubling before it"))
    return out


def forced_response(p: Params, well: str, Omega_range, step: float = 0.005,
                    sweep_tol: float = 1e-8, max_periods: int = 1000,
                    jump_threshold: float = 0.05, hb_tol: float = 1e-6, H_max: int = 40,
                    ds_max: float = 0.01) -> ForcedResponse:
    """The four routes of the module docstring at p (its Omega is ignored) for the well whose
    center has the Eq. (17) label `well`, over Omega_range = (min, max)."""
    lo, hi = harmonic_balance.check_range(Omega_range, "Omega_range")
    if not 0 < step < (hi - lo) / 4:
        raise ValueError(f"step = {step!r}: must be in (0, (max - min)/4)")
    fit = duffing.well_fit(p, well)
    saddle = _saddle(p, fit.center)
    # 4. sweeps: up from the well's center, down from where the up sweep ended
    n = int(round((hi - lo) / step))
    grid = lo + (hi - lo) * np.arange(n + 1) / n
    up = sweep.frequency_sweep(p.replace(Omega=lo), grid, [fit.center, 0.0], sweep_tol,
                               max_periods, jump_threshold)
    down = sweep.frequency_sweep(p.replace(Omega=hi), grid[::-1], up.y0[-1], sweep_tol,
                                 max_periods, jump_threshold)
    # 3. shooting from both ends of the range (the second is skipped if the first reached it)
    first = _continue_from(p, down.y0[0], lo, hi, -1.0, ds_max)
    ones = [first]
    low = forced.periodic_orbit(p.replace(Omega=lo), up.y0[0])
    if not (abs(first.values[-1] - lo) < 1e-9 and np.max(np.abs(first.y0[-1] - low.y0)) < 1e-6):
        ones.append(_continue_from(p, low.y0, lo, hi, +1.0, ds_max))
    branches = ones + [b2 for b in ones for b2 in _period_doubled(b, lo, hi, ds_max)]
    # 2. H-harmonic balance: H from the convergence test at the largest 1T orbit, then
    #    continued along each 1T branch from its first point (steps up to 2 ds_max)
    k = int(np.argmax(first.fundamental))
    q = first.params_at(k)
    H, _, decay = harmonic_balance.converged_harmonics(
        q, shooting_coefficients(q, first.y0[k], 1), hb_tol, H_max)
    hb = []
    for b in ones:
        q0 = b.params_at(0)
        start = harmonic_balance.solve(q0, H, shooting_coefficients(q0, b.y0[0], H))
        hb.append(harmonic_balance.continue_hb(q0, H, start, (lo, hi), ds=ds_max,
                                               ds_max=2 * ds_max,
                                               direction=np.sign(b.values[1] - b.values[0])))
    # 1. one-harmonic balance of the Duffing fit
    A = np.linspace(1e-3, 1.5 * max(np.max(b.fundamental) for b in ones), 1500)
    om_lo, om_hi, st_lo, st_hi = fit.response(p.M0, A)
    jumps = tuple(classify(up, branches, step, saddle, fit.center)
                  + classify(down, branches, step, saddle, fit.center))
    return ForcedResponse(p, well, fit, np.concatenate([A, A[::-1]]),
                          np.concatenate([om_lo, om_hi[::-1]]),
                          np.concatenate([st_lo, st_hi[::-1]]), H, tuple(decay), tuple(hb),
                          tuple(branches), (up, down), jumps, saddle)


def shooting_coefficients(p: Params, y0, H: int) -> np.ndarray:
    """Fourier coefficients (harmonic_balance layout, H harmonics) of theta along the orbit
    from y0 over one forcing period (the HB start from a shooting orbit)."""
    return harmonic_balance.coefficients(
        lambda tau: simulate(p, y0, 2 * np.pi / p.Omega, t_eval=tau / p.Omega,
                                    rtol=forced.RTOL, atol=forced.ATOL).theta, H)


# -- the forced-response cases as a chunked sweep (pipeline.chunks): one case per item ------
# A case is the unit: its up sweep hands its last state to the down sweep, and the shooting
# continuation starts from the sweeps' states, so one case cannot be split without changing it.
def case_params(case: dict) -> Params:
    """The model point of a case block {alpha, beta, gamma, kappa, xi, M0, Omega: {min}}."""
    return Params(case["alpha"], case["beta"], case["gamma"], case["kappa"], xi=case["xi"],
                  M0=case["M0"], Omega=case["Omega"]["min"])


def case_responses(cfg: dict, lo: int, hi: int) -> list[ForcedResponse]:
    """The ForcedResponse of cases lo..hi-1 of a block {cases, sweep, hb_tol, H_max, ds_max}."""
    sw = cfg["sweep"]
    return [forced_response(case_params(c), c["well"], (c["Omega"]["min"], c["Omega"]["max"]),
                            step=sw["step"], sweep_tol=sw["tol"], max_periods=c["max_periods"],
                            jump_threshold=sw["jump_threshold"], hb_tol=cfg["hb_tol"],
                            H_max=cfg["H_max"], ds_max=cfg["ds_max"])
            for c in cfg["cases"][lo:hi]]
