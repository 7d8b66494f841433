"""P(1,1,1) events along epsilon from the graph (G) of solver/boundaries/p111_graph.py.

Every check here is against an independent computation: the certified P(1,1,1) search
(solver.orbits.p111_orbits, complete at each epsilon), scipy root finding on the fold system of
the residuals (25), (26), and brentq on the orbit solver's multipliers.
"""

import numpy as np
import pytest
from scipy import optimize

from solver.boundaries import conditions as C
from solver.boundaries import p111_graph as G
from solver.boundaries.events import one_parameter_events
from solver.boundaries.p111_events import _Graph, p111_eps_events
from solver.boundaries.params import along
from solver.errors import DomainError
from solver.model import Model
from solver.orbits import p111_orbits, p111_orbits_batch

EXAMPLE = Model(1e-4, 1e3, 1e-4, 2e-5, 0.2)   # the README example
PUMPS = [EXAMPLE, Model(2e-4, 1e3, 1.5e-4, 2e-5, 0.0, 0.1), Model(5e-5, 1e3, 8e-5, 2e-5, -0.3)]


def _at(m, eps):
    return Model(m.delta, m.kappa, m.beta, eps, m.eta, m.zeta)


def _p111(events):
    return [e for e in events if e.orbit == "P(1,1,1)"]


def test_graph_points_are_the_orbits_of_the_certified_search():
    """(G): the roots u of E(u) = epsilon, with sigma_A = theta(u) - u/2, are exactly the orbits
    of the certified search (same count, sigma_A and u_A to 1e-9), and solve (25), (26) to the
    residuals' rounding (1e-8 of beta + eps)."""
    for m in PUMPS:
        gr = _Graph(along(m, "epsilon"), 1e-6, 1e-4, 1.0)
        u = G.u_grid()
        g = gr.at(u)
        e = g["eps"]
        ok = np.isfinite(e) & (np.sign(g["det"]) == np.sign(np.r_[g["det"][1:], g["det"][-1]]))
        for eps in (3e-6, 2.5e-5, 7.7e-5):
            k = np.nonzero(ok[:-1] & (np.sign(e[:-1] - eps) * np.sign(e[1:] - eps) < 0))[0]
            uc, _, _ = G.bisect_u(lambda x, i: gr.at(x)["eps"] - eps, u[k], u[k + 1],
                                  e[k] - eps, e[k + 1] - eps)
            sc = gr.at(uc)["sigma_a"]
            orbits = p111_orbits(_at(m, eps))
            assert len(orbits) == len(uc)
            for o in orbits:
                ua = (o["sigma_b"] - o["sigma_a"]) % 1.0
                j = int(np.argmin(np.abs(uc - ua)))
                assert abs(uc[j] - ua) < 1e-9
                assert abs((sc[j] - o["sigma_a"] + 0.5) % 1.0 - 0.5) < 1e-9
            # the residuals' rounding: in the thin layer near u = 1/2 (where P, Q are singular)
            # one ulp of u moves them by ~1e-13, so 1e-8 of beta + eps there
            r = C.p111_residuals(_at(m, eps), sc, uc)
            r_ref = C.p111_residuals(_at(m, eps), np.array([o["sigma_a"] for o in orbits]),
                                     np.array([(o["sigma_b"] - o["sigma_a"]) % 1.0 for o in orbits]))
            assert np.max(np.abs(r)) < max(1e-8 * (m.beta + eps), 4 * np.max(np.abs(r_ref)))


