"""The raw SYNTHETIC recordings of the virtual bench (synthetic.raw_forced_records,
raw_releases, duffing_base_records), on small configurations.

Oracles, independent of the recording code: the motion is simulated again here, from the
configuration alone (the first step from the well, each next from the end of the previous
one), densely, and its derivatives taken by finite differences; the raw channels are turned
back into the model coordinate by dipteran.experiment.units; the residual must be the stated
noise (noise, quantisation and the time stamp's error, per sample), the dropped samples and
the clipped ones must be what the configuration says, and the files as lean as their
resolution."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from dipteran.experiment import double_well, prototype, synthetic, units
from dipteran.statics.landscape import equilibria

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "data" / "examples"
G0 = 9.80665                 # standard gravity: the unit g, stated here independently
SEED = 4242
TIMING = {"jitter": 2.0e-5, "time_resolution": 1.0e-5}
FORCED = {"moment_amplitude": 0.015, "f_min": 7.0, "f_max": 7.6, "steps": 2, "periods": 12,
          "truth_periods": 4, "motion_tol": 0.01, "settle_periods": 17,
          "sample_rate": 240.0, "slow_rate": 64.0, "slow_steps": {"up": [2]},
          "no_excitation_steps": {"down": [1]},
          "pot": {"sensitivity": 0.8, "noise": 0.001, "resolution": 0.001, "drift": 2.0e-3},
          "acc": {"arm": 0.1, "noise": 0.01, "resolution": 0.002, "range": 2.5},
          "moment": {"noise": 2.0e-5, "resolution": 1.0e-5},
          "drop": 0.05, "timing": TIMING}
RELEASES = {"duration": 1.5, "hold": 0.1,
            "records": [{"theta0_deg": 100, "sensor": "laser"},
                        {"theta0_deg": 60, "sensor": "pot"}],
            "laser": {"arm": 0.1, "sample_rate": 500.0, "noise": 0.02, "resolution": 0.01,
                      "range": 175.0},
            "pot": {"sample_rate": 240.0, "sensitivity": 0.8, "noise": 0.001,
                    "resolution": 0.001, "drift": 2.0e-3},
            "drop": 0.05, "timing": TIMING}
DUFFING = {"well": 0.003, "well_frequency": 8.0, "damping_ratio": 0.02, "levels": [1.0],
           "frequencies": [6.0, 9.0], "periods": 12, "truth_periods": 4, "motion_tol": 0.01,
           "settle_periods": 17, "sample_rate": 64.0,
           "chirp": {"level": 0.15, "start": 5.0, "end": 9.0, "duration": 6.0},
           "acc": {"noise": 0.002, "resolution": 0.001, "range": 2.0},
           "vel": {"noise": 2.0e-4, "resolution": 1.0e-4},
           "disp": {"sensitivity": 1.0, "noise": 0.002, "resolution": 0.001, "drift": 1.0e-3},
           "base": {"noise": 0.005, "resolution": 0.001},
           "drop": 0.05, "timing": TIMING}
CFG = {"seed": SEED, "raw": {"forced_records": FORCED, "releases": RELEASES,
                             "duffing_base": DUFFING}}
DT = 2e-4                    # s: the dense grid of the oracle's finite differences (its
#                              truncation and the integrator's error both ~1e-2 of the noise)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    folder = tmp_path_factory.mktemp("raw")
    stems = synthetic.write_raw(folder, CFG)
    return folder, stems


def _load(folder, name):
    """[(stem, table, sidecar)] as written (the files, not the generator's objects)."""
    out = []
    for side in sorted((folder / name).glob("*.yaml")):
        out.append((side.stem, pd.read_csv(side.with_suffix(".csv")),
                    yaml.safe_load(side.read_text())))
    return out


def _ordered(items):
    """Forced records in bench order: the up sweep, then the down sweep, by step."""
    return sorted(items, key=lambda it: (it[2]["forcing"]["direction"] != "up",
                                         it[2]["forcing"]["step"]))


def _dense(fn, t_end):
    """x, x', x'' on a uniform grid of step DT (central differences of a dense solution)."""
    t = np.arange(0.0, t_end + 3 * DT, DT)
    x = fn(t)
    return t, x, np.gradient(x, DT), np.gradient(np.gradient(x, DT), DT)


def _timing_sigma(rate_of_change):
    """The error a stamp's time makes in a reading: the stamp is the sampling instant (its
    jitter included) to the time resolution, so only that quantisation."""
    return np.abs(rate_of_change) * TIMING["time_resolution"] / math.sqrt(12)


def _robust_std(z):
    return 1.4826 * np.median(np.abs(z - np.median(z)))


def _sensor_sigma(noise, res):
    return math.hypot(noise, res / math.sqrt(12))


class Pooled(dict):
    """Normalised residuals z = residual / stated sigma, pooled per channel over the records:
    `check` asserts that each pool has mean 0 and std 1 within 4 standard errors (robust: the
    MAD-based std, for a channel where a few samples are spoiled by a kink of the motion)."""

    def add(self, channel, z):
        self.setdefault(channel, []).append(np.asarray(z, float))

    def check(self, robust=()):
        assert self
        for channel, parts in self.items():
            z = np.concatenate(parts)
            n = z.size
            assert n >= 100, (channel, n)
            if channel in robust:
                assert abs(np.median(z)) < 5 / math.sqrt(n), (channel, np.median(z))
                assert abs(_robust_std(z) - 1) < 5 * 0.83 / math.sqrt(n) + 0.02, \
                    (channel, _robust_std(z), n)
                assert np.mean(np.abs(z) > 5) < 0.02, channel
            else:
                assert abs(np.mean(z)) < 4 / math.sqrt(n), (channel, np.mean(z))
                assert abs(np.std(z) - 1) < 4 / math.sqrt(2 * n) + 0.02, (channel, np.std(z), n)


def _line(t, r, sigma):
    """Straight line through the residual r(t), and 5 standard errors of its slope and
    intercept for a noise sigma."""
    line = np.polyfit(t, r, 1)
    s_slope = sigma / (math.sqrt(t.size) * np.std(t))
    s_icpt = sigma * math.sqrt(1 / t.size + np.mean(t) ** 2 / (t.size * np.var(t)))
    return line, 5 * s_slope, 5 * s_icpt


def test_same_seed_same_bytes_other_seed_other_bytes(written, tmp_path):
    folder, stems = written
    again = synthetic.write_raw(tmp_path / "again", CFG)
    assert again == stems and all(stems.values())
    files = sorted(p.relative_to(folder) for p in folder.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(tmp_path / "again")
                           for p in (tmp_path / "again").rglob("*") if p.is_file())
    for f in files:
        assert (folder / f).read_bytes() == (tmp_path / "again" / f).read_bytes(), f
    other = synthetic.raw_items({"seed": SEED + 1, "raw": {"releases": RELEASES}})["releases"]
    mine = _load(folder, "releases")
    assert not any(a[1].equals(b[1]) for a, b in zip(mine, other))


def test_every_file_is_synthetic_with_its_truth(written):
    folder, _ = written
    for name in synthetic.RAW_FOLDERS:
        for stem, _, meta in _load(folder, name):
            assert meta["synthetic"] is True and "SYNTHETIC" in meta["title"], stem
            assert meta["truth"], stem


def test_forced_records_recover_the_simulated_angle_and_acceleration(written):
    """pot_V -> angle and acc_g -> thetaddot (units.channel_si, units.to_coordinate) against
    the prototype simulated again here: residuals are the stated noise per sample (the pot's
    after its zero offset and drift are removed by a straight line), the drift the stated
    one, and the chain of steps (each from the end of the last) reproduces truth's starts."""
    folder, _ = written
    proto = prototype.Prototype()
    items = _ordered(_load(folder, "forced_records"))
    assert [it[2]["forcing"]["direction"] for it in items] == ["up", "up", "down", "down"]
    y = (max(e.theta for e in equilibria(proto.params()) if e.kind == "center"), 0.0)
    pot, acc = FORCED["pot"], FORCED["acc"]
    clock, pool = 0.0, Pooled()
    for stem, table, meta in items:
        f, m0 = meta["forcing"]["frequency"], meta["forcing"]["level"]
        duration = FORCED["periods"] / f
        assert meta["truth"]["theta_start"] == pytest.approx(y[0], abs=1e-6), stem
        assert meta["truth"]["thetadot_start"] == pytest.approx(y[1], abs=1e-4), stem

        def solve(t, y=y, f=f, m0=m0):
            return prototype.simulate(proto, y[0], t, omega0=y[1], m0_total=m0,
                                      omega=2 * np.pi * f)[0]

        tg, th, thd, thdd = _dense(solve, duration)
        t = table["t_s"].to_numpy()
        q, angle = units.channel_si(table["pot_V"].to_numpy(), meta["channels"]["pot_V"])
        assert q == "angle"
        r = angle - np.interp(t, tg, th)
        sig = np.hypot(_sensor_sigma(pot["noise"], pot["resolution"]) / pot["sensitivity"],
                       _timing_sigma(np.interp(t, tg, thd)))
        line, tol_slope, tol_icpt = _line(t, r, float(np.sqrt(np.mean(sig ** 2))))
        # the drift, in rad/s, and the zero: the instrument offset plus the drift so far
        assert line[0] == pytest.approx(pot["drift"] / pot["sensitivity"], abs=tol_slope), stem
        assert line[1] == pytest.approx(proto.offset + pot["drift"] * clock / pot["sensitivity"],
                                        abs=tol_icpt), stem
        pool.add("pot_V", (r - np.polyval(line, t)) / sig)
        # the accelerometer, unclipped samples; its residual is noise, quantisation, timing
        spec = meta["channels"]["acc_g"]
        q, a_si = units.channel_si(table["acc_g"].to_numpy(), spec)
        assert q == "acceleration"
        a = units.to_coordinate(q, a_si, spec["arm"], angular=units.angular("acceleration", "g"))
        free = np.abs(table["acc_g"].to_numpy()) < acc["range"]
        jerk = np.gradient(thdd, DT)
        sig = np.hypot(_sensor_sigma(acc["noise"], acc["resolution"]) * G0 / acc["arm"],
                       _timing_sigma(np.interp(t, tg, jerk)))
        pool.add("acc_g", (a - np.interp(t, tg, thdd))[free] / sig[free])
        end = prototype.simulate(proto, y[0], [0.0, duration], omega0=y[1], m0_total=m0,
                                 omega=2 * np.pi * f)
        y, clock = (float(end[0][-1]), float(end[1][-1])), clock + duration
    # robust: the Coulomb friction's step in thetaddot at a reversal spoils a few samples
    pool.check(robust=("acc_g",))


def test_forced_truth_is_the_fundamental_of_the_simulated_angle(written):
    """truth amplitude, phase (theta ~ mean + A sin(2 pi f t + phase)), mean and well from an
    FFT of the angle simulated here over the last truth_periods, from truth's start."""
    folder, _ = written
    proto = prototype.Prototype()
    saddle = synthetic.saddle(proto)
    assert abs(float(prototype.holding_moment(proto, saddle))) < 1e-10
    for stem, _, meta in _load(folder, "forced_records"):
        tr, f = meta["truth"], meta["forcing"]["frequency"]
        n, per = FORCED["truth_periods"], 512
        t = (FORCED["periods"] - n + np.arange(n * per) / per) / f
        th = prototype.simulate(proto, tr["theta_start"], np.r_[0.0, t],
                                omega0=tr["thetadot_start"], m0_total=FORCED["moment_amplitude"],
                                omega=2 * np.pi * f)[0][1:]
        X = np.fft.rfft(th) / th.size
        z1 = 2 * X[n] * np.exp(-1j * 2 * np.pi * f * t[0])     # the phase at t = 0
        # (to 1e-3: an unsettled record is no exact harmonic, and its samples differ)
        assert tr["amplitude"] == pytest.approx(abs(z1), rel=1e-3), stem
        # A sin(wt + p) = Im(A e^{i(wt + p)}): the FFT's cos phase is p - pi/2
        assert math.remainder(tr["phase"] - (np.angle(z1) + np.pi / 2), 2 * np.pi) \
            == pytest.approx(0.0, abs=1e-3), stem
        assert tr["mean"] == pytest.approx(X[0].real, abs=1e-4), stem
        assert tr["well"] == ("intra-well (right)" if th.min() > saddle else
                              "intra-well (left)" if th.max() < saddle else "cross-well")
        assert tr["motion"].startswith("period-") or tr["motion"] == "non-periodic"


def test_sampling_drops_and_rates_are_as_configured(written):
    """Each record's rows are the (k + 1/2)/rate instants of its duration minus the dropped
    ones: the dropped fraction over all records is drop within 4 binomial sigmas; gaps are
    where rows are missing; one-sample steps spread by the jitter (twice, and the stamp's
    quantisation); slow steps at slow_rate; the excitation left out as configured."""
    folder, _ = written
    dropped = expected = 0
    jit = []
    for name in ("forced_records", "duffing_base", "releases"):
        for stem, table, meta in _load(folder, name):
            rate = meta["instrument"]["sample_rate"]
            forcing = meta.get("forcing", {})
            duration = (RELEASES["duration"] if name == "releases" else
                        DUFFING["chirp"]["duration"] if "sweep" in forcing else
                        (FORCED if name == "forced_records" else DUFFING)["periods"]
                        / forcing["frequency"])
            n = int(np.sum((np.arange(int(duration * rate) + 2) + 0.5) / rate < duration))
            t = table.iloc[:, 0].to_numpy() * units.factor("time", meta["units"]["time"])
            assert np.all(np.diff(t) > 0), stem
            assert 0.8 * n <= len(table) <= n, stem
            steps = np.round(np.diff(t) * rate).astype(int)
            assert steps.min() >= 1 and steps.sum() == n - 1, stem     # gaps = missing rows
            one = np.diff(t)[steps == 1] - 1 / rate                    # the clock's jitter
            jit.append(one)
            dropped += n - len(table)
            expected += n - 6                                         # first/last 3 kept
            if name == "forced_records":
                fd = forcing["direction"]
                slow = forcing["step"] in FORCED["slow_steps"].get(fd, [])
                assert rate == (FORCED["slow_rate"] if slow else FORCED["sample_rate"]), stem
                has = "m_Nm" in table
                assert has == (forcing["step"] not in FORCED["no_excitation_steps"].get(fd, []))
                assert has == ("m_Nm" in meta["channels"])
    one = np.concatenate(jit)
    spread = math.sqrt(2 * TIMING["jitter"] ** 2 + 2 * TIMING["time_resolution"] ** 2 / 12)
    assert abs(np.std(one) / spread - 1) < 4 / math.sqrt(2 * one.size) + 0.02, np.std(one)
    p = FORCED["drop"]
    assert abs(dropped - p * expected) <= 4 * math.sqrt(expected * p * (1 - p)) + 1, \
        (dropped, expected)


def test_clipping_is_at_the_configured_range(written):
    """The tip accelerometer reads exactly +-range where the true acceleration (simulated
    here) exceeds the range by 5 noise sigmas, and never where it is 5 sigmas below; this
    configuration clips some samples, and the laser of the releases clips at its range."""
    folder, _ = written
    proto = prototype.Prototype()
    acc = FORCED["acc"]
    clipped = 0
    for stem, table, meta in _load(folder, "forced_records"):
        tr, f = meta["truth"], meta["forcing"]["frequency"]
        t = table["t_s"].to_numpy()
        tg, th, thd, thdd = _dense(lambda tt: prototype.simulate(
            proto, tr["theta_start"], tt, omega0=tr["thetadot_start"],
            m0_total=FORCED["moment_amplitude"], omega=2 * np.pi * f)[0],
            FORCED["periods"] / f)
        true_g = np.interp(t, tg, thdd) * acc["arm"] / G0
        read = table["acc_g"].to_numpy()
        assert np.abs(read).max() <= acc["range"] + 1e-12, stem
        s = 5 * acc["noise"] + acc["resolution"]
        over = np.abs(true_g) > acc["range"] + s
        assert np.all(read[over] == np.sign(true_g[over]) * acc["range"]), stem
        assert np.all(np.abs(read[np.abs(true_g) < acc["range"] - s]) < acc["range"]), stem
        clipped += int(np.sum(np.abs(read) == acc["range"]))
    assert clipped > 0
    laser = [it for it in _load(folder, "releases") if "laser_mm" in it[1]][0][1]["laser_mm"]
    assert laser.max() == RELEASES["laser"]["range"] and np.sum(laser == laser.max()) >= 2


def test_releases_recover_the_simulated_release(written):
    """laser_mm (arc length at arm) and pot_V back to the angle (units) match the release
    simulated here from rest at theta0 (config) at truth's release time (which lies in the
    configured hold plus one sample), the offset and (pot) drift removed by a straight line."""
    folder, _ = written
    proto, pool = prototype.Prototype(), Pooled()
    for (stem, table, meta), rec in zip(sorted(_load(folder, "releases"),
                                               key=lambda it: it[0].startswith("release_pot")),
                                        RELEASES["records"]):
        s = RELEASES[rec["sensor"]]
        t_rel = meta["truth"]["t_release"]
        assert RELEASES["hold"] <= t_rel <= RELEASES["hold"] + 1 / s["sample_rate"]
        th0 = math.radians(rec["theta0_deg"])
        assert meta["truth"]["theta_start"] == pytest.approx(th0)
        t = table["t_ms"].to_numpy() * 1e-3
        name, spec = next(iter(meta["channels"].items()))
        q, si = units.channel_si(table[name].to_numpy(), spec)
        angle = units.to_coordinate(q, si, spec.get("arm", 1.0)) if q == "displacement" else si

        def release(tt):
            out = np.full(tt.size, th0)
            after = tt > t_rel
            out[after] = prototype.simulate(proto, th0, np.r_[t_rel, tt[after]], t0=t_rel)[0][1:]
            return out

        tg, th, thd, _ = _dense(release, RELEASES["duration"])
        r = angle - np.interp(t, tg, th)
        unclipped = np.abs(table[name].to_numpy()) < s["range"] if "range" in s else \
            np.ones(t.size, bool)
        scale = s["sensitivity"] if rec["sensor"] == "pot" else 1e3 * s["arm"]   # per rad
        sig = np.hypot(_sensor_sigma(s["noise"], s["resolution"]) / scale,
                       _timing_sigma(np.interp(t, tg, thd)))
        line, tol_slope, tol_icpt = _line(t[unclipped], r[unclipped],
                                          float(np.sqrt(np.mean(sig[unclipped] ** 2))))
        assert line[1] == pytest.approx(proto.offset, abs=tol_icpt), stem
        assert line[0] == pytest.approx(s.get("drift", 0.0) / scale, abs=tol_slope), stem
        pool.add(rec["sensor"], (r - np.polyval(line, t))[unclipped] / sig[unclipped])
    # robust: the release instant (a kink in the angle) spoils a sample or two
    pool.check(robust=("laser", "pot"))


def _duffing_oracle(meta, y0):
    """x(t) of the double well from the config (k1, k3, c by hand), forced by -a_b(t) =
    level sin(omega t + pi) (the record's own drive; a cross-well transient is chaotic, so
    written as the generator's rounding writes it), simulated on the dense grid."""
    w = 2 * np.pi * DUFFING["well_frequency"]
    k1 = -w ** 2 / 2
    dw = double_well.DoubleWell(k1, -k1 / DUFFING["well"] ** 2, 2 * DUFFING["damping_ratio"] * w)
    assert (meta["truth"]["k1"], meta["truth"]["k3"], meta["truth"]["c"]) == \
        pytest.approx((dw.k1, dw.k3, dw.c), rel=1e-9)
    fo = meta["forcing"]
    if "sweep" in fo:
        f0, f1 = fo["sweep"]["start"], fo["sweep"]["end"]
        T = DUFFING["chirp"]["duration"]
        drive = double_well.Forcing(fo["level"], 2 * np.pi * f0, math.pi,
                                    2 * np.pi * (f1 - f0) / T)
    else:
        T = DUFFING["periods"] / fo["frequency"]
        drive = double_well.Forcing(fo["level"], 2 * np.pi * fo["frequency"], math.pi)
    tg, x, v, a = _dense(lambda tt: double_well.simulate(dw, y0, tt, drive)[0], T)
    return dw, drive, T, tg, x, v, a


def test_duffing_absolute_minus_base_is_the_relative_acceleration(written):
    """acc_abs_g - base_ms2 (both to m/s^2 by units) = x'' of the double well simulated here
    (finite differences of a dense solution), and vel_ms, disp_V are x' and x (the latter
    with its drift); each residual within its stated noise; the steps chain (end -> start)."""
    folder, _ = written
    acc, vel, disp, base = (DUFFING[k] for k in ("acc", "vel", "disp", "base"))
    items = _load(folder, "duffing_base")
    steps = _ordered([it for it in items if "frequency" in it[2]["forcing"]])
    chirp = [it for it in items if "sweep" in it[2]["forcing"]]
    assert len(chirp) == 1 and "base_ms2" in chirp[0][2]["channels"]
    y0, clock, pool = np.array([DUFFING["well"], 0.0]), 0.0, Pooled()
    for stem, table, meta in steps + chirp:
        if "sweep" in meta["forcing"]:
            y0, clock = np.array([DUFFING["well"], 0.0]), 0.0
        assert (meta["truth"]["x_start"], meta["truth"]["xdot_start"]) == \
            pytest.approx(tuple(y0), abs=1e-9), stem
        assert meta["channels"]["acc_abs_g"]["frame"] == "absolute"
        dw, drive, T, tg, x, v, a = _duffing_oracle(meta, y0)
        t = table["t_s"].to_numpy()
        _, a_abs = units.channel_si(table["acc_abs_g"].to_numpy(), meta["channels"]["acc_abs_g"])
        _, a_b = units.channel_si(table["base_ms2"].to_numpy(), meta["channels"]["base_ms2"])
        # the base accelerometer reads a_b = -drive
        jb = np.gradient(-drive.value(tg), DT)
        sig_b = np.hypot(_sensor_sigma(base["noise"], base["resolution"]),
                         _timing_sigma(np.interp(t, tg, jb)))
        pool.add("base_ms2", (a_b + drive.value(t)) / sig_b)
        # the physics: absolute minus base is the relative acceleration
        free = np.abs(table["acc_abs_g"].to_numpy()) < acc["range"]
        # (abs and base are sampled at one instant: the stamp's error is that of x'')
        sig = np.hypot.reduce([np.full(t.size, _sensor_sigma(acc["noise"], acc["resolution"])
                                       * G0),
                               np.full(t.size, _sensor_sigma(base["noise"], base["resolution"])),
                               _timing_sigma(np.interp(t, tg, np.gradient(a, DT)))])
        rel = units.relative_to_base(a_abs, a_b)
        pool.add("acc_abs_g - base_ms2", (rel - np.interp(t, tg, a))[free] / sig[free])
        # the vibrometer (relative velocity) and the displacement transducer
        _, vv = units.channel_si(table["vel_ms"].to_numpy(), meta["channels"]["vel_ms"])
        sig = np.hypot(_sensor_sigma(vel["noise"], vel["resolution"]),
                       _timing_sigma(np.interp(t, tg, a)))
        pool.add("vel_ms", (vv - np.interp(t, tg, v)) / sig)
        q, xx = units.channel_si(table["disp_V"].to_numpy(), meta["channels"]["disp_V"])
        assert q == "displacement"
        per_m = disp["sensitivity"] * 1e3                                      # V per m
        r = xx - np.interp(t, tg, x) - disp["drift"] * (clock + t) / per_m
        sig = np.hypot(_sensor_sigma(disp["noise"], disp["resolution"]) / per_m,
                       _timing_sigma(np.interp(t, tg, v)))
        pool.add("disp_V", r / sig)
        if "sweep" not in meta["forcing"]:
            end = double_well.simulate(dw, y0, [0.0, T], drive)[:, -1]
            y0, clock = end, clock + T
    pool.check()


def test_duffing_truth_and_channels(written):
    """Every step of the high level drives across the barrier in this configuration (the
    simulated x changes sign), as truth says, and the model is duffing, no geometry."""
    folder, _ = written
    for stem, table, meta in _load(folder, "duffing_base"):
        assert meta["model"] == "duffing" and "geometry" not in meta
        assert meta["forcing"]["type"] == "base" and meta["units"]["acceleration"] == "m/s^2"
        if "frequency" in meta["forcing"]:
            tr = meta["truth"]
            _, _, T, tg, x, _, _ = _duffing_oracle(meta, np.array([tr["x_start"],
                                                                   tr["xdot_start"]]))
            last = tg > T - DUFFING["truth_periods"] / meta["forcing"]["frequency"]
            assert tr["well"] == ("cross-well" if x[last].min() < 0 < x[last].max() else
                                  "intra-well (right)" if x[last].min() > 0 else
                                  "intra-well (left)"), stem


def _decimals_of(text_column):
    return max((len(s.split(".")[1]) if "." in s else 0) for s in text_column)


def test_files_are_lean(written):
    """Values written to the instrument's resolution (no more decimals than it implies), no
    index column, at most 9 bytes per cell (a float's repr would take ~19)."""
    folder, _ = written
    for name in synthetic.RAW_FOLDERS:
        for side in sorted((folder / name).glob("*.yaml")):
            meta = yaml.safe_load(side.read_text())
            text = side.with_suffix(".csv").read_text()
            lines = text.splitlines()
            header = lines[0].split(",")
            assert header[0] == meta["columns"]["time"]
            assert header[1:] == list(meta["channels"])
            cells = [ln.split(",") for ln in lines[1:]]
            for j, col in enumerate(header):
                res = meta["instrument"]["resolution"][col]
                allowed = max(0, -math.floor(math.log10(res) + 1e-9))
                d = _decimals_of([c[j] for c in cells])
                assert d <= allowed, (side.stem, col, d, allowed)
            assert len(text.encode()) - len(lines[0]) <= 9 * len(header) * len(cells), side.stem


def test_shipped_examples_are_synthetic_and_small():
    """data/examples/: every raw example file is SYNTHETIC with a truth, each folder under
    1.5 MB, with the kinds the README promises."""
    for name, kinds in (("forced_records", {"forced_record"}), ("releases", {"free_release"}),
                        ("duffing_base", {"forced_record"})):
        folder = EXAMPLES / name
        files = sorted(folder.glob("*.yaml"))
        assert files, name
        assert sum(p.stat().st_size for p in folder.iterdir()) < 1.5e6, name
        seen = set()
        for side in files:
            meta = yaml.safe_load(side.read_text())
            assert meta["synthetic"] is True and meta["truth"], side
            assert side.with_suffix(".csv").exists()
            seen.add(meta["kind"])
        assert seen == kinds, name
