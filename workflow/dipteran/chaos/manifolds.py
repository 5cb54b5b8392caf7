"""Stable and unstable manifolds of the saddle orbit of system (10), and their separation.

The saddle equilibrium of (11) (theta = 0 for the homoclinic loops of region IV, theta = pi for
the heteroclinic connections of the saddles +-pi) becomes, under small forcing, a saddle
periodic orbit y*(T), with Floquet multipliers mu_u > 1 > mu_s > 0.  It is found by multiple
shooting (`saddle_orbit`: segments over which the saddle stretches by at most
exp(SEGMENT_STRETCH); one period stretches by mu_u ~ exp(lambda T), 2e8 at Omega0 = 0.4, too
much for single shooting), and its Floquet vectors by power iteration through the segments.
Its unstable manifold is grown forward in time from the points y*(t0) + s0 q_u(t0), t0 in
[0, T), with q_u the T-periodic Floquet vector (`SaddleOrbit.floquet_start`): one fundamental
domain of the linearised manifold in (T, theta, omega), every point at the same small distance
s0 from the orbit however large mu_u is; the stable one backward from y*(t0) + s0 q_s(t0).
Each start point reaches a section line L across the unperturbed separatrix once; as t0 sweeps
the period, its crossing time covers exactly one forcing period.  So the crossing coordinate
x_u(tau) (x_s(tau)) as a function of the crossing phase tau in [0, 2 pi/Omega0) is the
manifold W^u (W^s) of the section map at phase tau, met on L, and

    d(tau) = x_u(tau) - x_s(tau)

is the separation of the manifolds on L: to first order in (xi, M0) a positive multiple of the
Melnikov function M(tau) (Guckenheimer & Holmes 1983, Sec. 4.5).  Damping alone gives d < 0
(W^u inside W^s); the manifolds touch where max_tau d = 0 and intersect transversally above.

Sections, crossed where |omega| is large (so the forcing's wiggles cannot fake a crossing):
homoclinic (right loop, theta > 0): L = {theta = theta_3, omega > 0}, the top of the loop
(W^u: first rising crossing forward; W^s: first falling crossing backward, past the turning
point).  Heteroclinic (upper connection -pi -> pi, omega > 0): L = {theta = 0}.  x = omega.
Further sections nearer the departing saddle (SECTIONS) serve where the unstable manifold
folds back before the first one.
Under strong forcing a manifold folds in phase before L (its crossing time falls somewhere
as t0 rises): x(tau) is then multi-valued, and d is measured along that manifold against the
other one, which must still be a function of the phase.  Where both fold, or a manifold's
first crossing jumps (it folds back before L and a trajectory grazes L), `ManifoldFold` is
raised instead of a value.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from dipteran.core.params import NAMES, Params
from dipteran.integrate import kernels
from dipteran.integrate.simulate import Event, simulate, simulate_ensemble
from dipteran.statics.landscape import equilibria, stiffness

ORBITS = ("homoclinic", "heteroclinic")
#: adaptive integration of the manifold points (they leave the saddle by a factor 1/s0)
RTOL, ATOL = 1e-12, 1e-14
#: longest time a manifold point may take to reach its section
T_MAX = 400.0
#: multiple shooting of the saddle orbit: the forcing period is cut into segments over which
#: the saddle stretches by at most exp(SEGMENT_STRETCH).  Single shooting over a whole period
#: stretches by mu_u ~ exp(lambda T) (2e8 at Omega0 = 0.4 on theta = 0): Newton then leaves the
#: saddle, and the monodromy's small multiplier drowns in the round-off of its large one.
SEGMENT_STRETCH = 2.0
#: Newton tolerance max_k |y_k(t_(k+1)) - y_(k+1)| of the matched segment end points
SADDLE_TOL = 1e-10
SADDLE_ITER = 30
#: the saddle orbit is continued from M0 = M0_START (where the linearisation is accurate) in
#: steps of M0_STEP x
M0_START, M0_STEP = 2e-3, 1.25
#: manifold points are inserted where neighbours separate by more than REFINE x their share
#: (`_branch`), down to start parameters DU_MIN apart (a fold never resolves)
REFINE, DU_MIN = 1.5, 1e-7


class ManifoldFold(RuntimeError):
    """The manifolds fold before their section (strong forcing): the first crossings of
    neighbouring start points jump, or both manifolds fold in phase, so their separation on
    the section is not defined."""


#: the sections, as fractions f of the way from the departing saddle (theta = 0; -pi) to the
#: first section's theta (theta_3; 0): theta = theta_d + f (theta_1st - theta_d).  The first
#: crosses the separatrix where |omega| is largest; the others, nearer the departing saddle,
#: are met before the unstable manifold folds back under strong forcing (`chaos.tangency`
#: tries them in turn; the tangency does not depend on the section)
SECTIONS = {"homoclinic": (1.0, 0.6), "heteroclinic": (1.0, 0.7, 0.35)}


class SaddleLost(RuntimeError):
    """No saddle periodic orbit here: multiple shooting does not converge from the continued
    guess, or the orbit found is no saddle (complex or negative multipliers): the forcing is
    too strong for the saddle to survive as such."""


@dataclass(frozen=True)
class Geometry:
    """Where an orbit type lives at p: the saddle angle, the section, what is measured."""

    orbit: str
    saddle: float          # theta of the saddle equilibrium of (11)
    center: float          # theta of the section: theta_3 (homoclinic) or 0 (heteroclinic) first
    shift: float           # W^u starts at the saddle shifted by this (-2 pi: from -pi)
    section: float = 1.0   # its fraction f of SECTIONS


def geometry(p: Params, orbit: str, section: float = 1.0) -> Geometry:
    """The saddle and the section (fraction `section` of SECTIONS) of `orbit` at p;
    ValueError where that orbit does not exist."""
    if orbit not in ORBITS:
        raise ValueError(f"orbit = {orbit!r}: must be one of {ORBITS}")
    if section not in SECTIONS[orbit]:
        raise ValueError(f"section = {section!r}: must be one of {SECTIONS[orbit]} ({orbit})")
    eq = {e.label: e for e in equilibria(p.replace(xi=0.0, M0=0.0))}
    if orbit == "homoclinic":
        if "theta3" not in eq or eq["theta1"].kind != "saddle":
            raise ValueError(f"orbit = 'homoclinic': needs the saddle theta = 0 and the wells "
                             f"theta_3,4 (region IV); at alpha = {p.alpha}, beta = {p.beta}, "
                             f"gamma = {p.gamma} the equilibria are "
                             f"{[(e.label, e.kind) for e in eq.values()]}")
        return Geometry(orbit, 0.0, section * eq["theta3"].theta, 0.0, section)
    if eq["theta2"].kind != "saddle":
        raise ValueError(f"orbit = 'heteroclinic': needs the saddles theta = +-pi; at alpha = "
                         f"{p.alpha}, beta = {p.beta}, gamma = {p.gamma} theta = pi is a "
                         f"{eq['theta2'].kind}")
    return Geometry(orbit, np.pi, -np.pi + section * np.pi, -2 * np.pi, section)


@dataclass(frozen=True)
class SaddleOrbit:
    """The saddle periodic orbit by multiple shooting: y*(t_k) at the nodes t_k = k T/N
    (k < N), the segment Jacobians Phi_k = dy(t_(k+1))/dy(t_k), and the unit Floquet vectors
    v_u, v_s at the nodes with the stretch factors g_u[k] = |Phi_k v_u[k]| and g_s[k] =
    |Phi_k^-1 v_s[k+1]|: mu_u = prod g_u and 1/mu_s = prod g_s, never read off the product of
    the Phi_k, whose small multiplier drowns in its round-off."""

    p: Params
    times: np.ndarray
    nodes: np.ndarray
    jacobians: np.ndarray
    v_u: np.ndarray
    g_u: np.ndarray
    v_s: np.ndarray
    g_s: np.ndarray
    residual: float
    iterations: int

    @property
    def period(self) -> float:
        return 2 * np.pi / self.p.Omega

    @property
    def y0(self) -> np.ndarray:
        return self.nodes[0]

    @property
    def mu_u(self) -> float:
        return float(np.exp(np.sum(np.log(self.g_u))))

    @property
    def mu_s(self) -> float:
        return float(np.exp(-np.sum(np.log(self.g_s))))

    def floquet_start(self, t0s, stable: bool):
        """y*(t0) and the periodic Floquet vector q(t0) = exp(-rho t0) Phi(t0, 0) v(0) of the
        unstable (stable) multiplier, rho = ln(mu)/T, so q(T) = q(0) = v(0), at the times t0s
        (n,): arrays (n, 2), (n, 2).  The points y*(t0) + s q(t0), t0 in [0, T), are one
        fundamental domain of the linearised manifold in (T, theta, omega), all a distance ~s
        from the orbit: every manifold trajectory c exp(rho t) q(t) meets it once, at
        c exp(rho t0) = s.  One integration per segment, from its node."""
        T, n = self.period, len(self.times)
        t0s = np.mod(np.asarray(t0s, float), T)
        seg = np.minimum((t0s * n / T).astype(int), n - 1)
        v, logs = (self.v_s, -np.log(self.g_s)) if stable else (self.v_u, np.log(self.g_u))
        rho = float(np.sum(logs)) / T
        ys, qs = np.empty((len(t0s), 2)), np.empty((len(t0s), 2))
        for k in np.unique(seg):
            amp = np.exp(np.sum(logs[:k]) - rho * self.times[k])      # |q(t_k)|
            at_node = (seg == k) & (t0s <= self.times[k])
            ys[at_node], qs[at_node] = self.nodes[k], amp * v[k]
            inner = np.nonzero((seg == k) & (t0s > self.times[k]))[0]
            if len(inner) == 0:
                continue
            order = inner[np.argsort(t0s[inner])]
            tr = simulate(self.p, self.nodes[k], float(t0s[order[-1]]), t_eval=t0s[order],
                          rtol=RTOL, atol=ATOL, t0=float(self.times[k]), tangent=True)
            ys[order] = tr.y
            qs[order] = (amp * np.exp(-rho * (t0s[order] - self.times[k])))[:, None] \
                * (tr.Phi @ v[k])
        return ys, qs


@dataclass(frozen=True)
class Separation:
    """The manifolds of one saddle orbit met on the section: crossing phases tau and
    coordinates x of W^u and W^s (sorted by phase; in the order of the start where that
    manifold folds in phase), the saddle orbit, and d at the phases tau (see `separation`)."""

    saddle: SaddleOrbit
    tau_u: np.ndarray
    x_u: np.ndarray
    tau_s: np.ndarray
    x_s: np.ndarray
    tau: np.ndarray
    d: np.ndarray

    @property
    def max_d(self) -> float:
        return float(self.d.max())


def segments(p: Params, geo: Geometry) -> int:
    """The number N of shooting segments of one forcing period: the saddle's rate lambda
    (the unstable eigenvalue of (11) linearised there) stretches by at most
    exp(SEGMENT_STRETCH) over each."""
    K = float(stiffness(geo.saddle, p))
    lam = np.sqrt(-K / p.kappa)
    return max(1, int(np.ceil(lam * 2 * np.pi / p.Omega / SEGMENT_STRETCH)))


def _linear_nodes(p: Params, geo: Geometry, times):
    """The saddle orbit at the node times from the linearisation kappa theta'' + K theta =
    M0 sin(Omega T + phi) about the saddle (K < 0): theta = M0 sin(Omega T + phi)/(K - kappa
    Omega^2)."""
    K = float(stiffness(geo.saddle, p))
    amp = p.M0 / (K - p.kappa * p.Omega**2)
    ph = p.Omega * times + p.phi
    return np.column_stack([geo.saddle + amp * np.sin(ph), amp * p.Omega * np.cos(ph)])


def _matching(p, times, nodes):
    """Mismatches y_k(t_(k+1)) - y_(k+1) (cyclic: y_N = y_0) and the segment Jacobians."""
    ends = np.append(times[1:], 2 * np.pi / p.Omega)
    out = [simulate(p, y, te, t_eval=[te], rtol=RTOL, atol=ATOL, t0=float(t), tangent=True)
           for t, y, te in zip(times, nodes, ends)]
    F = np.array([o.y[-1] for o in out]) - np.roll(nodes, -1, axis=0)
    return F, np.array([o.Phi[-1] for o in out])


def _newton_matrix(J):
    """d(mismatch)/d(nodes): Phi_k on the diagonal blocks, -I on the cyclic superdiagonal."""
    n = len(J)
    A = np.zeros((2 * n, 2 * n))
    for k in range(n):
        j = (k + 1) % n
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] += J[k]
        A[2 * k:2 * k + 2, 2 * j:2 * j + 2] -= np.eye(2)
    return A


def _shoot(p: Params, nodes) -> SaddleOrbit:
    """Multiple shooting from `nodes` (at t_k = k T/N): Newton with step halving on the
    matching conditions of the segments."""
    n = len(nodes)
    times = np.arange(n) * (2 * np.pi / p.Omega / n)
    y = np.array(nodes, float)
    F, J = _matching(p, times, y)
    for it in range(1, SADDLE_ITER + 1):
        dy = np.linalg.solve(_newton_matrix(J), -F.ravel()).reshape(n, 2)
        lam = 1.0
        while True:
            try:
                F_new, J_new = _matching(p, times, y + lam * dy)
                if np.abs(F_new).max() < np.abs(F).max() or lam < 1e-3:
                    break
            except RuntimeError:                 # the kernel gave up far off the orbit
                if lam < 1e-3:
                    raise
            lam *= 0.5
        y, F, J = y + lam * dy, F_new, J_new
        if np.abs(F).max() < SADDLE_TOL:
            return _floquet(p, times, y, J, float(np.abs(F).max()), it)
    raise SaddleLost(f"saddle orbit: multiple shooting ({n} segments) did not converge at "
                       f"{p}: matching error {np.abs(F).max():.3g} after {SADDLE_ITER} "
                       f"Newton steps")


def _power(mats, order, start):
    """Power iteration of a unit vector through the segment maps mats[k], k in `order`
    (cyclic): the vectors at the visited nodes, the stretch of each map, and whether one
    cycle returned the vector to itself (+) or to its opposite (-): the multiplier's sign."""
    n = len(mats)
    v, vs, gs = start / np.linalg.norm(start), np.zeros((n, 2)), np.zeros(n)
    for _ in range(12):
        v_first = v
        for k in order:
            vs[k] = v
            w = mats[k] @ v
            gs[k] = np.linalg.norm(w)
            v = w / gs[k]
        if abs(abs(v @ v_first) - 1) < 1e-14:
            return vs, gs, float(np.sign(v @ v_first))
    raise SaddleLost("saddle orbit: the Floquet vectors do not converge (complex "
                       "multipliers, or two of nearly equal size: the orbit is not a saddle)")


