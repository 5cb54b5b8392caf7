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
# # Free vibration of the dipteran flight robot (Han & Zhang, Sections 3.3, 5.1 and 5.3)
#
# This notebook looks at the conservative system (11), $\kappa\ddot\theta = -PEN'(\theta)$. It
# covers the Hamiltonian $H = \kappa\omega^2/2 + PEN(\theta)$ (Eq. 14) and its phase portraits
# (Fig. 5), the exact period of every orbit (the integral behind Eqs. 32 and 37–41), and the
# backbones (Fig. 14). It also compares the model with the cubic and pendulum approximations of
# Section 5.3 and their exact Jacobi-elliptic solutions, and with the printed forms (33)–(35).
#
# It first re-plots Figs. 5 and 14 from the tables the pipeline wrote (`results/data/*.csv`).
# Then it explores the parameter point of the next cell through the library: `dipteran.period`,
# `dipteran.free.conservative`, `dipteran.free.elliptic` and `dipteran.audit.free`. **Every number comes
# from the library**, and the notebook only calls it and plots.
#
# Change the parameters in the next cell and re-run.

# %%
from pathlib import Path

import numpy as np

alpha, beta, gamma, kappa = 1.0, 1.5, 0.0, 1.0   # the parameter point (prototype: region IV)
initial = [(0.5, 0.0), (0.0, 0.2), (np.pi, 0.4)]  # (theta0, omega0) whose orbits are shown
T_end = 30.0                                      # length of the time histories

# the repo is the first folder, from here upwards, that holds the Snakefile
ROOT = next((d for d in [Path.cwd(), *Path.cwd().parents] if (d / "Snakefile").is_file()), None)
if ROOT is None:
    raise RuntimeError(f"no Snakefile above {Path.cwd()}: run this notebook inside the dipteran repo")
RESULTS = ROOT / "results"

# %%
import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import display

import dipteran as D
from dipteran.free import conservative
from dipteran.free import elliptic
from dipteran.audit import engine as audit_engine
from dipteran.free.printed_recipe import printed_recipe

TICKS = (np.linspace(-np.pi, np.pi, 5), [r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"])
STYLE = {"small": "--", "middle": "-.", "separatrix": "-.", "large": "-"}

# %% [markdown]
# ## Figs. 5 and 14 from the committed tables
#
# Each CSV is tidy (`panel, series, x, y, z`). In Fig. 5 the phase-portrait panels (b, d, f, h)
# hold one series `family:H=...` per orbit, with $x = \theta$, $y = \omega$ and $z = H$. In
# Fig. 14 the panels (a, b) hold `alpha=..,beta=..:kind` with $x = \Omega$ and
# $y = A_f$. Nothing is recomputed here.

# %%
def replot_fig05():
    csv = RESULTS / "data" / "fig05.csv"
    if not csv.is_file():
        print(f"{csv} is missing: run the pipeline (snakemake results/data/fig05.csv); skipping.")
        return
    data = pd.read_csv(csv)
    fig, axes = plt.subplots(1, 4, figsize=(15, 3.4), sharey=False)
    for ax, letter in zip(axes, "bdfh"):
        for series, rows in data[data.panel == letter].groupby("series", sort=False):
            family = series.split(":")[0]
            if family in STYLE:
                ax.plot(rows.x, rows.y, STYLE[family], lw=1)
        ax.set(xlim=(-np.pi, np.pi), xlabel=r"$\theta$", title=f"fig05 ({letter})")
        ax.set_xticks(*TICKS)
    axes[0].set_ylabel(r"$\omega$")
    fig.tight_layout()
    plt.show()


def replot_fig14():
    csv = RESULTS / "data" / "fig14.csv"
    if not csv.is_file():
        print(f"{csv} is missing: run the pipeline (snakemake results/data/fig14.csv); skipping.")
        return
    data = pd.read_csv(csv)
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    for ax, letter in zip(axes, "ab"):
        for series, rows in data[data.panel == letter].groupby("series", sort=False):
            ls = "--" if series.startswith("as printed") else \
                {"in-well": "-", "cross-well": "-.", "rotation": ":"}[series.split(":")[-1]]
            ax.plot(rows.x, rows.y, ls, label=series)
        ax.set(xlabel=r"$\Omega$", ylabel=r"$A_f$", title=f"fig14 ({letter})", xlim=(0, None))
        ax.legend(fontsize=6)
    fig.tight_layout()
    plt.show()


replot_fig05()
replot_fig14()

# %% [markdown]
# ## The parameter point: equilibria, separatrix levels and orbits
#
# The separatrix levels are the energies $PEN(\theta_s)$ of the saddles. An orbit below the
# lowest level that bounds its well stays *in-well*. One between two levels goes *cross-well*.
# One above all levels *rotates*. `dipteran.period` reports the kind with the period. On a
# separatrix it raises `ValueError` (infinite period).

# %%
p = D.Params(alpha, beta, gamma, kappa)
levels = conservative.separatrix_energies(p)
print("equilibria:", [(round(e.theta, 6), e.kind) for e in D.equilibria(p)])
print("separatrix levels H_s:", levels)
orbits = [D.period(p, th0, w0) for th0, w0 in initial]
pd.DataFrame([dict(theta0=o.theta0, omega0=o.omega0, H=o.energy, kind=o.kind, period=o.period,
                   frequency=o.frequency, amplitude=o.amplitude) for o in orbits])

# %% [markdown]
# Near a separatrix the period grows like $-c\log|H - H_s|$. Here
# $c = \sum n\sqrt{\kappa/|K_s|}$ over the saddles the orbit passes near, $n$ times per period.
# The slope from two exact periods matches the library's $c$:

# %%
orb_near = D.period(p, *initial[0])
H_s, c = conservative.separatrix_log_slope(p, orb_near)
print(f"nearest level H_s = {H_s:.6g}, predicted slope c = {c:.6g}")

# %% [markdown]
# ## The backbones of this point
#
# Every branch, each point from the exact period. The small-amplitude end is
# $\Omega_n = \sqrt{K/\kappa}$ (Eq. 36).

# %%
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 3.8))
for b in conservative.backbones(p, points=6, closest=1e-4):
    ls = {"in-well": "-", "cross-well": "-.", "rotation": ":"}[b.kind]
    ax1.plot(b.frequency, b.amplitude, ls, label=b.kind)
    ax2.plot(b.energy, b.frequency, ls, label=b.kind)
