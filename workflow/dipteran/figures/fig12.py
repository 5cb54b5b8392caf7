"""Fig. 12: free vibration of the full model (11) for three initial conditions, integrated, with
the printed elliptic forms (34), (35) beside its angle history (dashed, as printed)."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.free.conservative import orbit, separatrix_energies, trajectory
from dipteran.free.elliptic import printed_solution
from dipteran.core.params import Params
from dipteran.statics.landscape import potential
from dipteran.figures.layout import parts
from dipteran.figures.layout.phase import level_curve


def _label(ic):
    return rf"$(\theta_0,\omega_0)=({ic[0]:g},{ic[1]:g})$"


SECTION = "Section 5.1: free vibration"


def run(cfg: dict, out: dict):
    p = Params(cfg["alpha"], cfg["beta"], cfg["gamma"], cfg["kappa"])
    T = np.linspace(0.0, cfg["T_end"], cfg["points"])
    frames = []
    with plotting.style():
        fig = plt.figure(figsize=(9.0, 8.2))
        ax3 = fig.add_subplot(2, 2, 1, projection="3d")
        axp, axt, axw = (fig.add_subplot(2, 2, i) for i in (2, 3, 4))
        theta = np.linspace(-np.pi, np.pi, 721)
        for H in separatrix_energies(p):
            th, om = level_curve(lambda x: potential(x, p), p.kappa, H, theta, [0.0, np.pi])
            axp.plot(th, om, color="0.6", lw=0.8)
            axp.plot(th, -om, color="0.6", lw=0.8)
            frames.append(plotting.tidy("b", f"separatrix:H={H:.10g}", np.r_[th, th[::-1]],
                                        np.r_[om, -om[::-1]]))
        axp.plot([], [], color="0.6", lw=0.8, label="separatrices")
        w_full = th_full = 0.0          # the frame is set by the full model's motion
        for j, (ic, number) in enumerate(zip(cfg["initial"], cfg["printed"])):
            color = f"C{j}"
            kind = orbit(p, *ic).kind
            th, om = trajectory(p, ic[0], ic[1], T)
            w_full, th_full = max(w_full, np.abs(om).max()), max(th_full, np.abs(th).max())
            name = f"full:{ic[0]:g},{ic[1]:g}"
            ax3.plot(T, th, om, color=color)
            axp.plot(th, om, color=color, label=f"{_label(ic)}, {kind}")
            axt.plot(T, th, color=color, label=_label(ic))
            axw.plot(T, om, color=color)
            frames += [plotting.tidy("a", name, T, th, om), plotting.tidy("c", name, T, th),
                       plotting.tidy("d", name, T, om)]
            if number is None:
                continue
            form = printed_solution(number, p, *ic)
            th_p = form.theta(T)
            lab = f"as printed, Eq. ({number}), k = {form.k:.3g}"
            axt.plot(T, th_p, color=color, label=lab, **plotting.PRINTED_STYLE)
            frames.append(plotting.tidy("c", f"as printed, Eq. ({number}):{ic[0]:g},{ic[1]:g}",
                                        T, th_p))
        ax3.set(xlabel=r"$T$", ylabel=r"$\theta$", zlabel=r"$\omega$", title="full model")
        ax3.view_init(elev=22, azim=-58)
        plotting.panel_letter(ax3, "a")
        axp.set(xlabel=r"$\theta$", ylabel=r"$\omega$", xlim=(-np.pi, np.pi),
                ylim=(-1.6 * w_full, 1.6 * w_full))
        axp.set_xticks(*parts.THETA_TICKS)
        axp.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), fontsize=6, ncol=2)
        plotting.panel_letter(axp, "b")
        axt.set(xlabel=r"$T$", ylabel=r"$\theta$", xlim=(0, T[-1]),
                ylim=(-1.3 * th_full, 2.1 * th_full))
        axt.legend(loc="upper center", fontsize=6, ncol=2)
        plotting.panel_letter(axt, "c")
        axw.set(xlabel=r"$T$", ylabel=r"$\omega$", xlim=(0, T[-1]),
                ylim=(-1.6 * w_full, 1.6 * w_full))
        plotting.panel_letter(axw, "d")
        fig.suptitle(rf"$\alpha={p.alpha:g},\ \beta={p.beta:g},\ \gamma={p.gamma:g},\ "
                     rf"\kappa={p.kappa:g}$;  solid: full model (11), integrated; dashed: as printed")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
