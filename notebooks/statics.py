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
# # Statics of the dipteran flight robot (Han & Zhang, Sections 3–4)
#
# This notebook looks at the conservative system (11) at rest: the potential energy
# $PEN(\theta)$ (Eq. 12), the restoring moment $M_s = dPEN/d\theta$ (Eq. 13b), the stiffness
# $K = dM_s/d\theta$ (Eq. 18), and the equilibria $\theta_{1..4}$ of Eq. (17) with their kind
# (center or saddle, Eqs. 20–31).
#
# It first re-plots panels (b) and (d) of Figs. 2 and 4 from the tables the pipeline wrote
# (`results/data/*.csv`), then explores one parameter point and an $\alpha$ sweep of your
# choice. **Every number comes from the `dipteran` library** (`import dipteran as D`); the
# notebook only calls it and plots, it never re-implements the model.
#
# Change the parameters in the next cell and re-run.

# %%
from pathlib import Path

import numpy as np

alpha, beta, gamma = 1.0, 1.5, 0.0           # the parameter point (paper's prototype beta = 1.5)
alpha_sweep = np.linspace(0.05, 3.0, 119)    # alpha values of the bifurcation diagram
gamma_sweep = [0.0, 0.5]                     # one diagram per gravity ratio gamma
# Section 4: pitchforks, bifurcation sets, regions, linear stability
beta_diagram = 2.0                           # beta of the classified bifurcation diagram
gamma_plane = [0.0, 0.05, 0.5]               # one region map of the alpha-beta plane per gamma
plane = np.linspace(0.01, 3.0, 151)          # alpha (= beta) grid of the region maps
kappa, xi = 1.0, 0.1                         # inertia and damping ratio for the p-q plane

# the repo is the first folder, from here upwards, that holds the Snakefile
ROOT = next((d for d in [Path.cwd(), *Path.cwd().parents] if (d / "Snakefile").is_file()), None)
if ROOT is None:
    raise RuntimeError(f"no Snakefile above {Path.cwd()}: run this notebook inside the dipteran repo")
RESULTS = ROOT / "results"

# %%
from dataclasses import asdict

import matplotlib.pyplot as plt
import pandas as pd
from IPython.display import display

import dipteran as D