def test_example_near_pitchfork_is_a_fold_pair_located_on_its_own_system():
    """The README's 'pitchfork' of the symmetric P(1,1,1) at epsilon ~ 6.82e-05 is not one: the
    mirror symmetry (sigma_A, u_A) -> (1 - sigma_A, 1 - u_A) is broken by the damping, so it
    unfolds into an existence fold (one stable and one unstable orbit born together) beside a
    branch that passes through without any change. Checked: the value equals bisection on the
    certified search's orbit count (2 below, 4 above) to 1e-10 relative, and the point solves
    (R_1, R_2, det dR/d(sigma_A, u_A)) = 0; the orbits near sigma_A = 1/2 are all stable below
    and exactly one is unstable above (the new pair's saddle), so the branch through the old
    symmetric orbit keeps its stability, and no `fold` (multiplier +1 without an existence fold)
    is listed."""
    ev = _p111(one_parameter_events(EXAMPLE, "epsilon", 6e-5, 7.5e-5, 1))
    assert [e.kind for e in ev] == ["existence", "existence"]
    a, b = ev
    assert a.value == b.value and a.becomes == b.becomes == "exists"
    assert {a.index, b.index} == {1, 2}
    assert sorted([a.stable, b.stable]) == [False, True] and a.admissible and b.admissible
    v = a.value
    # independent location: bisection on the certified search's orbit count (2 below, 4 above)
    lo_, hi_ = v * (1 - 1e-6), v * (1 + 1e-6)
    assert len(p111_orbits(_at(EXAMPLE, lo_))) == 2 and len(p111_orbits(_at(EXAMPLE, hi_))) == 4
    while hi_ - lo_ > 1e-12 * v:
        mid = 0.5 * (lo_ + hi_)
        try:
            n_mid = len(p111_orbits(_at(EXAMPLE, mid)))
        except DomainError:   # the search refuses a near-double root: mid is at the fold
            lo_ = hi_ = mid
            break
        if n_mid >= 4:
            hi_ = mid
        else:
            lo_ = mid
    assert abs(0.5 * (lo_ + hi_) / v - 1) < 1e-10
    # and the fold solves its own system: residuals and det dR/d(sigma_A, u_A) vanish there
    mod = _at(EXAMPLE, v)
    assert np.max(np.abs(C.p111_residuals(mod, a.sigma_a, a.u_a))) < 1e-10 * (mod.beta + v)
    assert abs(C.p111_fold(mod, a.sigma_a, a.u_a)) < 1e-4 * abs(
        C.p111_fold(_at(EXAMPLE, v * (1 + 1e-4)), a.sigma_a, a.u_a))
    below, above = (p111_orbits(_at(EXAMPLE, v * (1 + s * 1e-8))) for s in (-1, 1))
    assert (len(below), len(above)) == (2, 4)
    # the branch through sigma_A ~ 1/2 keeps its stability: every orbit near 1/2 stable below;
    # above, the new pair adds exactly one unstable orbit
    for eps in (v * (1 - 1e-3), v * (1 + 1e-3)):
        near_half = [o for o in p111_orbits(_at(EXAMPLE, eps)) if abs(o["sigma_a"] - 0.5) < 0.1]
        n_unstable = sum(not o["stable"] for o in near_half)
        assert n_unstable == (0 if eps < v else 1)


def test_mirror_branches_both_period_double_and_mirror_each_other():
    """Both asymmetric stable orbits (sigma_A ~ 0.47 and ~ 0.53 at 7.5e-05) lose stability by
    period doubling, each listed with its own value, located to 1e-9 relative against brentq on
    the most negative multiplier + 1 of the certified search's orbit; the two are near mirror
    images (sigma_A, u_A) -> (1 - sigma_A, 1 - u_A) (to 1e-3) at values 6e-5 apart (relative):
    the symmetry is broken at O(delta)."""
    ev = [e for e in _p111(one_parameter_events(EXAMPLE, "epsilon", 7.5e-5, 9e-5, 1))
          if e.kind == "period_doubling"]
    assert len(ev) == 2 and all(e.becomes == "unstable" for e in ev)
    p, q = ev
    assert abs(p.sigma_a + q.sigma_a - 1) < 1e-3 and abs(p.u_a + q.u_a - 1) < 1e-3
    assert 1e-5 < abs(q.value / p.value - 1) < 1e-4

    delta = EXAMPLE.delta
    p = np.exp(delta - delta / 1.2 - delta / 0.8)    # exp(delta - lam_X - lam_Y), eta = 0.2
    for e in ev:
        # (1 + l1)(1 + l2) = 1 + s + p from the certified search's own orbit and multipliers (their
        # sum is the trace, exact to rounding even where single eigenvalues are not)
        def f(eps, e=e):
            os = p111_orbits(_at(EXAMPLE, eps))
            o = min(os, key=lambda o: abs((o["sigma_a"] - e.sigma_a + 0.5) % 1 - 0.5))
            return 1.0 + float(np.sum(o["multipliers"]).real) - np.exp(-delta) + p
        ref = optimize.brentq(f, e.value * (1 - 1e-5), e.value * (1 + 1e-5), xtol=1e-20, rtol=1e-14)
        assert abs(e.value / ref - 1) < 1e-10


def test_p111_multiplier_identities():
    """On every orbit of random pumps (eta, zeta in (-0.5, 0.5)): one multiplier is exp(-delta)
    and their product is exp(-(lam_X + lam_Y)) (1e-12): the identities behind the trace form of
    the period-doubling and fold conditions (solver.boundaries.p111_events.multiplier_traces),
    which then equal the eigenvalue products' signs away from double roots."""
    from solver.boundaries.p111_events import orbit_conditions
    from solver.orbits.flight import _Par

    rng = np.random.default_rng(11)
    n = 0
    for _ in range(12):
        m = Model(10 ** rng.uniform(-4.5, -3.5), 1e3, 10 ** rng.uniform(-4.3, -3.7),
                  10 ** rng.uniform(-5, -4), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5))
        par = _Par.of(m)
        for o in p111_orbits(m):
            lam = o["multipliers"]
            assert np.min(np.abs(lam - np.exp(-m.delta))) < 1e-12
            assert abs(np.prod(lam).real - np.exp(-(par.lam_x + par.lam_y))) < 1e-12 * max(1, np.abs(lam).max())
            tr = orbit_conditions(m, np.array([o["sigma_a"]]), np.array([(o["sigma_b"] - o["sigma_a"]) % 1]))
            assert tr["stable"][0] == bool(np.all(np.abs(lam) < 1))
            prod_pd, prod_f = np.prod(1 + lam).real, np.prod(1 - lam).real
            for a, b in ((tr["period_doubling"][0], prod_pd), (tr["fold"][0], prod_f)):
                if abs(b) > 1e-6 * np.prod(1 + np.abs(lam)):
                    assert np.sign(a) == np.sign(b)
            n += 1
    assert n > 20


