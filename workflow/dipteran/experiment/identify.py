"""Identification of the model's parameters from bench data, with uncertainty (lmfit).

Static curve (dimensionless, nominal units of `units`):
    M(theta_m) = sigma M_s(theta_m - delta; alpha, beta, gamma) - bias + mu_s s,
with M_s from dipteran.moment (Eq. 13b, derived), theta_m the instrument's angle, delta its
zero offset, sigma = k l^2 / (k l^2)_nominal the moment scale, bias a constant moment, mu_s
the hinge friction and s = +1 / -1 the approach direction.  What is NOT identifiable: M_s
depends on (alpha, beta, gamma, sigma) through three combinations only (scaling alpha and
beta by lambda, sigma by 1/lambda and shifting gamma leaves M unchanged), and alpha <-> beta
is a symmetry.  The missing combination is fixed by the gravity moment m g d, which weighing
gives (sidecar m, d): gamma sigma = m g d/(k l^2)_nominal.  The order alpha < beta is taken
from the sidecar's a < b.  Each reading is weighted by sqrt(u_M^2 + (K u_theta)^2)
(effective variance, K = dM/dtheta, Eq. 18).

Free releases: kappa, xi and the friction mu (units of system (10)), the camera's zero
offset, and per release a release-time, an initial-angle and a zero-drift correction (the
hold is fitted with the swing; the drift that processing removed from the rest at the end is
refined, or found when the record does not end at rest).  Every static parameter the release
model depends on (REFINED: alpha, beta, sigma -- hence gamma = gamma_g / sigma -- and the
bias) is refined with the static fit as a Gaussian prior, so that the static fit's
uncertainty propagates.  Holding the bias at the static value instead biased the release fit:
the static curve knows the bias to ~30 % only, and a bias error shifts the rest angles of
both wells alike, which the fit blamed mostly on delta_cam (over 20 synthetic data sets its
error was 13 of its sigmas rms, and the 68 % intervals of kappa, xi, mu, delta_cam covered
the truth 19 % of the time; experiment.coverage reproduces this).  The model is integrated
by the kernels (dipteran.simulate) half-swing by half-swing: between turning points
sgn(omega) is constant, so the Coulomb moment and the bias
are one constant moment C = bias - mu sgn(omega), which is the kernel's forcing
M0 sin(Omega T + phi) with Omega -> 0 and phi = +-pi/2.  At a turning point where
|M_s - bias| <= mu the wings stick.  kappa is identified in the nominal time unit.

Uncertainty: standard errors from the covariance (lmfit; static readings carry their own
uncertainty, so the static covariance is not rescaled; the release residuals' sigma is
estimated, so theirs is, and inflated by the AR(1) factor of their lag-1 autocorrelation:
`_ar1_inflation`) and from a bootstrap of n_boot refits (static: readings resampled;
releases: each release's residuals resampled onto its fitted curve, and the prior's centre
drawn from the static fit's distribution).
"""
from __future__ import annotations

from dataclasses import dataclass

import lmfit
import numpy as np
import pandas as pd

from dipteran.core.params import Params
from dipteran.forced.shooting import periodic_orbit
from dipteran.integrate.simulate import Event, simulate
from dipteran.pipeline.io import known_digits
from dipteran.statics.landscape import equilibria, moment, stiffness

#: the kernel's forcing frequency that makes M0 sin(Omega T + pi/2) a constant moment
OMEGA_CONSTANT = 1e-12
STATIC_NAMES = ("alpha", "beta", "gamma", "sigma", "delta", "bias", "mu_s")
DYNAMIC_NAMES = ("kappa", "xi", "mu", "delta_cam")
#: the static fit's parameters that the release fit refines, with the static fit as a Gaussian
#: prior (their covariance: `static_covariance`): every one the release model depends on --
#: alpha, beta, gamma = gamma_g / sigma and the bias (bias / sigma in the release equation)
REFINED = ("alpha", "beta", "sigma", "bias")


def _two_digits(error: float) -> float:
    return known_digits(error, error)[1]


