"""Fig. 13: the free-vibration frequency Omega_n = sqrt(K/kappa), Eq. (36) derived, at each
equilibrium where it is a center, against alpha; the printed K_3 of Eq. (22) dashed."""
import matplotlib.pyplot as plt
import numpy as np

from dipteran.pipeline import plotting
from dipteran.core.numeric import evaluate_grid
from dipteran.figures.layout import parts

SECTION = "Section 5.1: free vibration"
#: (panel, equilibrium, stiffness expression, printed stiffness part or None)
PANELS = (("a", r"$S_1$: $\theta_1 = 0$", "K1", None),
          ("b", r"$S_2$: $\theta_2 = \pi$", "K2", None),
          ("c", r"$S_{3,4}$: $\theta_{3,4} = \pm\arccos(\cdot)$", "K3", "22"))


def frequency(name: str, alpha, beta, gamma, kappa):
    """sqrt(K/kappa) where the equilibrium exists and is a center (K > 0), NaN elsewhere."""
    with np.errstate(divide="ignore", invalid="ignore"):
        K = evaluate_grid(name, 0.0, alpha=alpha, beta=beta, gamma=gamma)
        if name == "K3":
            exists = evaluate_grid("theta3_exists", 0.0, alpha=alpha, beta=beta, gamma=gamma) > 0
            K = np.where(exists, K, np.nan)                  # Eq. (17), derived
        return np.where(K > 0, np.sqrt(K / kappa), np.nan), K


def pitchforks(name: str, alpha, beta, gamma, kappa) -> np.ndarray:
    """The alpha where the center of `name` appears or vanishes inside the grid: the edges of
    the set where Omega_n is finite, bisected to 1e-14.  There the center meets a saddle in a
    pitchfork and K = 0 (checked: Omega_n on the finite side is below 1e-4), so the curve's
    end point is Omega_n = 0 exactly."""
    finite = lambda a: bool(np.isfinite(frequency(name, np.array([a]), beta, gamma, kappa)[0][0]))
    ok = np.isfinite(frequency(name, alpha, beta, gamma, kappa)[0])
    out = []
    for i in np.flatnonzero(ok[1:] != ok[:-1]):
        lo, hi = (alpha[i], alpha[i + 1]) if ok[i] else (alpha[i + 1], alpha[i])   # lo finite
        while abs(hi - lo) > 1e-14:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if finite(mid) else (lo, mid)
        edge = frequency(name, np.array([lo]), beta, gamma, kappa)[0][0]
        if edge > 1e-4:
            raise ValueError(f"fig13: {name} at beta = {beta:g}: the center ends at alpha = "
                             f"{lo:.12g} with Omega_n = {edge:.3g}, not in a pitchfork")
        out.append(lo)
    return np.array(out)


def run(cfg: dict, out: dict):
    gamma, kappa = cfg["gamma"], cfg["kappa"]
    alpha = parts.grid(cfg, "alpha")
    frames = []
    with plotting.style():
        fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.8))
        for ax, (letter, title, name, printed) in zip(axes, PANELS):
            drawn, shown = [], []       # the betas with a curve, and the curves' points
            for j, beta in enumerate(cfg["betas"]):
                W, K = frequency(name, alpha, beta, gamma, kappa)
                frames.append(plotting.tidy(letter, f"Omega_n:beta={beta:g}", alpha, W))
                if not np.isfinite(W).any():
                    continue
                drawn.append(beta)
                shown.append(np.array([alpha[np.isfinite(W)], W[np.isfinite(W)]]))
                ends = pitchforks(name, alpha, beta, gamma, kappa)
                frames.append(plotting.tidy(letter, f"pitchfork:beta={beta:g}", ends,
                                            np.zeros_like(ends)))
                a_all = np.r_[alpha, ends]
                order = np.argsort(a_all, kind="stable")
                ax.plot(a_all[order], np.r_[W, np.zeros_like(ends)][order], color=f"C{j}",
                        label=rf"$\beta={beta:g}$")
                ax.plot(ends, np.zeros_like(ends), ls="none", marker="o", ms=3, color=f"C{j}")
                if printed:
                    with np.errstate(invalid="ignore"):
                        Kp = parts.printed_fn(printed)(alpha, beta, gamma)
                        Wp = np.where(np.isfinite(W), np.sqrt(Kp / kappa), np.nan)
                    frames.append(plotting.tidy(letter, f"as printed, Eq. ({printed}):"
                                                        f"beta={beta:g}", alpha, Wp))
                    # printed K_3 = derived K_3/(alpha beta) at gamma = 0: zero at the same ends
                    ax.plot(a_all[order], np.r_[Wp, np.zeros_like(ends)][order], color=f"C{j}",
                            **plotting.PRINTED_STYLE)
            if printed:
                ax.plot([], [], color="0.3", label=f"as printed, Eqs. (36), ({printed})",
                        **plotting.PRINTED_STYLE)
            missing = [f"{b:g}" for b in cfg["betas"] if b not in drawn]
            none = f"\n(no center for $\\beta = {', '.join(missing)}$)" if missing else ""
            if letter == "b" and shown:     # a small region (alpha + beta < 1 at gamma = 0)
                a_s, W_s = np.concatenate(shown, axis=1)
                ax.set(xlim=(0, 1.3 * a_s.max()), ylim=(0, 1.8 * W_s.max()))
            else:
                ax.set(xlim=(0, alpha[-1]), ylim=(0, cfg["Omega_max"]))
            ax.set(xlabel=r"$\alpha$", title=f"{title}, where a center{none}")
            ax.legend(loc="upper left", ncol=2)
            plotting.panel_letter(ax, letter)
        axes[0].set_ylabel(r"$\Omega_n = \sqrt{K/\kappa}$")
        fig.suptitle(rf"$\gamma={gamma:g},\ \kappa={kappa:g}$")
        fig.tight_layout()
        plotting.save_figure(fig, out["png"], out["svg"])
    return plotting.save_table(frames, out["csv"])
