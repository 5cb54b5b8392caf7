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

Raw records (raw_forced_records, raw_releases, duffing_base_records; write_raw writes the
example folders of data/examples/): raw time series of the bench's sensors (potentiometer,
tip accelerometer, moment sensor, laser displacement; for a magnetically bistable cantilever
without the robot's geometry, simulated by `double_well`: an accelerometer on the mass, a
vibrometer, a displacement transducer and the base accelerometer), in the format of kind
forced_record and of free_release with `channels:`, each with its truth.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from dipteran.experiment import processing, units
from dipteran.experiment.prototype import Prototype, acceleration, holding_moment, simulate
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
    return sorted(items) + write_folder(folder, shipped_records(cfg))


def shipped_records(cfg: dict) -> list:
    """The raw forced records of the shipped set: the steps cfg["shipped_records"] of the raw
    forced_records block (the same bytes as in data/examples/forced_records/)."""
    if not cfg.get("shipped_records"):
        return []
    only = {**cfg, "raw": {"forced_records": cfg["raw"]["forced_records"]}}
    items = raw_items(only)["forced_records"]
    return [it for it in items if it[0] in cfg["shipped_records"]]


# -- raw recordings (data/examples/): the virtual bench's instruments, SYNTHETIC --------------
# Raw time series in the format of kind forced_record and of free_release with `channels:`
# (data/examples/README.md).  Every sensor reads the truth through dipteran.experiment.units
# (from_coordinate: the model coordinate -> what a sensor at radius arm reads, in SI;
# channel_raw: SI -> the channel's unit, a voltage through its sensitivity), then adds its
# imperfections: Gaussian noise, a drift (potentiometer, displacement transducer), clipping at
# its range (accelerometers, laser), quantisation to its resolution.  (A potentiometer reads
# the angle, which is the coordinate: channel_raw alone.)  The sampling instants are
# (k + 1/2)/rate plus a Gaussian jitter, stamped as taken to the time resolution (the jitter
# shows as uneven steps); a fraction of the samples is dropped (missing rows; never the first
# or last three).  The truth of a forced record comes from the simulation itself, over its last
# `truth_periods` drive periods (its motion: the attractor, continued `settle_periods` on).
RAW_FOLDERS = ("forced_records", "releases", "duffing_base")
_SOURCE = "dipteran.experiment.synthetic (virtual prototype, SYNTHETIC)"
_FIT_SAMPLES = 256         # uniform samples per drive period of the truth's harmonic fit
_HARMONICS = 3             # harmonics fitted with the fundamental (orthogonal on that grid)
_STROBES = 17              # strobe states of the continued attractor that name its motion


def _decimals(res: float) -> int:
    """The decimals that write every multiple of `res` exactly (0.002 -> 3, 1e-5 -> 5)."""
    for d in range(13):
        scaled = res * 10 ** d
        if abs(scaled - round(scaled)) <= 1e-9 * scaled:
            return d
    raise ValueError(f"resolution {res!r} needs more than 12 decimals")


def _quantise(values, res: float) -> np.ndarray:
    """Values to the nearest multiple of res, as the shortest decimals (no -0.0)."""
    return np.round(res * np.round(np.asarray(values, float) / res), _decimals(res)) + 0.0


def _reading(rng, clean, noise: float, res: float, limit: float | None = None) -> np.ndarray:
    """A sensor's reading of `clean` (its unit): Gaussian noise, quantised to res, clipped to
    +-limit (the range, taken to the resolution below it)."""
    out = _quantise(clean + rng.normal(0.0, noise, np.shape(clean)), res)
    if limit is not None:
        lim = float(_quantise(res * np.floor(limit / res + 1e-9), res))
        out = np.clip(out, -lim, lim)
    return out


def _instants(rng, duration: float, rate: float, jitter: float) -> np.ndarray:
    """True sampling instants in (0, duration): (k + 1/2)/rate plus the clock's jitter."""
    t = (np.arange(int(np.floor(duration * rate - 0.5)) + 1) + 0.5) / rate
    t = t[t < duration]
    t = t + rng.normal(0.0, jitter, t.size)
    if np.any(np.diff(t) <= 0) or t[0] <= 0 or t[-1] >= duration:
        raise ValueError(f"jitter {jitter!r} s is not small against 1/rate = {1 / rate!r} s")
    return t


