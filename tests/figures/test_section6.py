"""Figures 1, 22-24 and the bench pipeline: built from the shipped SYNTHETIC data into a scratch
folder; the numbers behind each figure checked against independent oracles (the geometry and
the moment typed by hand, the unit conversion by hand, the linear frequency sqrt(K/kappa))."""
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from dipteran import figures
from dipteran.experiment import bench, formats
from dipteran.experiment.prototype import Prototype
from dipteran.pipeline import config

from oracles import K, M, theta3

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "data" / "experimental"
FAST = {"seed": 1, "static_bootstrap": 5, "release_bootstrap": 0, "release_window": 20.0,
        "continuation_ds_max": 0.04}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Process and fit the shipped data, then build figs 1, 22-24 from those tables."""
    tmp = tmp_path_factory.mktemp("bench")
    processed = {n: tmp / f"{n}.csv" for n in formats.PROCESSED} | {"meta": tmp / "meta.json"}
    bench.process(DATA, processed)
    fitted = {n: tmp / f"{n}.csv" for n in ("fit", "theory", "predictions", "residuals")}
    bench.fit(processed, FAST, fitted)
    cfg = config.load(REPO / "config" / "config.yaml", REPO / "config" / "schema.yaml")["figures"]
    paths = {"static": processed["static"], "cycles": processed["cycles"],
             "sweeps": processed["sweeps"], "meta": processed["meta"],
             "predictions": fitted["predictions"], "fit": fitted["fit"],
             "theory": fitted["theory"], "records": processed["records"],
             "strobe": processed["strobe"], "traces": processed["traces"],
             "frf": processed["frf"]}
    out = {}
    for name in ("fig01", "fig22", "fig23", "fig24", "ext_bench_records"):
        block = dict(cfg[name])
        if "inputs" in block:
            block["inputs"] = {k: str(paths[k]) for k in block["inputs"]}
        files = {k: tmp / f"{name}.{k}" for k in ("png", "svg", "csv")}
        figures.run(name, block, files)
        out[name] = (block, pd.read_csv(files["csv"]), files)
    return out, processed, fitted


def test_fig01_spring_length_and_mass_radius_by_hand(built):
    out, _, _ = built
    cfg, t, _ = out["fig01"]
    pr = Prototype()
    for letter, th in zip("abc", cfg["angles"]):
        L = t[(t.panel == letter) & (t.series == "spring_length")]["y"].iloc[0]
        a, b = pr.a * 1e3, pr.b * 1e3
        assert L == pytest.approx(math.sqrt(a * a + b * b - 2 * a * b * math.cos(th)))
        m = t[(t.panel == letter) & (t.series == "mB")]
        assert math.hypot(m["x"].iloc[0], m["y"].iloc[0]) == pytest.approx(pr.d * 1e3)


def test_fig22_data_are_the_shipped_readings_converted_by_hand(built):
    out, _, _ = built
    _, t, _ = out["fig22"]
    raw = pd.read_csv(DATA / "static_moment.csv")
    up = raw[raw["approach"] == "up"]
    d = t[(t.panel == "a") & (t.series == "data:up")]
    # oracle: deg -> rad and N mm / (2 k l^2) with 2 k l^2 = 2 * 40 N/m * (0.1 m)^2 = 0.8 N m
    np.testing.assert_allclose(d["x"], np.radians(up["angle_deg"]), rtol=1e-9)
    np.testing.assert_allclose(d["y"], up["moment_Nmm"] * 1e-3 / 0.8, rtol=1e-9)


def test_fig22_nominal_theory_is_the_hand_typed_moment(built):
    out, _, _ = built
    _, t, _ = out["fig22"]
    n = t[t.series == "theory:nominal"]
    gamma = 0.015 * 9.81 * 0.1 / (40.0 * 0.1**2)
    # (x is stored to 10 digits: sin(x) at the stored +-pi is 4e-10, hence atol)
    np.testing.assert_allclose(n["y"], M(n["x"].to_numpy(), 1.0, 1.5, gamma), atol=1e-9)


def test_fig23_in_well_backbone_starts_at_the_linear_frequency(built):
    out, _, fitted = built
    _, t, _ = out["fig23"]
    b = t[t.series == "backbone:nominal:in-well"].sort_values("y")
    gamma = 0.015 * 9.81 * 0.1 / (40.0 * 0.1**2)
    w0 = math.sqrt(K(theta3(1.0, 1.5, gamma), 1.0, 1.5, gamma) / 1.0)   # oracle: sqrt(K/kappa)
    assert b["x"].iloc[0] == pytest.approx(w0, rel=5e-3)
    assert (np.diff(b["x"].to_numpy()) < 0).all()       # softening: frequency falls with amplitude


def _release_from_rest(theta0, al, be, ga, kappa):
    """(half peak-to-peak amplitude, frequency, the other turning point) of
    kappa theta'' = -M(theta) from rest at theta0 by solve_ivp (hand-typed moment): half a
    period to the other turning point."""
    from scipy.integrate import solve_ivp

    def turn(t, y):
        return y[1]
    turn.terminal, turn.direction = True, 1.0       # omega back up through 0: the far turn
    sol = solve_ivp(lambda t, y: (y[1], -M(y[0], al, be, ga) / kappa), (0.0, 200.0),
                    (theta0, 0.0), events=turn, rtol=1e-11, atol=1e-12, first_step=1e-6)
    t_half, th_far = sol.t_events[0][0], sol.y_events[0][0][0]
    return abs(theta0 - th_far) / 2, math.pi / t_half, th_far


@pytest.mark.parametrize("theta0", [0.75, 1.0, 1.15, 1.2, 1.6, 2.2, 3.0])
def test_fig23_nominal_backbone_passes_through_releases_integrated_by_solve_ivp(built, theta0):
    """Releases from rest between the right well and pi (in-well below the barrier, cross-well
    above) by an independent integrator lie on the plotted nominal backbone."""
    out, _, _ = built
    _, t, _ = out["fig23"]
    gamma = 0.015 * 9.81 * 0.1 / (40.0 * 0.1**2)
    amp, freq, far = _release_from_rest(theta0, 1.0, 1.5, gamma, 1.0)
    kind = "in-well" if far > 0 else "cross-well"         # in-well: it stays right of 0
    b = t[t.series == f"backbone:nominal:{kind}"].sort_values("y")
    # distance to the drawn polyline, in the axes' proportions (x over ~1, y over ~3.2)
    P = np.c_[b["x"], b["y"] / 3.2]
    q = np.array([freq, amp / 3.2])
    a, d = P[:-1], np.diff(P, axis=0)
    s = np.clip(np.einsum("ij,ij->i", q - a, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
    dist = np.min(np.hypot(*(a + s[:, None] * d - q).T))
    assert dist < 1e-3, (theta0, kind, dist)


def test_fig23_backbones_are_dense_and_smooth(built):
    """No corner: in the axes' proportions, consecutive segments of each plotted backbone turn
    by a few degrees at most (the old 40-angle sampling turned 13 degrees at A ~ 0.45)."""
    out, _, _ = built
    _, t, _ = out["fig23"]
    for series in ("backbone:fitted:in-well", "backbone:fitted:cross-well"):
        b = t[t.series == series].sort_values("y")
        dx, dy = np.diff(b["x"].to_numpy()) / 1.0, np.diff(b["y"].to_numpy()) / 3.2
        heading = np.degrees(np.arctan2(dy, dx))
        turn = np.abs((np.diff(heading) + 180) % 360 - 180)
        assert turn.max() < 6.0, (series, turn.max())
        assert np.hypot(dx, dy).max() < 0.05, series


def test_fig24_jump_points_follow_the_papers_text(built):
    out, processed, _ = built
    _, t, files = out["fig24"]
    sw = pd.read_csv(processed["sweeps"])
    jump = {s.split(":")[1]: (x, y) for s, x, y in zip(t.series, t.x, t.y) if s.startswith("jump:")}
    assert set(jump) == set("ABCDEF")
    assert jump["A"][0] == sw[sw.direction == "down"]["Omega"].max()     # down sweep starts at A
    assert jump["E"][0] == sw[sw.direction == "up"]["Omega"].min()       # up sweep starts at E
    assert jump["C"][1] > jump["D"][1] and jump["B"][1] > jump["F"][1]   # C -> D down, F -> B up
    assert jump["D"][0] < jump["C"][0] and jump["B"][0] > jump["F"][0]


def test_every_figure_and_table_says_synthetic(built):
    out, _, fitted = built
    for name in ("fig22", "fig23", "fig24", "ext_bench_records"):
        assert "SYNTHETIC" in out[name][2]["svg"].read_text(), name
    for f in fitted.values():
        assert pd.read_csv(f)["synthetic"].all()


def test_ext_bench_records_amplitudes_are_the_simulated_ones(built):
    """Panel (d): each raw record's fundamental within 4 of its standard errors of the
    sidecar's truth (the simulated angle's harmonic, independent of the processing); the
    7.6 Hz records lie on two branches (the hysteresis)."""
    out, _, _ = built
    table = out["ext_bench_records"][1]
    d = table[table["series"].str.startswith("records:")]
    truth = {yaml.safe_load(p.read_text())["truth"]["amplitude"]: p.stem
             for p in DATA.glob("step_*.yaml")}
    assert len(d) == len(truth) == 4
    for a, u in zip(d["y"], d["z"]):
        assert min(abs(a - t) for t in truth) <= 4 * u, (a, u, sorted(truth))
    at = d[np.isclose(d["x"], d["x"].iloc[0]) | (d["x"].duplicated(keep=False))]
    assert at["y"].max() > 2.5 * at["y"].min()


def test_residual_table_has_every_data_set(built):
    _, _, fitted = built
    r = pd.read_csv(fitted["residuals"])
    assert {"static moment", "sweep up", "sweep down"} <= set(r["data_set"])
    assert (r["data_set"].str.startswith("release")).sum() == 4
    assert (r.loc[r.model == "fitted", "r2"] > 0.9).all()


def _users_copy(tmp_path):
    """The README's example: the shipped folder with renamed columns and other units."""
    dst = tmp_path / "mine"
    shutil.copytree(DATA, dst)
    for stem in ("release_p060deg", "release_p100deg", "release_p150deg", "release_m120deg"):
        t = pd.read_csv(dst / f"{stem}.csv")
        pd.DataFrame({"zeit_s": t["t_ms"] / 1e3, "winkel_rad": np.radians(t["theta_deg"])}).to_csv(
            dst / f"{stem}.csv", index=False, float_format="%.12g")
        meta = yaml.safe_load((dst / f"{stem}.yaml").read_text())
        meta["units"] = {"time": "s", "angle": "rad"}
        meta["columns"] = {"time": "zeit_s", "angle": "winkel_rad"}
        meta["instrument"]["resolution"] = {"angle": math.radians(0.1)}
        (dst / f"{stem}.yaml").write_text(yaml.safe_dump(meta))
    return dst


