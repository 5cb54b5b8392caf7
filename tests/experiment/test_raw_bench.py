"""Raw bench records (kind forced_record, free releases in sensor channels): every mistake of
the user report is refused naming the file, the line and the column or key; processing
recovers the virtual bench's truth (amplitude, phase, motion, well) within its stated
uncertainty, with the coverage of its 68 % intervals stated; fits are judged by named
thresholds; only files marked synthetic are labelled so; fig24 draws one direction and no
jumps.  Oracles: the mutation (we know what we broke), the sidecars' `truth` (the simulated
motion, independent of the processing), closed-form statistics."""
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from dipteran.experiment import bench, formats, identify
from dipteran.figures import fig22, fig24

REPO = Path(__file__).resolve().parents[2]
RECORDS = REPO / "data" / "examples" / "forced_records"
STEP = "step_up06_7p00Hz"          # an in-well, period-1 step with the excitation channel


@pytest.fixture(scope="module")
def processed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("raw")
    out = {n: tmp / f"{n}.csv" for n in formats.PROCESSED} | {"meta": tmp / "meta.json"}
    bench.process(RECORDS, out)
    return pd.read_csv(out["records"])


def _truth(rec):
    return [yaml.safe_load((RECORDS / f"{n}.yaml").read_text())["truth"] for n in rec["file"]]


def test_processing_recovers_the_simulated_amplitude_and_phase(processed):
    """Every record's fundamental (amplitude, phase against the drive) within 4 of its stated
    standard errors of the truth: the true angle's harmonic over the last periods."""
    truth = _truth(processed)
    da = (processed["amplitude"] - [t["amplitude"] for t in truth]) / processed["u_amplitude"]
    dp = (processed["phase"] - [t["phase"] for t in truth]) / processed["u_phase"]
    assert np.all(np.abs(da) < 4) and np.all(np.abs(dp) < 4), (da.round(1), dp.round(1))


def test_coverage_of_the_68_percent_intervals_is_within_binomial_limits(processed):
    """Measured on the 24 records: the amplitude's 1-sigma interval covers the truth 67 % of
    the time and the phase's 58 % (at this commit); both must lie within 3 binomial sigmas of
    0.68 (an error too small by 2x covers ~38 %, too large by 2x ~95 %)."""
    truth = _truth(processed)
    n = len(processed)
    limit = 3 * np.sqrt(0.68 * 0.32 / n)
    for col in ("amplitude", "phase"):
        cover = np.mean(np.abs(processed[col] - [t[col] for t in truth])
                        <= processed[f"u_{col}"])
        assert abs(cover - 0.68) <= limit, (col, cover)


def test_motion_and_well_classes_match_the_simulation(processed):
    truth = _truth(processed)
    assert list(processed["motion"]) == [t["motion"] for t in truth]
    assert list(processed["well"]) == [t["well"] for t in truth]
    assert set(processed["well"]) == {"intra-well (right)"}      # the sweep stays in one well


def test_the_jump_of_the_stepped_sweep_is_in_the_records(processed):
    """The up sweep jumps to the resonant branch between 7.6 and 7.9 Hz (the simulation's
    steps: amplitude 0.12 -> 0.34 rad), the down sweep drops between 7.6 and 7.3 Hz."""
    up = processed[processed["direction"] == "up"].sort_values("step")
    jump = np.argmax(np.diff(up["amplitude"].to_numpy()))
    assert up["file"].iloc[jump + 1] == "step_up09_7p90Hz"


# -- refusals -----------------------------------------------------------------------------------
def _copy(tmp_path, stem=STEP):
    for ext in ("csv", "yaml"):
        shutil.copy(RECORDS / f"{stem}.{ext}", tmp_path / f"{stem}.{ext}")
    return tmp_path / f"{stem}.csv", tmp_path / f"{stem}.yaml"


def _edit(side, fn):
    meta = yaml.safe_load(side.read_text())
    fn(meta)
    side.write_text(yaml.safe_dump(meta, sort_keys=False))


def _release_from_record(csv, side):
    """The user's mistake: a forced record's position channel declared as a free release."""
    frame = pd.read_csv(csv)[["t_s", "pot_V"]]
    frame.to_csv(csv, index=False)
    _edit(side, lambda m: (m.update(kind="free_release"), m.pop("forcing"),
                           m["channels"].pop("acc_g"), m["channels"].pop("m_Nm")))


def _cell(csv, line, column, value):
    lines = csv.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[line - 1].split(",")
    cells[header.index(column)] = value
    lines[line - 1] = ",".join(cells)
    csv.write_text("\n".join(lines) + "\n")


def _truncate(csv, seconds):
    frame = pd.read_csv(csv)
    frame[frame["t_s"] <= frame["t_s"].iloc[0] + seconds].to_csv(csv, index=False)


