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
from dipteran.experiment import formats, identify, identify_duffing, processing, raw_records, units
from dipteran.forced.shooting import continue_orbits, periodic_orbit
from dipteran.pipeline import provenance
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


#: the columns of each processed table, written (header only) when the folder has no data of
#: its kind: every output exists for any subset of kinds
COLUMNS = {
    "static": ["file", "line", "theta", "moment", "u_moment", "u_theta", "direction"],
    "releases": ["release", "T", "theta"],
    "release_info": ["release", "T_release", "theta_hold", "noise", "drift"],
    "cycles": ["cycle", "T", "amplitude", "center", "frequency", "frequency_crossings", "kind",
               "release"],
    "sweeps": ["file", "line", "Omega", "amplitude", "u_amplitude", "direction", "M0", "phase",
               "mean"],
    "discarded": ["file", "reason", "count"],
    "records": ["file", "direction", "step", "drive", "Omega", "level", "channel",
                "samples_per_period", "dropped", "T_settled", "periods_discarded", "amplitude",
                "u_amplitude", "phase", "u_phase", "half_p2p", "half_p2p_samples", "mean", "h2",
                "h3", "motion", "well", "channels_disagree"],
    "strobe": ["file", "Omega", "theta", "omega"],
    "traces": ["file", "T", "y", "steady"],
    "frf": raw_records.FRF_COLUMNS,
}
#: at most this many forced records keep their time series (traces.csv) for the raw-record
#: figure: one of each (motion, well) class first, then by file name
TRACES = 3


def _frame(rows, columns) -> pd.DataFrame:
    frames = [r for r in rows if len(r)]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=columns)


def _traced(records: pd.DataFrame) -> list[str]:
    """The records whose time series are kept (TRACES): one per (motion, well) class."""
    if records.empty:
        return []
    first = records.drop_duplicates(["motion", "well"])["file"].tolist()
    rest = [f for f in records["file"] if f not in first]
    return (first + rest)[:TRACES]