for H in levels:
    ax2.axvline(H, color="0.6", lw=0.8)
ax1.set(xlabel=r"$\Omega$", ylabel=r"$A_f$", xlim=(0, None))
ax2.set(xlabel=r"$H$", ylabel=r"$\Omega$")
ax1.legend()
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Time histories: full model, exact elliptic solution of an approximation, printed form
#
# The full model is integrated (`conservative.trajectory`, which uses `dipteran.simulate`).
# The approximation that fits the point's structure gives its exact Jacobi-elliptic solution
# from the same start (`dipteran.free.elliptic`): the double-well Duffing (50) in region IV, the
# soft Duffing (60) for a single well at 0. The printed forms (33)–(35) are evaluated as printed.

# %%
T = np.linspace(0.0, T_end, 601)
region = D.equilibria(p)
double_well = any(e.label == "theta3" and e.kind == "center" for e in region)
approx = elliptic.double_well_duffing(p) if double_well else (
    elliptic.soft_duffing(p) if any(e.label == "theta1" and e.kind == "center" for e in region)
    else None)
number = "35" if double_well else "33"
th0, w0 = initial[0]
th_full, _ = conservative.trajectory(p, th0, w0, T)
plt.figure(figsize=(9, 3.4))
plt.plot(T, th_full, label="full model (11), integrated")
if approx is not None:
    try:
        plt.plot(T, approx.solution(th0, w0).theta_values(T), ":", label=f"{approx.name}, exact")
    except ValueError as err:          # e.g. outside the soft well: unbounded
        print(err)
form = elliptic.printed_solution(number, p, th0, w0)
plt.plot(T, form.theta(T), "--", label=f"as printed, Eq. ({number}), k = {form.k:.3g}")
plt.xlabel("$T$")
plt.ylabel(r"$\theta$")
plt.legend(fontsize=7)
plt.show()

# %% [markdown]
# ## The printed recipe (37)–(41) against the exact period
#
# (38) gives the turning points, (37) the integral between them, (40) calls that the period,
# and (41) the frequency. The recipe needs γ = 0 and an in-well orbit of region IV. The exact
# period is twice the integral.

# %%
try:
    E = orbits[0].energy
    recipe = printed_recipe(p, E)
    print(f"H = {E:.6g}: printed T_fin - T_ini = {recipe['T']:.10g}, exact period "
          f"{orbits[0].period:.10g}, ratio {orbits[0].period / recipe['T']:.6g}")
except ValueError as err:
    print(err)

# %% [markdown]
# ## The audit of Eqs. (32)–(43), (50)–(52), (55)–(57) and (60)–(62)
#
# The verdicts, decided by `dipteran.audit.engine` from the evidence of `dipteran.audit.free`
# (the same rows as in the pipeline's `results/tables/equation_audit.csv`, fewer random points).

# %%
evidence = pd.DataFrame([r.as_dict() for r in audit_engine.section_rows("free")])
with pd.option_context("display.max_colwidth", 120, "display.max_rows", 100):
    display(evidence[["equation", "verdict", "counterexample"]])
