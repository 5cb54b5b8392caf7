"""Identification of the cubic double-well model (model duffing: a bench without the
mechanism's geometry) from free releases and raw forced records (lmfit), in SI units.

    x'' + c x' + k1 x + k3 x^3 = -a_b(t)      (x relative to the base; experiment.double_well)

Releases: k1, k3, c, the sensor's zero offset x0, and per release its release time and a
correction of the held position; the model is integrated by double_well.simulate from rest.
Start values from the processed cycles: the in-well frequency sqrt(-2 k1), the wells' centres
+-sqrt(-k1/k3) and the log decrement (c = delta omega_w / pi).
Forced records: k1, k3, c from the fundamental of each record (amplitude and, with an
excitation channel, phase relative to the base acceleration), each matched to the periodic
orbit the bench was on (double_well.periodic_orbit from the guesses nearest the record's
amplitude and mean), followed as the parameters move.  Start values, when no release gave
them: the frequency of the largest in-well response (sqrt(-2 k1)), the mean of the in-well
records (the well), and the peak's height (c = level / (amplitude omega)).
What the data do not determine is reported by identify.identifiability, as for the mechanism.
"""
from __future__ import annotations

import lmfit
import numpy as np
import pandas as pd

from dipteran.experiment import double_well as dwm
from dipteran.experiment import identify, raw_records

NAMES = ("k1", "k3", "c")
#: frequencies of each theory curve over the records' range
THEORY_POINTS = 60
#: Newton steps per orbit in the fits (a guess that needs more is on no nearby orbit)
NEWTON_STEPS = 12
#: an orbit whose fundamental is within this fraction of a record's is the record's (the
#: guesses are tried in turn until one is; else the nearest found)
SAME_ORBIT = 0.2
#: the records the 1T periodic orbits of the model can describe (raw_records.PERIOD_ONE)
PERIOD_ONE = raw_records.PERIOD_ONE


def _start_from_releases(cycles: pd.DataFrame):
    inwell = cycles[cycles["kind"] == "in-well"]
    if len(inwell) < 3:
        return None
    w = float(inwell["frequency"].median())
    x_star = float(np.median(np.abs(inwell["center"])))
    A = inwell["amplitude"].to_numpy()
    slope = np.polyfit(inwell["T"], np.log(A), 1)[0]
    return {"k1": -w * w / 2, "k3": w * w / (2 * x_star ** 2), "c": max(-2 * slope, 1e-4)}


def _start_from_records(rec: pd.DataFrame):
    """Start values from the in-well records at the lowest level (the most nearly linear):
    the resonance where their phase against the drive passes pi/2 (sqrt(-2 k1)), the damping
    of each as a linear oscillator (1/H = k - omega^2 + i c omega with H = z / (-a_b): c =
    level sin(phase) / (amplitude omega), their median) and their mean (the well)."""
    intra = rec[rec["well"].str.startswith("intra")]
    use = intra[intra["level"] == intra["level"].min()] if len(intra) else rec
    use = use.sort_values("Omega").drop_duplicates("Omega")
    ph = np.mod(use["phase"].to_numpy(), 2 * np.pi)
    w, a = use["Omega"].to_numpy(), use["amplitude"].to_numpy()
    cross = np.nonzero((ph[:-1] - np.pi / 2) * (ph[1:] - np.pi / 2) < 0)[0]
    if cross.size:
        i = cross[0]
        f = (np.pi / 2 - ph[i]) / (ph[i + 1] - ph[i])
        w_r, a_r = w[i] + f * (w[i + 1] - w[i]), a[i] + f * (a[i + 1] - a[i])
    else:
        i = int(np.argmax(a / use["level"].to_numpy()))
        w_r, a_r = w[i], a[i]
    means = np.abs(intra["mean"].dropna())
    x_star = float(means.median()) if len(means) else float(rec["amplitude"].max())
    c = use["level"].to_numpy() * np.sin(use["phase"].to_numpy()) / (a * w)
    c = c[c > 0]
    return {"k1": -w_r * w_r / 2, "k3": w_r * w_r / (2 * x_star ** 2),
            "c": float(np.median(c)) if c.size else float(use["level"].iloc[0] / (a_r * w_r))}


def _params(start) -> lmfit.Parameters:
    ps = lmfit.Parameters()
    ps.add("k1", start["k1"], max=-1e-9)
    ps.add("k3", start["k3"], min=1e-12)
    ps.add("c", start["c"], min=1e-6)
    return ps


