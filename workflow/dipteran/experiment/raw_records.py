"""A raw forced record -> one point of the forced response, its stroboscopic points, its FRF.

Each response channel is analysed in its own quantity (recordings: the steady window after the
transient, the harmonics by least squares at the drive frequency) and its complex amplitudes
are turned into those of the model coordinate (units.harmonic_to_coordinate: a velocity or an
acceleration divided by (i k omega)^order; a channel of absolute motion minus the base's).
The primary channel -- the first position channel (angle, displacement, or a voltage of one),
else the first response channel -- gives the point; the others must agree with it on the
fundamental (CHANNELS_AGREE).  Time-domain properties need a position: the motion class
(period-n or non-periodic, from the strobe points) and the wells (intra-well or cross-well,
about the saddle at 0) are "unknown" for a record with no position channel.

Units of the outputs: model dipteran -- system (10): T = omega_n t, theta in rad, Omega =
omega/omega_n, the drive M0 = moment / (2 k l^2) (a base acceleration through
units.base_moment at the record's mean angle); model duffing -- SI (s, m, rad/s, m/s^2).
The phase is that of the coordinate's fundamental relative to the drive sin(omega t): the
excitation channel's fundamental when there is one, else the nominal drive starting at the
record's first sample.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from dipteran.experiment import processing, recordings, units
from dipteran.experiment.formats import POSITIONS, Dataset, primary_channel, resolution_si

#: the motions the 1T periodic orbits of a model can describe: a record with another (a
#: period-n, non-periodic) is reported with its class but not fitted, nor drawn as a sweep
#: point (one without a position channel cannot tell, and is taken as it is)
PERIOD_ONE = ("period-1", "unknown (no position channel)")
#: the harmonics fitted to each channel (the fundamental and the distortion)
N_HARMONICS = 5
#: strobe points n periods apart agree within this fraction of the response's range (plus
#: their noise): a record accepted as settled (recordings.settled, 2 % of the fundamental)
#: may still creep by about 1 % of its range per period, which is not a period of its own
STROBE_RTOL = 0.01
#: the longest period (in drive periods) looked for, as far as the steady window affords
#: recordings.PERIOD_REPEATS returns of it
MAX_PERIOD = 8
#: the fundamental of a secondary channel may differ from the primary's by this fraction
#: (sensor calibration): more is reported as disagreeing channels
CHANNELS_AGREE = 0.10


@dataclass(frozen=True)
class Point:
    """One forced record, processed (see the module doc for units)."""

    row: dict
    strobe: pd.DataFrame
    trace: pd.DataFrame
    frf: pd.DataFrame


def _scale(meta: dict) -> float:
    """T = t * scale: model dipteran omega_n (system (10)), duffing 1 (SI)."""
    return units.omega_n(meta["geometry"]) if meta["model"] == "dipteran" else 1.0


def drive(meta: dict) -> tuple[str, float]:
    """(type, level in SI) of a record's drive: a moment (N m) or a base acceleration (m/s^2)."""
    f = meta["forcing"]
    quantity = "moment" if f["type"] == "moment" else "acceleration"
    return f["type"], f["level"] * units.factor(quantity, meta["units"][quantity])


def drive_frequency(meta: dict) -> float:
    """The drive's angular frequency (rad/s) of a stepped record."""
    return meta["forcing"]["frequency"] * units.factor("frequency", meta["units"]["frequency"])


def _orders(omega: float) -> np.ndarray:
    """k omega for the harmonics k = 1..N_HARMONICS."""
    return np.arange(1, N_HARMONICS + 1) * omega