def _signature(orbits):
    """Sorted (admissible, every multiplier inside the unit circle) flags of the orbits."""
    return tuple(sorted((o["admissible"], bool(np.all(np.abs(o["multipliers"]) < 1))) for o in orbits))


@pytest.mark.parametrize("pump", PUMPS)
def test_brute_force_grid_changes_are_all_explained_by_listed_events(pump):
    """On a 400-point epsilon grid of the certified search, every change of the orbit count or of
    the sorted (admissible, stable) flags between neighbours has a listed P(1,1,1) event between
    them, and every listed existence event sits in a cell where the count changes by 2 (or
    where another event also sits). The graph's own completeness check agrees: its root count at
    lo, middle and hi equals the certified search's."""
    lo, hi = 1e-6, 1e-4
    ev, check = p111_eps_events(along(pump, "epsilon"), lo, hi, 1.0)
    assert all(n_search == n_graph for _, n_search, n_graph in check)
    eps = np.linspace(lo, hi, 400)
    res = p111_orbits_batch(Model(np.full(eps.size, pump.delta), pump.kappa, pump.beta, eps,
                                  pump.eta, pump.zeta))
    vals = np.array([e.value for e in ev])
    for i in range(eps.size - 1):
        inside = (vals > eps[i]) & (vals <= eps[i + 1])
        if _signature(res[i]) != _signature(res[i + 1]):
            assert inside.any(), (eps[i], eps[i + 1], _signature(res[i]), _signature(res[i + 1]))
    for e in ev:
        if e.kind != "existence":
            continue
        i = int(np.searchsorted(eps, e.value) - 1)
        others = [x for x in ev if eps[i] < x.value <= eps[i + 1] and x.value != e.value]
        if not others:
            assert abs(len(res[i + 1]) - len(res[i])) == 2


def test_stability_changes_confirmed_by_impacting_simulation():
    """At delta = 1e-3 (so that a stable orbit contracts within a few thousand revolutions):
    2 % below the listed period doubling of the orbit continued from sigma_A ~ 0.46, the kicked
    impacting simulation settles back on that P(1,1,1) (impact phases to 1e-5), 2 % above it it
    leaves it; 2 % above the listed fold pair, the pair's stable orbit is an attractor."""
    from solver.orbits import orbit_start
    from solver.simulate import simulate

    base = Model(1e-3, 1e3, 1e-3, 2e-4, 0.2)
    ev = _p111(one_parameter_events(base, "epsilon", 6e-4, 9e-4, 1))
    pd = [e for e in ev if e.kind == "period_doubling" and e.sigma_a < 0.5]
    folds = [e for e in ev if e.kind == "existence"]
    assert len(pd) == 1 and pd[0].becomes == "unstable" and len(folds) == 2
    cases = [(pd[0].value * 0.98, pd[0].sigma_a, True), (pd[0].value * 1.02, pd[0].sigma_a, False)]
    born = [e for e in folds if e.stable][0]
    cases.append((born.value * 1.02, None, True))
    for eps, sa, stable in cases:
        mm = _at(base, eps)
        os = p111_orbits(mm)
        if sa is None:   # the stable member of the pair born at the fold
            i = [k for k, o in enumerate(os) if o["stable"] and abs(o["sigma_a"] - born.sigma_a) < 0.02][0]
        else:
            i = min(range(len(os)), key=lambda k: abs(os[k]["sigma_a"] - sa))
        assert os[i]["stable"] == stable
        st = orbit_start(mm, "P(1,1,1)", index=i)
        run = simulate(mm, "impact", {"phi": st["phi"], "psi": st["psi"] + 1e-7, "z": st["z"]},
                       periods=32, transient_periods=6000, points=10)
        if stable:
            assert run.attractor.type == "P(1,1,1)"
            ph = np.sort(np.mod(np.asarray(run.impact_times)[:2], 1.0))
            ref = np.sort([os[i]["sigma_a"], os[i]["sigma_b"]])
            np.testing.assert_allclose(ph, ref, atol=1e-5)
        else:
            assert run.attractor.type != "P(1,1,1)"