def _kept(rng, n: int, drop: float) -> np.ndarray:
    """Mask of the samples kept (~drop of them dropped, never the first or last three)."""
    keep = rng.random(n) >= drop
    keep[:3] = keep[-3:] = True
    return keep


def _stamps(t, unit: str, res: float) -> np.ndarray:
    """Sample times as the DAQ stamps them: in `unit`, to the time resolution res (s)."""
    f = units.factor("time", unit)
    return _quantise(np.asarray(t) / f, res / f)


def _grid(*parts) -> tuple[np.ndarray, list]:
    """The sorted union of time arrays and, for each, its indices into the union."""
    union = np.unique(np.concatenate(parts))
    return union, [np.searchsorted(union, p) for p in parts]


def _harmonic(t, x, omega):
    """(mean, amplitude, phase) of x ~ mean + amplitude sin(omega t + phase) + harmonics."""
    cols = [np.ones_like(t)]
    for k in range(1, _HARMONICS + 1):
        cols += [np.sin(k * omega * t), np.cos(k * omega * t)]
    c = np.linalg.lstsq(np.column_stack(cols), x, rcond=None)[0]
    return float(c[0]), float(np.hypot(c[1], c[2])), float(np.arctan2(c[2], c[1]))


def _motion(xs, vs, omega, scale, tol) -> str:
    """period-p: the stroboscopic states xs, vs (one per drive period) repeat after p periods
    (p <= 8) to tol x scale in the norm sqrt(dx^2 + (dv/omega)^2); else non-periodic."""
    for p in range(1, 9):
        if xs.size > p and np.max(np.hypot(xs[p:] - xs[:-p], (vs[p:] - vs[:-p]) / omega)) \
                <= tol * scale:
            return f"period-{p}"
    return "non-periodic"


def _well(x, saddle) -> str:
    return ("intra-well (right)" if np.min(x) > saddle else
            "intra-well (left)" if np.max(x) < saddle else "cross-well")


def _steady_truth(t_fit, x_fit, xs, vs, later, omega, saddle, tol) -> dict:
    """The truth of a stepped drive: mean, amplitude, phase of the fundamental and the well
    over the record's last periods (t_fit, x_fit: uniform samples); `motion` that of the
    attractor the step settles to (the strobe states `later`, after the record, continued from
    its end state); `transient` the relative change of the record's strobe state (xs, vs) over
    its last p periods, p that motion's period (1 if non-periodic): 0 when settled."""
    mean, amp, phase = _harmonic(t_fit, x_fit, omega)
    scale = max(0.5 * float(np.ptp(x_fit)), 1e-12)
    motion = _motion(*later, omega, scale, tol)
    p = int(motion.split("-")[1]) if motion.startswith("period-") else 1
    change = float(np.hypot(xs[-1] - xs[-1 - p], (vs[-1] - vs[-1 - p]) / omega)) / scale
    return {"amplitude": amp, "phase": phase, "mean": mean, "motion": motion,
            "well": _well(x_fit, saddle), "transient": change}


def _rounded(truth: dict) -> dict:
    return {k: (round(float(v), 10) + 0.0 if not isinstance(v, str) else v)
            for k, v in truth.items()}


def _imperfections(specs: dict, timing: dict, drop: float, extra: str = "") -> str:
    """The notes line that states each channel's imperfections (its unit) and the timing."""
    parts = []
    for name, (unit, s) in specs.items():
        bits = [f"noise sigma {s['noise']:g} {unit}", f"resolution {s['resolution']:g} {unit}"]
        if s.get("drift"):
            bits.append(f"drift {s['drift']:g} {unit}/s")
        if s.get("range"):
            bits.append(f"range +-{s['range']:g} {unit} (clipped beyond)")
        parts.append(f"{name}: " + ", ".join(bits))
    return ("SYNTHETIC. " + "; ".join(parts) + f"; ~{100 * drop:g} % of the samples dropped "
            f"(missing rows); sampling instants jittered (sigma {timing['jitter']:g} s) and "
            f"stamped as taken, to {timing['time_resolution']:g} s."
            + (" " + extra if extra else ""))