def process(folder, out: dict) -> dict:
    """Validate `folder` and write the processed tables to the paths in `out` (PROCESSED
    names plus 'meta', a JSON file).  Any subset of kinds: a table without data is written
    with its header only.  Each table says per row whether its file is synthetic, and
    carries the folder's data hash (provenance.data_hash)."""
    data = formats.validate_folder(folder)
    model = data[0].meta["model"]
    geo = data[0].meta.get("geometry")
    tables = {n: [] for n in PROCESSED}
    info, disc, traces = [], [], []
    for d in data:
        flag = {"synthetic": d.synthetic}
        if d.kind == "static_moment":
            x = d.dimensionless()
            n = len(x)
            tables["static"].append(pd.DataFrame({
                "file": d.name, "line": x["line"], "theta": x["angle"], "moment": x["moment"],
                "u_moment": x["moment_uncertainty"],
                "u_theta": x["angle_uncertainty"] if "angle_uncertainty" in x else np.zeros(n),
                "direction": x["direction"].map({"up": 1, "down": -1}) if "direction" in x
                else np.zeros(n, int), **flag}))
        elif d.kind == "free_release":
            T, theta, res = release_coordinate(d)
            r = processing.release(d.name, T, theta, res)
            tables["releases"].append(pd.DataFrame({"release": d.name, "T": r.t - r.t_release,
                                                    "theta": r.theta, **flag}))
            info.append({"release": d.name, "T_release": r.t_release,
                         "theta_hold": r.theta_release, "noise": r.noise, "drift": r.drift,
                         **r.checks, **flag})
            if len(r.cycles):
                tables["cycles"].append(r.cycles.assign(release=d.name,
                                                        T=r.cycles["T"] - r.t_release, **flag))
            disc += [{"file": d.name, "reason": k, "count": v, **flag}
                     for k, v in r.discarded.items()]
        elif d.kind == "forced_sweep":
            x = d.dimensionless()
            M0 = units.to_dimensionless(
                "moment", d.meta["forcing"]["moment_amplitude"] *
                units.factor("moment", d.meta["units"]["moment"]), geo)
            tables["sweeps"].append(pd.DataFrame({
                "file": d.name, "line": x["line"], "Omega": x["frequency"],
                "amplitude": x["amplitude"],
                "u_amplitude": x["amplitude_uncertainty"] if "amplitude_uncertainty" in x
                else np.full(len(x), np.nan), "direction": x["direction"], "M0": M0, **flag}))
        else:
            point = raw_records.process(d)
            if point.row:
                tables["records"].append(pd.DataFrame([point.row]))
                r = point.row
            if point.row and r["motion"] in raw_records.PERIOD_ONE:
                tables["sweeps"].append(pd.DataFrame([{
                    "file": d.name, "line": np.nan, "Omega": r["Omega"],
                    "amplitude": r["half_p2p"], "u_amplitude": r["u_amplitude"],
                    "direction": r["direction"] or "stepped", "M0": r["level"],
                    "phase": r["phase"], "mean": r["mean"], **flag}]))
            tables["strobe"].append(point.strobe.assign(**flag))
            tables["frf"].append(point.frf.assign(**flag))
            traces.append(point.trace.assign(**flag))
    tables["release_info"] = [pd.DataFrame(info)] if info else []
    tables["discarded"] = [pd.DataFrame(disc)] if disc else []
    frames = {n: _frame(rows, COLUMNS[n] + ["synthetic"]) for n, rows in tables.items()}
    keep = _traced(frames["records"])
    frames["traces"] = _frame([t for t in traces if len(t) and t["file"].iat[0] in keep],
                              COLUMNS["traces"] + ["synthetic"])
    files = [f for d in data for f in (d.csv, d.sidecar)]
    data_hash = provenance.data_hash(files)
    kinds = {k: sum(d.kind == k for d in data) for k in formats.KINDS}
    truth = next((d.meta["truth"] for d in data if "truth" in d.meta), None)
    meta = {"folder": str(folder), "model": model, "kinds": kinds,
            "synthetic": sorted(d.csv.name for d in data if d.synthetic),
            "geometry": geo, "nominal": nominal(geo) if geo else None, "truth": truth,
            "files": [d.csv.name for d in data], "data_hash": data_hash}
    for name, frame in frames.items():
        _csv(frame.assign(**{provenance.DATA_HASH_COLUMN: data_hash}), out[name])
    write_text(out["meta"], json.dumps(meta, indent=1, sort_keys=True) + "\n")
    return meta


def release_coordinate(d: formats.Dataset):
    """(time, coordinate, resolution) of a free release: dimensionless T and theta for model
    dipteran, SI (s, m) for model duffing; from columns.angle or its one position channel."""
    if "channels" in d.meta:
        name, ch = next(iter(d.meta["channels"].items()))
        _, y = units.channel_coordinate(d.si[name].to_numpy(), ch, d.meta["model"])
        res = abs(float(units.channel_coordinate(formats.resolution_si(d.meta, name), ch,
                                                 d.meta["model"])[1]))
    else:
        y, res = d.si["angle"].to_numpy(), formats.resolution_si(d.meta, "angle")
    t = d.si["time"].to_numpy()
    if d.meta["model"] == "dipteran":
        t = units.to_dimensionless("time", t, d.meta["geometry"])
    return t, y, res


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


def _read(processed: dict, name: str) -> pd.DataFrame:
    return pd.read_csv(processed[name])


def nominal_values(nom: dict) -> dict:
    """The static parameters at the nominal geometry (what the fits start from, and hold when
    no static curve determines them)."""
    return {"alpha": nom["alpha"], "beta": nom["beta"], "gamma": nom["gamma"], "sigma": 1.0,
            "delta": 0.0, "bias": 0.0, "mu_s": 0.0}


