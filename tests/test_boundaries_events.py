"""solver.boundaries.events: every event along a parameter, against independent computations.

- fine-grid bisection on the exact orbit solver's flags and multipliers
  (tests/support/event_reference.py), along epsilon on random pumps and along design keys;
- the closed-form existence fold of (18) and its leading order (20, corrected), the leading-order
  admissibility bounds (22), (23) as delta -> 0, with the error shrinking at the predicted order;
- impacting simulations on both sides of a period doubling.
"""

from __future__ import annotations

import numpy as np
import pytest

from solver.boundaries import conditions as C
from solver.boundaries.events import lines_events, one_parameter_events
from solver.errors import DomainError
from solver.model import Design, Model
from solver.orbits import orbit_start, pm10_orbits, pm10_rhs
from solver.simulate import simulate
from tests.support.event_reference import reference_events

DESIGN = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)


def _match(ref, events, rtol):
    mine = [(e.orbit, e.m, e.phase, e.kind, e.face, e.value) for e in events]

    def found(a, lst):
        return [b for b in lst if b[:5] == a[:5] and abs(b[5] - a[5]) <= rtol * abs(a[5])]

    missed = [r for r in ref if not found(r, mine)]
    extra = [e for e in mine if not found(e, ref)]
    return missed, extra


@pytest.mark.parametrize("seed", range(6))
def test_events_along_epsilon_match_flag_bisection_on_random_pumps(seed):
    """Random pumps (delta, beta 10^-4.5..10^-1.5, kappa 10^2..10^5, eta, zeta in (-0.5, 0.5)),
    m_max = 4, epsilon over [0, hi] and [lo, hi]: every event of the fine-grid flag bisection
    (2 x 8000 nodes) is found with its kind, orbit, phase and face within 1e-9 relative, and
    nothing else is listed."""
    rng = np.random.default_rng(100 + seed)
    for k in range(2):
        m = Model(10 ** rng.uniform(-4.5, -1.5), 10 ** rng.uniform(2, 5), 10 ** rng.uniform(-4.5, -1.5),
                  1e-5, rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5))
        hi = 10 ** rng.uniform(-4, -1.5)
        lo = 0.0 if k == 0 else hi * 10 ** rng.uniform(-3, -0.5)
        ev = one_parameter_events(m, "epsilon", lo, hi, 4, p111=False)
        ref = reference_events(m, "epsilon", lo, hi, 4, n=8000)
        missed, extra = _match(ref, ev, 1e-9)
        assert not missed and not extra, (m, lo, hi, missed, extra)
        assert [e.value for e in ev] == sorted(e.value for e in ev)


@pytest.mark.parametrize("parameter", ["speed_rpm", "backlash", "inertia_y", "damping_y",
                                       "eccentricity", "delta", "eta"])
def test_events_along_other_parameters_match_flag_bisection(parameter):
    """Design keys move delta, kappa, beta, eta, zeta together: the events still match the fine-grid
    flag bisection (1e-9 relative) over a factor of 10 each way (eta: (-0.9, 0.9))."""
    pump = DESIGN if parameter not in ("delta", "eta") else Model(3e-4, 1e3, 2e-4, 5e-5, 0.1, 0.05)
    v = getattr(pump, parameter)
    lo, hi = (-0.9, 0.9) if parameter == "eta" else (v / 10, v * 10)
    ev = one_parameter_events(pump, parameter, lo, hi, 4, p111=False)
    ref = reference_events(pump, parameter, lo, hi, 4, n=6000)
    missed, extra = _match(ref, ev, 1e-9)
    assert ref and not missed and not extra, (missed, extra)


def test_existence_fold_is_the_closed_form_of_eq18():
    """Along epsilon the existence fold is explicit, epsilon = |rhs_m| of (18) (to rounding), and
    found by root finding along delta it satisfies |rhs_m(delta)| = epsilon to 1e-12 relative."""
    m = Model(2e-4, 1e3, 1e-4, 2e-5, 0.3, 0.1)
    ev = one_parameter_events(m, "epsilon", 0.0, 1e-3, 4, p111=False)
    for mm in range(1, 5):
        got = [e.value for e in ev if e.kind == "existence" and e.m == mm]
        assert len(got) == 2 and got[0] == got[1]
        assert got[0] == pytest.approx(abs(float(pm10_rhs(m, mm))), rel=1e-15)
    ev = one_parameter_events(m, "delta", 1e-5, 1e-1, 4, p111=False)
    for mm in range(1, 5):
        (d,) = {e.value for e in ev if e.kind == "existence" and e.m == mm}
        rhs = abs(float(pm10_rhs(Model(d, 1e3, 1e-4, 2e-5, 0.3, 0.1), mm)))
        assert rhs == pytest.approx(2e-5, rel=1e-12)
        above = [e for e in ev if e.kind == "existence" and e.m == mm]
        assert all(e.becomes == "gone" for e in above)   # more damping: the orbits die