def test_users_folder_with_renamed_columns_and_other_units_processes_the_same(tmp_path):
    mine = _users_copy(tmp_path)
    a = {n: tmp_path / f"a_{n}.csv" for n in formats.PROCESSED} | {"meta": tmp_path / "a.json"}
    b = {n: tmp_path / f"b_{n}.csv" for n in formats.PROCESSED} | {"meta": tmp_path / "b.json"}
    bench.process(DATA, a)
    bench.process(mine, b)
    for n in ("cycles", "release_info"):
        x, y = pd.read_csv(a[n]), pd.read_csv(b[n])
        num = x.select_dtypes("number").columns
        np.testing.assert_allclose(y[num], x[num], rtol=1e-6, atol=1e-9)


@pytest.mark.slow
def test_snakemake_stops_on_a_bad_file_before_any_job(tmp_path):
    mine = _users_copy(tmp_path)
    lines = (mine / "static_moment.csv").read_text().splitlines()
    lines[4] = lines[4].replace(lines[4].split(",")[1], "abc", 1)
    (mine / "static_moment.csv").write_text("\n".join(lines) + "\n")
    run = subprocess.run([str(Path(sys.executable).with_name("snakemake")), "-n", "--cores", "1",
                          "--config", f"experimental_dir={mine}"], cwd=REPO,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode != 0
    text = run.stdout + run.stderr
    assert "static_moment.csv, line 5, column 'moment_Nmm'" in text, text[-2000:]
    assert "expected" in text and "Job " not in text


def test_caption_numbers_match_their_sources():
    """Every number of the captions of figs 1, 22-24, against the prototype, the config and
    the virtual instruments it describes."""
    from dipteran.experiment import processing, synthetic
    from oracles import theta3 as th3
    pr = Prototype()
    cfg = config.load(REPO / "config" / "config.yaml", REPO / "config" / "schema.yaml")
    syn = cfg["experiment"]["synthetic"]
    cap = {n: (REPO / "workflow" / "report" / f"{n}.rst").read_text() for n in
           ("fig01", "fig22", "fig23", "fig24")}
    p = pr.params()
    checks = [
        ("fig01", "a = 100 mm, b = 150 mm, l = 100 mm, d = 100 mm",
         (pr.a, pr.b, pr.l, pr.d) == (0.1, 0.15, 0.1, 0.1)),
        ("fig01", "θ = 0.3, 0.7 and 1.6 rad", cfg["figures"]["fig01"]["angles"] == [0.3, 0.7, 1.6]),
        ("fig01", "θ₃ ≈ 0.70", round(th3(p.alpha, p.beta, p.gamma), 2) == 0.70),
        ("fig22", "100, 150, 100,\n100 mm, m = 15 g, k = 40 N/m", (pr.m, pr.k) == (0.015, 40.0)),
        ("fig22", "100 mm lever", synthetic.LEVER == 0.1),
        ("fig22", "at 24 angles", len(syn["static_angles_deg"]) == 24),
        ("fig23", "60°, 100°, 150° and −120°", syn["releases_deg"] == [60, 100, 150, -120]),
        ("fig23", "240 frames/s", synthetic.FPS == 240.0),
        ("fig23", "about 1 % of", synthetic.DROP == 0.01),
        ("fig24", "15 N·mm", syn["sweep"]["moment_amplitude"] == 0.015),
        ("fig24", "from 5 to 9 Hz", (syn["sweep"]["f_min"], syn["sweep"]["f_max"]) == (5.0, 9.0)),
        ("fig24", "60\nforcing periods", syn["sweep"]["periods"] == 60),
        ("fig24", "agree to 2 % plus four noise sigmas", syn["sweep"]["settle"] == 0.02),
    ]
    for name, text, ok in checks:
        flat = " ".join(cap[name].split())
        assert " ".join(text.split()) in flat, (name, text)
        assert ok, (name, text)
    import inspect
    assert inspect.signature(processing.steady_amplitude).parameters["n_settled"].default == 4