@dataclass
class Fit:
    """Fitted values, covariance and bootstrap standard errors, residuals, chi^2/dof."""

    values: dict
    stderr: dict
    bootstrap: dict
    residual: np.ndarray      # (data - model) / uncertainty
    chisqr_dof: float
    result: lmfit.minimizer.MinimizerResult

    def table(self, data_set: str, truth: dict | None = None) -> pd.DataFrame:
        # a standard error is itself known to a few per cent (the bootstrap's to 1/sqrt(2 N)):
        # written to 2 significant digits
        rows = [{"data_set": data_set, "parameter": n, "value": v,
                 "stderr_covariance": _two_digits(self.stderr.get(n, np.nan)),
                 "stderr_bootstrap": _two_digits(self.bootstrap.get(n, np.nan)),
                 "truth": (truth or {}).get(n, np.nan), **identifiability(self, n)}
                for n, v in self.values.items()]
        return pd.DataFrame(rows)


#: a fitted parameter is determined by the data when its standard error is at most this
#: fraction of its value (else the data leave it open: reported, with its correlations)
DETERMINED_RELATIVE = 0.5


def identifiability(fit: Fit, name: str) -> dict:
    """`determined` (yes / no: why) and `correlation` (the parameter it is most correlated
    with, and the coefficient) of one fitted parameter, from the fit's covariance."""
    v, err = fit.values[name], fit.stderr.get(name, np.nan)
    res = fit.result
    corr = ""
    if res.covar is not None and name in res.var_names:
        i = res.var_names.index(name)
        sd = np.sqrt(np.diag(res.covar))
        c = res.covar[i] / (sd[i] * sd)
        c[i] = 0.0
        others = [(abs(c[j]), res.var_names[j], c[j]) for j in range(len(c))
                  if res.var_names[j] in fit.values]
        if others:
            _, other, cj = max(others)
            corr = f"{other} {cj:+.2f}"
    if not np.isfinite(err):
        why = "no: no covariance (the data do not constrain it)"
    elif err > DETERMINED_RELATIVE * abs(v):
        why = f"no: stderr/|value| = {err / max(abs(v), 1e-300):.2g} > {DETERMINED_RELATIVE}"
    else:
        why = "yes"
    return {"determined": why, "correlation": corr}


# -- static -----------------------------------------------------------------------------------
def static_model(theta_m, direction, v: dict):
    """The dimensionless holding moment at instrument angle theta_m (see module doc)."""
    p = Params(alpha=v["alpha"], beta=v["beta"], gamma=v["gamma"])
    return v["sigma"] * moment(np.asarray(theta_m) - v["delta"], p) - v["bias"] + \
        v["mu_s"] * np.asarray(direction)


def _static_params(alpha0, beta0, gamma_g, friction: bool):
    ps = lmfit.Parameters()
    ps.add("alpha", alpha0, min=0.05 * alpha0, max=20 * alpha0)
    ps.add("beta", beta0, min=0.05 * beta0, max=20 * beta0)
    ps.add("sigma", 1.0, min=0.1, max=10.0)
    ps.add("gamma_g", gamma_g, vary=False)
    ps.add("gamma", expr="gamma_g / sigma")
    ps.add("delta", 0.0, min=-0.5, max=0.5)
    ps.add("bias", 0.0, min=-1.0, max=1.0)
    ps.add("mu_s", 0.0, min=0.0, max=1.0, vary=friction)
    return ps


def fit_static(theta_m, moment_m, u_moment, u_theta, direction, alpha0, beta0, gamma_g,
               n_boot: int = 0, seed: int = 0) -> Fit:
    """Fit the static curve (dimensionless arrays).  direction: +1/-1 per reading, or all 0
    (no direction column: friction not identifiable, mu_s fixed at 0)."""
    th, M = np.asarray(theta_m, float), np.asarray(moment_m, float)
    s = np.asarray(direction, float)
    friction = bool(np.any(s > 0) and np.any(s < 0))
    p_nom = Params(alpha=alpha0, beta=beta0, gamma=gamma_g)
    u = np.sqrt(np.asarray(u_moment) ** 2 + (stiffness(th, p_nom) * np.asarray(u_theta)) ** 2)

    def run(idx, start):
        def resid(ps):
            return (M[idx] - static_model(th[idx], s[idx], ps.valuesdict())) / u[idx]
        return lmfit.minimize(resid, start, method="leastsq", scale_covar=False)

    start = _static_params(alpha0, beta0, gamma_g, friction)
    res = run(np.arange(th.size), start)
    names = [n for n in STATIC_NAMES if friction or n != "mu_s"]
    boot = {}
    if n_boot:
        rng = np.random.default_rng(seed)
        draws = []
        for _ in range(n_boot):
            idx = rng.integers(0, th.size, th.size)
            if friction and (np.all(s[idx] > 0) or np.all(s[idx] < 0)):
                continue
            draws.append([run(idx, res.params).params[n].value for n in names])
        boot = dict(zip(names, np.std(draws, axis=0, ddof=1)))
    return _fit(res, names, boot)


