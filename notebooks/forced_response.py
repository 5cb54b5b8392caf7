# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Forced response of the dipteran flight robot (Han & Zhang, Section 5.2 and Fig. 24)
#
# The forced system (10), $\kappa\ddot\theta + C(\theta)\dot\theta + M_s(\theta) =
# M_0\sin(\Omega_0 T + \varphi)$, in one well, by four routes:
#
# 1. the one-harmonic balance of the Duffing approximation (44), derived (Eqs. 46–49 corrected);
# 2. the $H$-harmonic balance of the full model (alternating frequency–time);
# 3. periodic orbits by shooting, continued in $\Omega_0$, with Floquet stability;
# 4. brute-force up and down sweeps, whose jumps the continuation explains.
#
# It re-plots Fig. 15 and `ext_forced_response` from the committed tables, then runs the four
# routes for the parameters of the next cell. **Every number comes from the `dipteran`
# library**; the notebook only calls it and plots.

# %%
from pathlib import Path

import numpy as np

alpha, beta, gamma, kappa = 1.0, 1.5, 0.0, 1.0   # the paper's prototype (region IV, double well)
xi, M0 = 0.02, 0.015                              # damping ratio and forcing amplitude
well = "theta3"                                   # the well: an Eq. (17) label of a center
Omega_range = (0.6, 1.2)                          # sweep and continuation range of Omega0
sweep_step = 0.01                                 # coarser than the figure's 0.005, to be quick

ROOT = next((d for d in [Path.cwd(), *Path.cwd().parents] if (d / "Snakefile").is_file()), None)
if ROOT is None:
    raise RuntimeError(f"no Snakefile above {Path.cwd()}: run this notebook inside the dipteran repo")
RESULTS = ROOT / "results"

# %%
import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import display

import dipteran as D
from dipteran.forced import duffing
from dipteran.audit import engine as audit_engine
from dipteran.forced import harmonic_balance
from dipteran.forced.routes import forced_response

# %% [markdown]
# ## Fig. 15 slices and the forced response, from the committed tables
#
# Tidy CSVs (`panel, series, x, y, z`). In `fig15.csv`, panels e–h are slices at fixed
# $\xi$: `derived:xi=...` (z = 1 stable, 0 unstable) and `printed47:xi=...` (Eq. 47 as
# printed). In `ext_forced_response.csv` the series are `<case>:<route>...` (see its caption).

# %%
def table(name):
    csv = RESULTS / "data" / f"{name}.csv"
    if not csv.is_file():
        print(f"{csv} is missing: run the pipeline (snakemake results/data/{name}.csv); skipping.")
        return None
    return pd.read_csv(csv)


fig15 = table("fig15")
if fig15 is not None:
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.5), sharey=True)
    for ax, letter in zip(axes, "efgh"):
        for series, rows in fig15[fig15.panel == letter].groupby("series", sort=False):
            if series.startswith("derived"):
                ax.plot(rows.x, np.where(rows.z > 0, rows.y, np.nan), "-", label=series)
                ax.plot(rows.x, np.where(rows.z > 0, np.nan, rows.y), ":", color="0.5")
            else:
                ax.plot(rows.x, rows.y, "--", lw=0.8, label=series.replace("printed47", "as printed (47)"))
        ax.set(xlabel="$s$", title=f"fig15 ({letter})", ylim=(0, 5))
    axes[0].set_ylabel("$A_p$")
    axes[0].legend(fontsize="x-small")
    plt.show()

ext = table("ext_forced_response")
if ext is not None:
    fig, ax = plt.subplots(figsize=(7, 4))
    for series, rows in ext[ext.series.str.match(r"prototype:(shooting_T\d:\d|sweep_(up|down))$")].groupby("series"):
        style = dict(ls="none", marker="^" if "up" in series else "v", ms=3) if "sweep" in series else {}
        ax.plot(rows.x, rows.y, label=series, **style)
    ax.set(xlabel=r"$\Omega_0$", ylabel="fundamental amplitude", title="ext_forced_response: prototype")
    ax.legend(fontsize="x-small")
    plt.show()

