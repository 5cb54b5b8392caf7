"""Extension: errors of the elliptic forms against the full model (11).  For each parameter
point and normalised energy s = (H - H_min)/(H_s - H_min) (H_s the lowest separatrix level),
the full model starts at rest at its outer turning point; its period comes from quadrature
(dipteran.period) and from event-located integration, its motion theta(T) from integration.
From the same start: the exact elliptic solutions of the approximations (50), (55), (60)
(dipteran.free.elliptic) and the printed forms (33)-(35) as printed.  Errors: the period ratio
T_form/T_full and max |theta_form - theta_full| over one period of the full model, divided by
its amplitude.  The configured levels s are marked and tabulated; the curves are dense in s
and break at s = 1 and where a form changes its Jacobi kind (its own separatrix, where its
period diverges).  `table` turns the figure's tidy CSV into results/tables/elliptic_vs_full.csv."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.ticker import LogFormatterSciNotation, LogLocator, NullFormatter
from scipy.optimize import brentq

from dipteran.free import elliptic

from dipteran.pipeline import plotting
from dipteran.free.conservative import orbit, separatrix_energies, trajectory
from dipteran.free.printed_recipe import ode_period
from dipteran.core.params import Params
from dipteran.statics.landscape import equilibria, potential

SECTION = "Section 5.1: free vibration"
#: form name -> (label, builder of the solution from (p, theta0)), the printed ones dashed
APPROXIMATIONS = {"duffing": ("double-well Duffing (50), exact", elliptic.double_well_duffing),
                  "soft_duffing": ("soft Duffing (60), exact", elliptic.soft_duffing),
                  "pendulum": ("pendulum (55), exact", elliptic.pendulum)}
MARKERS = {"duffing": "o", "soft_duffing": "s", "pendulum": "^", "33": "v", "34": "D", "35": "x"}
COLORS = {"duffing": "C0", "soft_duffing": "C0", "pendulum": "C1", "33": "C2", "34": "C1",
          "35": "C2"}
#: log-spaced levels per curve over the configured range (plus clusters at the breaks)
DENSE = 40


def _label(form: str) -> str:
    return APPROXIMATIONS[form][0] if form in APPROXIMATIONS else f"as printed, Eq. ({form})"


def _start(p: Params, s: float):
    """(theta0, H, full orbit): rest at the outer turning point of the orbit at level s (the
    root of PEN = H beyond the center theta_c >= 0)."""
    c = [e for e in equilibria(p) if e.kind == "center" and e.theta >= 0][0]
    V = lambda x: float(potential(np.array(x), p))
    H = V(c.theta) + s * (separatrix_energies(p)[0] - V(c.theta))
    # the root lies before the first saddle beyond the center that is above H (a step scan
    # would step over the narrow hump of a level just below a separatrix)
    beyond = sorted(abs(e.theta) for e in equilibria(p)
                    if e.kind == "saddle" and abs(e.theta) > c.theta and V(abs(e.theta)) > H)
    hi = beyond[0] if beyond else c.theta + 1e-3
    while V(hi) < H:
        hi += 1e-2
    th0 = brentq(lambda x: V(x) - H, c.theta, hi, xtol=1e-15, rtol=1e-15)
    return th0, H, orbit(p, th0, 0.0)


def compare(p: Params, forms, s: float, samples: int, integrate: bool = True) -> list[dict]:
    """One row per form at level s (see the module docstring); integrate = False skips the
    full model's event-located period (the check of the quadrature, NaN then)."""
    th0, H, full = _start(p, s)
    T_ode = ode_period(p, th0, full.period) if integrate else np.nan
    times = np.linspace(0.0, full.period, samples)
    th_full, _ = trajectory(p, th0, 0.0, times)
    rows = []
    for form in forms:
        if form in APPROXIMATIONS:
            sol = APPROXIMATIONS[form][1](p).solution(th0, 0.0)
            period, th = sol.period, sol.theta_values(times)
            modulus, kind = float(sol.m), sol.kind
        else:
            sol = elliptic.printed_solution(form, p, th0, 0.0)
            period, th, modulus, kind = sol.period, sol.theta(times), sol.k, sol.kind
        rows.append(dict(alpha=p.alpha, beta=p.beta, s=s, H=H, theta0=th0, form=form,
                         kind=kind, full_kind=full.kind, modulus=modulus,
                         T_full_quadrature=full.period, T_full_integration=T_ode,
                         T_form=period, period_ratio=period / full.period,
                         max_theta_error=float(np.max(np.abs(th - th_full)) / full.amplitude)))
    return rows


