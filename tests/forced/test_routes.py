"""The four routes of the forced response against each other (ext_forced_response's cases):
sweep jumps at continuation folds within one step, the escape identified by the multipliers
and the sweep's states, H-HB on the shooting orbits, 1-HB of the Duffing fit to the order
that theory predicts."""
import numpy as np
import pytest

import dipteran as D
from dipteran.pipeline import config
from dipteran.forced import duffing
from dipteran.forced import shooting as forced
from dipteran.forced import sweep
from dipteran.figures import ext_forced_response



@pytest.fixture(scope="module")
def results(rebuild):
    """The configured cases as the session's rebuild computed them (the gathered chunked
    sweep results/forced/ext_forced_response.json, read back as ForcedResponse records)."""
    cfg = config.load(rebuild / "config" / "config.yaml", rebuild / "config" / "schema.yaml")
    block = cfg["figures"]["ext_forced_response"]
    block = {**block, "inputs": {k: rebuild / v for k, v in block["inputs"].items()}}
    return block, dict(zip((c["name"] for c in block["cases"]),
                           ext_forced_response.load(block)))


@pytest.mark.slow
def test_every_sweep_jump_is_explained(results):
    block, res = results
    for name, r in res.items():
        assert r.jumps, name
        assert all(j.kind != "unexplained" for j in r.jumps), [j.detail for j in r.jumps]
        # each sweep has exactly its jumps classified
        assert len(r.jumps) == sum(len(sw.jumps) for sw in r.sweeps)


@pytest.mark.slow
def test_fold_jumps_lie_within_one_step_of_a_continuation_fold(results):
    block, res = results
    step = block["sweep"]["step"]
    n_fold = 0
    for r in res.values():
        folds = [f.value for b in r.branches for f in b.folds]
        for j in r.jumps:
            if j.kind != "fold":
                continue
            n_fold += 1
            assert min(abs(f - j.jump.Omega_before) for f in folds) <= step * (1 + 1e-9)
            lo, hi = sorted((j.jump.Omega_before, j.jump.Omega_after))
            assert lo - step <= j.at <= hi + step
            # up sweeps jump at the fold where the lower branch ends, down sweeps at the upper
            b = next(b for b in r.branches if any(f.value == j.at for f in b.folds))
            fold = next(f for f in b.folds if f.value == j.at)
            before = j.jump.fundamental_before
            assert abs(before - fold.fundamental) < abs(j.jump.fundamental_after - fold.fundamental)
    assert n_fold >= 5


@pytest.mark.slow
def test_the_escape_follows_a_period_doubling_and_ends_in_the_other_well(results):
    _, res = results
    r = res["prototype_escape"]
    esc = [j for j in r.jumps if j.kind == "escape after period doubling"]
    assert len(esc) == 1
    j = esc[0]
    down = r.sweeps[1]
    i = j.jump.index
    # before: the sweep is on the 2T orbit born at the period doubling (multiplier -1)
    assert down.period_multiple[i - 1] == 2
    pd = next(d for b in r.branches if b.period_multiple == 1 for d in b.period_doublings
              if d.value == j.at)
    assert np.min(np.abs(pd.multipliers + 1)) < 1e-7
    assert j.jump.Omega_before < pd.value
    # after: the other well (mirror center), i.e. across the saddle theta = 0
    assert r.saddle == 0.0
    assert down.mean[i] < 0 < down.mean[i - 1]
    assert down.mean[i] == pytest.approx(-r.fit.center, abs=0.1)
    # and the 2T orbit the sweep followed has itself period-doubled within the jump step
    pd2 = [d.value for b in r.branches if b.period_multiple == 2 for d in b.period_doublings]
    assert any(j.jump.Omega_after < v < j.jump.Omega_before for v in pd2)


@pytest.mark.slow
def test_settled_sweep_states_are_the_stable_shooting_orbits(results):
    """Every settled 1T sweep state is a periodic orbit (Newton from it moves < 1e-6) and
    stable; its fundamental matches the orbit's."""
    _, res = results
    r = res["prototype"]
    for sw in r.sweeps:
        for k in range(0, len(sw.Omega), 10):
            if sw.period_multiple[k] != 1:
                continue
            q = r.p.replace(Omega=float(sw.Omega[k]))
            orb = D.periodic_orbit(q, sw.y0[k])
            assert np.max(np.abs(orb.y0 - sw.y0[k])) < 1e-6
            assert orb.stable
            assert orb.fundamental == pytest.approx(sw.fundamental[k], abs=1e-6)


@pytest.mark.slow
def test_hb_branches_lie_on_the_shooting_orbits(results):
    _, res = results
    for r in res.values():
        for h in r.hb:
            for k in range(0, len(h.Omega), 12):
                q = r.p.replace(Omega=float(h.Omega[k]))
                x0 = np.array([h.z[k, 0] + h.z[k, 1::2].sum(),
                               q.Omega * (np.arange(1, h.H + 1) * h.z[k, 2::2]).sum()])
                P = forced.strobe(q, x0, 1, tangent=False)[0]
                assert np.max(np.abs(P - x0)) < 1e-5       # HB truncation at tol 1e-6 M0
                orb = D.periodic_orbit(q, x0)
                assert orb.fundamental == pytest.approx(h.fundamental[k], abs=1e-6)
                assert orb.stable == h.stable[k] or min(abs(abs(m) - 1) for m in orb.multipliers) < 1e-3


def _one_harmonic(fit, s_, M0):
    return duffing.amplitudes(s_, fit.xi, fit.epsilon, fit.kappa, fit.B(M0))[0]