def _dw(v) -> dwm.DoubleWell:
    return dwm.DoubleWell(v["k1"], v["k3"], v["c"])


# -- releases ----------------------------------------------------------------------------------
def release_prediction(v: dict, r: identify.ReleaseData, i: int) -> np.ndarray:
    """The sensor's reading of release i: held at theta_hold + dx_i until tau_i, then free."""
    x_hold = r.theta_hold + v[f"dx_{i}"] - v["x0"]
    out = np.full(r.T.size, x_hold)
    m = r.T > v[f"tau_{i}"]
    if m.any():
        t = np.r_[0.0, r.T[m] - v[f"tau_{i}"]]
        out[m] = dwm.simulate(_dw(v), (x_hold, 0.0), t)[0][1:]
    return out + v["x0"]


def fit_releases(releases, start) -> identify.Fit:
    ps = _params(start)
    ps.add("x0", 0.0, min=-0.1, max=0.1)
    for i, r in enumerate(releases):
        ps.add(f"tau_{i}", 0.0, min=-0.5, max=0.5)
        ps.add(f"dx_{i}", 0.0, min=-abs(r.theta_hold) - 1e-3, max=abs(r.theta_hold) + 1e-3)

    def resid(p):
        v = p.valuesdict()
        return np.concatenate([(r.theta - release_prediction(v, r, i)) / r.noise
                               for i, r in enumerate(releases)])

    res = lmfit.minimize(resid, ps, method="leastsq", scale_covar=True)
    return identify._fit(res, list(NAMES) + ["x0"], {})


# -- forced records ------------------------------------------------------------------------------
def _orbit(dw, r, start):
    """The orbit record r's bench was on: continued from `start`, else from the state the
    record's own harmonics give at the drive's zero phase, else from guesses about the wells
    (the one nearest the record's amplitude)."""
    forcing = dwm.Forcing(-r.level, r.Omega)
    guesses = [start] if start is not None else []
    mean = r.mean if np.isfinite(r.mean) else None
    if start is None and mean is not None:
        guesses.append((mean + r.amplitude * np.sin(r.phase),
                        r.amplitude * r.Omega * np.cos(r.phase)))
    for x_star in ([w for w in dw.wells() if mean is None or np.sign(w) == np.sign(mean)]
                   if not str(r.well).startswith("cross") else [0.0]):
        guesses += [(x_star + r.amplitude, 0.0), (x_star - r.amplitude, 0.0),
                    (x_star, r.amplitude * r.Omega), (x_star, -r.amplitude * r.Omega)]
    found = []
    for g in guesses:
        try:
            orb = dwm.periodic_orbit(dw, forcing, g, max_iter=NEWTON_STEPS)
        except ValueError:
            continue
        if abs(abs(orb.harmonics(1)[1]) / r.amplitude - 1) <= SAME_ORBIT:
            return orb
        found.append(orb)
    if not found:
        return None
    return min(found, key=lambda o: abs(abs(o.harmonics(1)[1]) - r.amplitude))


def forced_model(v: dict, rec: pd.DataFrame, starts: list) -> np.ndarray:
    """(fundamental amplitude, phase) of the orbit each record's bench was on (NaN if none)."""
    dw = _dw(v)
    out = np.full((len(rec), 2), np.nan)
    for i, r in enumerate(rec.itertuples()):
        orb = _orbit(dw, r, starts[i])
        if orb is None:
            continue
        starts[i] = orb.y0
        z = orb.harmonics(1)[1]
        out[i] = abs(z), np.angle(z)
    return out


def fit_forced(rec: pd.DataFrame, start: dict, with_phase: bool) -> identify.Fit:
    starts = [None] * len(rec)
    a, u = rec["amplitude"].to_numpy(), rec["u_amplitude"].to_numpy()
    ph, uph = rec["phase"].to_numpy(), rec["u_phase"].to_numpy()

    def resid(p):
        m = forced_model(p.valuesdict(), rec, starts)
        ra = np.where(np.isfinite(m[:, 0]), (a - m[:, 0]) / u, a / u)
        if not with_phase:
            return ra
        dph = (ph - m[:, 1] + np.pi) % (2 * np.pi) - np.pi
        return np.r_[ra, np.where(np.isfinite(m[:, 1]), dph / uph, np.pi / uph)]

    res = lmfit.minimize(resid, _params(start), method="leastsq", scale_covar=True)
    return identify._fit(res, list(NAMES), {})