def _floquet(p, times, nodes, J, residual, iterations) -> SaddleOrbit:
    """Floquet vectors at the nodes, forward through Phi_k for v_u, backward through Phi_k^-1
    for v_s, oriented theta > 0 at T = 0; the multipliers must be mu_u > 1 > mu_s > 0."""
    n = len(J)
    vu, gu, sign_u = _power(J, range(n), np.array([1.0, 0.0]))
    # backward, Phi_k^-1 maps node k+1 to node k: vb[k] is the vector at node k+1 (mod n)
    vb, gb, sign_s = _power(np.linalg.inv(J), range(n - 1, -1, -1), np.array([1.0, 0.0]))
    vs = np.roll(vb, 1, axis=0)
    vu *= np.sign(vu[0, 0])
    vs *= np.sign(vs[0, 0])
    log_mu_u, log_mu_s = np.sum(np.log(gu)), -np.sum(np.log(gb))
    if sign_u < 0 or sign_s < 0 or not log_mu_u > 0 > log_mu_s:
        raise SaddleLost(f"saddle orbit: multipliers {sign_u * np.exp(log_mu_u):.4g}, "
                           f"{sign_s * np.exp(log_mu_s):.4g}: need mu_u > 1 > mu_s > 0")
    return SaddleOrbit(p, times, nodes, J, vu, gu, vs, gb, residual, iterations)