def _raw_sidecar(kind, model_, title, units_, columns, channels, instrument, truth_, notes,
                 geometry=None, forcing=None) -> dict:
    meta = {"kind": kind, "synthetic": True, "model": model_, "title": title,
            "source": _SOURCE, "units": units_, "columns": columns, "channels": channels,
            "instrument": instrument}
    if geometry is not None:
        meta["geometry"] = geometry
    if forcing is not None:
        meta["forcing"] = forcing
    meta["notes"] = notes
    meta["truth"] = _rounded(truth_)
    return meta


def _stem(*parts) -> str:
    return "_".join(str(p) for p in parts).replace(".", "p").replace("-", "m")


def saddle(proto: Prototype) -> float:
    """The true angle of the saddle between the wells (the bias moves it off 0)."""
    from scipy.optimize import brentq
    return float(brentq(lambda th: float(holding_moment(proto, th, 0.0)), -0.3, 0.3,
                        xtol=1e-14))


def _pot_spec(s: dict) -> dict:
    return {"role": "response", "quantity": "voltage", "unit": "V",
            "sensitivity": {"value": float(s["sensitivity"]),
                            "per": {"quantity": "angle", "unit": "rad"}}}


def raw_forced_records(proto: Prototype, rng, cfg: dict) -> list:
    """Stepped sine sweeps, up then down, of the moment cfg moment_amplitude sin(2 pi f t)
    (N m, total about O): one forced_record per step, the end state of each step the start of
    the next, `periods` drive periods per step (its transient included).  Channels: pot_V (the
    potentiometer, theta + offset, with a slow drift over the bench clock), acc_g (a tip
    accelerometer at radius arm reading arm thetaddot, clipped at its range), m_Nm (the moment
    sensor; left out of the steps no_excitation_steps).  The steps slow_steps are sampled at
    slow_rate, the rest at sample_rate.  [(stem, table, sidecar)]."""
    f_grid = np.round(np.linspace(cfg["f_min"], cfg["f_max"], cfg["steps"]), 6)
    m0, periods = float(cfg["moment_amplitude"]), int(cfg["periods"])
    n_fit = int(cfg["truth_periods"])
    n_late = max(int(cfg["settle_periods"]), _STROBES)
    pot, acc, mom, timing = cfg["pot"], cfg["acc"], cfg["moment"], cfg["timing"]
    arm = float(acc["arm"])
    spec = {"pot_V": _pot_spec(pot),
            "acc_g": {"role": "response", "quantity": "acceleration", "unit": "g", "arm": arm},
            "m_Nm": {"role": "excitation", "quantity": "moment", "unit": "N*m"}}
    theta_s = saddle(proto)
    y = np.array([max(e.theta for e in equilibria(proto.params()) if e.kind == "center"), 0.0])
    clock, items = 0.0, []
    for direction, grid in (("up", f_grid), ("down", f_grid[::-1])):
        for step, f in enumerate(grid, start=1):
            f = float(f)
            w, duration = 2 * np.pi * f, periods / f
            slow = step in cfg["slow_steps"].get(direction, [])
            rate = float(cfg["slow_rate"] if slow else cfg["sample_rate"])
            t = _instants(rng, duration, rate, timing["jitter"])
            strobe = np.arange(periods + 1) / f
            t_fit = (periods - n_fit + np.arange(n_fit * _FIT_SAMPLES) / _FIT_SAMPLES) / f
            union, (i_t, i_s, i_f) = _grid(t, strobe, t_fit)
            th, om = simulate(proto, y[0], union, omega0=y[1], m0_total=m0, omega=w)
            start, y = y, np.array([th[i_s[-1]], om[i_s[-1]]])
            thdd = acceleration(proto, t, th[i_t], om[i_t], m0_total=m0, omega=w)
            cols = {"t_s": _stamps(t, "s", timing["time_resolution"]),
                    "pot_V": _reading(rng, units.channel_raw(th[i_t] + proto.offset,
                                                             spec["pot_V"])
                                      + pot["drift"] * (clock + t), pot["noise"],
                                      pot["resolution"]),
                    "acc_g": _reading(rng, units.channel_raw(units.from_coordinate(
                        "acceleration", thdd, arm, angular=False), spec["acc_g"]),
                        acc["noise"], acc["resolution"], acc["range"])}
            excitation = step not in cfg["no_excitation_steps"].get(direction, [])
            if excitation:
                cols["m_Nm"] = _reading(rng, units.channel_raw(m0 * np.sin(w * t), spec["m_Nm"]),
                                        mom["noise"], mom["resolution"])
            keep = _kept(rng, t.size, cfg["drop"])
            table = pd.DataFrame({k: v[keep] for k, v in cols.items()})
            later = simulate(proto, y[0], np.arange(n_late + 1) / f, omega0=y[1], m0_total=m0,
                             omega=w)
            steady = _steady_truth(union[i_f], th[i_f], th[i_s], om[i_s],
                                   [v[-_STROBES:] for v in later], w, theta_s, cfg["motion_tol"])
            used = {k: spec[k] for k in cols if k in spec}
            res = {"t_s": timing["time_resolution"], "pot_V": pot["resolution"],
                   "acc_g": acc["resolution"], "m_Nm": mom["resolution"]}
            meta = _raw_sidecar(
                "forced_record", "dipteran",
                f"Stepped sine {f:g} Hz, sweep {direction}, step {step} (SYNTHETIC)",
                {"time": "s", "frequency": "Hz", "moment": "N*m"}, {"time": "t_s"}, used,
                {"name": "potentiometer; tip accelerometer" + ("; moment sensor" if excitation
                                                               else ""),
                 "sample_rate": rate, "resolution": {k: float(res[k]) for k in cols}},
                {**truth(proto), **steady, "theta_start": start[0], "thetadot_start": start[1],
                 "saddle": theta_s},
                _imperfections({"pot_V": ("V", pot), "acc_g": ("g", acc)}
                               | ({"m_Nm": ("N*m", mom)} if excitation else {}), timing,
                               cfg["drop"],
                               f"Drive m0 sin(2 pi f t), t from the step's start (an integer "
                               f"number of periods per step: the drive's phase is continuous). "
                               f"Pot drift over the bench clock (sweep start). truth: amplitude, "
                               f"phase, mean of the true angle over the last {n_fit} periods, "
                               f"theta ~ mean + amplitude sin(2 pi f t + phase); motion: the "
                               f"attractor the step settles to; transient: relative change of "
                               f"the stroboscopic state over the last p periods (period-p); "
                               f"theta_start, thetadot_start the true state at t = 0."),
                geometry=_geometry(proto),
                forcing={"type": "moment", "level": m0, "frequency": f,
                         "direction": direction, "step": step})
            items.append((_stem("step", f"{direction}{step:02d}", f"{f:.2f}Hz"), table, meta))
            clock += duration
    return items


