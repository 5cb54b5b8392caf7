"""The release fit against the truth over many SYNTHETIC data sets: errors in units of the
stated standard error, and the coverage of the 68 % intervals.

A data set is the shipped design (config experiment.synthetic: the static readings and the
releases) measured from one seed by `synthetic`, processed by `processing` and fitted as
`bench.fit_parameters` does (static fit, then the releases with the static fit as prior).
The switches that isolate a cause: the prototype (Prototype.replace: bias=0, friction=0,
offset=0), the static parameters the release fit refines (`refined`; ("alpha", "beta") is the
fit before the bias was refined), and `static_from_truth`, the static values replaced by the
prototype's before the release fit (held exactly: their prior is made negligibly narrow).

    python -m dipteran.experiment.coverage --seeds 0-19 [--refined alpha,beta]
        [--static-from-truth bias] [--prototype bias=0]
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from dipteran.pipeline import safeyaml

from dipteran.experiment import identify, processing, synthetic, units
from dipteran.experiment.prototype import Prototype

CONFIG = Path(__file__).resolve().parents[3] / "config" / "config.yaml"
#: the prior width (relative) of a static value taken from the truth: held, not fitted
EXACT = 1e-6


def design(config=CONFIG) -> tuple[dict, float]:
    """(config experiment.synthetic, experiment.release_window) of the shipped data set."""
    exp = safeyaml.load_file(config)["experiment"]
    return exp["synthetic"], float(exp["release_window"])


def data_set(seed: int, cfg: dict, window: float, proto: Prototype = Prototype()):
    """(static readings: theta, moment, u_moment, u_theta, direction, dimensionless;
    identify.ReleaseData per release) of one seed, generated in the order of synthetic.write."""
    rng = np.random.default_rng(seed)
    geo = proto.geometry()

    def x(quantity, unit, values):               # the bench files' one conversion (units)
        return units.to_dimensionless(quantity, np.asarray(values) * units.factor(quantity, unit),
                                      geo)

    table, _ = synthetic.static_moment(proto, rng, np.array(cfg["static_angles_deg"], float))
    static = {"theta": x("angle", "deg", table["angle_deg"]),
              "moment": x("moment", "N*mm", table["moment_Nmm"]),
              "u_moment": x("moment", "N*mm", table["u_moment_Nmm"]),
              "u_theta": x("angle", "deg", table["u_angle_deg"]),
              "direction": np.where(table["approach"] == "up", 1.0, -1.0)}
    releases = []
    for th0 in cfg["releases_deg"]:
        tab, _ = synthetic.free_release(proto, rng, th0, cfg["release_duration"])
        r = processing.release(f"{th0}", x("time", "ms", tab["t_ms"]),
                               x("angle", "deg", tab["theta_deg"]), synthetic.CAM_RES)
        m = r.t - r.t_release <= window
        releases.append(identify.ReleaseData(r.t[m] - r.t_release, r.theta[m],
                                             r.theta_release, r.noise))
    return static, releases


def release_errors(seed: int, cfg: dict, window: float, proto: Prototype = Prototype(),
                   refined=identify.REFINED, static_from_truth=()) -> pd.DataFrame:
    """One row per parameter the release fit reports (identify.DYNAMIC_NAMES and the refined
    static ones): value, stderr, truth and z = (value - truth)/stderr, for the data set of
    `seed`."""
    truth = synthetic.truth(proto)
    st, rels = data_set(seed, cfg, window, proto)
    nom = proto.params()
    fs = identify.fit_static(st["theta"], st["moment"], st["u_moment"], st["u_theta"],
                             st["direction"], nom.alpha, nom.beta, nom.gamma)
    refined = tuple(refined)
    static, cov = dict(fs.values), identify.static_covariance(fs, refined)
    for name in static_from_truth:
        if name not in ("alpha", "beta", "gamma", "bias"):
            raise ValueError(f"static_from_truth: {name!r} is not one of alpha, beta, gamma, bias")
        # the fit's bias is in the static curve's units (M = sigma M_s - bias)
        static[name] = truth[name] * (static["sigma"] if name == "bias" else 1.0)
        if name in refined:
            i = refined.index(name)
            cov[i, :] = cov[:, i] = 0.0
            cov[i, i] = (EXACT * max(abs(static[name]), 1e-3)) ** 2
    fd = identify.fit_releases(rels, static, cov, kappa0=nom.kappa, refined=refined)
    rows = [{"seed": seed, "parameter": n, "value": fd.values[n], "stderr": fd.stderr[n],
             "truth": truth[n]} for n in fd.values]
    out = pd.DataFrame(rows)
    return out.assign(z=(out["value"] - out["truth"]) / out["stderr"])


def summary(errors: pd.DataFrame, pooled=identify.DYNAMIC_NAMES) -> pd.DataFrame:
    """Per parameter, and 'all' (the parameters `pooled`): mean z, rms z and the fraction of
    |z| <= 1 (the coverage of the 68 % intervals)."""
    def row(z):
        return {"mean_z": z.mean(), "rms_z": float(np.sqrt(np.mean(z ** 2))),
                "coverage": float(np.mean(np.abs(z) <= 1.0)), "n": int(z.size)}
    out = {n: row(g["z"]) for n, g in errors.groupby("parameter", sort=False)}
    out["all"] = row(errors.loc[errors["parameter"].isin(pooled), "z"])
    return pd.DataFrame(out).T


def _seeds(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi) + 1)) if hi else [int(s) for s in text.split(",")]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0-19", help="a range lo-hi or a list a,b,c")
    ap.add_argument("--refined", default=",".join(identify.REFINED))
    ap.add_argument("--static-from-truth", default="")
    ap.add_argument("--prototype", default="", help="changes, e.g. bias=0,friction=0")
    a = ap.parse_args(argv)
    proto = Prototype().replace(**{k: float(v) for k, v in
                                   (kv.split("=") for kv in a.prototype.split(",") if kv)})
    cfg, window = design()
    errors = pd.concat([release_errors(s, cfg, window, proto, a.refined.split(","),
                                       [n for n in a.static_from_truth.split(",") if n])
                        for s in _seeds(a.seeds)], ignore_index=True)
    print(summary(errors).to_string(float_format=lambda x: f"{x:.3f}"))


if __name__ == "__main__":
    main()