def saddle_orbit(p: Params, geo: Geometry, guess: SaddleOrbit | None = None) -> SaddleOrbit:
    """The saddle orbit at p by multiple shooting (`segments` of the period).  Without a guess
    it is continued in M0 from M0_START (linear guess) in steps of M0_STEP, each start the
    last orbit's offsets from the saddle scaled with M0; a guess (an orbit at another M0, same
    Omega) is scaled the same way."""
    base = np.array([geo.saddle, 0.0])
    n = segments(p, geo)
    if guess is not None:
        if len(guess.nodes) != n or guess.p.Omega != p.Omega:
            raise ValueError(f"guess: a SaddleOrbit at Omega = {p.Omega} with {n} nodes, got "
                             f"Omega = {guess.p.Omega}, {len(guess.nodes)} nodes")
        return _shoot(p, base + (guess.nodes - base) * (p.M0 / guess.p.M0))
    m = min(p.M0, M0_START)
    times = np.arange(n) * (2 * np.pi / p.Omega / n)
    orb = _shoot(p.replace(M0=m), _linear_nodes(p.replace(M0=m), geo, times))
    while m < p.M0:
        m_next = min(p.M0, m * M0_STEP)
        orb = _shoot(p.replace(M0=m_next), base + (orb.nodes - base) * (m_next / m))
        m = m_next
    return orb