def raw_releases(proto: Prototype, rng, cfg: dict) -> list:
    """Free releases from rest (held `hold` s first), each recorded by one sensor: `laser`
    (displacement at radius arm: the arc length arm (theta + offset), mm, clipped at its
    range) or `pot` (the potentiometer voltage, with a drift).  [(stem, table, sidecar)]."""
    timing, items = cfg["timing"], []
    for rec in cfg["records"]:
        sensor, th0_deg = rec["sensor"], rec["theta0_deg"]
        s = cfg[sensor]
        rate = float(s["sample_rate"])
        t = _instants(rng, cfg["duration"], rate, timing["jitter"])
        t_rel = cfg["hold"] + rng.uniform(0, 1 / rate)
        th0 = np.radians(th0_deg)
        after = t >= t_rel
        theta = np.full(t.size, th0)
        theta[after] = simulate(proto, th0, np.r_[t_rel, t[after]], t0=t_rel)[0][1:]
        seen = theta + proto.offset
        if sensor == "laser":
            name, unit = "laser_mm", "mm"
            spec = {"role": "response", "quantity": "displacement", "unit": "mm",
                    "arm": float(s["arm"])}
            clean = units.channel_raw(units.from_coordinate("displacement", seen, s["arm"]),
                                      spec)
            value = _reading(rng, clean, s["noise"], s["resolution"], s.get("range"))
            what = f"laser displacement sensor at radius {s['arm']:g} m (arc length)"
        elif sensor == "pot":
            name, unit = "pot_V", "V"
            spec = _pot_spec(s)
            clean = units.channel_raw(seen, spec) + s["drift"] * t   # angle: the coordinate
            value = _reading(rng, clean, s["noise"], s["resolution"], s.get("range"))
            what = "potentiometer"
        else:
            raise ValueError(f"release sensor {sensor!r}: one of laser, pot")
        keep = _kept(rng, t.size, cfg["drop"])
        table = pd.DataFrame({"t_ms": _stamps(t, "ms", timing["time_resolution"])[keep],
                              name: value[keep]})
        meta = _raw_sidecar(
            "free_release", "dipteran",
            f"Free release from {th0_deg:g} deg, {sensor} (SYNTHETIC)",
            {"time": "ms"}, {"time": "t_ms"}, {name: spec},
            {"name": what, "sample_rate": rate,
             "resolution": {"t_ms": round(timing["time_resolution"] * 1e3, 12),
                            name: float(s["resolution"])}},
            {**truth(proto), "theta_start": th0, "t_release": t_rel},
            _imperfections({name: (unit, s)}, timing, cfg["drop"],
                           f"Held at {th0_deg:g} deg (true angle), released from rest at "
                           f"{t_rel * 1e3:.3f} ms (true, truth.t_release in s)."),
            geometry=_geometry(proto))
        items.append((_stem("release", sensor, f"{th0_deg:+04d}deg".replace("+", "p")),
                      table, meta))
    return items


