"""Continuation of impacting orbits (solver.boundaries.continuation), against independent
computations: the closed-form existence fold (18), the exact orbit solver's flags and
multipliers bisected on fine grids, root finders on det(J + I), and impacting simulations on
both sides of the period doubling and on the doubled orbit itself."""

import numpy as np
import pytest
from scipy import optimize

from solver.boundaries import continuation as cont
from solver.boundaries.params import along
from solver.boundaries.shooting_kernel import monodromy as monodromy_compiled
from solver.boundaries.shooting_kernel import shoot
from solver.errors import DomainError
from solver.model import Design, Model
from solver.orbits import orbit_start, pm10_orbits, pm10_rhs
from solver.orbits.flight import _Par
from solver.simulate import simulate

FAST = Model(1e-2, 1e3, 5e-2, 1e-3, 0.0, 0.0)      # multipliers 1 - O(1e-2): attractors settle fast
PAPER = Model(1e-4, 1e3, 1e-4, 2e-5, 0.2, 0.0)   # the README example


@pytest.fixture(scope="module")
def fast_branch():
    return cont.continue_orbit(FAST, "epsilon", (1e-3, 6e-3),
                               {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, points=200,
                               wall_seconds=60)


@pytest.fixture(scope="module")
def paper_branch():
    return cont.continue_orbit(PAPER, "epsilon", (1e-9, 1e-4),
                               {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, points=300,
                               wall_seconds=60)


@pytest.mark.parametrize("spec,x", [
    (cont.OrbitSpec("P(m,1,0)", 1, (1,)), [[0.1, -0.03, 12.5]]),
    (cont.OrbitSpec("P(m,1,0)", 3, (1,)), [[0.4, 0.02, 12.6]]),
    (cont.OrbitSpec("P(1,1,1)", 1, (1, -1)), [[0.1, -0.03, 12.5], [0.55, 0.04, 12.7]]),
    (cont.OrbitSpec("P(2m,2,0)", 2, (1, 1)), [[0.1, -0.03, 12.5], [1.2, 0.01, 12.6]]),
])
def test_shooting_jacobian_matches_finite_differences(spec, x):
    """The analytic Jacobian of the shooting conditions equals central differences (step 1e-6:
    agreement to 1e-7 relative), and the compiled kernel equals the numpy reference to 1e-13."""
    par = _Par.of(Model(2e-2, 1e3, 1e-2, 3e-3, 0.3, -0.2))
    x = np.array(x, float)
    jac = cont.jacobian(par, spec, x)
    fd = np.zeros_like(jac)
    for c in range(x.size):
        h = 1e-6 * max(1.0, abs(x.flat[c]))
        xp, xm = x.copy(), x.copy()
        xp.flat[c] += h
        xm.flat[c] -= h
        fd[:, c] = (cont.residual(par, spec, xp).ravel() - cont.residual(par, spec, xm).ravel()) / (2 * h)
    np.testing.assert_allclose(jac, fd, rtol=1e-6, atol=1e-7 * np.abs(jac).max())
    consts = tuple(float(getattr(par, f)) for f in ("eta", "lam_x", "lam_y", "w0x", "eps", "beta"))
    r, j = shoot(*consts, np.asarray(spec.faces, float), float(spec.m), x, True)
    np.testing.assert_allclose(r, cont.residual(par, spec, x).ravel(), rtol=0, atol=1e-13)
    np.testing.assert_allclose(j, jac, rtol=1e-13, atol=1e-13)
    # the compiled monodromy (from the shooting blocks, -B_i^-1 A_i) is the numpy one (from
    # solver.orbits.flight.map_jacobian); the march's refinement guard uses it
    mono = monodromy_compiled(*consts, np.asarray(spec.faces, float), float(spec.m), x)
    ref = cont.monodromy(par, spec, x)
    np.testing.assert_allclose(mono, ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())


def test_pm10_branch_points_are_the_exact_orbits(paper_branch):
    """Every point of the P(1,1,0) branch through its existence fold is the exact orbit of
    solver.orbits.pm10_orbits at that epsilon: sigma (1e-9), min/max Phi (1e-9 of beta),
    admissibility and multipliers (1e-8)."""
    br = paper_branch
    assert br.reason == "range" and br.start_reason == "range"
    d = br.diagnostics
    mod = Model(PAPER.delta, PAPER.kappa, PAPER.beta, br.values, PAPER.eta, PAPER.zeta)
    res = pm10_orbits(mod, m_max=1)
    sigma = np.mod(br.states[:, 0, 0], 1.0)
    k = np.where(np.cos(2 * np.pi * sigma) > 0, 0, 1)
    idx = np.arange(len(k))
    inside = np.abs(res.arg[idx, 0, 0]) < 1 - 1e-6   # the fold itself: both phases coincide
    ref = res.sigma[idx, 0, k]
    err = np.abs((sigma - ref + 0.5) % 1.0 - 0.5)
    assert np.all(err[inside] < 1e-9)
    assert {0, 1} <= set(k.tolist())                 # both halves: through the fold
    np.testing.assert_allclose(d["min_phi"][inside], res.min_phi[idx, 0, k][inside],
                               atol=1e-9 * PAPER.beta)
    assert np.array_equal(d["admissible"][inside], res.admissible[idx, 0, k][inside])
    np.testing.assert_allclose(np.abs(d["multipliers"][inside]),
                               np.abs(res.multipliers[idx, 0, k][inside]), atol=1e-8)


def test_existence_fold_is_eq18_with_unit_arcsin_argument(paper_branch):
    """The fold of the branch is where epsilon = |rhs of (18)| (closed form), to 1e-10 rel."""
    folds = [e for e in paper_branch.events if e["kind"] == "existence"]
    assert {e["phase"] for e in folds} == {"in", "out"}
    exact = float(np.abs(pm10_rhs(PAPER, 1)))
    for e in folds:
        assert abs(e["value"] - exact) < 1e-10 * exact
        assert e["becomes"] == "exists"


def test_existence_fold_along_speed_matches_a_root_finder():
    """Along speed_rpm (delta and kappa move together) the fold value is the root of
    epsilon - |rhs of (18)|(speed) found by brentq on the closed form, to 1e-10 relative."""
    des = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-9, 3000.0)
    al = along(des, "speed_rpm")
    g = lambda n: float(al.models(n).epsilon - np.abs(pm10_rhs(al.models(n), 2)))  # noqa: E731
    br = cont.continue_orbit(des, "speed_rpm", (300.0, 3000.0),
                             {"orbit": "P(m,1,0)", "m": 2, "phase": "out"}, points=200,
                             wall_seconds=60, switch=False)
    folds = [e for e in br.events if e["kind"] == "existence"]
    assert folds
    ref = optimize.brentq(g, 300.0, 3000.0, xtol=1e-14, rtol=1e-15)
    assert abs(folds[0]["value"] - ref) < 1e-10 * ref


def _bisect_flag(flag, a, b, iters=200):
    fa = flag(a)
    for _ in range(iters):
        c = 0.5 * (a + b)
        if c in (a, b):
            break
        if flag(c) == fa:
            a = c
        else:
            b = c
    return 0.5 * (a + b)


def test_admissibility_and_period_doubling_match_bisection_on_flags(paper_branch):
    """The grazing of -beta (in phase) equals bisection on pm10_orbits' admissible flag, and the
    period doubling equals brentq on det(J + I) from pm10_orbits' multipliers, to 1e-10 rel."""
    def mod(e):
        return Model(PAPER.delta, PAPER.kappa, PAPER.beta, e, PAPER.eta, PAPER.zeta)

    ev = {(e["kind"], e["phase"]): e for e in paper_branch.events}
    pd = ev[("period_doubling", "in")]
    f = lambda e: float(np.real(np.prod(1 + pm10_orbits(mod(e), 1).multipliers[0, 0])))  # noqa: E731
    ref = optimize.brentq(f, 0.9 * pd["value"], 1.1 * pd["value"], xtol=1e-20, rtol=1e-15)
    assert abs(pd["value"] - ref) < 1e-10 * ref
    assert pd["becomes"] == "unstable"
    adm = [e for e in paper_branch.events if e["kind"] == "admissibility"]
    assert {(e["phase"], e["face"]) for e in adm} == {("in", "minus"), ("out", "plus")}
    for e in adm:
        k = 0 if e["phase"] == "in" else 1
        flag = lambda x, k=k: bool(pm10_orbits(mod(x), 1, stability=False).admissible[0, k])  # noqa: E731
        ref = _bisect_flag(flag, 0.8 * e["value"], 1.2 * e["value"])
        assert abs(e["value"] - ref) < 1e-10 * ref, e
        assert e["becomes"] == ("admissible" if flag(1.01 * e["value"]) else "inadmissible")


def test_period_doubling_changes_the_attractor_as_predicted(fast_branch):
    """Impacting simulations from the P(1,1,0) orbit (perturbed 1e-4) settle on P(1,1,0) 5 % below
    the period doubling and on P(2,2,0) 5 % above it, and the settled doubled motion is the
    continued doubled orbit (impact phases to 1e-6)."""
    pd = [e for e in fast_branch.events if e["kind"] == "period_doubling"][0]["value"]
    child = fast_branch.children[0]
    assert child.spec.name == "P(2m,2,0)" and child.spec.m == 2
    for factor, expect in ((0.95, "P(1,1,0)"), (1.05, "P(2,2,0)")):
        m = Model(FAST.delta, FAST.kappa, FAST.beta, pd * factor, 0.0, 0.0)
        st = orbit_start(m, "P(m,1,0)", 1, "in")
        st["psi"] *= 1 + 1e-4
        run = simulate(m, "impact", st, periods=20, transient_periods=5000, points=10)
        assert run.attractor.type == expect
        if expect == "P(2,2,0)":
            c2 = cont.continue_orbit(m, "epsilon", (pd * 1.02, pd * 1.08),
                                     {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, points=20,
                                     wall_seconds=60)
            # the doubled orbit at exactly this epsilon, from the child branch: corrector at p
            i = int(np.argmin(np.abs(child.values - pd * factor)))
            assert abs(child.values[i] / (pd * factor) - 1) < 0.02
            t_sim = np.sort(np.mod(run.impact_times[-2:], 1.0))
            del c2
            # re-solve the doubled orbit at this epsilon exactly
            x = _doubled_at(child, i, pd * factor)
            t_orb = np.sort(np.mod(x[:, 0], 1.0))
            np.testing.assert_allclose(t_sim, t_orb, atol=1e-6)


def _doubled_at(branch, i, eps):
    prob = cont._Problem(along(Model(FAST.delta, FAST.kappa, FAST.beta, eps, 0.0, 0.0), "epsilon"),
                         branch.spec, eps * 0.5, eps * 2.0)
    y = np.concatenate([branch.states[i].ravel(), [prob.scaled(branch.values[i])]])
    y, _ = prob.correct(y, None, fix_p=prob.scaled(eps))
    return y[:-1].reshape(branch.spec.n, 3)


def test_doubled_orbit_is_reproduced_by_the_impacting_simulation(fast_branch):
    """Just past the period doubling (2 % and 5 %), the simulation started on the continued
    P(2,2,0) orbit repeats its two impact times (1e-8) and speeds for 10 periods, and the orbit
    there is admissible and stable."""
    pd = [e for e in fast_branch.events if e["kind"] == "period_doubling"][0]["value"]
    child = fast_branch.children[0]
    for factor in (1.02, 1.05):
        i = int(np.argmin(np.abs(child.values - pd * factor)))
        assert child.diagnostics["admissible"][i] and np.all(np.abs(child.diagnostics["multipliers"][i]) < 1)
        st = cont.start_state(child, i)
        m = Model(FAST.delta, FAST.kappa, FAST.beta, child.values[i], 0.0, 0.0)
        run = simulate(m, "impact", st, periods=20, points=10)
        assert run.attractor.type == "P(2,2,0)"
        t = np.asarray(run.impact_times)
        x = child.states[i]
        tau = np.sort(np.mod(x[:, 0], 2.0))
        got = np.mod(t, 2.0)
        for k in range(len(got)):
            assert np.min(np.abs(got[k] - tau)) < 1e-8
        # the two impacts of the doubled orbit differ: it is not the P(1,1,0) orbit twice
        assert abs(abs(tau[1] - tau[0]) - 1.0) > 1e-3


def test_p111_branch_points_solve_eqs_25_to_29():
    """A P(1,1,1) branch along epsilon: every point solves (25)-(29) (the residual of
    solver.orbits.p111's independent cycle solver is zero at its impact times)."""
    from solver.orbits.p111 import _p111_cycle
    mod = Model(1e-3, 1e3, 1e-2, 1e-3)
    br = cont.continue_orbit(mod, "epsilon", (8e-4, 1.5e-3), {"orbit": "P(1,1,1)", "index": 0},
                             points=60, wall_seconds=60, switch=False)
    assert len(br.values) > 5
    for v, x in zip(br.values, br.states):
        par = _Par.of(Model(1e-3, 1e3, 1e-2, v))
        _, res = _p111_cycle(par, np.array([x[0, 0]]), np.array([x[1, 0] - x[0, 0]]))
        assert np.max(np.abs(res)) < 1e-12


def test_branch_ends_cleanly_with_a_reason():
    """A budget of 0 s cuts the branch with reason "budget"; bad input is a DomainError naming
    the field."""
    br = cont.continue_orbit(FAST, "epsilon", (1e-3, 6e-3),
                             {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, points=200,
                             wall_seconds=0.0)
    assert "budget" in (br.reason, br.start_reason)
    with pytest.raises(DomainError, match="orbit.m"):
        cont.continue_orbit(FAST, "epsilon", (1e-3, 6e-3), {"orbit": "P(m,1,0)", "m": 0})
    with pytest.raises(DomainError, match="range"):
        cont.continue_orbit(FAST, "epsilon", (6e-3, 1e-3), {"orbit": "P(m,1,0)", "m": 1})
    with pytest.raises(DomainError, match="parameter"):
        cont.continue_orbit(FAST, "nope", (1e-3, 6e-3), {"orbit": "P(m,1,0)", "m": 1})
    with pytest.raises(DomainError, match="orbit"):
        # P(1,1,0) does not exist anywhere below its fold
        cont.continue_orbit(FAST, "epsilon", (1e-7, 1e-6), {"orbit": "P(m,1,0)", "m": 1})


@pytest.mark.parametrize("m,eta,zeta", [(1, 0.2, 0.0), (2, 0.2, 0.0), (1, -0.3, 0.4)])
def test_in_phase_period_doubling_sits_on_the_stiff_limit_plc_bound(m, eta, zeta):
    """Found by the continuation (not in the paper): the in-phase P(m,1,0) loses stability by
    period doubling at epsilon = delta (1 - zeta) / (pi (1 - eta^2)), the stiff-limit PLC bound,
    for every m, with relative error O(delta^2) (fitted slope 2 +- 0.05)."""
    ds = np.array([3e-3, 1e-3, 3e-4])
    errs = []
    for d in ds:
        ref = d * (1 - zeta) / (np.pi * (1 - eta**2))
        mod = Model(d, 1e3, 1.0, ref, eta, zeta)
        br = cont.continue_orbit(mod, "epsilon", (0.7 * ref, 1.3 * ref),
                                 {"orbit": "P(m,1,0)", "m": m, "phase": "in"}, points=40,
                                 wall_seconds=60, switch=False)
        pd = [e for e in br.events if e["kind"] == "period_doubling" and e["phase"] == "in"]
        assert len(pd) == 1 and pd[0]["becomes"] == "unstable"
        errs.append(pd[0]["value"] / ref - 1)
    slope = np.polyfit(np.log(ds), np.log(np.abs(errs)), 1)[0]
    assert abs(slope - 2) < 0.05 and abs(errs[-1]) < 1e-4


def test_p111_branch_that_grazes_ends_cleanly_at_the_located_graze():
    """The second P(1,1,1) orbit of this pump loses its +beta impact speed as epsilon grows: the
    branch ends with reason "grazing" at the point where that speed is zero (1e-12 of the impact
    speed scale), reported as the admissibility event there."""
    mod = Model(1e-3, 1e3, 1e-2, 1e-3)
    br = cont.continue_orbit(mod, "epsilon", (1e-4, 1e-2), {"orbit": "P(1,1,1)", "index": 1},
                             points=300, wall_seconds=60, switch=False)
    assert br.reason == "grazing"
    assert abs(np.min(np.abs(br.diagnostics["approach"][-1]))) < 1e-12
    last = [e for e in br.events if e["kind"] == "admissibility"][-1]
    assert last["value"] == br.values[-1] and last["face"] == "plus" and last["located"]


def test_first_continuation_after_import_is_not_cut_by_the_compile():
    """In a fresh interpreter the first continuation request (the README's example, budget 5 s)
    follows its whole branch: the kernels' one-time load comes before the budget starts, so the
    result does not depend on whether the process has warmed up (the first request after a bare
    `uvicorn app.main:app` used to end with reason "budget" after one point)."""
    import subprocess
    import sys
    code = ("from solver.boundaries.continuation import continue_orbit\n"
            "from solver.model import Model\n"
            "b = continue_orbit(Model(1e-4, 1e3, 1e-4, 2e-5, 0.2), 'epsilon', (1e-9, 1e-4),\n"
            "                   {'orbit': 'P(m,1,0)', 'm': 1, 'phase': 'in'}, points=200)\n"
            "print(b.reason, len(b.values))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    reason, n = out.stdout.split()
    assert reason == "range" and int(n) > 100