def test_existence_fold_along_delta_approaches_eq20_corrected_at_order_delta_squared():
    """(18)-(19): the fold delta* solves epsilon = delta^2 m^2 (1 + eta^2) / (6 (1 - eta^2)^2)
    + O(delta^4) (the corrected (20)). Relative error of the leading order: O(delta*^2), so
    it falls 100-fold when epsilon (~ delta*^2) falls 100-fold."""
    eta = 0.3
    errs = []
    for eps in (1e-4, 1e-6, 1e-8):
        ev = one_parameter_events(Model(1e-4, 1e3, 1e-2, eps, eta), "delta", 1e-7, 1.0, 1, p111=False)
        (d,) = {e.value for e in ev if e.kind == "existence"}
        lead = np.sqrt(6 * eps * (1 - eta**2) ** 2 / (1 + eta**2))
        errs.append(abs(d - lead) / lead)
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    np.testing.assert_allclose(ratios, 100.0, rtol=0.05)


@pytest.mark.parametrize("m, phase, sign", [(1, "in", 1.0), (2, "out", 0.0), (3, "in", 1.0)])
def test_minus_face_event_along_beta_approaches_eq22_eq23(m, phase, sign):
    """(22), (23) where their expansion point is the flight's minimum (odd m in phase, even m out
    of phase; README): the admissibility event along beta is beta* = sign eps + pi m^2 delta /
    (4 (1 - eta^2)) + O(delta^2), with eps = 0.2 delta. The error falls at least 4-fold when delta
    halves (observed: 8-fold, the O(delta^2) term of (22), (23) vanishes here)."""
    eta = 0.2
    errs = []
    for d in (4e-5, 2e-5, 1e-5):
        eps = 0.2 * d
        lead = sign * eps + np.pi * m**2 * d / (4 * (1 - eta**2))
        ev = one_parameter_events(Model(d, 1e3, lead, eps, eta), "beta", lead / 3, lead * 3, m,
                                  p111=False)
        got = [e for e in ev if e.kind == "admissibility" and e.face == "minus" and e.m == m
               and e.phase == phase]
        assert len(got) == 1 and got[0].becomes == "admissible"
        errs.append(abs(got[0].value - lead))
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    assert np.all(ratios > 3.8), ratios


def test_period_doubling_confirmed_by_impacting_simulation():
    """Both sides of the in-phase P(1,1,0) period doubling along epsilon (2 % away), simulated
    with the impacting model from the orbit plus a 1e-7 kick: below it the motion returns to the
    orbit (P(1,1,0), its impact velocity to 1e-6 after 8000 revolutions); above it the motion leaves
    it and the times between impacts alternate about one revolution (0.89, 1.11, ...: a period-2
    pattern), as a multiplier through -1 predicts."""
    base = Model(1e-3, 1e3, 2e-3, 1e-3, 0.1)
    ev = one_parameter_events(base, "epsilon", 1e-5, 1e-2, 1, p111=False)
    (pd,) = [e for e in ev if e.kind == "period_doubling" and e.phase == "in"]
    assert pd.becomes == "unstable" and pd.admissible
    for f, stable in ((0.98, True), (1.02, False)):
        mm = Model(1e-3, 1e3, 2e-3, pd.value * f, 0.1)
        ref = pm10_orbits(mm, m_max=1)
        assert bool(ref.stable[0, 0]) == stable and bool(ref.admissible[0, 0])
        st = orbit_start(mm, "P(m,1,0)", 1, "in")
        run = simulate(mm, "impact", {"phi": st["phi"], "psi": st["psi"] + 1e-7, "z": st["z"]},
                       periods=64, transient_periods=8000, points=10)
        v = np.asarray(run.impact_velocities)
        if stable:
            assert run.attractor.type == "P(1,1,0)"
            np.testing.assert_allclose(v, ref.impact_velocity[0, 0], rtol=1e-6)
        else:
            assert run.attractor.type != "P(1,1,0)"
            gaps = np.diff(np.asarray(run.impact_times)) - 1.0
            assert np.min(np.abs(gaps)) > 0.05
            assert np.all(np.sign(gaps[1:]) != np.sign(gaps[:-1]))