def _kind(p: Params, form: str, s: float) -> str:
    """The Jacobi form (dn, cn, sn, ...) of `form` started at the model's turning point of s."""
    th0 = _start(p, s)[0]
    if form in APPROXIMATIONS:
        return APPROXIMATIONS[form][1](p).solution(th0, 0.0).kind
    return elliptic.printed_solution(form, p, th0, 0.0).kind


def _breaks(p: Params, forms, rows: pd.DataFrame) -> list[float]:
    """Where a curve is undefined: s = 1 (the model's separatrix, its period diverges) and
    each s where a form changes its Jacobi kind (e.g. the Duffing (50) from dn to cn at its
    own separatrix, where its period diverges), bisected to 1e-12 in s."""
    out = [1.0]
    for form in forms:
        r = rows[rows.form == form].sort_values("s")
        for (s0, k0), (s1, k1) in zip(zip(r.s, r.kind), zip(r.s[1:], r.kind[1:])):
            if k0 == k1 or (s0 < 1 < s1):
                continue
            while s1 - s0 > 1e-12:
                mid = 0.5 * (s0 + s1)
                s0, s1 = (mid, s1) if _kind(p, form, mid) == k0 else (s0, mid)
            out.append(0.5 * (s0 + s1))
    return sorted(set(out))


def _dense(p: Params, forms, s_cfg, samples: int) -> pd.DataFrame:
    """The curves: rows on DENSE log-spaced levels over the configured range, then levels
    clustered logarithmically (1e-1 ... 1e-7 relative) on both sides of each break, and a
    NaN row at each break so that the lines stop there."""
    top = max(s_cfg) if len(separatrix_energies(p)) > 1 else 1.0
    base = np.geomspace(min(s_cfg), top, DENSE)
    base = base[(base < 1 - 1e-9) | (base > 1 + 1e-9)]
    rows = pd.DataFrame([r for s in base for r in compare(p, forms, s, samples, False)])
    breaks = _breaks(p, forms, rows)
    near = [b * (1 + sign * 10.0**-k) for b in breaks for sign in (-1, 1) for k in range(1, 8)]
    near = [x for x in near if min(s_cfg) < x < top and x not in set(base)]
    rows = pd.concat([rows, pd.DataFrame([r for s in near
                                          for r in compare(p, forms, s, samples, False)])])
    gaps = pd.DataFrame([dict(s=b, form=f) for b in breaks if b < top for f in forms])
    return pd.concat([rows, gaps], ignore_index=True).sort_values("s", kind="stable")


def _log_ticks(ax):
    """Major ticks at 1, 2, 5 x 10^k on the log y axis, all labelled (a range of less than a
    decade has no labelled power of ten)."""
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(LogFormatterSciNotation(labelOnlyBase=False))
    ax.yaxis.set_minor_formatter(NullFormatter())


