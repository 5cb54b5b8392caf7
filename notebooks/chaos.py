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
# # Chaos thresholds of the dipteran flight robot (Han & Zhang, Section 5.3, Figs. 17, 19, 21)
#
# Melnikov theory: along a separatrix $(\theta_s, \omega_s)$ of the conservative system the
# energy balance $M(T_0) = -\xi J_c \pm M_0 F(\Omega_0)\{\cos,\sin\}(\Omega_0 T_0)$ has simple
# zeros (a transverse homoclinic or heteroclinic tangle, the route to chaos) when
# $M_0 > \xi R(\Omega_0)$, $R = J_c/|F|$, to first order in $(\xi, M_0)$.
#
# 1. the three approximations (50), (55), (60): thresholds as printed (Eqs. 54, 59, 64), corrected
#    (closed forms derived by residues), and by mpmath quadrature;
# 2. the exact threshold of the full model (10) on its own separatrices, by two routes.
#
# **Every number comes from the `dipteran` library**; the notebook only calls it and plots.

# %%
alpha, beta, gamma, kappa = 1.0, 1.5, 0.0, 1.0   # the paper's prototype (region IV, double well)
alpha_single, beta_single = 2.5, 1.0             # a single-well point (region II) for (55), (60)
Omega_grid = (0.05, 4.0, 80)                     # Omega_0 range and number of points
xi = 0.05                                        # damping ratio for M0_crit = xi R

# %%
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import sympy as sp
from IPython.display import Markdown, display

import dipteran as D
from dipteran.chaos import approximations as A
from dipteran.chaos import melnikov as M
from dipteran.chaos.melnikov_exact import melnikov, separatrix
from dipteran.core import printed

ROOT = next((d for d in [Path.cwd(), *Path.cwd().parents] if (d / "Snakefile").is_file()), None)
RESULTS = ROOT / "results" if ROOT else None
Om = np.linspace(*Omega_grid)
p = D.Params(alpha, beta, gamma, kappa)
q = D.Params(alpha_single, beta_single, gamma, kappa)

# %% [markdown]
# ## The corrected closed forms (derived by sympy) beside the printed ones

# %%
for key in A.KEYS:
    cf = M.closed_form(key)
    _, number, part = M.PRINTED[key]
    display(Markdown(f"**{key}**, Eq. ({A.EQUATION[key]}): corrected $M_0/\\xi_0 = "
                     f"{sp.latex(cf.ratio)}$; printed Eq. ({number}): "
                     f"$R = {sp.latex(printed.part(part).expr.rhs)}$"))

# %% [markdown]
# ## Thresholds at the model points: printed, corrected, mpmath quadrature, exact full model

# %%
rows = []
for key, point in (("duffing", p), ("pendulum", q), ("soft_duffing", q)):
    vals = A.coefficients(key, point)
    for w in (0.5, 1.0, 2.0):
        rows.append({"approximation": key, "alpha": point.alpha, "beta": point.beta,
                     "Omega0": w, "printed": M.printed_ratio(key, vals, w),
                     "corrected": M.corrected_ratio(key, vals, w),
                     "quadrature": float(M.quadrature(key, vals, w).ratio),
                     "exact full model": D.melnikov_threshold(point, w, A.ORBIT[key])})
pd.DataFrame(rows)

# %% [markdown]
# ## Two routes for the full model agree (theta-domain and time-domain quadrature)

# %%
for point, orbit in ((p, "homoclinic"), (p, "heteroclinic"), (q, "heteroclinic")):
    a, b = melnikov(point, Om, orbit, "theta"), melnikov(point, Om, orbit, "time")
    sep = separatrix(point, orbit)
    print(f"{orbit:12s} alpha={point.alpha:g} beta={point.beta:g} region {sep.region}: saddle "
          f"{sep.saddle:.6g}, T=0 at theta={sep.theta_a:.12g}; max relative route difference "
          f"of F: {np.max(np.abs(a.F - b.F) / np.max(np.abs(a.F))):.2e}, J: "
          f"{abs(a.J - b.J) / a.J:.2e}")

# %% [markdown]
# ## R(Omega_0): exact against the approximations, and the sign changes of F

