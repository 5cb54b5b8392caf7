"""The SYNTHETIC bench data set: the virtual prototype measured by virtual instruments.

Static moment: a protractor sets the angle (placement error sigma = 0.3 deg about the mark),
a handheld dynamometer on a 100 mm lever reads the holding moment (noise 0.05 N, resolution
0.01 N), each angle approached from below (up) and from above (down), the friction opposing.
Free releases: the wings are held at an angle, released from rest, and tracked by a camera
(240 frames/s, ~1 % of frames dropped, angle noise 0.1 deg quantised to 0.1 deg, a zero
drift of 0.3 deg/s, a tracking window that clips angles below -125 deg).  Forced sweeps: a
moment m0 sin(2 pi f t) drives the bench at stepped f, up then down; the camera record of
each step gives its steady amplitude by `processing.steady_amplitude`.  Every file says
`synthetic: true`.  Deterministic: one seed.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from dipteran.experiment import processing
from dipteran.experiment.prototype import Prototype, holding_moment, simulate
from dipteran.pipeline.io import write_text
from dipteran.statics.landscape import equilibria

LEVER = 0.1                # m: dynamometer lever arm
FORCE_NOISE, FORCE_RES = 0.05, 0.01          # N
ANGLE_SET_NOISE = np.radians(0.3)            # protractor placement (rad)
FPS, DROP = 240.0, 0.01
CAM_NOISE, CAM_RES = np.radians(0.1), np.radians(0.1)
DRIFT = np.radians(0.3)    # rad/s
CLIP_LOW = np.radians(-125.0)
HOLD = 0.1                 # s held before the release


def _geometry(proto):
    return {k: float(v) for k, v in proto.geometry().items()}


def truth(proto: Prototype) -> dict:
    """The prototype's parameters as the fits name them (units of system (10))."""
    p, unit = proto.params(), proto.moment_unit()
    return {"alpha": p.alpha, "beta": p.beta, "gamma": p.gamma, "sigma": 1.0,
            "delta": proto.offset, "bias": proto.bias / unit, "mu_s": proto.friction / unit,
            "kappa": p.kappa, "xi": p.xi, "mu": proto.friction / unit,
            "delta_cam": proto.offset}


def _sidecar(kind, title, units_, columns, instrument, proto, **extra):
    return {"kind": kind, "synthetic": True, "title": title,
            "source": "dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)",
            "units": units_, "columns": columns, "instrument": instrument,
            "geometry": _geometry(proto), **extra,
            "truth": {k: round(float(v), 10) for k, v in truth(proto).items()}}


def static_moment(proto: Prototype, rng, angles_deg):
    """Rows (angle_deg, moment_Nmm, u_moment_Nmm, u_angle_deg, approach) and the sidecar."""
    rows = []
    for direction, s in (("up", 1.0), ("down", -1.0)):
        marks = angles_deg if s > 0 else angles_deg[::-1]
        for mark in marks:
            true = np.radians(mark) - proto.offset + rng.normal(0, ANGLE_SET_NOISE)
            force = holding_moment(proto, true, s) / LEVER + rng.normal(0, FORCE_NOISE)
            force = FORCE_RES * np.round(force / FORCE_RES)
            rows.append((mark, round(force * LEVER * 1e3, 4), direction))
    u_m = np.hypot(FORCE_NOISE, FORCE_RES / np.sqrt(12)) * LEVER * 1e3
    table = pd.DataFrame(rows, columns=["angle_deg", "moment_Nmm", "approach"])
    table.insert(2, "u_moment_Nmm", round(u_m, 4))
    table.insert(3, "u_angle_deg", np.degrees(ANGLE_SET_NOISE).round(4))
    meta = _sidecar("static_moment", "Static moment against angle (SYNTHETIC)",
                    {"angle": "deg", "moment": "N*mm"},
                    {"angle": "angle_deg", "moment": "moment_Nmm",
                     "moment_uncertainty": "u_moment_Nmm", "angle_uncertainty": "u_angle_deg",
                     "direction": "approach"},
                    {"name": "handheld dynamometer on a 100 mm lever; protractor",
                     "resolution": {"moment": FORCE_RES * LEVER * 1e3, "angle": 1.0}}, proto)
    return table, meta


def camera(proto: Prototype, rng, t, theta):
    """What the camera records of a true angle history: frames kept, angle in deg."""
    keep = rng.random(t.size) > DROP
    keep[:3] = keep[-3:] = True
    seen = theta + proto.offset + DRIFT * t + rng.normal(0, CAM_NOISE, t.size)
    seen = np.maximum(CAM_RES * np.round(seen / CAM_RES), CLIP_LOW)
    return t[keep], seen[keep]