def _cross(q: Params, ys, t0s, geo: Geometry, forward: bool):
    """Crossing times and omega on the section L of the orbits from (t0s[i], ys[i]), all in one
    ensemble: the start time enters as the forcing phase phi + Omega t0 (system (10) depends
    on T only through the forcing)."""
    rows = np.tile(np.array(q.values(), float), (len(t0s), 1))
    rows[:, NAMES.index("phi")] += q.Omega * np.asarray(t0s)
    # theta rises through the section forward in time (on W^u) and so falls in the order of
    # a backward integration (on W^s)
    direction = 1 if forward else -1
    ens = simulate_ensemble(rows, ys, direction * T_MAX, method="dop853", rtol=RTOL,
                            atol=ATOL, max_events=1,
                            events=[Event("theta", geo.center, direction=direction,
                                          terminal=1)])
    hit = ens.events[0]
    missed = (hit.count == 0) | (ens.status != kernels.OK)
    if np.any(missed):
        why = {kernels.STATUS[c] for c in ens.status[missed]}
        raise RuntimeError(f"{geo.orbit} manifold at M0 = {q.M0:.4g}, Omega0 = {q.Omega:g}: "
                           f"{int(np.sum(missed))} manifold points did not reach the section "
                           f"within T_MAX = {T_MAX} (integration: {', '.join(sorted(why))})")
    return np.asarray(t0s) + hit.t[:, 0], hit.y[:, 0, 1]