def test_events_along_backlash_from_the_graph_at_each_value_match_brute_force():
    """Along beta (the graph at each value, solver/boundaries/p111_sweep.py): the example at
    epsilon = 7e-05 has the mirror pair's period doublings (both listed, near mirror images), the
    fold where the pair born at the imperfect pitchfork dies (two `existence` events, `gone`), and
    on a 300-point beta grid of the certified search every change of the sorted (admissible,
    stable) flags has a listed event in its cell; each period doubling equals brentq on the trace
    form of the certified search's multipliers to 1e-10."""
    m = _at(EXAMPLE, 7e-5)
    lo, hi = 8e-5, 1.1e-4
    ev = _p111(one_parameter_events(m, "beta", lo, hi, 1))
    kinds = sorted(e.kind for e in ev)
    assert kinds == ["existence", "existence", "period_doubling", "period_doubling"]
    pd = [e for e in ev if e.kind == "period_doubling"]
    assert abs(pd[0].sigma_a + pd[1].sigma_a - 1) < 1e-2
    assert all(e.becomes == "gone" for e in ev if e.kind == "existence")
    bs = np.linspace(lo, hi, 300)
    res = p111_orbits_batch(Model(np.full(bs.size, m.delta), m.kappa, bs, m.epsilon, m.eta, m.zeta))
    vals = np.array([e.value for e in ev])
    for i in range(bs.size - 1):
        if _signature(res[i]) != _signature(res[i + 1]):
            assert ((vals > bs[i]) & (vals <= bs[i + 1])).any(), (bs[i], bs[i + 1])
    delta = m.delta
    p = np.exp(delta - delta / 1.2 - delta / 0.8)
    for e in pd:
        def f(b, e=e):
            os = p111_orbits(Model(m.delta, m.kappa, b, m.epsilon, m.eta, m.zeta))
            o = min(os, key=lambda o: abs((o["sigma_a"] - e.sigma_a + 0.5) % 1 - 0.5))
            return 1.0 + float(np.sum(o["multipliers"]).real) - np.exp(-delta) + p
        ref = optimize.brentq(f, e.value * (1 - 2e-5), e.value * (1 + 2e-5), xtol=1e-22, rtol=1e-14)
        assert abs(e.value / ref - 1) < 1e-10


def test_eccentricity_events_are_the_epsilon_events_times_the_pitch_radius():
    """Along the design's eccentricity only epsilon = e / r moves: the P(1,1,1) events are those
    along epsilon of its model, value times r (1e-14), same kinds, indices and states."""
    from solver.model import Design

    d = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
    m, r = d.to_model(), d.pitch_radius
    hi = 20 * float(m.delta)
    a = _p111(one_parameter_events(d, "eccentricity", 0.0, hi * r, 1))
    b = _p111(one_parameter_events(m, "epsilon", 0.0, hi, 1))
    assert len(a) == len(b) > 4
    for x, y in zip(a, b):
        assert (x.kind, x.index, x.face, x.becomes, x.stable) == (y.kind, y.index, y.face, y.becomes, y.stable)
        assert abs(x.value / (y.value * r) - 1) < 1e-14


def test_graph_rows_have_the_same_poles():
    """The rows (F_1, G_2) of (G) are a non-singular combination of (F_1, F_2) unless c_1 = 0,
    which would show as a pole of E (a sign change of det M) that (F_1, F_2) do not have: on 30
    random pumps (delta, beta in [1e-5, 1e-2], eta, zeta in (-0.9, 0.9)) both row pairs change
    sign at the same cells wherever E reaches below 1, and give the same E (1e-8) outside the
    layer |u - 1/2| < 1e-6. Inside it they differ by up to ~1e-5 for small delta (a known limit:
    the kernel forms cos(pi u) from pi u, whose rounding is relative 1e-16 / |u - 1/2|)."""
    from solver.orbits.flight import _Par

    rng = np.random.default_rng(1)
    u = G.u_grid()
    for _ in range(30):
        m = Model(10 ** rng.uniform(-5, -2), 1e3, 10 ** rng.uniform(-5, -2), 1e-5,
                  rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9))
        k = G.constants(_Par.of(m))
        g0, g1 = G.graph(k, u, 0), G.graph(k, u, 1)
        low = np.fmin(g0["eps"][1:], g0["eps"][:-1]) < 1.0
        for g in (g0, g1):
            g["ch"] = (np.sign(g["det"][1:]) != np.sign(g["det"][:-1])) & low
        assert np.array_equal(g0["ch"], g1["ch"])
        ok = (g0["eps"] < 1e-2) & (np.abs(u - 0.5) > 1e-6)
        assert np.all(np.abs(g0["eps"][ok] / g1["eps"][ok] - 1) < 1e-8)