def fit_parameters(processed: dict, cfg: dict):
    """(meta, static table, static fit, releases, release fit) of the processed tables: the
    static curve, then the releases with the static fit as the prior of the static parameters
    they refine (identify.REFINED, covariance from identify.static_covariance).  A kind the
    folder lacks gives None (no static curve: the releases fit the bias freely, and alpha,
    beta, gamma stay at the nominal geometry, reported as held)."""
    meta = json.loads(Path(processed["meta"]).read_text())
    nom = meta["nominal"]
    st = _read(processed, "static")
    fs = identify.fit_static(st["theta"], st["moment"], st["u_moment"], st["u_theta"],
                             st["direction"], nom["alpha"], nom["beta"], nom["gamma"],
                             n_boot=cfg["static_bootstrap"], seed=cfg["seed"]) if len(st) else None
    info = _read(processed, "release_info")
    rels = identify.release_data(_read(processed, "releases"), info, cfg["release_window"]) \
        if len(info) else []
    fd = None
    if rels and fs is not None:
        fd = identify.fit_releases(rels, fs.values, identify.static_covariance(fs),
                                   kappa0=nom["kappa"], n_boot=cfg["release_bootstrap"],
                                   seed=cfg["seed"])
    elif rels:
        fd = identify.fit_releases(rels, nominal_values(nom), np.zeros((0, 0)),
                                   kappa0=nom["kappa"], n_boot=cfg["release_bootstrap"],
                                   seed=cfg["seed"], refined=(), free=("bias",))
    return meta, st, fs, rels, fd


#: the parameters of system (10) a fit may hold at the nominal geometry, and why
HELD = "held: the nominal geometry (no static curve in the folder)"


def _held_rows(data_set: str, values: dict, names, truth: dict) -> pd.DataFrame:
    return pd.DataFrame([{"data_set": data_set, "parameter": n, "value": values[n],
                          "stderr_covariance": np.nan, "stderr_bootstrap": np.nan,
                          "truth": truth.get(n, np.nan), "determined": HELD, "correlation": ""}
                         for n in names])


def fit(processed: dict, cfg: dict, out: dict):
    """Fit, theory and residual statistics from the processed tables, for whatever kinds the
    folder holds; writes out['fit'], out['theory'], out['predictions'] and out['residuals'].
    Every table carries the data hash of the processed tables it came from."""
    meta = json.loads(Path(processed["meta"]).read_text())
    if meta["model"] == "duffing":
        tables = identify_duffing.fit_tables(processed, meta, cfg)
    else:
        tables = _fit_dipteran(processed, meta, cfg)
    syn = set(meta["synthetic"])
    every = syn == set(meta["files"])            # a table of the whole folder: all marked?
    for name, frame in tables.items():
        frame = frame.assign(model=meta["model"], **{provenance.DATA_HASH_COLUMN: meta["data_hash"]})
        frame = frame.assign(synthetic=frame["file"].map(lambda f: f"{f}.csv" in syn)
                             if "file" in frame else every)
        _csv(frame, out[name])
    return tables["fit"]


