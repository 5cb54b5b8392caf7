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
# # Bench data against theory (Han & Zhang, Section 6)
#
# This notebook validates a folder of bench files, processes it, fits the model and shows
# the residuals. These are the same library calls that the rules `experiment_process` and
# `experiment_fit` make (`dipteran.experiment`). The shipped folder `data/experimental/` is
# **SYNTHETIC**: it comes from the virtual prototype, which adds Coulomb hinge friction, a
# bias moment, an angle offset and instrument effects to the ideal model (10).
#
# To look at your own files, point `folder` at them (see `data/experimental/README.md` for
# the format).

# %%
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

folder = Path("..") / "data" / "experimental"   # a folder of CSV + YAML sidecars
window = 30.0          # dimensionless time after each release that the time-domain fit uses
n_boot = 30            # bootstrap refits of the static curve

# %%
from dipteran.experiment import bench, formats, identify, processing, units

data = formats.validate_folder(folder)       # raises DataError naming file, line, column
for d in data:
    print(f"{d.name:20s} {d.kind:15s} rows {len(d.si):5d}  synthetic: {d.synthetic}")
geometry = data[0].meta["geometry"]
nominal = bench.nominal(geometry)
print("nominal (10):", {k: round(v, 4) for k, v in nominal.items()},
      "| 2kl^2 =", units.moment_unit(geometry), "N m | omega_n =", round(units.omega_n(geometry), 3))

# %% [markdown]
# ## Static moment (Fig. 22): the fit with its uncertainty

# %%
st = next(d for d in data if d.kind == "static_moment").dimensionless()
s = st["direction"].map({"up": 1, "down": -1}).to_numpy()
fs = identify.fit_static(st["angle"], st["moment"], st["moment_uncertainty"],
                         st["angle_uncertainty"], s, nominal["alpha"], nominal["beta"],
                         nominal["gamma"], n_boot=n_boot)
for n, v in fs.values.items():
    print(f"{n:6s} {v: .5f}  +- {fs.stderr[n]:.5f} (covariance)  +- {fs.bootstrap[n]:.5f} (bootstrap)")
th = np.linspace(-np.pi, np.pi, 400)
fig, ax = plt.subplots()
for sign, c in ((1, "C0"), (-1, "C3")):
    ax.plot(th, identify.static_model(th, sign, fs.values), color=c)
    m = s == sign
    ax.errorbar(st["angle"][m], st["moment"][m], yerr=st["moment_uncertainty"][m], fmt="o", ms=3, color=c)
ax.set(xlabel="theta (rad)", ylabel="M (units of 2kl^2)", title="SYNTHETIC" if data[0].synthetic else "bench")

# %% [markdown]
# ## Free releases (Fig. 23): processing, then the time-domain fit through the kernels

# %%
rels, names = [], []
for d in (d for d in data if d.kind == "free_release"):
    x = d.dimensionless()
    r = processing.release(d.name, x["time"].to_numpy(), x["angle"].to_numpy(), np.radians(0.1))
    print(d.name, "discarded:", r.discarded, "| checks:", {k: round(v, 4) for k, v in r.checks.items()})
    m = r.t <= r.t_release + window
    rels.append(identify.ReleaseData(r.t[m] - r.t_release, r.theta[m], r.theta_release, r.noise))
    names.append(d.name)
fd = identify.fit_releases(rels, fs.values, identify.static_covariance(fs), kappa0=nominal["kappa"])
for n, v in fd.values.items():
    print(f"{n:9s} {v: .5f}  +- {fd.stderr[n]:.5f}")

# %%
fig, ax = plt.subplots()
r = rels[0]
model = identify.release_prediction(fd.result.params.valuesdict(), r, 0)   # the fit's own model
ax.plot(r.T, r.theta, ".", ms=2, label=names[0])
ax.plot(r.T, model, label="fitted model")
ax.set(xlabel="T", ylabel="theta (rad)")
ax.legend()
print(identify.statistics(r.theta, model, np.full(r.T.size, r.noise), 4))