CASES = {
    "a forced record declared as a free release": (
        _release_from_record, "csv", "'pot_V'", "no hold before the release"),
    "Hz declared as rad/s": (
        lambda c, s: _edit(s, lambda m: m["units"].update(frequency="rad/s")), "yaml",
        "key units.frequency", "is the unit Hz"),
    "peak-to-peak given as the level": (
        lambda c, s: _edit(s, lambda m: m["forcing"].update(level=0.030)), "yaml",
        "key forcing.level", "peak-to-peak"),
    "a level that does not match the excitation": (
        lambda c, s: _edit(s, lambda m: m["forcing"].update(level=0.05)), "yaml",
        "key forcing.level", "x the declared level"),
    "an angle of 13 rad": (
        lambda c, s: _cell(c, 40, "pot_V", "10.400"), "csv", "'pot_V'", "implausible"),
    "a drive above the Nyquist frequency": (
        lambda c, s: _edit(s, lambda m: m["forcing"].update(frequency=130.0)), "yaml",
        "key forcing.frequency", "Nyquist"),
    "a voltage with no sensitivity": (
        lambda c, s: _edit(s, lambda m: m["channels"]["pot_V"].pop("sensitivity")), "yaml",
        "key channels.pot_V", "sensitivity"),
    "a linear sensor with no arm": (
        lambda c, s: _edit(s, lambda m: m["channels"]["acc_g"].pop("arm")), "yaml",
        "key channels.acc_g", "radius"),
    "absolute motion on the mechanism": (
        lambda c, s: _edit(s, lambda m: m["channels"]["acc_g"].update(frame="absolute")), "yaml",
        "key channels.acc_g.frame", "absolute"),
    "a swept sine without its excitation": (
        lambda c, s: (_edit(s, lambda m: (m["forcing"].pop("frequency"),
                                          m["forcing"].update(sweep={"start": 5.0, "end": 9.0}),
                                          m["channels"].pop("m_Nm"))),
                      pd.read_csv(c).drop(columns="m_Nm").to_csv(c, index=False)), "yaml",
        "key channels", "FRF"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_each_mistake_is_refused_naming_the_file_and_where(case, tmp_path):
    mutate, which, column, words = CASES[case]
    csv, side = _copy(tmp_path)
    mutate(csv, side)
    with pytest.raises(formats.DataError) as info:
        formats.validate_folder(tmp_path)
    err = info.value
    assert Path(err.file).name == (csv if which == "csv" else side).name, str(err)
    assert err.column == column, str(err)
    assert words in str(err) and "expected" in str(err), str(err)


def test_a_record_cut_inside_its_transient_is_refused_by_name(tmp_path):
    """The jump step (up09) needs ~200 time units to settle; its first 3 s do not."""
    csv, _ = _copy(tmp_path, "step_up09_7p90Hz")
    _truncate(csv, 3.0)
    with pytest.raises(formats.DataError) as info:
        formats.validate_folder(tmp_path)
    assert "does not settle" in str(info.value) and csv.name in str(info.value)


def test_the_untouched_record_is_valid(tmp_path):
    """The control: the same copy, unmutated, loads (so each refusal above is its mutation's)."""
    _copy(tmp_path)
    (d,) = formats.validate_folder(tmp_path)
    assert d.kind == "forced_record" and set(d.si.columns) >= {"time", "pot_V", "acc_g", "m_Nm"}


# -- judging fits, labels, jumps ----------------------------------------------------------------
def test_a_poor_fit_is_flagged_by_the_named_thresholds():
    """The user report's fit (R^2 = -6.9, chi^2/dof = 7.8) is flagged; a fit within its noise
    is not; two points for two parameters cannot mean anything."""
    rng = np.random.default_rng(1)
    x = np.linspace(0, 1, 50)
    obs = np.sin(3 * x) + rng.normal(0, 0.05, x.size)
    good = identify.statistics(obs, np.sin(3 * x), np.full(x.size, 0.05), 2)
    bad = identify.statistics(obs, np.sin(3 * x) + 0.8, np.full(x.size, 0.3), 2)
    assert good["quality"] == "good", good
    assert bad["r2"] < identify.R2_POOR and bad["chi2_dof"] > identify.CHI2_POOR
    assert bad["quality"] == "poor" and "R^2" in bad["flags"] and "chi2/dof" in bad["flags"]
    few = identify.statistics(obs[:2], obs[:2] + 0.01, np.ones(2), 2)
    assert few["quality"] == "not meaningful"


def test_runs_statistic_matches_its_closed_form():
    """Signs + + - - + + - -: 4 runs of 8 with n1 = n2 = 4: mean 5, variance 12/7."""
    z = identify.runs_z([1, 1, -1, -1, 1, 1, -1, -1])
    assert z == pytest.approx((4 - 5) / np.sqrt(12 / 7))


def test_only_files_marked_synthetic_are_labelled_so():
    meta = {"files": ["a.csv", "b.csv"], "synthetic": ["a.csv"]}
    assert fig22.label(meta) == "bench data (1 of 2 files SYNTHETIC)"
    assert fig22.label(meta, ["a"]) == "SYNTHETIC data (virtual prototype)"
    assert fig22.label(meta, ["b"]) == "bench data"


def _sweep(direction, amps):
    w = np.linspace(0.8, 1.2, len(amps))
    return pd.DataFrame({"Omega": w if direction == "up" else w[::-1], "amplitude": amps,
                         "u_amplitude": 0.001, "direction": direction})


def test_jumps_come_from_the_data_for_one_direction_or_none():
    smooth = [0.10, 0.11, 0.12, 0.13, 0.14, 0.15]
    jumping = [0.10, 0.11, 0.12, 0.40, 0.41, 0.42]
    assert fig24.jump_points(_sweep("up", smooth)) == {}
    one = fig24.jump_points(_sweep("up", jumping))
    assert set(one) == {"jump up", "after up"} and one["jump up"][1] == 0.12
    both = fig24.jump_points(pd.concat([_sweep("up", jumping), _sweep("down", jumping[::-1])]))
    assert set(both) == set("ABCDEF")
