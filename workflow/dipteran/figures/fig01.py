"""Fig. 1(c): the mechanism drawn from its geometry (the photographs (a, b) cannot be redrawn).

Hinge O at the origin, C at distance b below it on the symmetry line OC; the wings OA and OB
(|OA| = |OB| = a) turn by theta from OC, clockwise and counter-clockwise; a spring (k, l) and
a parallel damper c join A and B to C; a mass m sits on each wing at the radius of inertia d.
The geometry is the virtual prototype's (alpha = 1, beta = 1.5), in mm.
"""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.experiment.prototype import Prototype
from dipteran.pipeline import plotting

SECTION = "Section 2: the model"


def points(proto: Prototype, theta: float) -> dict:
    """Positions (mm) of O, C, A, B and the two masses at angle theta."""
    s, c = np.sin(theta), np.cos(theta)
    mm = 1e3
    return {"O": (0.0, 0.0), "C": (0.0, -proto.b * mm),
            "A": (-proto.a * mm * s, -proto.a * mm * c), "B": (proto.a * mm * s, -proto.a * mm * c),
            "mA": (-proto.d * mm * s, -proto.d * mm * c), "mB": (proto.d * mm * s, -proto.d * mm * c)}


def _spring(p, q, turns=6, width=4.0, offset=0.0):
    """A zigzag spring from p to q (straight ends)."""
    p, q = np.asarray(p), np.asarray(q)
    d = q - p
    n = np.array([-d[1], d[0]]) / np.hypot(*d)
    s = np.linspace(0, 1, 4 * turns + 1)
    zig = np.zeros_like(s)
    zig[1:-1:2] = width
    zig[2:-1:2] = -width
    core = (s > 0.15) & (s < 0.85)
    zig = np.where(core, zig, 0.0)
    pts = p + np.outer(s, d) + np.outer(zig + offset, n)
    return pts[:, 0], pts[:, 1]


def _damper(ax, p, q, offset, color):
    """A dashpot from p to q, drawn beside the spring at a normal `offset` (mm)."""
    p, q = np.asarray(p), np.asarray(q)
    d = q - p
    n = np.array([-d[1], d[0]]) / np.hypot(*d)
    a, b, mid, w = p + offset * n, q + offset * n, p + 0.5 * d + offset * n, 3.0
    ax.plot(*np.c_[a, mid - 0.05 * d], color=color, lw=0.8)
    cup = [mid - 0.05 * d + w * n, mid + 0.08 * d + w * n, mid + 0.08 * d - w * n,
           mid - 0.05 * d - w * n]
    ax.plot(*np.array(cup).T, color=color, lw=0.8)
    piston = mid + 0.02 * d
    ax.plot(*np.array([piston + 0.8 * w * n, piston - 0.8 * w * n]).T, color=color, lw=0.8)
    ax.plot(*np.c_[piston, b], color=color, lw=0.8)


def run(cfg: dict, out: dict):
    proto = Prototype()
    frames = []
    angles = cfg["angles"]
    with plotting.style():
        fig, axes = plt.subplots(1, len(angles), figsize=(3.0 * len(angles), 3.4))
        axes = np.atleast_1d(axes)
        for ax, th, letter in zip(axes, angles, "abcd"):
            P = points(proto, th)
            for wing, tip in (("A", "mA"), ("B", "mB")):
                end = np.array(P[tip]) * 1.5
                ax.plot([0, end[0]], [0, end[1]], color="0.3", lw=2.0)
                ax.plot(*_spring(P[wing], P["C"]), color="C0", lw=0.9)
                _damper(ax, P[wing], P["C"], 9.0 if wing == "B" else -9.0, "C1")
                ax.plot(*P[tip], "o", color="C3", ms=8)
            for name in ("O", "A", "B", "C"):
                if not (name in "AB" and np.allclose(P[name], P["m" + name])):
                    ax.plot(*P[name], "ko", ms=3)     # (a mass at d = a hides A, B)
                ax.annotate(name, P[name], textcoords="offset points", xytext=(4, 3), fontsize=8)
            ax.annotate("m", P["mB"], textcoords="offset points", xytext=(6, -10), fontsize=8,
                        color="C3")
            ax.plot([0, 0], [20, -proto.b * 1e3 - 15], color="0.6", lw=0.6, ls=":")
            L = np.hypot(P["A"][0] - P["C"][0], P["A"][1] - P["C"][1])
            ax.set_title(rf"$\theta = {th:g}$ rad, $|AC| = {L:.1f}$ mm", fontsize=8)
            ax.set_aspect("equal")
            ax.set(xlim=(-170, 170), ylim=(-185, 40), xlabel="x (mm)")
            plotting.panel_letter(ax, letter)
            for name, xy in P.items():
                frames.append(plotting.tidy(letter, name, [xy[0]], [xy[1]], [th]))
            frames.append(plotting.tidy(letter, "spring_length", [th], [L]))
        axes[0].set_ylabel("y (mm)")
        fig.suptitle(f"Fig. 1(c) from its geometry: a = {proto.a * 1e3:g} mm, b = "
                     f"{proto.b * 1e3:g} mm, l = {proto.l * 1e3:g} mm, d = {proto.d * 1e3:g} mm "
                     r"($\alpha$ = 1, $\beta$ = 1.5); spring (blue), damper (orange), mass (red)",
                     fontsize=8)
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