def test_states_above_events_agree_with_the_orbit_solver():
    """becomes / admissible / stable of every event is the orbit solver's state just above it."""
    m = Model(1e-4, 1e3, 1e-4, 2e-5, 0.2)
    ev = one_parameter_events(m, "epsilon", 0.0, 1e-3, 4, p111=False)
    vals = sorted({e.value for e in ev}) + [1e-3]
    for e in ev:
        nxt = vals[vals.index(e.value) + 1]
        mid = 0.5 * (e.value + nxt)
        r = pm10_orbits(Model(1e-4, 1e3, 1e-4, mid, 0.2), m_max=4)
        if e.orbit == "PLC":
            assert e.becomes == ("silent" if C.plc(Model(1e-4, 1e3, 1e-4, mid, 0.2)) > 0 else "rattle")
            continue
        k = 0 if e.phase == "in" else 1
        assert e.admissible == bool(r.admissible[e.m - 1, k])
        if e.kind in ("period_doubling", "fold", "torus"):
            assert e.becomes == ("stable" if np.all(np.abs(r.multipliers[e.m - 1, k]) < 1) else "unstable")


def test_lines_events_equals_one_line_at_a_time():
    """The batched pass over many lines gives each line's own events."""
    specs = [(DESIGN, "speed_rpm", 1000.0, 6000.0), (DESIGN.to_model(), "epsilon", 0.0, 1e-3),
             (DESIGN, "backlash", 5e-6, 5e-5)]
    together = lines_events(specs, m_max=3)
    for spec, got in zip(specs, together):
        alone = one_parameter_events(*spec, m_max=3, p111=False)
        assert [(e.kind, e.m, e.phase, e.face) for e in got] == [(e.kind, e.m, e.phase, e.face) for e in alone]
        np.testing.assert_allclose([e.value for e in got], [e.value for e in alone], rtol=1e-12)


def test_bad_input_is_a_domain_error():
    m = Model(1e-4, 1e3, 1e-4, 2e-5)
    for args, match in ((("colour", 0, 1), "must be one of"), (("epsilon", 1e-4, 1e-5), "increasing"),
                        (("epsilon", 1e-5, 1e-5), "increasing"), (("epsilon", 0.0, 2.0), r"\[0, 1\]"),
                        (("speed_rpm", 1.0, 2.0), "needs the pump as a design"),
                        (("eta", -1.0, 0.5), r"\(-1, 1\)")):
        with pytest.raises(DomainError, match=match):
            one_parameter_events(m, *args)
    with pytest.raises(DomainError, match="m_max"):
        one_parameter_events(m, "epsilon", 0.0, 1e-4, m_max=21)


def test_p111_fold_with_a_singular_corrector_is_not_a_crash():
    """Found by schemathesis: zeta = 1.1e-16 (one ulp off the 2-dof model) made the P(1,1,1) fold
    corrector meet a singular chord system (numpy LinAlgError: a 500 on /v1/boundaries). The fold
    is then not located on that chord; the other events are unchanged against zeta = 0."""
    from solver.boundaries.events import one_parameter_events
    from solver.model import Model

    nudged = one_parameter_events(Model(1e-4, 1e3, 1e-4, 2e-5, 0.2, 1.1102230246251565e-16),
                                  "epsilon", 0.0, 1e-3, m_max=4)
    exact = one_parameter_events(Model(1e-4, 1e3, 1e-4, 2e-5, 0.2, 0.0), "epsilon", 0.0, 1e-3,
                                 m_max=4)
    key = lambda e: (e.orbit, e.m, e.phase, e.kind, getattr(e, "face", None))  # noqa: E731
    pm = [e for e in nudged if e.orbit != "P(1,1,1)"]
    pe = [e for e in exact if e.orbit != "P(1,1,1)"]
    assert [key(e) for e in pm] == [key(e) for e in pe]
    for a, b in zip(pm, pe):
        assert abs(a.value - b.value) <= 1e-9 * max(abs(b.value), 1e-12)