def _drive_harmonics(d: Dataset, keep, omega):
    """(phase of the drive's fundamental, the base's harmonics as a displacement or None)
    from the excitation channel; (0, None) without one: the drive is sin(omega t)."""
    exc = [n for n, c in d.meta["channels"].items() if c["role"] == "excitation"]
    if not exc:
        return 0.0, None
    ch = d.meta["channels"][exc[0]]
    t = d.si["time"].to_numpy()[keep]
    h = recordings.harmonics(t, d.si[exc[0]].to_numpy()[keep], omega, N_HARMONICS,
                             mask=clipped(d, exc[0])[keep])
    quantity = units.channel_reading(ch)[0]
    if quantity == "moment":
        return float(np.angle(h.z[0])), None
    base = units.harmonic_to_coordinate(h.z, units.ORDER[quantity], _orders(omega))
    accel = units.coordinate_to_harmonic(base[0], 2, omega)      # the drive: an acceleration
    return float(np.angle(accel)), base


def clipped(d: Dataset, name: str) -> np.ndarray:
    """The samples of a channel at its range's limit (processing.clipped: a saturated
    sensor), excluded from its fits."""
    return processing.clipped(d.si[name].to_numpy(), resolution_si(d.meta, name))


def _channel(d: Dataset, name: str, keep, omega, base):
    """(harmonics fit, the coordinate's complex amplitudes k = 1..N) of one response channel,
    its clipped samples excluded and a slow drift (a potentiometer's) fitted; a channel of absolute motion has the base's subtracted
    (recordings convention)."""
    ch = d.meta["channels"][name]
    quantity, y = units.channel_coordinate(d.si[name].to_numpy()[keep], ch, d.meta["model"])
    h = recordings.harmonics(d.si["time"].to_numpy()[keep], y, omega, N_HARMONICS, drift=True,
                             mask=clipped(d, name)[keep])
    z = units.harmonic_to_coordinate(h.z, units.ORDER[quantity], _orders(omega))
    if ch.get("frame") == "absolute":
        z = units.relative_to_base(z, base)
    return h, z