@dataclass(frozen=True)
class Branch:
    """One manifold met on the section: start parameters u = t0/T in [0, 1), crossing times tc
    (rising by T over the domain) and coordinates x; graph: tc strictly rising, so x is a
    function of the crossing phase (else the manifold folds in phase before the section)."""

    u: np.ndarray
    tc: np.ndarray
    x: np.ndarray
    graph: bool

    def spline(self, T):
        """x as a periodic cubic spline of the crossing phase (a graph only)."""
        tau, first = np.unique(np.mod(self.tc, T), return_index=True)   # sorted, each once
        return CubicSpline(np.append(tau, tau[0] + T), np.append(self.x[first], self.x[first][0]),
                           bc_type="periodic")

    def curve(self, T, fine):
        """(crossing phase, x) at `fine` equal steps of u, from periodic cubic splines in u of
        x and of tc - u T: the manifold's trace on the section even where it folds in phase."""
        uu = np.append(self.u, 1.0)
        lag = CubicSpline(uu, np.append(self.tc - self.u * T, self.tc[0]), bc_type="periodic")
        x = CubicSpline(uu, np.append(self.x, self.x[0]), bc_type="periodic")
        uf = np.arange(fine) / fine
        return np.mod(lag(uf) + uf * T, T), x(uf)