def free_release(proto: Prototype, rng, theta0_deg, duration):
    """One release from rest at theta0 (deg, true angle), held HOLD s first."""
    t = np.arange(0.0, duration, 1.0 / FPS) + rng.uniform(0, 1 / FPS)
    t_rel = HOLD + rng.uniform(0, 1 / FPS)
    th0 = np.radians(theta0_deg)
    after = t >= t_rel
    theta = np.full(t.size, th0)
    theta[after] = simulate(proto, th0, np.r_[t_rel, t[after]], t0=t_rel)[0][1:]
    tc, seen = camera(proto, rng, t, theta)
    table = pd.DataFrame({"t_ms": np.round(tc * 1e3, 4), "theta_deg": np.degrees(seen).round(3)})
    meta = _sidecar("free_release", f"Free release from {theta0_deg:g} deg (SYNTHETIC)",
                    {"time": "ms", "angle": "deg"}, {"time": "t_ms", "angle": "theta_deg"},
                    {"name": "camera tracking", "frame_rate": FPS,
                     "resolution": {"angle": float(np.degrees(CAM_RES)), "time": 1e3 / FPS}},
                    proto, notes=f"released at {t_rel * 1e3:.3f} ms (true), omega0 = 0")
    return table, meta


def forced_sweep(proto: Prototype, rng, m0_total, freqs_hz, periods, settle):
    """Up then down sweep of the driving frequency: steady amplitudes (deg) per step."""
    rows = []
    y = np.array([max(e.theta for e in equilibria(proto.params()) if e.kind == "center"), 0.0])
    for direction, grid in (("up", freqs_hz), ("down", freqs_hz[::-1])):
        for f in grid:
            w = 2 * np.pi * f
            tt = np.arange(0.0, periods / f, 1.0 / FPS)
            tt = tt[tt < periods / f * (1 - 1e-9)]
            th, om = simulate(proto, y[0], np.r_[tt, periods / f], omega0=y[1], m0_total=m0_total,
                              omega=w)
            y = np.array([th[-1], om[-1]])
            tc, seen = camera(proto, rng, tt, th[:-1])
            amp = processing.steady_amplitude(tc, seen - DRIFT * tc, 1.0 / f, settle)
            if amp is not None:
                rows.append((f, np.degrees(amp.amplitude), np.degrees(amp.uncertainty), direction))
    table = pd.DataFrame(rows, columns=["f_Hz", "amp_deg", "u_amp_deg", "sweep"]).round(5)
    meta = _sidecar("forced_sweep", "Stepped frequency sweeps, up and down (SYNTHETIC)",
                    {"frequency": "Hz", "angle": "deg", "moment": "N*mm"},
                    {"frequency": "f_Hz", "amplitude": "amp_deg",
                     "amplitude_uncertainty": "u_amp_deg", "direction": "sweep"},
                    {"name": "camera tracking; shaker moment", "frame_rate": FPS,
                     "resolution": {"angle": float(np.degrees(CAM_RES))}}, proto,
                    forcing={"moment_amplitude": float(m0_total * 1e3)}, directions=["up", "down"],
                    notes=f"{periods} forcing periods per step; steady amplitude by "
                          f"processing.steady_amplitude (tol {settle})")
    return table, meta


def write(folder, cfg: dict):
    """Write the data set into `folder` (CSV + YAML per measurement)."""
    folder = Path(folder)
    proto = Prototype()
    rng = np.random.default_rng(cfg["seed"])
    items = {"static_moment": static_moment(proto, rng, np.array(cfg["static_angles_deg"], float))}
    for th0 in cfg["releases_deg"]:
        items[f"release_{th0:+04d}deg".replace("+", "p").replace("-", "m")] = \
            free_release(proto, rng, th0, cfg["release_duration"])
    sweep = cfg["sweep"]
    f = np.round(np.arange(sweep["f_min"], sweep["f_max"] + 1e-9, sweep["f_step"]), 6)
    items["forced_sweep"] = forced_sweep(proto, rng, sweep["moment_amplitude"], f,
                                         sweep["periods"], sweep["settle"])
    for stem, (table, meta) in items.items():
        write_text(folder / f"{stem}.csv", table.to_csv(index=False, lineterminator="\n"))
        write_text(folder / f"{stem}.yaml", yaml.safe_dump(meta, sort_keys=False))
    return sorted(items)