def _fit_dipteran(processed: dict, meta: dict, cfg: dict) -> dict:
    meta, st, fs, rels, fd = fit_parameters(processed, cfg)
    nom = meta["nominal"]
    truth = meta["truth"] or {}
    values = {**nominal_values(nom), "kappa": nom["kappa"], "xi": 0.0}
    fit_tables, stats, preds = [], [], []
    if fs is not None:
        values.update(fs.values)
        fit_tables.append(fs.table("static", truth))
        pred_static = identify.static_model(st["theta"], st["direction"], fs.values)
        nominal_static = identify.static_model(st["theta"], st["direction"], nominal_values(nom))
        stats += [{"data_set": "static moment", "fit": "fitted",
                   **identify.statistics(st["moment"], pred_static, st["u_moment"],
                                         len(fs.values) - 1)},
                  {"data_set": "static moment", "fit": "nominal",
                   **identify.statistics(st["moment"], nominal_static, st["u_moment"], 0)}]
        preds.append(pd.DataFrame({"data_set": "static", "file": st["file"], "x": st["theta"],
                                   "observed": st["moment"], "predicted": pred_static,
                                   "nominal": nominal_static}))
    if fd is not None:
        values.update(fd.values)       # the static parameters as the releases refined them
        fit_tables.append(fd.table("releases", truth))
        if fs is None:
            fit_tables.append(_held_rows("releases", values, ("alpha", "beta", "gamma"), truth))
        fp = fd.result.params.valuesdict()
        names = _read(processed, "release_info")["release"]
        for i, (r, name) in enumerate(zip(rels, names)):
            model = identify.release_prediction(fp, r, i)
            stats.append({"data_set": f"release {name}", "fit": "fitted",
                          **identify.statistics(r.theta, model, np.full(r.T.size, r.noise),
                                                fd.result.nvarys / len(rels))})
            preds.append(pd.DataFrame({"data_set": "release", "file": name, "x": r.T,
                                       "observed": r.theta, "predicted": model,
                                       "nominal": np.nan}))
    sw = _read(processed, "sweeps")
    theory = pd.DataFrame(columns=["Omega", "amplitude", "stable", "point", "branch", "M0"])
    if len(sw):
        sw = sw.assign(M0=sw["M0"] / values["sigma"])
        ff = identify.fit_forced(sw, values)
        fit_tables.append(ff.table("forced", truth))
        if fs is None:
            fit_tables.append(_held_rows("forced", values, ("alpha", "beta", "gamma"), truth))
        # the theory: the static and release fits' model where they ran (a prediction of the
        # forced response), else the forced fit's own
        p = fitted_params(values if fd is not None else {**values, **ff.values})
        lo, hi = float(sw["Omega"].min()), float(sw["Omega"].max())
        theory = pd.concat([forced_theory(p, M0, (lo, hi), cfg["continuation_ds_max"]).assign(M0=M0)
                            for M0 in sorted(sw["M0"].unique())], ignore_index=True)
        own = identify.forced_amplitudes(fitted_params({**values, **ff.values}), sw,
                                         [None] * len(sw))
        for direction in sorted(sw["direction"].unique()):
            m = (sw["direction"] == direction).to_numpy()
            s = sw[m]
            th = np.concatenate([_nearest_stable(theory[theory["M0"] == M0], g["Omega"],
                                                 g["amplitude"])
                                 for M0, g in s.groupby("M0", sort=False)]) \
                if s["M0"].nunique() > 1 else _nearest_stable(theory, s["Omega"], s["amplitude"])
            u = s["u_amplitude"].fillna(float(s["amplitude"].std())).to_numpy()
            ok = np.isfinite(th)
            label = "prediction (static and release fits)" if fd is not None else "forced fit"
            stats.append({"data_set": f"sweep {direction}", "fit": f"{label}, nearest stable branch",
                          **identify.statistics(s["amplitude"].to_numpy()[ok], th[ok], u[ok], 0)})
            okf = np.isfinite(own[m])
            stats.append({"data_set": f"sweep {direction}", "fit": "forced fit",
                          **identify.statistics(s["amplitude"].to_numpy()[okf], own[m][okf],
                                                u[okf], len(ff.values))})
            preds.append(pd.DataFrame({"data_set": f"sweep {direction}", "file": s["file"],
                                       "x": s["Omega"], "observed": s["amplitude"],
                                       "predicted": th, "nominal": np.nan,
                                       "forced_fit": own[m]}))
    empty_fit = pd.DataFrame(columns=["data_set", "parameter", "value", "stderr_covariance",
                                      "stderr_bootstrap", "truth", "determined", "correlation"])
    return {"fit": pd.concat(fit_tables, ignore_index=True) if fit_tables else empty_fit,
            "theory": theory,
            "predictions": pd.concat(preds, ignore_index=True) if preds else pd.DataFrame(
                columns=["data_set", "file", "x", "observed", "predicted", "nominal"]),
            "residuals": pd.DataFrame(stats, columns=[
                "data_set", "fit", "n", "rmse", "r2", "chi2_dof", "runs_z", "quality", "flags"])}
