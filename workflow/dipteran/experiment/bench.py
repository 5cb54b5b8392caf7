"""The bench pipeline: a validated folder -> processed tables -> fits, theory, residual statistics.

`process` writes the processed tables (dimensionless, system (10)); `fit` reads them, fits
the static curve and the releases (identify), continues the forced response of the fitted
model (dipteran.continue_orbits) and writes the parameter table, the theory curves and the
residual statistics (RMSE, R^2, chi^2/dof per data set) that the report shows.  Every table
carries `synthetic` from the sidecars.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from dipteran.core import model
from dipteran.core import symbols as S
from dipteran.core.params import Params
from dipteran.experiment import formats, identify, processing, units
from dipteran.forced.shooting import continue_orbits, periodic_orbit
from dipteran.pipeline.io import atomic_write, write_text
from dipteran.statics.landscape import equilibria

PROCESSED = formats.PROCESSED


def _csv(frame: pd.DataFrame, path):
    atomic_write(path, lambda f: frame.to_csv(f, index=False, float_format="%.10g"))


def nominal(geometry: dict) -> dict:
    """alpha, beta, gamma, kappa of system (10) from the sidecar geometry (core.model.GROUPS)."""
    subs = {getattr(S, n): geometry[n] for n in ("a", "b", "l", "d", "m", "k", "g")}
    return {n: float(model.GROUPS[getattr(S, n)].subs(subs))
            for n in ("alpha", "beta", "gamma", "kappa")}


def process(folder, out: dict) -> dict:
    """Validate `folder` and write the processed tables to the paths in `out` (PROCESSED
    names plus 'meta', a JSON file)."""
    data = formats.validate_folder(folder)
    geo = data[0].meta["geometry"]
    synthetic = any(d.synthetic for d in data)
    static, rel, info, cyc, swp, disc = [], [], [], [], [], []
    for d in data:
        x = d.dimensionless()
        if d.kind == "static_moment":
            n = len(x)
            static.append(pd.DataFrame({
                "file": d.name, "line": x["line"], "theta": x["angle"], "moment": x["moment"],
                "u_moment": x["moment_uncertainty"],
                "u_theta": x["angle_uncertainty"] if "angle_uncertainty" in x else np.zeros(n),
                "direction": x["direction"].map({"up": 1, "down": -1}) if "direction" in x
                else np.zeros(n, int)}))
        elif d.kind == "free_release":
            res = d.meta["instrument"]["resolution"].get("angle", 0.0) * \
                units.factor("angle", d.meta["units"]["angle"])
            r = processing.release(d.name, x["time"].to_numpy(), x["angle"].to_numpy(), res)
            rel.append(pd.DataFrame({"release": d.name, "T": r.t - r.t_release, "theta": r.theta}))
            info.append({"release": d.name, "T_release": r.t_release,
                         "theta_hold": r.theta_release, "noise": r.noise, "drift": r.drift,
                         **r.checks})
            if len(r.cycles):
                cyc.append(r.cycles.assign(release=d.name, T=r.cycles["T"] - r.t_release))
            disc += [{"file": d.name, "reason": k, "count": v} for k, v in r.discarded.items()]
        else:
            M0 = units.to_dimensionless(
                "moment", d.meta["forcing"]["moment_amplitude"] *
                units.factor("moment", d.meta["units"]["moment"]), geo)
            swp.append(pd.DataFrame({
                "file": d.name, "line": x["line"], "Omega": x["frequency"],
                "amplitude": x["amplitude"],
                "u_amplitude": x["amplitude_uncertainty"] if "amplitude_uncertainty" in x
                else np.full(len(x), np.nan), "direction": x["direction"], "M0": M0}))
    tables = {"static": pd.concat(static), "releases": pd.concat(rel),
              "release_info": pd.DataFrame(info), "cycles": pd.concat(cyc),
              "sweeps": pd.concat(swp),
              "discarded": pd.DataFrame(disc, columns=["file", "reason", "count"])}
    truth = next((d.meta["truth"] for d in data if "truth" in d.meta), None)
    meta = {"folder": str(folder), "synthetic": synthetic, "geometry": geo,
            "nominal": nominal(geo), "truth": truth,
            "files": [d.csv.name for d in data]}
    for name, frame in tables.items():
        _csv(frame.assign(synthetic=synthetic), out[name])
    write_text(out["meta"], json.dumps(meta, indent=1, sort_keys=True) + "\n")
    return meta


def release_data(releases: pd.DataFrame, info: pd.DataFrame, window: float):
    """identify.ReleaseData per release, the first `window` time units after the release."""
    out = []
    for r in info.itertuples():
        x = releases[(releases["release"] == r.release) & (releases["T"] <= window)]
        out.append(identify.ReleaseData(x["T"].to_numpy(), x["theta"].to_numpy(),
                                        r.theta_hold, r.noise))
    return out


def fitted_params(values: dict) -> Params:
    """The fitted model as dipteran.Params (kappa, xi from the releases)."""
    return Params(alpha=values["alpha"], beta=values["beta"], gamma=values["gamma"],
                  kappa=values["kappa"], xi=values["xi"])


def forced_theory(p: Params, M0: float, Omega_range, ds_max: float) -> pd.DataFrame:
    """The 1T forced-response branches of the ideal model (10) at p, M0 around its right
    well, continued in Omega over Omega_range from both ends (stable and unstable points,
    folds); `branch` 0 starts at the low end, 1 at the high end (skipped if 0 reached it)."""
    lo, hi = Omega_range
    center = max(e.theta for e in equilibria(p) if e.kind == "center")
    frames = []
    for i, (start, direction) in enumerate(((lo, 1.0), (hi, -1.0))):
        q = p.replace(M0=M0, Omega=start)
        orb = periodic_orbit(q, (center, 0.0))
        br = continue_orbits(q, "Omega", (lo, hi), orb, ds=ds_max / 2, ds_max=ds_max,
                             direction=direction)
        if i == 1 and frames and abs(frames[0]["Omega"].iloc[-1] - hi) < 1e-9 and \
                abs(frames[0]["amplitude"].iloc[-1] - br.half_p2p[0]) < 1e-6:
            break
        frames.append(pd.DataFrame({"Omega": br.values, "amplitude": br.half_p2p,
                                    "stable": br.stable, "point": "branch", "branch": i}))
        frames.append(pd.DataFrame({"Omega": [f.value for f in br.folds],
                                    "amplitude": [f.half_p2p for f in br.folds],
                                    "stable": False, "point": "fold", "branch": i}))
    return pd.concat(frames, ignore_index=True)


def _stable_segments(theory: pd.DataFrame):
    """(Omega pair, amplitude pair) of every segment between two stable branch points."""
    for _, b in theory[theory["point"] == "branch"].groupby("branch"):
        x, y, s = b["Omega"].to_numpy(), b["amplitude"].to_numpy(), b["stable"].to_numpy()
        for i in np.nonzero(s[:-1] & s[1:] & (x[:-1] != x[1:]))[0]:
            yield x[i:i + 2], y[i:i + 2]


def _nearest_stable(theory: pd.DataFrame, Omega, amplitude):
    """At each Omega, the stable theory amplitude nearest the observed one (NaN if none)."""
    segs = list(_stable_segments(theory))
    out = []
    for w, a in zip(Omega, amplitude):
        cands = [y[0] + (y[1] - y[0]) * (w - x[0]) / (x[1] - x[0])
                 for x, y in segs if min(x) <= w <= max(x)]
        out.append(min(cands, key=lambda c: abs(c - a)) if cands else np.nan)
    return np.array(out)


def fit_parameters(processed: dict, cfg: dict):
    """(meta, static table, static fit, releases, release fit) of the processed tables: the
    static curve, then the releases with the static fit as the prior of the static parameters
    they refine (identify.REFINED, covariance from identify.static_covariance)."""
    meta = json.loads(Path(processed["meta"]).read_text())
    nom = meta["nominal"]
    st = pd.read_csv(processed["static"])
    fs = identify.fit_static(st["theta"], st["moment"], st["u_moment"], st["u_theta"],
                             st["direction"], nom["alpha"], nom["beta"], nom["gamma"],
                             n_boot=cfg["static_bootstrap"], seed=cfg["seed"])
    rels = release_data(pd.read_csv(processed["releases"]), pd.read_csv(processed["release_info"]),
                        cfg["release_window"])
    fd = identify.fit_releases(rels, fs.values, identify.static_covariance(fs),
                               kappa0=nom["kappa"],
                               n_boot=cfg["release_bootstrap"], seed=cfg["seed"])
    return meta, st, fs, rels, fd


def fit(processed: dict, cfg: dict, out: dict):
    """Fit, theory and residual statistics from the processed tables; writes out['fit'],
    out['theory'], out['predictions'] and out['residuals']."""
    meta, st, fs, rels, fd = fit_parameters(processed, cfg)
    nom = meta["nominal"]
    truth = meta["truth"] or {}
    table = pd.concat([fs.table("static", truth), fd.table("releases", truth)], ignore_index=True)
    values = {**fs.values, **fd.values}       # the static parameters as the releases refined them
    p = fitted_params(values)
    sw = pd.read_csv(processed["sweeps"])
    M0 = float(sw["M0"].iloc[0]) / values["sigma"]
    theory = forced_theory(p, M0, (float(sw["Omega"].min()), float(sw["Omega"].max())),
                           cfg["continuation_ds_max"])
    # predictions beside the data, and the residual statistics
    pred_static = identify.static_model(st["theta"], st["direction"], fs.values)
    nominal_static = identify.static_model(
        st["theta"], st["direction"],
        {"alpha": nom["alpha"], "beta": nom["beta"], "gamma": nom["gamma"], "sigma": 1.0,
         "delta": 0.0, "bias": 0.0, "mu_s": 0.0})
    stats = [{"data_set": "static moment", "model": "fitted",
              **identify.statistics(st["moment"], pred_static, st["u_moment"], len(fs.values) - 1)},
             {"data_set": "static moment", "model": "nominal",
              **identify.statistics(st["moment"], nominal_static, st["u_moment"], 0)}]
    preds = [pd.DataFrame({"data_set": "static", "key": st["file"], "x": st["theta"],
                           "observed": st["moment"], "predicted": pred_static,
                           "nominal": nominal_static})]
    fp = fd.result.params.valuesdict()
    for i, (r, name) in enumerate(zip(rels, pd.read_csv(processed["release_info"])["release"])):
        model = identify.release_prediction(fp, r, i)
        stats.append({"data_set": f"release {name}", "model": "fitted",
                      **identify.statistics(r.theta, model, np.full(r.T.size, r.noise),
                                            fd.result.nvarys / len(rels))})
        preds.append(pd.DataFrame({"data_set": "release", "key": name, "x": r.T,
                                   "observed": r.theta, "predicted": model, "nominal": np.nan}))
    for direction in sorted(sw["direction"].unique()):
        s = sw[sw["direction"] == direction]
        th = _nearest_stable(theory, s["Omega"], s["amplitude"])
        ok = np.isfinite(th)
        u = s["u_amplitude"].fillna(float(s["amplitude"].std())).to_numpy()
        stats.append({"data_set": f"sweep {direction}", "model": "fitted (nearest stable branch)",
                      **identify.statistics(s["amplitude"].to_numpy()[ok], th[ok], u[ok], 0)})
        preds.append(pd.DataFrame({"data_set": f"sweep {direction}", "key": s["file"],
                                   "x": s["Omega"], "observed": s["amplitude"], "predicted": th,
                                   "nominal": np.nan}))
    flag = {"synthetic": meta["synthetic"]}
    _csv(table.assign(**flag), out["fit"])
    _csv(theory.assign(M0=M0, **flag), out["theory"])
    _csv(pd.concat(preds, ignore_index=True).assign(**flag), out["predictions"])
    _csv(pd.DataFrame(stats).assign(**flag), out["residuals"])
    return table
