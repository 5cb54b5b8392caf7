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
from dipteran.integrate.simulate import Event, simulate
from dipteran.pipeline.io import known_digits
from dipteran.statics.landscape import moment, stiffness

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
                 "truth": (truth or {}).get(n, np.nan)} for n, v in self.values.items()]
        return pd.DataFrame(rows)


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
                 mu0=0.001, n_boot: int = 0, seed: int = 0, refined=REFINED) -> Fit:
    """Fit kappa, xi, mu (and the camera offset, release times) to the releases.  The static
    parameters `refined` (default REFINED: all that the release model depends on) vary too,
    held to the static fit by a Gaussian prior (their covariance prior_cov, in the order of
    `refined`), so that the static fit's uncertainty reaches kappa, xi, mu and delta_cam;
    the static parameters not refined are held at the static fit's values.  The fit reports
    DYNAMIC_NAMES and the refined static parameters (gamma with sigma)."""
    refined = tuple(refined)
    cov = np.atleast_2d(np.asarray(prior_cov, float))
    if cov.shape != (len(refined),) * 2 or set(refined) - set(REFINED):
        raise ValueError(f"fit_releases: prior_cov must be the {len(refined)} x {len(refined)} "
                         f"covariance of refined = {refined} (any of {REFINED}), "
                         f"got shape {cov.shape}")
    whiten = np.linalg.inv(np.linalg.cholesky(cov))
    centre = np.array([static[n] for n in refined])

    def run(rels, start, prior_centre):
        def resid(ps):
            v = ps.valuesdict()
            prior = whiten @ (np.array([v[n] for n in refined]) - prior_centre)
            return np.concatenate([(r.theta - release_prediction(v, r, i)) / r.noise
                                   for i, r in enumerate(rels)] + [prior])
        return lmfit.minimize(resid, start, method="leastsq", scale_covar=True,
                              epsfcn=1e-10)

    start = _dynamic_params(releases, static, refined, kappa0, xi0, mu0)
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
    names = DYNAMIC_NAMES + refined + (("gamma",) if "sigma" in refined else ())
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
            fit = run(new, res.params, rng.multivariate_normal(centre, cov))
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


def statistics(observed, predicted, uncertainty, n_params: int) -> dict:
    """RMSE, R^2 and chi^2/dof of one data set against a model."""
    o, p, u = (np.asarray(x, float) for x in (observed, predicted, uncertainty))
    r = o - p
    return {"n": int(o.size), "rmse": float(np.sqrt(np.mean(r ** 2))),
            "r2": float(1 - np.sum(r ** 2) / np.sum((o - o.mean()) ** 2)),
            "chi2_dof": float(np.sum((r / u) ** 2) / max(o.size - n_params, 1))}