def _fit(res, names, boot) -> Fit:
    vals = {n: float(res.params[n].value) for n in names}
    err = {n: float(res.params[n].stderr) if res.params[n].stderr is not None else np.nan
           for n in names}
    return Fit(vals, err, {k: float(v) for k, v in boot.items()}, res.residual,
               float(res.redchi), res)


# -- free releases through the kernels -------------------------------------------------------
def release_model(p: Params, bias: float, mu: float, theta0: float, T) -> np.ndarray:
    """theta(T) (T >= 0 from a release at rest at theta0) with hinge Coulomb friction mu and
    a constant bias moment, integrated exactly half-swing by half-swing by dipteran.simulate."""
    T = np.asarray(T, float)
    out = np.full(T.size, theta0)
    t, th = 0.0, theta0
    while True:
        net = -float(moment(th, p)) + bias
        if abs(net) <= mu:                       # stuck at a turning point
            out[T >= t] = th
            return out
        s = np.sign(net)
        C = bias - mu * s
        q = p.replace(M0=abs(C), Omega=OMEGA_CONSTANT, phi=np.copysign(np.pi / 2, C))
        m = T > t
        if not m.any():
            return out
        t_end = T[-1] - t
        tr = simulate(q, (th, 0.0), t_end, t_eval=T[m] - t,
                      events=[Event("omega", 0.0, direction=-int(s), terminal=1)])
        n = tr.t.size
        out[np.nonzero(m)[0][:n]] = tr.theta
        if not tr.events[0].t.size:
            return out
        t, th = t + float(tr.events[0].t[0]), float(tr.events[0].y[0, 0])


@dataclass(frozen=True)
class ReleaseData:
    """A processed release, ready to fit: T from the detected release (the hold at T < 0
    included: it measures the initial angle), measured theta, the measured mean angle of the
    hold (the start value of the fitted correction dth), and the noise sigma."""

    T: np.ndarray
    theta: np.ndarray
    theta_hold: float
    noise: float


def release_data(releases: pd.DataFrame, info: pd.DataFrame, window: float):
    """ReleaseData per release of the processed tables, the first `window` time units after
    the release."""
    out = []
    for r in info.itertuples():
        x = releases[(releases["release"] == r.release) & (releases["T"] <= window)]
        out.append(ReleaseData(x["T"].to_numpy(), x["theta"].to_numpy(), r.theta_hold, r.noise))
    return out


def release_prediction(v: dict, r: ReleaseData, i: int) -> np.ndarray:
    """What the camera sees of release i at the release fit's values v (lmfit valuesdict):
    the kernels' release_model at alpha, beta, gamma, kappa, xi, the bias bias / sigma and
    the friction mu, from the held angle theta_hold + dth_i, seen through the camera's zero
    offset delta_cam and the residual drift drift_i, released at T = tau_i."""
    p = Params(alpha=v["alpha"], beta=v["beta"], gamma=v["gamma"], kappa=v["kappa"], xi=v["xi"])
    return release_model(p, v["bias"] / v["sigma"], v["mu"],
                         r.theta_hold + v[f"dth_{i}"] - v["delta_cam"], r.T - v[f"tau_{i}"]) \
        + v["delta_cam"] + v[f"drift_{i}"] * r.T


def _dynamic_params(releases, static, refined, kappa0, xi0, mu0):
    ps = lmfit.Parameters()
    ps.add("alpha", static["alpha"], min=0.05, max=50.0, vary="alpha" in refined)
    ps.add("beta", static["beta"], min=0.05, max=50.0, vary="beta" in refined)
    ps.add("sigma", static["sigma"], min=0.1, max=10.0, vary="sigma" in refined)
    ps.add("bias", static["bias"], min=-1.0, max=1.0, vary="bias" in refined)
    ps.add("gamma_g", static["gamma"] * static["sigma"], vary=False)   # m g d, weighed
    ps.add("gamma", expr="gamma_g / sigma")
    ps.add("kappa", kappa0, min=0.05, max=20.0)
    ps.add("xi", xi0, min=0.0, max=1.0)
    ps.add("mu", mu0, min=0.0, max=0.5)
    ps.add("delta_cam", 0.0, min=-0.5, max=0.5)
    for i, _ in enumerate(releases):
        ps.add(f"tau_{i}", 0.0, min=-2.0, max=2.0)
        ps.add(f"dth_{i}", 0.0, min=-0.1, max=0.1)
        ps.add(f"drift_{i}", 0.0, min=-0.01, max=0.01)
    return ps