def _branch(orb: SaddleOrbit, geo, stable, s0, points) -> Branch:
    """The manifold points y*(t0) + s0 q(t0) of one fundamental domain
    (`SaddleOrbit.floquet_start`), t0 = u T, met on the section, W^u forward and W^s (stable)
    backward in time: `points` equal steps in u, refined by midpoints wherever neighbours
    separate, in crossing phase by more than REFINE T/points or on the section by more than
    REFINE pi ptp(x)/points (the largest step of a sinusoid is pi ptp/points), until none do
    or neighbours are DU_MIN apart.  ManifoldFold where neighbours still separate: the first
    crossing jumps, the manifold folds back before the section (a trajectory grazes it)."""
    q, T = orb.p, orb.period
    u = list(np.arange(points + 1) / points)        # u = 1 is u = 0 one period later
    hits = {}
    # W^s of the heteroclinic orbit arrives at +pi from the left (theta < pi); W^u leaves -pi
    sign = -1.0 if geo.orbit == "heteroclinic" and stable else 1.0
    shift = np.array([0.0 if stable else geo.shift, 0.0])

    def at(us):
        new = np.array([ui for ui in us if ui not in hits])
        if len(new):
            y, v = orb.floquet_start(new * T, stable)
            tc, x = _cross(q, y + shift + sign * s0 * v, new * T, geo, not stable)
            hits.update(zip(new, zip(tc, x)))
        return np.array([hits[ui] for ui in us]).T

    while True:
        tc, x = at(u)
        gaps, steps = np.diff(tc), np.abs(np.diff(x))     # crossing times rise by T in all
        wide = (np.abs(gaps) > REFINE * T / points) \
            | (steps > REFINE * np.pi * np.ptp(x) / points)
        split = np.nonzero(wide & (np.diff(u) > DU_MIN))[0]
        if len(split) == 0:
            break
        u = sorted(set(u) | {0.5 * (u[i] + u[i + 1]) for i in split})
    name = f"{geo.orbit} {'W^s' if stable else 'W^u'} at M0 = {q.M0:.4g}, Omega0 = {q.Omega:g}"
    if np.any(wide):
        i = int(np.argmax(np.where(wide, np.abs(gaps) / T + steps / np.ptp(x), 0.0)))
        raise ManifoldFold(f"{name}: between the neighbouring starts t0/T = {u[i]:.7g}, "
                           f"{u[i + 1]:.7g} the first crossing of the section jumps by "
                           f"{abs(gaps[i]) / T:.3g} T in phase and by {steps[i]:.3g} in omega: "
                           f"the manifold folds back before the section (the forcing is too "
                           f"strong for a separation on it)")
    return Branch(np.array(u[:-1]), tc[:-1], x[:-1], bool(np.all(gaps > 0)))


def separation(p: Params, orbit: str = "homoclinic", s0: float = 1e-7, points: int = 64,
               fine: int = 4096, guess: SaddleOrbit | None = None,
               section: float = 1.0) -> Separation:
    """The manifolds of the saddle orbit at p (its M0, Omega, xi) on the section of `orbit`,
    and their separation d on `fine` points: d(tau) = x_u - x_s on equal phases (periodic
    cubic splines through each) where both are functions of the phase; where one manifold
    folds in phase, d = x - (the other's x at the same phase) along it, at `fine` equal steps
    of its start parameter (`Branch.curve`): it crosses the other iff d > 0 somewhere.
    ManifoldFold where both fold.  guess: the saddle orbit at another M0 (default: continued
    from the linearisation); section: which of SECTIONS[orbit]."""
    geo = geometry(p, orbit, section)
    if p.M0 <= 0:
        raise ValueError(f"p.M0 = {p.M0}: must be > 0 (the saddle orbit needs forcing)")
    orb = saddle_orbit(p, geo, guess)
    T = orb.period
    bu, bs = _branch(orb, geo, False, s0, points), _branch(orb, geo, True, s0, points)
    if bu.graph and bs.graph:
        tau = np.linspace(0.0, T, fine, endpoint=False)
        d = bu.spline(T)(tau) - bs.spline(T)(tau)
    elif bs.graph:
        tau, x = bu.curve(T, fine)
        d = x - bs.spline(T)(tau)
    elif bu.graph:
        tau, x = bs.curve(T, fine)
        d = bu.spline(T)(tau) - x
    else:
        raise ManifoldFold(f"{orbit} manifolds at M0 = {p.M0:.4g}, Omega0 = {p.Omega:g}: both "
                           f"fold in phase before the section (their crossing times fall "
                           f"somewhere along the start): no separation on it")

    def listed(b):                               # sorted by phase where a graph
        order = np.argsort(np.mod(b.tc, T)) if b.graph else np.arange(len(b.u))
        return np.mod(b.tc, T)[order], b.x[order]

    return Separation(orb, *listed(bu), *listed(bs), tau, d)