TICKS = (np.linspace(-np.pi, np.pi, 5), [r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"])
MARK = {"center": dict(marker="o", mfc="k", mec="k"), "saddle": dict(marker="o", mfc="w", mec="k")}

# %% [markdown]
# ## Figs. 2(b, d) and 4(b, d) from the committed tables
#
# Each CSV is tidy (`panel, series, x, y, z`): a curve is a series `alpha=...` with
# $x = \theta$, $y$ = value; an equilibrium marker is a series `alpha=...:kind:label`.
# Nothing is recomputed here. With the default `config/config.yaml`, $\beta = 1$ and panels
# (b) and (d) are $\gamma = 0.5$ and $\gamma = 0$.

# %%
QUANTITY = {"fig02": r"$PEN$", "fig04": r"$M_s$"}


def replot(name: str):
    csv = RESULTS / "data" / f"{name}.csv"
    if not csv.is_file():
        print(f"{csv} is missing: run the pipeline (snakemake results/data/{name}.csv) "
              f"to write it; skipping {name}.")
        return
    data = pd.read_csv(csv)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
    for ax, letter in zip(axes, "bd"):
        panel = data[data.panel == letter]
        curves = [s for s in panel.series.unique() if ":" not in s]   # alpha=..., in order
        for series, rows in panel.groupby("series", sort=False):
            if ":" in series:                                   # alpha=...:kind:label
                kind = series.split(":")[1]
                ax.plot(rows.x, rows.y, ls="none", ms=4, zorder=3, **MARK[kind])
            else:
                ax.plot(rows.x, rows.y, color=f"C{curves.index(series)}",
                        label=series.replace("alpha", r"$\alpha$"))
        ax.set(xlim=(-np.pi, np.pi), xlabel=r"$\theta$", title=f"{name} ({letter})")
        ax.set_xticks(*TICKS)
        ax.legend(ncol=2, fontsize="small")
    axes[0].set_ylabel(QUANTITY[name])
    fig.suptitle(f"{csv.relative_to(RESULTS.parent)}  (● center, ○ saddle)")
    fig.tight_layout()
    plt.show()


for name in QUANTITY:
    replot(name)

# %% [markdown]
# ## One parameter point through the library
#
# $PEN$, $M_s$ and $K$ over $\theta \in (-\pi, \pi)$ for the parameters above, with the
# equilibria marked. When $\alpha = \beta$ the spring length vanishes at $\theta = 0$: the
# moment jumps there and the library refuses to evaluate $M_s$ or $K$ at exactly
# $\theta = 0$ (it raises `ValueError`). The grid below has an even number of points, so it
# never contains $\theta = 0$, and in that case the curves are drawn either side of it.

# %%
p = D.Params(alpha, beta, gamma)
theta = np.linspace(-np.pi, np.pi, 722)[1:-1]       # open interval; an even count skips 0
segments = [theta]
if p.alpha == p.beta:                               # draw either side of the cusp apart
    segments = [theta[theta < 0], theta[theta > 0]]
    print(f"alpha = beta = {alpha}: theta = 0 is a cusp (the moment jumps), not on the grid")
eqs = D.equilibria(p)

fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
for ax, fn, label in zip(axes, [D.potential, D.moment, D.stiffness], ["$PEN$", "$M_s$", "$K$"]):
    for th in segments:
        ax.plot(th, fn(th, p), color="C0")
    ax.axhline(0.0, color="0.7", lw=0.8)
    for e in eqs:
        if not e.cusp or fn is D.potential:             # M_s and K have no value at the cusp
            ax.plot([e.theta], fn(np.array([e.theta]), p), ls="none", ms=5, zorder=3,
                    **MARK[e.kind])
    ax.set(xlim=(-np.pi, np.pi), xlabel=r"$\theta$", ylabel=label)
    ax.set_xticks(*TICKS)
fig.suptitle(rf"$\alpha={alpha:g},\ \beta={beta:g},\ \gamma={gamma:g}$  (● center, ○ saddle)")
fig.tight_layout()
plt.show()

# %% [markdown]
# The equilibria in $(-\pi, \pi]$, labelled as in Eq. (17). `degenerate`: $K = 0$ and the kind
# was read from a higher Taylor term; `cusp`: $\alpha = \beta$ at $\theta = 0$, $K = -\infty$.

# %%
pd.DataFrame([asdict(e) for e in eqs],
             columns=["theta", "stiffness", "kind", "label", "degenerate", "cusp"])

# %% [markdown]
# ## Bifurcation diagram: equilibrium angles against $\alpha$
#
# For fixed $\beta$, each $\gamma$ of `gamma_sweep` gives one diagram (cf. Fig. 6(b, d)):
# centers filled, saddles open. The pitchfork branches $\theta_{3,4}$ leave $\theta_1 = 0$
# or $\theta_2 = \pi$ where the bifurcation set (24) is crossed.

# %%
fig, axes = plt.subplots(1, len(gamma_sweep), figsize=(5 * len(gamma_sweep), 3.8),
                         sharey=True, squeeze=False)
for ax, g in zip(axes[0], gamma_sweep):
    points = [(a, e.theta, e.kind) for a in alpha_sweep
              for e in D.equilibria(D.Params(float(a), beta, g))]
    sweep = pd.DataFrame(points, columns=["alpha", "theta", "kind"])
    for kind, rows in sweep.groupby("kind"):
        ax.plot(rows.alpha, rows.theta, ls="none", ms=3, label=kind, **MARK[kind])
    ax.set(xlabel=r"$\alpha$", title=rf"$\beta={beta:g},\ \gamma={g:g}$")
    ax.set_yticks(*TICKS)
    ax.legend(fontsize="small")
axes[0, 0].set_ylabel(r"equilibrium $\theta$")
fig.tight_layout()
plt.show()

# %% [markdown]
# ## The audit of the printed equations (12)–(31)
#
# How each printed equation of Sections 3–4 compares with the derivation (the pipeline's
# `results/tables/equation_audit.csv`).

# %%
audit_csv = RESULTS / "tables" / "equation_audit.csv"
if audit_csv.is_file():
    audit = pd.read_csv(audit_csv, dtype=str).fillna("")
    number = pd.to_numeric(audit.equation.str.extract(r"^(\d+)", expand=False), errors="coerce")
    with pd.option_context("display.max_colwidth", 80, "display.max_rows", 200):
        display(audit[number.between(12, 31)][["equation", "verdict", "note"]])
else:
    print(f"{audit_csv} is missing: run the pipeline (snakemake results/tables/equation_audit.csv) "
          f"to write it; skipping the audit table.")

# %% [markdown]
# ## Section 4: the region of the parameter point, and its structure
#
# `D.region(p)` names the region (I–IV, or B1/B2 exactly on a bifurcation set) and returns the
# equilibrium structure it was read from: IV = double well (centers $\theta_{3,4}$),
# I = single well at $\pi$, II/III = single well at 0 with $\alpha > \beta$ / $\alpha < \beta$.

# %%
r = D.region(p)
print(f"region {r.label}: centers {r.centers}, saddles {r.saddles}, degenerate {r.degenerate}")
print(f"K(0) = {r.K1:.6g}, K(pi) = {r.K2:.6g}")

# %% [markdown]
# ## Pitchforks located and classified
#
# `dipteran.bifurcation.sets.pitchforks` finds where the moment and the stiffness vanish together on a
# line through parameter space (here: $\alpha$ at $\beta$ = `beta_diagram`) and classifies each
# from the cubic Taylor coefficient $C$ of $M_s$: $C > 0$ is supercritical (the new pair are
# centers). The diagram marks them on the equilibria of `D.equilibria`.

# %%
from dipteran.bifurcation.sets import bifurcation_sets, pitchforks

fig, axes = plt.subplots(1, len(gamma_sweep), figsize=(5 * len(gamma_sweep), 3.8),
                         sharey=True, squeeze=False)
for ax, g in zip(axes[0], gamma_sweep):
    points = [(a, e.theta, e.kind) for a in alpha_sweep
              for e in D.equilibria(D.Params(float(a), beta_diagram, g))]
    sweep = pd.DataFrame(points, columns=["alpha", "theta", "kind"])
    for kind, rows in sweep.groupby("kind"):
        ax.plot(rows.alpha, rows.theta, ls="none", ms=3, label=kind, **MARK[kind])
    found = pitchforks(D.Params(1.0, beta_diagram, g), "alpha", alpha_sweep[0], alpha_sweep[-1])
    for f in found:
        ax.plot([f.value], [f.theta], marker="*", ms=12, mfc="C1", mec="k", ls="none")
    ax.set(xlabel=r"$\alpha$", title=rf"$\beta={beta_diagram:g},\ \gamma={g:g}$")
    ax.set_yticks(*TICKS)
    ax.legend(fontsize="small")
    display(pd.DataFrame([dict(gamma=g, set=f.set, theta=f.theta, alpha=f.value, cubic=f.cubic,
                               criticality=f.criticality, pair=f.pair_side) for f in found]))
axes[0, 0].set_ylabel(r"equilibrium $\theta$")
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Bifurcation sets and regions in the $\alpha$–$\beta$ plane
#
# B1 ($K(0) = 0$) and B2 ($K(\pi) = 0$), derived (the printed B2 of Eq. 24 has $-\gamma$),
# over the region map `dipteran.bifurcation.regions.region_map`; the star is the parameter point above
# (when its $\gamma$ is one of `gamma_plane`).

# %%
from dipteran.bifurcation.regions import region_map

COLORS = {"I": "#cfe3f3", "II": "#f6dcc0", "III": "#e4d4ee", "IV": "#d3ecd0", "B1": "k", "B2": "k"}
A, B = np.meshgrid(plane, plane)
fig, axes = plt.subplots(1, len(gamma_plane), figsize=(4.2 * len(gamma_plane), 4), squeeze=False)
for ax, g in zip(axes[0], gamma_plane):
    labels = region_map(A, B, g)
    for lab in np.unique(labels):
        sel = labels == lab
        ax.plot(A[sel], B[sel], ls="none", marker="s", ms=2, color=COLORS[lab], label=lab)
    for name, curves in bifurcation_sets(g, plane, plane).items():
        for c in curves:
            ax.plot(c[:, 0], c[:, 1], color="k" if name == "B1" else "C0", lw=1.5)
    if g == gamma:
        ax.plot([alpha], [beta], marker="*", ms=12, mfc="C3", mec="k")
    ax.set(xlabel=r"$\alpha$", ylabel=r"$\beta$", title=rf"$\gamma={g:g}$", aspect="equal")
    ax.legend(fontsize="small", markerscale=3, loc="upper left")
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Linear stability: the equilibria on the $p$–$q$ plane
#
# `dipteran.bifurcation.stability.linearize` evaluates the derived Jacobian of the damped system (10) at each
# equilibrium ($p = \mathrm{tr}\,J$, $q = \det J = K/\kappa$; Eqs. 25–27 print it without
# $\kappa$). With damping, $p$ stays 0 at $\theta = 0, \pi$.

# %%
from dipteran.bifurcation.stability import linearize

lin = linearize(D.Params(alpha, beta, gamma, kappa=kappa, xi=xi))
display(pd.DataFrame([dict(label=l.equilibrium.label, theta=l.equilibrium.theta, p=l.trace,
                           q=l.det, Delta=l.discriminant, kind=l.kind) for l in lin]))