def duffing_base_records(rng, cfg: dict) -> list:
    """A bench without the robot's geometry: a magnetically bistable cantilever, the cubic
    double well x'' + c x' + k1 x + k3 x^3 = -a_b(t) (x relative to the base, m; wells at
    +-cfg well, in-well frequency well_frequency, c = 2 damping_ratio omega_w), under the base
    acceleration a_b = level sin(2 pi f t).  Per level (each from rest in the right well):
    stepped frequencies up then down (end state -> next start), then one linear swept sine
    (cfg chirp) from rest.  Channels: acc_abs_g (accelerometer on the mass, ABSOLUTE: x'' +
    a_b, g, clipped at its range), vel_ms (laser vibrometer, relative, m/s), disp_V
    (displacement transducer, V per mm, with a drift), base_ms2 (the base accelerometer,
    the excitation).  Simulated by dipteran.experiment.double_well.  [(stem, table, sidecar)]."""
    # imported here: the robot's data set (write) does not depend on the double-well module
    from dipteran.experiment import double_well as dwm

    w_w = 2 * np.pi * float(cfg["well_frequency"])
    dw = dwm.DoubleWell.from_wells(float(cfg["well"]), w_w, 2 * cfg["damping_ratio"] * w_w)
    periods, n_fit = int(cfg["periods"]), int(cfg["truth_periods"])
    rate = float(cfg["sample_rate"])
    n_late = max(int(cfg["settle_periods"]), _STROBES)
    acc, vel, disp, base, timing = cfg["acc"], cfg["vel"], cfg["disp"], cfg["base"], cfg["timing"]
    spec = {"acc_abs_g": {"role": "response", "quantity": "acceleration", "unit": "g",
                          "frame": "absolute"},
            "vel_ms": {"role": "response", "quantity": "velocity", "unit": "m/s"},
            "disp_V": {"role": "response", "quantity": "voltage", "unit": "V",
                       "sensitivity": {"value": float(disp["sensitivity"]),
                                       "per": {"quantity": "displacement", "unit": "mm"}}},
            "base_ms2": {"role": "excitation", "quantity": "acceleration", "unit": "m/s^2"}}
    res = {"t_s": timing["time_resolution"], "acc_abs_g": acc["resolution"],
           "vel_ms": vel["resolution"], "disp_V": disp["resolution"],
           "base_ms2": base["resolution"]}
    params = {"k1": dw.k1, "k3": dw.k3, "c": dw.c}
    well_x = float(cfg["well"])

    def record(t, x, v, a_b, forcing, clock):
        a_rel = forcing.value(t) - dw.c * v - dw.restoring(x)     # x'' of the model
        cols = {"t_s": _stamps(t, "s", timing["time_resolution"]),
                "acc_abs_g": _reading(rng, units.channel_raw(a_rel + a_b, spec["acc_abs_g"]),
                                      acc["noise"], acc["resolution"], acc["range"]),
                "vel_ms": _reading(rng, units.channel_raw(units.from_coordinate(
                    "velocity", v, angular=False), spec["vel_ms"]), vel["noise"],
                    vel["resolution"]),
                "disp_V": _reading(rng, units.channel_raw(units.from_coordinate(
                    "displacement", x), spec["disp_V"]) + disp["drift"] * (clock + t),
                    disp["noise"], disp["resolution"]),
                "base_ms2": _reading(rng, units.channel_raw(a_b, spec["base_ms2"]),
                                     base["noise"], base["resolution"])}
        keep = _kept(rng, t.size, cfg["drop"])
        return pd.DataFrame({k: v[keep] for k, v in cols.items()})

    imperfections = _imperfections(
        {"acc_abs_g": ("g", acc), "vel_ms": ("m/s", vel), "disp_V": ("V", disp),
         "base_ms2": ("m/s^2", base)}, timing, cfg["drop"],
        "Model x'' + c x' + k1 x + k3 x^3 = -a_b(t), x relative to the base (m); acc_abs_g "
        "reads x'' + a_b; disp_V drifts over the bench clock (the level's sweep start).")
    instrument = {"name": "accelerometer on the mass; laser vibrometer (relative); "
                          "displacement transducer; base accelerometer",
                  "sample_rate": rate, "resolution": {k: float(v) for k, v in res.items()}}
    units_ = {"time": "s", "frequency": "Hz", "acceleration": "m/s^2"}
    items = []
    freqs = [float(f) for f in cfg["frequencies"]]
    for level in (float(a) for a in cfg["levels"]):
        y, clock = np.array([well_x, 0.0]), 0.0
        for direction, grid in (("up", freqs), ("down", freqs[::-1])):
            for step, f in enumerate(grid, start=1):
                w, duration = 2 * np.pi * f, periods / f
                drive = dwm.Forcing(level, w)                                 # a_b(t)
                forcing = dwm.Forcing(units.base_forcing_duffing(level), w,
                                      units.BASE_FORCING_PHASE)               # -a_b(t)
                t = _instants(rng, duration, rate, timing["jitter"])
                strobe = np.arange(periods + 1) / f
                t_fit = (periods - n_fit + np.arange(n_fit * _FIT_SAMPLES) / _FIT_SAMPLES) / f
                union, (i_t, i_s, i_f) = _grid(t, strobe, t_fit)
                x, v = dwm.simulate(dw, y, union, forcing)
                start, y = y, np.array([x[i_s[-1]], v[i_s[-1]]])
                table = record(t, x[i_t], v[i_t], drive.value(t), forcing, clock)
                later = dwm.simulate(dw, y, np.arange(n_late + 1) / f, forcing)[:, -_STROBES:]
                steady = _steady_truth(union[i_f], x[i_f], x[i_s], v[i_s], later, w, 0.0,
                                       cfg["motion_tol"])
                meta = _raw_sidecar(
                    "forced_record", "duffing",
                    f"Base excitation {level:g} m/s^2 at {f:g} Hz, sweep {direction}, "
                    f"step {step} (SYNTHETIC)", units_, {"time": "t_s"}, spec, instrument,
                    {**params, **steady, "x_start": start[0], "xdot_start": start[1],
                     "well_position": well_x},
                    imperfections + f" truth: amplitude, phase, mean of x over the last {n_fit}"
                    f" periods, x ~ mean + amplitude sin(2 pi f t + phase) against a_b = level "
                    f"sin(2 pi f t), t from the step's start; motion: the attractor the step "
                    f"settles to; transient: relative change of the stroboscopic state over "
                    f"the last p periods (period-p); x_start, xdot_start at t = 0.",
                    forcing={"type": "base", "level": level, "frequency": f,
                             "direction": direction, "step": step})
                items.append((_stem("base", f"{level:g}ms2", f"{direction}{step:02d}",
                                    f"{f:.2f}Hz"), table, meta))
                clock += duration
    ch = cfg["chirp"]
    level, f0, f1, duration = (float(ch[k]) for k in ("level", "start", "end", "duration"))
    rate_ = 2 * np.pi * (f1 - f0) / duration                  # rad/s^2
    drive = dwm.Forcing(level, 2 * np.pi * f0, 0.0, rate_)
    forcing = dwm.Forcing(units.base_forcing_duffing(level), 2 * np.pi * f0,
                          units.BASE_FORCING_PHASE, rate_)
    t = _instants(rng, duration, rate, timing["jitter"])
    start = np.array([well_x, 0.0])
    x, v = dwm.simulate(dw, start, np.r_[0.0, t], forcing)[:, 1:]
    table = record(t, x, v, drive.value(t), forcing, 0.0)
    meta = _raw_sidecar(
        "forced_record", "duffing",
        f"Swept sine {f0:g}-{f1:g} Hz, base excitation {level:g} m/s^2 (SYNTHETIC)", units_,
        {"time": "t_s"}, spec, instrument,
        {**params, "x_start": start[0], "xdot_start": start[1], "well_position": well_x,
         "well": _well(x, 0.0)},
        imperfections + f" Linear chirp a_b = level sin(2 pi (f0 t + (f1 - f0) t^2 / "
        f"(2 T))), T = {duration:g} s, from rest in the right well.",
        forcing={"type": "base", "level": level, "sweep": {"start": f0, "end": f1}})
    items.append((_stem("chirp", f"{level:g}ms2", f"{f0:g}to{f1:g}Hz"), table, meta))
    return items