def run(cfg: dict, out: dict):
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(2, len(cfg["points"]), figsize=(9.5, 8.2), squeeze=False)
        for col, point in enumerate(cfg["points"]):
            p = Params(point["alpha"], point["beta"], cfg["gamma"], cfg["kappa"])
            levels = [s for s in cfg["s"] if s < 1 or len(separatrix_energies(p)) > 1]
            rows = pd.DataFrame([r for s in levels
                                 for r in compare(p, point["forms"], s, cfg["samples"])])
            la, lb = point["letters"]
            tag = f"alpha={p.alpha:g},beta={p.beta:g}"
            full = rows.drop_duplicates("s")
            frames.append(plotting.tidy(la, f"full:{tag}:period", full.s, full.T_full_quadrature,
                                        full.T_full_integration))
            dense = _dense(p, point["forms"], cfg["s"], cfg["samples"])
            for form in point["forms"]:
                r, d = rows[rows.form == form], dense[dense.form == form]
                style = plotting.PRINTED_STYLE if form not in APPROXIMATIONS else dict(ls="-")
                kw = dict(color=COLORS[form], **style)
                for ax, y in ((axes[0, col], "period_ratio"), (axes[1, col], "max_theta_error")):
                    ax.plot(d.s, d[y], **kw)                      # the curve, broken at NaN
                    ax.plot(r.s, r[y], ls="none", marker=MARKERS[form], ms=3.5,
                            color=COLORS[form])                  # the tabulated levels
                for ax in axes[:, col]:
                    ax.plot([], [], marker=MARKERS[form], ms=3.5, label=_label(form), **kw)
                frames += [plotting.tidy(la, f"{form}:{tag}:period_ratio", r.s, r.period_ratio,
                                         r.T_form),
                           plotting.tidy(lb, f"{form}:{tag}:theta_error", r.s, r.max_theta_error,
                                         r.modulus),
                           plotting.tidy(la, f"{form}:{tag}:period_ratio_curve", d.s,
                                         d.period_ratio, d.T_form),
                           plotting.tidy(lb, f"{form}:{tag}:theta_error_curve", d.s,
                                         d.max_theta_error, d.modulus)]
            kinds = ", ".join(f"s {'<' if k == 'in-well' else '>'} 1: {k}"
                              for k in full.full_kind.unique())
            for ax, letter, ylabel in ((axes[0, col], la, r"$T_\mathrm{form}/T_\mathrm{full}$"),
                                       (axes[1, col], lb, r"max$|\theta-\theta_\mathrm{full}|/A$")):
                ax.axvline(1.0, color="0.5", lw=0.8)
                ax.set(xscale="log", yscale="log", ylabel=ylabel,
                       xlim=(min(levels) / 1.2, 1.2 * max(max(levels), 1.0)),
                       xlabel=r"$s = (H-H_\min)/(H_s-H_\min)$",
                       title=rf"$\alpha={p.alpha:g},\ \beta={p.beta:g}$ ({kinds})")
                _log_ticks(ax)
                plotting.panel_letter(ax, letter)
            axes[0, col].axhline(1.0, color="0.5", lw=0.8)
            axes[1, col].legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize=7,
                                ncol=1)
        fig.suptitle(rf"$\gamma={cfg['gamma']:g},\ \kappa={cfg['kappa']:g}$; start at rest at "
                     r"the full model's outer turning point; full model by quadrature and "
                     r"integration")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])


def table(tidy: pd.DataFrame) -> pd.DataFrame:
    """The wide table of results/tables/elliptic_vs_full.csv from the figure's tidy CSV: one row
    per (alpha, beta, s, form) with both full-model periods, the form's period, the ratio, the
    waveform error and the form's modulus (m of the exact forms, printed k of (33)-(35))."""
    parts = tidy.series.str.split(":", expand=True)
    tidy = tidy.assign(form=parts[0], point=parts[1], what=parts[2])
    full = tidy[(tidy.form == "full") & (tidy.what == "period")].rename(
        columns={"y": "T_full_quadrature", "z": "T_full_integration"})
    ratio = tidy[tidy.what == "period_ratio"].rename(columns={"y": "period_ratio", "z": "T_form"})
    err = tidy[tidy.what == "theta_error"].rename(columns={"y": "max_theta_error",
                                                          "z": "modulus"})
    out = ratio.merge(err, on=["form", "point", "x"]).merge(
        full[["point", "x", "T_full_quadrature", "T_full_integration"]], on=["point", "x"])
    ab = out.point.str.extract(r"alpha=([\d.]+),beta=([\d.]+)").astype(float)
    out = out.assign(alpha=ab[0], beta=ab[1], s=out.x)
    cols = ["alpha", "beta", "s", "form", "T_full_quadrature", "T_full_integration", "T_form",
            "period_ratio", "max_theta_error", "modulus"]
    return out[cols].sort_values(["alpha", "beta", "form", "s"]).reset_index(drop=True)


def write_table(tidy_csv, out_csv):
    """results/tables/elliptic_vs_full.csv from results/data/ext_elliptic_error.csv."""
    tab = table(pd.read_csv(tidy_csv))
    plotting.write_text(out_csv, tab.to_csv(index=False, float_format="%.12g"))
    return tab
