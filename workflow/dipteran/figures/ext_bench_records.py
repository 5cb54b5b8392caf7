"""Raw forced records of the bench (experiment.raw_records): (a) the time series of the
records kept as traces, the steady window (after the detected transient) drawn solid; (b)
their amplitude spectra over the steady window (uniformly resampled, Hann window), in units
of the drive frequency; (c) the stroboscopic (Poincare) points at the drive's phase 0 of
every record; (d) the fundamental's amplitude of every stepped record against the drive
frequency, marked by its well class (intra-well, cross-well) and labelled when it is not
period-1; (e, f) the H1 gain and coherence of the swept-sine records.  The panels a record
cannot fill (no position channel, no swept sine) say so."""
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from dipteran.figures.fig22 import coordinate_units, label, not_drawn, provenance
from dipteran.pipeline import plotting
from dipteran.pipeline.figure_checks import INTENDED

SECTION = "Section 6: experimental validation"
WELL_MARKERS = {"intra-well (right)": ">", "intra-well (left)": "<", "cross-well": "D"}


def spectrum(T, y):
    """(frequency, amplitude) of a record's steady part: resampled onto its median step,
    mean removed, Hann window (amplitude-normalised)."""
    step = float(np.median(np.diff(T)))
    tu = np.arange(T[0], T[-1], step)
    yu = np.interp(tu, T, y)
    win = np.hanning(tu.size)
    amp = 2 * np.abs(np.fft.rfft((yu - yu.mean()) * win)) / win.sum()
    return 2 * np.pi * np.fft.rfftfreq(tu.size, step), amp


def _say(empty: dict):
    """Panels the data cannot fill: each place says why (its axes removed; after the
    layout, so that the others keep their places)."""
    for ax, text in empty.items():
        box = ax.get_position()
        ax.figure.text((box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2, text, ha="center",
                       va="center", fontsize=7)
        ax.remove()


def run(cfg: dict, out: dict):
    inp = cfg["inputs"]
    meta = json.loads(Path(inp["meta"]).read_text())
    rec, strobe = pd.read_csv(inp["records"]), pd.read_csv(inp["strobe"])
    traces, frf = pd.read_csv(inp["traces"]), pd.read_csv(inp["frf"])
    if rec.empty and frf.empty:
        return not_drawn(out, meta, "the folder holds no forced_record file")
    freq, unit = coordinate_units(meta)
    tlabel = r"$T = \omega_n t$" if meta["model"] == "dipteran" else "t (s)"
    frames = [provenance(meta)]
    empty = {}
    with plotting.style():
        fig, axes = plt.subplots(3, 2, figsize=(9.0, 9.6))
        (ax_t, ax_s), (ax_p, ax_a), (ax_g, ax_c) = axes
        files = list(dict.fromkeys(traces["file"]))
        for i, f in enumerate(files):
            tr = traces[traces["file"] == f]
            T, y, steady = tr["T"].to_numpy(), tr["y"].to_numpy(), tr["steady"].to_numpy(bool)
            ax_t.plot(T, np.where(steady, np.nan, y), color=f"C{i}", lw=0.5, alpha=0.5)
            ax_t.plot(T, np.where(steady, y, np.nan), color=f"C{i}", lw=0.7, label=f)
            frames.append(plotting.tidy("a", f"trace:{f}", T, y, steady.astype(float)))
            r = rec[rec["file"] == f].iloc[0]
            w, amp = spectrum(T[steady], y[steady])
            ax_s.semilogy(w / r["Omega"], np.maximum(amp, 1e-12), color=f"C{i}", lw=0.7, label=f)
            frames.append(plotting.tidy("b", f"spectrum:{f}", w / r["Omega"], amp))
        if files:
            ax_t.set(xlabel=tlabel, ylabel=f"response ({unit})")
            ax_t.legend(fontsize=5.5, loc="upper left", bbox_to_anchor=(0.0, -0.18), ncol=3)
            ax_s.set(xlabel="frequency / drive frequency", ylabel=f"amplitude ({unit})",
                     xlim=(0, 6))
        else:
            empty[ax_t] = "no record with a position channel"
            empty[ax_s] = "no record with a position channel"
        for i, (f, s) in enumerate(strobe.groupby("file", sort=False)):
            # a period-1 record strobes onto one point: its repeats coincide on purpose
            ax_p.plot(s["theta"], s["omega"], ".", ms=2.5, color=f"C{i % 10}", gid=INTENDED)
            frames.append(plotting.tidy("c", f"strobe:{f}", s["theta"], s["omega"]))
        if len(strobe):
            ax_p.set(xlabel=f"response at the drive's phase 0 ({unit})", ylabel="its rate")
        else:
            empty[ax_p] = "no strobe points (no position channel)"
        if len(rec):
            for well, g in rec.groupby("well"):
                ax_a.errorbar(g["Omega"], g["amplitude"], yerr=g["u_amplitude"],
                              fmt=WELL_MARKERS.get(well, "o"), ms=4, mfc="none", capsize=0,
                              elinewidth=0.6, label=well)
                frames.append(plotting.tidy("d", f"records:{well}", g["Omega"], g["amplitude"],
                                            g["u_amplitude"]))
            for r in rec[rec["motion"] != "period-1"].itertuples():
                ax_a.annotate(r.motion, (r.Omega, r.amplitude), textcoords="offset points",
                              xytext=(4, 4), fontsize=6)
            ax_a.set(xlabel=freq, ylabel=f"fundamental amplitude ({unit})",
                     title=f"{label(meta, rec['file'])}: {len(rec)} stepped records", )
            ax_a.legend(fontsize=6, loc="upper right")
        else:
            empty[ax_a] = "no stepped forced record"
        if len(frf):
            for i, (f, g) in enumerate(frf.groupby("file", sort=False)):
                ax_g.semilogy(g["Omega"], g["gain"], color=f"C{i}", lw=0.8, label=f)
                ax_c.plot(g["Omega"], g["coherence"], color=f"C{i}", lw=0.8, label=f)
                frames += [plotting.tidy("e", f"gain:{f}", g["Omega"], g["gain"]),
                           plotting.tidy("f", f"coherence:{f}", g["Omega"], g["coherence"])]
            ax_g.set(xlabel=freq, ylabel="|H1| (response per unit drive)")
            ax_c.set(xlabel=freq, ylabel="coherence", ylim=(0, 1.05))
            ax_g.legend(fontsize=6, loc="upper right")
        else:
            empty[ax_g] = "no swept-sine record"
            empty[ax_c] = "no swept-sine record"
        for ax, letter in zip(axes.ravel(), "abcdef"):
            if ax not in empty:
                plotting.panel_letter(ax, letter)
        fig.tight_layout()
        _say(empty)
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