def response(v: dict, level: float, omegas, guess) -> pd.DataFrame:
    """The 1T response of the fitted model at one level over `omegas` from a guess, both
    ways (double_well.response_curve: natural stepping, each ends at its fold)."""
    frames = []
    for branch, om in enumerate((omegas, omegas[::-1])):
        try:
            curve = dwm.response_curve(_dw(v), -level, om, guess)
        except ValueError:
            continue
        frames.append(pd.DataFrame({"Omega": curve.omegas,
                                    "amplitude": [o.half_p2p for o in curve],
                                    "stable": [o.stable for o in curve],
                                    "point": "branch", "branch": branch, "M0": level}))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(
        columns=["Omega", "amplitude", "stable", "point", "branch", "M0"])


def fit_tables(processed: dict, meta: dict, cfg: dict) -> dict:
    """The fit, theory, predictions and residual tables of a model-duffing folder."""
    truth = meta["truth"] or {}
    info = pd.read_csv(processed["release_info"])
    rec = pd.read_csv(processed["records"])
    cycles = pd.read_csv(processed["cycles"])
    fit_rows, stats, preds, theory = [], [], [], []
    start = None
    if len(info):
        rels = identify.release_data(pd.read_csv(processed["releases"]), info, np.inf)
        start = _start_from_releases(cycles)
        if start is None:
            raise ValueError("model duffing: the releases show fewer than 3 in-well cycles, "
                             "too few to start the fit")
        fr = fit_releases(rels, start)
        start = {n: fr.values[n] for n in NAMES}
        fit_rows.append(fr.table("releases", truth))
        v = fr.result.params.valuesdict()
        for i, (r, name) in enumerate(zip(rels, info["release"])):
            model = release_prediction(v, r, i)
            stats.append({"data_set": f"release {name}", "fit": "fitted",
                          **identify.statistics(r.theta, model, np.full(r.T.size, r.noise),
                                                fr.result.nvarys / len(rels))})
            preds.append(pd.DataFrame({"data_set": "release", "file": name, "x": r.T,
                                       "observed": r.theta, "predicted": model,
                                       "nominal": np.nan}))
    rec = rec[rec["motion"].isin(PERIOD_ONE)].reset_index(drop=True)
    if len(rec):
        with_phase = bool(np.all(np.isfinite(rec["u_phase"])))
        ff = fit_forced(rec, start or _start_from_records(rec), with_phase)
        fit_rows.append(ff.table("forced", truth))
        v = ff.values
        model = forced_model(v, rec, [None] * len(rec))
        for direction, g in rec.groupby(rec["direction"].fillna("stepped")):
            m = (rec["direction"].fillna("stepped") == direction).to_numpy()
            ok = np.isfinite(model[m, 0])
            stats.append({"data_set": f"sweep {direction or 'stepped'}", "fit": "forced fit",
                          **identify.statistics(g["amplitude"].to_numpy()[ok], model[m, 0][ok],
                                                g["u_amplitude"].to_numpy()[ok], len(NAMES))})
            preds.append(pd.DataFrame({"data_set": f"sweep {direction or 'stepped'}",
                                       "file": g["file"], "x": g["Omega"],
                                       "observed": g["amplitude"], "predicted": model[m, 0],
                                       "nominal": np.nan}))
        lo, hi = float(rec["Omega"].min()), float(rec["Omega"].max())
        omegas = np.linspace(lo, hi, THEORY_POINTS)
        well = _dw(v).wells()[-1]
        for level in sorted(rec["level"].unique()):
            theory.append(response(v, level, omegas, (well, 0.0)))
    empty_fit = pd.DataFrame(columns=["data_set", "parameter", "value", "stderr_covariance",
                                      "stderr_bootstrap", "truth", "determined", "correlation"])
    return {"fit": pd.concat(fit_rows, ignore_index=True) if fit_rows else empty_fit,
            "theory": pd.concat(theory, ignore_index=True) if theory else pd.DataFrame(
                columns=["Omega", "amplitude", "stable", "point", "branch", "M0"]),
            "predictions": pd.concat(preds, ignore_index=True) if preds else pd.DataFrame(
                columns=["data_set", "file", "x", "observed", "predicted", "nominal"]),
            "residuals": pd.DataFrame(stats, columns=[
                "data_set", "fit", "n", "rmse", "r2", "chi2_dof", "runs_z", "quality", "flags"])}