def process(d: Dataset) -> Point:
    """Process one stepped forced record (a swept-sine record: `frf`)."""
    meta = d.meta
    if "sweep" in meta["forcing"]:
        return frf(d)
    t = d.si["time"].to_numpy()
    omega = drive_frequency(meta)
    samp = recordings.sampling(d.name, t, omega)
    name = primary_channel(meta)
    ch = meta["channels"][name]
    positional = units.channel_reading(ch)[0] in POSITIONS
    _, y_all = units.channel_coordinate(d.si[name].to_numpy(), ch, meta["model"])
    settle = recordings.steady_start(d.name, t, y_all, omega, mask=clipped(d, name))
    keep = t >= settle.t_start
    ts, ys = t[keep], y_all[keep]
    ref_phase, base = _drive_harmonics(d, keep, omega)
    per_channel = {n: _channel(d, n, keep, omega, base) for n, c in meta["channels"].items()
                   if c["role"] == "response"}
    h, z = per_channel[name]
    amp = float(abs(z[0]))
    # the standard errors: the fit's (noise), or the scatter of the steady windows'
    # fundamentals about their mean where that is larger (what is left of a slow transient)
    steady = (settle.t_windows >= settle.t_start) & np.isfinite(settle.amplitude)
    n_w = int(steady.sum())
    scatter_a = float(np.std(settle.amplitude[steady], ddof=1) / np.sqrt(n_w)) if n_w > 1 else 0.0
    scatter_p = float(np.std(np.unwrap(settle.phase[steady]), ddof=1) / np.sqrt(n_w)) \
        if n_w > 1 else 0.0
    rel = amp / max(float(abs(h.z[0])), 1e-300)       # the primary channel -> the coordinate
    u_amp = max(float(h.amplitude_err[0]), scatter_a) * rel
    u_phase = max(float(h.phase_err[0]), scatter_p)
    phase = float((np.angle(z[0]) - ref_phase + np.pi) % (2 * np.pi) - np.pi)
    disagree = max((abs(abs(zz[0]) / amp - 1) for n, (_, zz) in per_channel.items() if n != name),
                   default=0.0)
    scale = _scale(meta)
    motion = well = "unknown (no position channel)"
    strobe = pd.DataFrame(columns=["file", "Omega", "theta", "omega"])
    if positional:
        ys = ys - h.drift * (ts - h.t_ref)      # a sensor's zero drift would part the strobes
        periods = (ts[-1] - ts[0]) * omega / (2 * np.pi)
        per = recordings.periodicity(ts, ys, omega, name=d.name, mask=clipped(d, name)[keep],
                                     rtol=STROBE_RTOL,
                                     max_n=int(np.clip(periods // (recordings.PERIOD_REPEATS + 1),
                                                       1, MAX_PERIOD)))
        motion, well = per.label, recordings.wells(ys, 0.0, name=d.name)
        strobe = pd.DataFrame({"file": d.name, "Omega": omega / scale, "theta": per.y,
                               "omega": per.v / scale}).dropna()
    # half peak-to-peak of the steady orbit, from the harmonics (the samples underestimate it
    # at few samples per period; recordings)
    tau = np.linspace(0, 2 * np.pi, 721, endpoint=False)
    orbit = sum(np.imag(zk * np.exp(1j * k * tau)) for k, zk in enumerate(z, 1) if np.isfinite(zk))
    kind, level = drive(meta)
    mean = float(h.offset) if positional else np.nan
    if meta["model"] == "dipteran":
        moment = level if kind == "moment" else units.base_moment(
            level, meta["geometry"], mean if positional else 0.0, direction="along")
        level = moment / units.moment_unit(meta["geometry"])
    row = {"file": d.name, "direction": meta["forcing"].get("direction", ""),
           "step": meta["forcing"].get("step", -1), "drive": kind,
           "Omega": omega / scale, "level": level, "channel": name,
           "samples_per_period": samp.samples_per_period, "dropped": samp.dropped_fraction,
           "T_settled": (settle.t_start - t[0]) * scale,
           "periods_discarded": settle.periods_discarded,
           "amplitude": amp, "u_amplitude": u_amp, "phase": phase,
           "u_phase": u_phase, "half_p2p": float(np.ptp(orbit) / 2),
           "half_p2p_samples": float(np.ptp(ys) / 2) if positional else np.nan,
           "mean": mean, "h2": float(abs(z[1]) / amp), "h3": float(abs(z[2]) / amp),
           "motion": motion, "well": well, "channels_disagree": float(disagree)}
    trace = pd.DataFrame({"file": d.name, "T": (t - t[0]) * scale, "y": y_all, "steady": keep}) \
        if positional else pd.DataFrame(columns=TRACE_COLUMNS)
    return Point(row, strobe, trace, pd.DataFrame(columns=FRF_COLUMNS))


FRF_COLUMNS = ["file", "Omega", "gain", "phase", "coherence"]
TRACE_COLUMNS = ["file", "T", "y", "steady"]


def frf(d: Dataset) -> Point:
    """A swept-sine record: H1 from the excitation channel to the primary response (its gain
    in coordinate per unit of the excitation channel's SI reading, system (10) frequencies for
    the mechanism), with the coherence, over the swept band."""
    meta = d.meta
    t = d.si["time"].to_numpy()
    name = primary_channel(meta)
    exc = next(n for n, c in meta["channels"].items() if c["role"] == "excitation")
    quantity, y = units.channel_coordinate(d.si[name].to_numpy(), meta["channels"][name],
                                           meta["model"])
    r = recordings.frf_h1(t, d.si[exc].to_numpy(), y, name=d.name)
    lo, hi = sorted(v * units.factor("frequency", meta["units"]["frequency"])
                    for v in meta["forcing"]["sweep"].values())
    band = (r.omega >= lo) & (r.omega <= hi)
    H = units.harmonic_to_coordinate(r.H[band], units.ORDER[quantity], r.omega[band])
    table = pd.DataFrame({"file": d.name, "Omega": r.omega[band] / _scale(meta), "gain": np.abs(H),
                          "phase": np.angle(H), "coherence": r.coherence[band]})
    return Point({}, pd.DataFrame(columns=["file", "Omega", "theta", "omega"]),
                 pd.DataFrame(columns=TRACE_COLUMNS), table)
