"""ext_forced_response: the forced response of the full model (10) in one well by four routes
(1-HB of the Duffing fit, H-HB, shooting continuation with Floquet stability, up/down sweeps),
each sweep jump explained by the continuation (dipteran.forced.routes; one ForcedResponse per
case, from the gathered chunked sweep `routes.case_responses`, input `responses`).  The theory
curves of Fig. 24."""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.figures.layout import branches
from dipteran.forced.routes import case_params
from dipteran.integrate.simulate import simulate
from dipteran.pipeline import records
from dipteran.pipeline.io import known_digits

SECTION = "Section 5.2: forced response"
COLORS = {1: "C0", 2: "C2"}
SWEEP = {"up": dict(marker="^", color="C3"), "down": dict(marker="v", color="C4")}


def _amplitude_panel(ax, r, case, frames, letter, zoom=None):
    name = case["name"]
    # NaN where the 1-HB relation has no solution: the line breaks there, it is not joined
    branches.draw(ax, r.hb1_Omega, r.hb1_amplitude, r.hb1_stable, "0.55", 1.0,
                  "1-HB of the Duffing fit")
    for b in r.branches:
        nu = b.period_multiple
        branches.draw(ax, b.values, b.fundamental, b.stable, COLORS[nu], 1.6,
                        f"shooting, {nu}T" if b is r.branches[0] or nu == 2 else None)
    for k, h in enumerate(r.hb):
        every = max(1, len(h.Omega) // 45)
        ax.plot(h.Omega[::every], h.fundamental[::every], "o", ms=3, mfc="none", mec="C1",
                mew=0.7, label=f"HB, H = {h.H}" if k == 0 else None)
    for direction, sw in zip(("up", "down"), r.sweeps):
        st = SWEEP[direction]
        ax.plot(sw.Omega[sw.settled], sw.fundamental[sw.settled], ls="none", ms=3.2,
                marker=st["marker"], color=st["color"], label=f"sweep {direction}")
        ax.plot(sw.Omega[~sw.settled], sw.fundamental[~sw.settled], ls="none", ms=3.2,
                marker=st["marker"], mfc="none", mec=st["color"])
    for b in r.branches:
        for f in b.folds:
            ax.plot(f.value, f.fundamental, "kx", ms=6, mew=1.2)
        for d in b.period_doublings:
            ax.plot(d.value, d.fundamental, "kD", ms=4, mfc="w")
    for j in r.jumps:
        ax.annotate("", xy=(j.jump.Omega_after, j.jump.fundamental_after),
                    xytext=(j.jump.Omega_before, j.jump.fundamental_before),
                    arrowprops=dict(arrowstyle="->", color=SWEEP[j.direction]["color"], lw=1.0))
    top = max(np.max(b.fundamental) for b in r.branches)
    if zoom:
        ax.set_xlim(*zoom)
    else:
        ax.set_xlim(case["Omega"]["min"], case["Omega"]["max"])
    ax.plot([], [], "kx", ms=6, mew=1.2, label="fold (shooting)")
    if any(b.period_doublings for b in r.branches):
        ax.plot([], [], "kD", ms=4, mfc="w", label="period doubling")
    if not all(np.all(sw.settled) for sw in r.sweeps):
        ax.plot([], [], "k^", ms=3.2, mfc="none", ls="none", label="hollow: sweep unsettled")
    ax.set_ylim(0, 1.12 * top)
    ax.set_xlabel(r"$\Omega_0$")
    ax.set_ylabel(r"fundamental amplitude of $\theta$")
    plotting.panel_letter(ax, letter)


def _multiplier_panel(ax, r, letter):
    for b in r.branches:
        mu = b.multipliers
        real = np.all(np.abs(mu.imag) < 1e-9, axis=1)
        c = COLORS[b.period_multiple]
        for k in (0, 1):
            ax.plot(b.values[real], mu[real, k].real, ".", ms=2.5, color=c)
        ax.plot(b.values[~real], np.abs(mu[~real, 0]), ".", ms=2.5, color="0.6")
        for f in b.folds:
            ax.plot(f.value, 1.0, "kx", ms=6, mew=1.2)
        for d in b.period_doublings:
            ax.plot(d.value, -1.0, "kD", ms=4, mfc="w")
    ax.axhline(1, color="k", lw=0.6)
    ax.axhline(-1, color="k", lw=0.6)
    ax.set_ylim(-1.6, 1.6)
    ax.set_xlabel(r"$\Omega_0$")
    ax.set_ylabel(r"Floquet multiplier $\mu$")
    ax.set_title(r"real $\mu$ (1T blue, 2T green); grey: $|\mu|$ of a complex pair")
    plotting.panel_letter(ax, letter)


def _escape_panel(ax, r, letter, frames, name):
    """The down-sweep step where the response escapes: theta(T) from the last state before."""
    jump = next(j for j in r.jumps if j.kind == "escape after period doubling")
    sw = r.sweeps[1]
    i = jump.jump.index
    q = r.p.replace(Omega=jump.jump.Omega_after)
    T = 2 * np.pi / q.Omega
    t = np.linspace(0, 60 * T, 6001)
    th = simulate(q, sw.y0[i - 1], t[-1], t_eval=t).theta
    ax.plot(t / T, th, "C4", lw=0.7)
    ax.axhline(r.saddle, color="k", lw=0.8)
    ax.axhline(r.fit.center, color="0.5", lw=0.6, ls="-.")
    ax.axhline(-r.fit.center, color="0.5", lw=0.6, ls="-.")
    ax.set_xlabel(r"$T$ in forcing periods")
    ax.set_ylabel(r"$\theta$")
    ax.set_title(rf"down sweep: escape at $\Omega_0={q.Omega:g}$ from the state at "
                 rf"{jump.jump.Omega_before:g}" "\n" r"(solid: saddle; dash-dot: the two wells)")
    frames.append(plotting.tidy(letter, f"{name}:escape_theta", t / T, th))
    plotting.panel_letter(ax, letter)


def _decay_panel(ax, results, cases, letter, frames):
    for (r, case), c in zip(zip(results, cases), ("C0", "C3", "C2")):
        H, res = np.array(r.hb_decay).T
        ax.semilogy(H, res / case["M0"], "o-", color=c, ms=3, label=f"{case['name']} (H = {r.H})")
        frames.append(plotting.tidy(letter, f"{case['name']}:hb_residual", H, res / case["M0"]))
    ax.set_xlabel("harmonics $H$")
    ax.set_ylabel(r"$\max_\tau |r(\tau)| / M_0$ at the largest orbit")
    ax.set_title("HB convergence test: time-domain residual")
    ax.legend()
    plotting.panel_letter(ax, letter)


def _frames(r, case, letter):
    name, out = case["name"], []
    ok = np.isfinite(r.hb1_Omega)
    out.append(plotting.tidy(letter, f"{name}:hb1_duffing_fit", r.hb1_Omega[ok],
                             r.hb1_amplitude[ok], r.hb1_stable[ok].astype(float)))
    for k, h in enumerate(r.hb):
        out.append(plotting.tidy(letter, f"{name}:hb_H{h.H}:{k}", h.Omega, h.fundamental,
                                 h.stable.astype(float)))
    for k, b in enumerate(r.branches):
        tag = f"{name}:shooting_T{b.period_multiple}:{k}"
        out.append(plotting.tidy(letter, tag, b.values, b.fundamental, b.stable.astype(float)))
        out.append(plotting.tidy(letter, f"{tag}:half_p2p", b.values, b.half_p2p,
                                 b.stable.astype(float)))
        out.append(plotting.tidy(letter, f"{tag}:multiplier", np.repeat(b.values, 2),
                                 b.multipliers.real.ravel(), b.multipliers.imag.ravel()))
        for f in b.folds + b.period_doublings:
            out.append(plotting.tidy(letter, f"{name}:{f.kind}", [f.value], [f.fundamental],
                                     [f.half_p2p]))
    for sw in r.sweeps:
        out.append(plotting.tidy(letter, f"{name}:sweep_{sw.direction}", sw.Omega,
                                 sw.fundamental, sw.half_p2p))
        # the strobe change of a settled sweep point is a convergence residual, known to its
        # order: two digits
        out.append(plotting.tidy(letter, f"{name}:sweep_{sw.direction}:settled", sw.Omega,
                                 sw.settled.astype(float),
                                 known_digits(sw.strobe_change, sw.strobe_change)[1]))
    for j in r.jumps:
        out.append(plotting.tidy(letter, f"{name}:jump_{j.direction}:{j.kind}",
                                 [j.jump.Omega_before], [j.jump.fundamental_before],
                                 [j.jump.Omega_after]))
    return out


def load(cfg: dict):
    """The ForcedResponse of every configured case (in order), from the gathered sweep;
    refuses a file whose cases are not the configured ones."""
    path = cfg["inputs"]["responses"]
    items = records.loads(Path(path).read_text())["items"]
    got = [(r.p.replace(Omega=1.0), r.well) for r in items]
    want = [(case_params(c).replace(Omega=1.0), c["well"]) for c in cfg["cases"]]
    if got != want:
        raise ValueError(f"inputs.responses = {path}: its cases {got} are not the configured "
                         f"cases {want}")
    return items


def run(cfg: dict, out: dict):
    cases = cfg["cases"]
    results = load(cfg)
    frames = []
    letters = iter("abcdefghijkl")
    decay_drawn = False                   # the HB convergence of all cases: one panel
    with plotting.style():
        fig, axes = plt.subplots(len(cases), 3, figsize=(15, 4.2 * len(cases)), squeeze=False)
        for row, (r, case) in enumerate(zip(results, cases)):
            la, lb, lc = next(letters), next(letters), next(letters)
            ax = axes[row, 0]
            _amplitude_panel(ax, r, case, frames, la)
            p = r.p
            ax.set_title(rf"{case['name']}: $\alpha={p.alpha:g}$, $\beta={p.beta:g}$, "
                         rf"$\xi={p.xi:g}$, $M_0={p.M0:g}$; well $\{case['well'][:-1]}_"
                         rf"{case['well'][-1]}$")
            b0 = r.branches[0]
            peak = b0.values[np.argmax(b0.fundamental)]
            mid = 0.5 * (case["Omega"]["min"] + case["Omega"]["max"])
            ax.legend(loc="upper left" if peak > mid else "upper right", fontsize=6)
            frames += _frames(r, case, la)
            _multiplier_panel(axes[row, 1], r, lb)
            if any(j.kind == "escape after period doubling" for j in r.jumps):
                _escape_panel(axes[row, 2], r, lc, frames, case["name"])
            elif not decay_drawn:
                _decay_panel(axes[row, 2], results, cases, lc, frames)
                decay_drawn = True
            else:
                folds = [f.value for b in r.branches for f in b.folds]
                pad = 2.5 * cfg["sweep"]["step"]
                _amplitude_panel(axes[row, 2], r, case, frames, lc,
                                 zoom=(min(folds) - pad, max(folds) + pad))
                axes[row, 2].set_title("zoom on the hysteresis: x folds, arrows sweep jumps")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