def fit_releases(releases: list[ReleaseData], static: dict, prior_cov, kappa0=1.0, xi0=0.01,
                 mu0=0.001, n_boot: int = 0, seed: int = 0, refined=REFINED, free=()) -> Fit:
    """Fit kappa, xi, mu (and the camera offset, release times) to the releases.  The static
    parameters `refined` (default REFINED: all that the release model depends on) vary too,
    held to the static fit by a Gaussian prior (their covariance prior_cov, in the order of
    `refined`), so that the static fit's uncertainty reaches kappa, xi, mu and delta_cam;
    the static parameters not refined are held at the static fit's values, except those in
    `free` (no static curve: they vary with no prior).  The fit reports DYNAMIC_NAMES and
    the refined and free static parameters (gamma with sigma)."""
    refined, free = tuple(refined), tuple(free)
    cov = np.atleast_2d(np.asarray(prior_cov, float))
    if cov.shape != (len(refined),) * 2 or set(refined) - set(REFINED):
        raise ValueError(f"fit_releases: prior_cov must be the {len(refined)} x {len(refined)} "
                         f"covariance of refined = {refined} (any of {REFINED}), "
                         f"got shape {cov.shape}")
    whiten = np.linalg.inv(np.linalg.cholesky(cov)) if refined else np.zeros((0, 0))
    centre = np.array([static[n] for n in refined])

    def run(rels, start, prior_centre):
        def resid(ps):
            v = ps.valuesdict()
            prior = whiten @ (np.array([v[n] for n in refined]) - prior_centre)
            return np.concatenate([(r.theta - release_prediction(v, r, i)) / r.noise
                                   for i, r in enumerate(rels)] + [prior])
        return lmfit.minimize(resid, start, method="leastsq", scale_covar=True,
                              epsfcn=1e-10)

    start = _dynamic_params(releases, static, refined + free, kappa0, xi0, mu0)
    v0 = start.valuesdict()
    for i, r in enumerate(releases):          # the release times: a grid search first
        taus = np.linspace(-1.5, 1.5, 31)
        cost = [np.sum((r.theta - release_prediction({**v0, f"tau_{i}": tau}, r, i)) ** 2)
                for tau in taus]
        start[f"tau_{i}"].value = float(taus[int(np.argmin(cost))])
    res = run(releases, start, centre)
    inflate = _ar1_inflation(res.residual, [r.T.size for r in releases])
    for n in res.params:
        if res.params[n].stderr is not None:
            res.params[n].stderr *= inflate
    names = DYNAMIC_NAMES + refined + free + (("gamma",) if "sigma" in refined else ())
    boot = {}
    if n_boot:
        # residuals resampled onto each fitted curve, and the prior's centre drawn from the
        # static fit's distribution (the static readings are a measurement too)
        rng = np.random.default_rng(seed)
        v = res.params.valuesdict()
        fitted = [release_prediction(v, r, i) for i, r in enumerate(releases)]
        draws = []
        for _ in range(n_boot):
            new = [ReleaseData(r.T, f + rng.choice(r.theta - f, r.T.size), r.theta_hold, r.noise)
                   for r, f in zip(releases, fitted)]
            fit = run(new, res.params, rng.multivariate_normal(centre, cov) if refined else centre)
            draws.append([fit.params[n].value for n in names])
        boot = dict(zip(names, np.std(draws, axis=0, ddof=1)))
    return _fit(res, names, boot)


def _ar1_inflation(residual, sizes) -> float:
    """sqrt((1 + rho)/(1 - rho)), rho the pooled lag-1 autocorrelation of the residuals of
    each release: frame-to-frame correlated errors (quantisation near turning points and at
    rest, imperfect drift removal) carry fewer independent samples than frames (AR(1))."""
    num = den = 0.0
    start = 0
    for n in sizes:
        r = residual[start:start + n]
        start += n
        num += float(np.sum(r[1:] * r[:-1]))
        den += float(np.sum(r * r))
    rho = min(max(num / den, 0.0), 0.95) if den > 0 else 0.0
    return float(np.sqrt((1 + rho) / (1 - rho)))