# %%
fig, axes = plt.subplots(1, 2, figsize=(12, 4))
for point, orbit, keys, color in ((p, "homoclinic", ["duffing"], "C0"),
                                  (q, "heteroclinic", ["pendulum", "soft_duffing"], "C1")):
    mel = melnikov(point, Om, orbit)
    axes[0].semilogy(Om, mel.ratio, color=color, label=f"exact {orbit}")
    axes[1].plot(Om, mel.F, color=color, label=f"F, {orbit}")
    for key, ls in zip(keys, ("-.", (0, (5, 1, 1, 1)))):
        vals = A.coefficients(key, point)
        axes[0].semilogy(Om, [M.corrected_ratio(key, vals, w) for w in Om], color=color,
                         linestyle=ls, label=f"corrected {key}")
        axes[0].semilogy(Om, [M.printed_ratio(key, vals, w) for w in Om], color=color,
                         linestyle="--", linewidth=0.8, label=f"as printed, Eq. ({M.PRINTED[key][1]})")
axes[0].set(xlabel=r"$\Omega_0$", ylabel=r"$R = M_{0,crit}/\xi$", ylim=(1e-2, 1e3))
axes[1].axhline(0, color="k", linewidth=0.5)
axes[1].set(xlabel=r"$\Omega_0$", ylabel=r"$F(\Omega_0)$")
for ax in axes:
    ax.legend(fontsize=7)
print(f"at xi = {xi}: M0_crit(Omega0 = 1) = {xi * D.melnikov_threshold(p, 1.0):.6g} (homoclinic, "
      f"alpha={alpha:g}, beta={beta:g})")

# %% [markdown]
# ## The committed figures' tables (if the pipeline has run)

# %%
def show_tables(names):
    """Panels and row counts of the committed figure tables (skipped where not built)."""
    for name in names:
        csv = RESULTS / "data" / f"{name}.csv" if RESULTS else None
        if csv is None or not csv.is_file():
            print(f"{name}: no committed table (run snakemake {name}); skipping")
            continue
        t = pd.read_csv(csv)
        print(name, "panels", sorted(t.panel.unique()), "rows", len(t))


show_tables(("fig17", "fig19", "fig21", "ext_melnikov_exact"))

# %% [markdown]
# ## Is Melnikov right here? The first tangency of the saddle orbit's manifolds
#
# `D.tangency` grows the stable and unstable manifolds of the saddle's periodic orbit (multiple
# shooting of the orbit, Floquet vectors by power iteration through its segments, manifolds
# started one distance from the orbit over a whole period) and finds the M0 where they first
# touch. Its ratio to the first-order prediction xi R tends to 1 as xi -> 0.

# %%
rows = []
for orbit in ("homoclinic", "heteroclinic"):
    R = D.melnikov_threshold(p, 1.0, orbit)
    for x in (0.1, 0.05, 0.02):
        tg = D.tangency(p.replace(xi=x), 1.0, orbit, guess=x * R)
        rows.append({"orbit": orbit, "xi": x, "tangency M0": tg.M0, "error": tg.error,
                     "xi R": x * R, "ratio": tg.M0 / (x * R)})
pd.DataFrame(rows)

# %% [markdown]
# ## Lyapunov exponents of a chaotic attractor, and Liouville's sum rule
#
# lambda_1 + lambda_2 is the time average of the trace -C(theta)/kappa of the Jacobian.

# %%
chaotic = p.replace(xi=0.1, M0=0.4, Omega=1.2)
ex = D.lyapunov(chaotic, (0.5, 0.0), 2000, transient=200)
print(f"lambda = {ex.exponents.round(4)} +- {ex.errors.round(4)} per unit T; "
      f"Kaplan-Yorke dimension of the section {1 + ex.exponents[0] / abs(ex.exponents[1]):.3f}")
th = np.angle(np.exp(1j * ex.strobe[:, 0]))
plt.figure(figsize=(5, 4))
plt.plot(th, ex.strobe[:, 1], ",k")
plt.xlabel(r"$\theta$ (mod $2\pi$)")
plt.ylabel(r"$\omega$")
plt.title(r"stroboscopic section, $\Omega_0 = 1.2$, $M_0 = 0.4$, $\xi = 0.1$")

# %%
show_tables(("ext_tangency", "ext_lyapunov_map", "ext_basins", "ext_poincare"))