# %% [markdown]
# ## The Duffing fit of the well, and its one-harmonic balance
#
# $\Omega_n^2 = K(\theta_c)$, $\varepsilon$ from the Taylor series of the derived moment
# (Lindstedt–Poincaré, with the quadratic term of an off-centre well), the damping from the
# Taylor series of $C(\theta)$. The printed (44) states $\varepsilon = -K/\pi$: see the audit
# table at the end.

# %%
p = D.Params(alpha, beta, gamma, kappa, xi=xi, M0=M0, Omega=Omega_range[0])
fit = duffing.well_fit(p, well)
fit

# %% [markdown]
# ## The four routes, and the sweep jumps explained
#
# `forced_response` runs the sweeps (up from the well's center, down from where the up sweep
# ended), continues the shooting orbits from both ends of the range (and the 2T orbits born at
# period doublings), chooses $H$ by the convergence test, continues the $H$-harmonic balance,
# and classifies every jump: a fold within the step, or an escape after period doubling.

# %%
r = forced_response(p, well, Omega_range, step=sweep_step)
print(f"H = {r.H}; residual decay (H, max|r|):", [(h, f"{v:.1e}") for h, v in r.hb_decay])
for j in r.jumps:
    print(f"{j.direction:>4} sweep, {j.kind}: {j.detail}")

# %%
fig, (ax, bx) = plt.subplots(1, 2, figsize=(14, 4.5))
ok = np.isfinite(r.hb1_Omega)
ax.plot(r.hb1_Omega[ok], np.where(r.hb1_stable[ok], r.hb1_amplitude[ok], np.nan), color="0.5",
        label="1-HB of the Duffing fit")
for b in r.branches:
    c = "C0" if b.period_multiple == 1 else "C2"
    ax.plot(b.values, np.where(b.stable, b.fundamental, np.nan), "-", color=c, lw=1.8,
            label=f"shooting {b.period_multiple}T (stable)")
    ax.plot(b.values, np.where(b.stable, np.nan, b.fundamental), ":", color=c)
    for f in b.folds:
        ax.plot(f.value, f.fundamental, "kx")
    for d in b.period_doublings:
        ax.plot(d.value, d.fundamental, "kD", mfc="w")
for h in r.hb:
    ax.plot(h.Omega, h.fundamental, "o", ms=3, mfc="none", color="C1")
for sw, m in zip(r.sweeps, "^v"):
    ax.plot(sw.Omega, sw.fundamental, m, ms=3, ls="none", label=f"sweep {sw.direction}")
ax.set(xlabel=r"$\Omega_0$", ylabel="fundamental amplitude", xlim=Omega_range)
ax.legend(fontsize="x-small")
for b in r.branches:
    real = np.all(np.abs(b.multipliers.imag) < 1e-9, axis=1)
    bx.plot(b.values[real], b.multipliers[real].real, ".", ms=2)
    bx.plot(b.values[~real], np.abs(b.multipliers[~real, 0]), ".", ms=2, color="0.6")
bx.axhline(1, color="k", lw=0.6)
bx.axhline(-1, color="k", lw=0.6)
bx.set(ylim=(-1.6, 1.6), xlabel=r"$\Omega_0$", ylabel=r"Floquet multipliers")
plt.show()

# %% [markdown]
# ## One orbit by shooting, and its Floquet multipliers
#
# `D.periodic_orbit(p, guess)` polishes an orbit by Newton on the stroboscopic map, with the
# monodromy from the tangent-linear kernel; the product of the multipliers is
# $\exp(-\int C/\kappa\, dT)$ (Liouville).

# %%
b0 = r.branches[0]
k = int(np.argmax(b0.fundamental))
orb = D.periodic_orbit(b0.params_at(k), b0.y0[k])
print(f"Omega0 = {orb.p.Omega:.6f}: y0 = {orb.y0}, |P(y0) - y0| = {orb.residual:.1e}, "
      f"multipliers {np.round(orb.multipliers, 6)}, stable {orb.stable}")

# %% [markdown]
# ## The audit of Eqs. (44)–(49) and the backbone
#
# Printed against derived, with amplitudes from both against simulations of (44) (and, for the
# side definitions, the exact free period of the full model).

# %%
with pd.option_context("display.max_colwidth", 200):
    display(pd.DataFrame([r.as_dict() for r in audit_engine.section_rows("forced")]))