def static_covariance(fit: Fit, names=REFINED) -> np.ndarray:
    """The covariance of `names` from a static fit."""
    order = list(fit.result.var_names)
    idx = [order.index(n) for n in names]
    return fit.result.covar[np.ix_(idx, idx)]


#: a comparison is flagged poor beyond these: chi^2/dof (the residuals are this many times
#: the stated uncertainty, squared), R^2 (the model explains less of the variation), and the
#: Wald-Wolfowitz z of the residuals' signs (runs: systematic misfit; |z| > 3 at 0.3 %)
CHI2_POOR, R2_POOR, RUNS_POOR = 3.0, 0.5, 3.0


def runs_z(residual) -> float:
    """The Wald-Wolfowitz runs statistic of the residuals' signs (0 for random signs; very
    negative for long runs of one sign: a systematic misfit)."""
    r = np.asarray(residual, float)
    s = r[r != 0] > 0
    n1, n2 = int(s.sum()), int((~s).sum())
    if n1 == 0 or n2 == 0:
        return float("-inf") if s.size > 1 else float("nan")
    runs = 1 + int(np.sum(s[1:] != s[:-1]))
    n = n1 + n2
    mean = 2 * n1 * n2 / n + 1
    var = 2 * n1 * n2 * (2 * n1 * n2 - n) / (n * n * (n - 1))
    return float((runs - mean) / np.sqrt(var)) if var > 0 else float("nan")


def statistics(observed, predicted, uncertainty, n_params: int) -> dict:
    """RMSE, R^2, chi^2/dof and the runs z of one data set against a model, and the verdict
    `quality` (good / poor / not meaningful) with the thresholds that decided it."""
    o, p, u = (np.asarray(x, float) for x in (observed, predicted, uncertainty))
    r = o - p
    spread = float(np.sum((o - o.mean()) ** 2))
    out = {"n": int(o.size), "rmse": float(np.sqrt(np.mean(r ** 2))),
           "r2": float(1 - np.sum(r ** 2) / spread) if spread > 0 else float("nan"),
           "chi2_dof": float(np.sum((r / u) ** 2) / max(o.size - n_params, 1)),
           "runs_z": runs_z(r)}
    out.update(quality(out, n_params))
    return out


def quality(stats: dict, n_params: int) -> dict:
    """The verdict of a comparison from its statistics by the named thresholds."""
    if stats["n"] <= n_params + 1 or not np.isfinite(stats["r2"]):
        why = (f"{stats['n']} points for {n_params} fitted parameters"
               if stats["n"] <= n_params + 1 else "the data do not vary (R^2 undefined)")
        return {"quality": "not meaningful", "flags": why}
    flags = [f"chi2/dof {stats['chi2_dof']:.3g} > {CHI2_POOR:g}"] * (stats["chi2_dof"] > CHI2_POOR) \
        + [f"R^2 {stats['r2']:.3g} < {R2_POOR:g}"] * (stats["r2"] < R2_POOR) \
        + [f"runs z {stats['runs_z']:.3g} < -{RUNS_POOR:g}"] * (stats["runs_z"] < -RUNS_POOR)
    return {"quality": "poor" if flags else "good", "flags": "; ".join(flags)}


# -- forced response (sweeps and raw forced records) through the shooting of system (10) -----
def forced_orbit(p: Params, Omega: float, M0: float, guesses):
    """The 1T periodic orbit (dipteran.periodic_orbit) at Omega, M0 from the first guess
    that converges, or None."""
    q = p.replace(Omega=float(Omega), M0=float(M0))
    for g in guesses:
        try:
            return periodic_orbit(q, g)
        except (RuntimeError, ValueError, FloatingPointError):
            continue
    return None


def _guesses(p: Params, Omega, amplitude, phase=np.nan, mean=np.nan):
    """Start states for the orbit a bench shows at half peak-to-peak `amplitude`: the state
    its own harmonics give at the drive's zero phase (a raw record's mean and phase), then at
    each centre of p, displaced by the amplitude in angle (either side) or in rate."""
    out = []
    if np.isfinite(phase) and np.isfinite(mean):
        out.append((mean + amplitude * np.sin(phase), amplitude * Omega * np.cos(phase)))
    for e in equilibria(p):
        if e.kind == "center":
            out += [(e.theta + amplitude, 0.0), (e.theta - amplitude, 0.0),
                    (e.theta, amplitude * Omega), (e.theta, -amplitude * Omega)]
    return out