def _csv(table: pd.DataFrame) -> str:
    """The table as CSV, each column with the fewest decimals that write it exactly."""
    cols = []
    for name in table.columns:
        v = table[name].to_numpy(float) + 0.0
        d = next((d for d in range(13) if np.array_equal(np.round(v, d), v)), None)
        if d is None:
            raise ValueError(f"column {name!r} is not written to a resolution (> 12 decimals)")
        cols.append([f"{x:.{d}f}" for x in v])
    return "\n".join([",".join(table.columns)] + [",".join(r) for r in zip(*cols)]) + "\n"


def write_folder(folder, items) -> list:
    """Write [(stem, table, sidecar)] into `folder` as stem.csv + stem.yaml; the stems."""
    folder = Path(folder)
    for stem, table, meta in items:
        write_text(folder / f"{stem}.csv", _csv(table))
        write_text(folder / f"{stem}.yaml", yaml.safe_dump(meta, sort_keys=False))
    return [stem for stem, _, _ in items]


def raw_items(cfg: dict) -> dict:
    """{folder name: [(stem, table, sidecar)]} of the raw blocks in cfg["raw"] (those present),
    each from its own random stream, seeded by cfg["seed"] and the folder's place in
    RAW_FOLDERS (so that one folder's records do not depend on the others')."""
    raw, out = cfg.get("raw") or {}, {}
    for i, name in enumerate(RAW_FOLDERS, start=1):
        if name not in raw:
            continue
        rng = np.random.default_rng([cfg["seed"], i])
        if name == "forced_records":
            out[name] = raw_forced_records(Prototype(), rng, raw[name])
        elif name == "releases":
            out[name] = raw_releases(Prototype(), rng, raw[name])
        else:
            out[name] = duffing_base_records(rng, raw[name])
    return out


def write_raw(folder, cfg: dict) -> dict:
    """Write each raw block of cfg["raw"] into folder/NAME/; {NAME: stems}."""
    return {name: write_folder(Path(folder) / name, items)
            for name, items in raw_items(cfg).items()}
