"""Extension: errors of the elliptic forms against the full model (11).  For each parameter
point and normalised energy s = (H - H_min)/(H_s - H_min) (H_s the lowest separatrix level),
the full model starts at rest at its outer turning point; its period comes from quadrature
(dipteran.period) and from event-located integration, its motion theta(T) from integration.
From the same start: the exact elliptic solutions of the approximations (50), (55), (60)
(dipteran.free.elliptic) and the printed forms (33)-(35) as printed.  Errors: the period ratio
T_form/T_full and max |theta_form - theta_full| over one period of the full model, divided by
its amplitude.  `table` turns the figure's tidy CSV into results/tables/elliptic_vs_full.csv."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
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


def _label(form: str) -> str:
    return APPROXIMATIONS[form][0] if form in APPROXIMATIONS else f"as printed, Eq. ({form})"


def _start(p: Params, s: float):
    """(theta0, H, full orbit): rest at the outer turning point of the orbit at level s (the
    root of PEN = H beyond the center theta_c >= 0)."""
    c = [e for e in equilibria(p) if e.kind == "center" and e.theta >= 0][0]
    V = lambda x: float(potential(np.array(x), p))
    H = V(c.theta) + s * (separatrix_energies(p)[0] - V(c.theta))
    hi = c.theta + 1e-3
    while V(hi) < H:
        hi += 1e-2
    th0 = brentq(lambda x: V(x) - H, c.theta, hi, xtol=1e-15, rtol=1e-15)
    return th0, H, orbit(p, th0, 0.0)


def compare(p: Params, forms, s: float, samples: int) -> list[dict]:
    """One row per form at level s (see the module docstring)."""
    th0, H, full = _start(p, s)
    T_ode = ode_period(p, th0, full.period)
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


def run(cfg: dict, out: dict):
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(2, len(cfg["points"]), figsize=(9.0, 7.0), squeeze=False)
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
            for form in point["forms"]:
                r = rows[rows.form == form]
                style = plotting.PRINTED_STYLE if form not in APPROXIMATIONS else dict(ls="-")
                kw = dict(marker=MARKERS[form], ms=3.5, label=_label(form), **style)
                axes[0, col].plot(r.s, r.period_ratio, **kw)
                axes[1, col].plot(r.s, r.max_theta_error, **kw)
                frames += [plotting.tidy(la, f"{form}:{tag}:period_ratio", r.s, r.period_ratio,
                                         r.T_form),
                           plotting.tidy(lb, f"{form}:{tag}:theta_error", r.s, r.max_theta_error,
                                         r.modulus)]
            kinds = ", ".join(f"s {'<' if k == 'in-well' else '>'} 1: {k}"
                              for k in full.full_kind.unique())
            for ax, letter, ylabel in ((axes[0, col], la, r"$T_\mathrm{form}/T_\mathrm{full}$"),
                                       (axes[1, col], lb, r"max$|\theta-\theta_\mathrm{full}|/A$")):
                ax.axvline(1.0, color="0.5", lw=0.8)
                ax.set(xscale="log", yscale="log", ylabel=ylabel,
                       xlabel=r"$s = (H-H_\min)/(H_s-H_\min)$",
                       title=rf"$\alpha={p.alpha:g},\ \beta={p.beta:g}$ ({kinds})")
                plotting.panel_letter(ax, letter)
            axes[0, col].axhline(1.0, color="0.5", lw=0.8)
            axes[0, col].legend(loc="best", fontsize=6)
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
    full = tidy[tidy.form == "full"].rename(columns={"y": "T_full_quadrature",
                                                    "z": "T_full_integration"})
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