def forced_amplitudes(p: Params, points: pd.DataFrame, starts: list):
    """Half peak-to-peak of the orbit each point's bench was on, at p: the stable orbit
    nearest the observed amplitude among the point's candidates: every distinct orbit found
    from `_guesses` at the first call (where the response is multivalued, one per branch),
    each continued from its last state in `starts` (updated in place: a list of states per
    point, or None at first), so that a branch the bench was on is not lost when the
    parameters pass a fold and come back; NaN where none converges."""
    out = np.full(len(points), np.nan)
    for i, r in enumerate(points.itertuples()):
        seeds = starts[i] or _guesses(p, r.Omega, r.amplitude, getattr(r, "phase", np.nan),
                                      getattr(r, "mean", np.nan))
        orbits = [forced_orbit(p, r.Omega, r.M0, [y]) for y in seeds]
        distinct, kept = [], []
        for y, o in zip(seeds, orbits):
            new = o is not None and all(np.linalg.norm(o.y0 - d.y0) > 1e-6 for d in distinct)
            if new:
                distinct.append(o)
            # a seed whose orbit merged with another's (its branch ended at a fold) keeps its
            # old state: the branch may come back as the parameters move on
            kept.append(o.y0 if new else np.asarray(y, float))
        if starts[i] is None:
            kept = [o.y0 for o in distinct]
        starts[i] = kept
        if not distinct:
            continue
        pool = [o for o in distinct if o.stable] or distinct
        out[i] = min(pool, key=lambda o: abs(o.half_p2p - r.amplitude)).half_p2p
    return out


#: the parameters a forced response determines with the static curve fixed (the backbone's
#: position: the inertia; the peak: the damping)
FORCED_NAMES = ("kappa", "xi")
#: the relative step of the central differences that give the forced fit's covariance: a
#: point whose branch ends at a fold near its frequency makes the residual jump there, and a
#: step this wide averages over such a jump instead of reading it as an infinite slope (the
#: minimisation itself steps finely: wide steps stall it on the jumps)
FORCED_STEP = 0.01


def fit_forced(points: pd.DataFrame, base: dict, vary=FORCED_NAMES) -> Fit:
    """Fit `vary` (of kappa, xi) to forced-response points (columns Omega, M0, amplitude =
    half peak-to-peak, u_amplitude, may be NaN: then the residual scale is estimated), the
    other parameters of system (10) held at `base`.  Each point is matched to the orbit the
    bench was on (forced_amplitudes), followed as the parameters move."""
    u = points["u_amplitude"].to_numpy(float)
    scale = not np.all(np.isfinite(u) & (u > 0))
    u = np.ones(len(points)) if scale else u
    a = points["amplitude"].to_numpy(float)
    starts = [None] * len(points)
    ps = lmfit.Parameters()
    ps.add("kappa", base["kappa"], min=0.05, max=20.0, vary="kappa" in vary)
    ps.add("xi", max(base["xi"], 1e-3), min=1e-5, max=1.0, vary="xi" in vary)

    def params(v):
        return Params(alpha=base["alpha"], beta=base["beta"], gamma=base["gamma"],
                      kappa=v["kappa"], xi=v["xi"])

    def resid(ps_):
        model = forced_amplitudes(params(ps_.valuesdict()), points, starts)
        return np.where(np.isfinite(model), (a - model) / u, a / u)

    res = lmfit.minimize(resid, ps, method="leastsq", scale_covar=scale, epsfcn=1e-8)
    names = [n for n in ("kappa", "xi") if n in vary]
    x = np.array([res.params[n].value for n in names])
    cols = []
    for j, n in enumerate(names):
        h = FORCED_STEP * abs(x[j])
        sides = []
        for sign in (1, -1):
            trial = res.params.copy()
            trial[n].value = x[j] + sign * h
            sides.append(resid(trial))
        cols.append((sides[0] - sides[1]) / (2 * h))
    J = np.array(cols).T
    cov = np.linalg.pinv(J.T @ J) * (res.redchi if scale else 1.0)
    res.covar, res.var_names = cov, names
    for j, n in enumerate(names):
        res.params[n].stderr = float(np.sqrt(cov[j, j]))
    return _fit(res, names, {})