@pytest.mark.parametrize("s_", [0.6, 0.8, 1.2])
def test_one_harmonic_balance_error_is_the_predicted_second_order_term(s_):
    """Weakly forced, weakly damped (xi = 1e-4), off resonance, prototype well (asymmetric):
    the 1-HB of the Duffing fit misses only the frequency dependence of the quadratic term's
    contribution, eps(Omega) = mu3/mu1 - 4/3 (mu2^2/mu1^2 + mu2^2/(2 mu1 (mu1 - 4 kappa Omega^2)))
    (second-order balance with mean and second harmonic, typed here as the oracle): relative
    error 3/4 |eps(Omega) - eps| A^2/|1 - kappa s^2|, which it matches to 2 %."""
    p = D.Params(1.0, 1.5, 0.0, 1.0, xi=1e-4)
    fit = duffing.well_fit(p, "theta3")
    mu1, mu2, mu3, kap = fit.mu1, fit.mu2, fit.mu3, fit.kappa
    W = s_ * fit.Omega_n
    eps_W = mu3 / mu1 - 4 / 3 * (mu2**2 / mu1**2 + mu2**2 / (2 * mu1 * (mu1 - 4 * kap * W**2)))
    for M0 in (0.002, 0.001):
        q = p.replace(M0=M0, Omega=W)
        A = D.periodic_orbit(q, [fit.center, 0.0]).fundamental
        err = abs(_one_harmonic(fit, s_, M0) - A) / A
        predicted = 0.75 * abs(eps_W - fit.epsilon) * A**2 / abs(1 - kap * s_**2)
        assert err == pytest.approx(predicted, rel=0.02)


def test_one_harmonic_balance_error_is_fourth_order_in_a_symmetric_well():
    """Single well (mu2 = 0, exact cubic term): the 1-HB error falls as A^4, the linear
    prediction's as A^2."""
    p = D.Params(2.5, 1.0, 0.0, 1.0, xi=0.05)
    fit = duffing.well_fit(p, "theta1")
    assert fit.mu2 == 0
    s_ = 0.8
    errs, lin = [], []
    for M0 in (0.004, 0.002):
        q = p.replace(M0=M0, Omega=s_ * fit.Omega_n)
        A = D.periodic_orbit(q, [0.0, 0.0]).fundamental
        errs.append(abs(_one_harmonic(fit, s_, M0) - A) / A)
        lin.append(abs(duffing.amplitudes(s_, fit.xi, 0.0, 1.0, fit.B(M0))[0] - A) / A)
    assert np.log2(errs[0] / errs[1]) == pytest.approx(4.0, abs=0.2)
    assert np.log2(lin[0] / lin[1]) == pytest.approx(2.0, abs=0.1)


def test_sweep_refuses_bad_input():
    p = D.Params(1.0, 1.5, 0.0, 1.0, xi=0.02, M0=0.01)
    with pytest.raises(ValueError, match="monotonic"):
        sweep.frequency_sweep(p, [0.8, 0.9, 0.85], [0.7, 0.0])
    with pytest.raises(ValueError, match="max_periods"):
        sweep.frequency_sweep(p, [0.8, 0.9], [0.7, 0.0], max_periods=5)
    with pytest.raises(ValueError, match="y0"):
        sweep.frequency_sweep(p, [0.8, 0.9], [0.7])
    with pytest.raises(ValueError, match="tol"):
        sweep.frequency_sweep(p, [0.8, 0.9], [0.7, 0.0], tol=0.1)


def test_settle_detects_a_2T_response_and_not_a_decaying_transient():
    """At Omega0 = 0.705 (M0 = 0.02) the stable response is 2T-periodic (after the period
    doubling); at 0.66 on the small orbit the transient alternates in sign and must not be
    taken for a 2T orbit."""
    p = D.Params(1.0, 1.5, 0.0, 1.0, xi=0.02, M0=0.02)
    br = D.continue_orbits(p.replace(Omega=1.2), "Omega", (0.7, 1.2), [0.72, 0.0], direction=-1)
    d = br.period_doublings[0]
    q = p.replace(Omega=d.value - 2e-3)
    y, n, m, _ = sweep.settle(q, d.y0 + [1e-3, 0.0], 1e-8, 3000)
    assert m == 2
    q = p.replace(Omega=0.66)
    y, n, m, _ = sweep.settle(q, [0.8, 0.0], 1e-8, 3000)
    assert m == 1
    orb = D.periodic_orbit(q, y)
    assert np.max(np.abs(orb.y0 - y)) < 1e-7


@pytest.mark.slow
def test_a_coarse_sweep_may_jump_one_step_before_the_fold():
    """Step 0.01: the down sweep leaves the upper branch at 0.88 -> 0.87 although the orbit
    exists down to the fold at 0.8683 (the state from 0.88 is outside its basin at 0.87);
    the jump is still within one step of the fold and classified as a fold."""
    from dipteran.forced.routes import forced_response
    p = D.Params(1.0, 1.5, 0.0, 1.0, xi=0.02, M0=0.015)
    r = forced_response(p, "theta3", (0.6, 1.2), step=0.01)
    down = [j for j in r.jumps if j.direction == "down"]
    assert len(down) == 1 and down[0].kind == "fold"
    j = down[0]
    assert j.jump.Omega_after > j.at > j.jump.Omega_after - 0.01
    upper = D.periodic_orbit(p.replace(Omega=j.jump.Omega_after), r.sweeps[1].y0[j.jump.index - 1])
    assert upper.stable and upper.fundamental > 0.4    # the upper orbit exists and is stable
