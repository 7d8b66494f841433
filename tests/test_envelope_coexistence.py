"""The rattle side of the envelope (solver/envelope/coexistence.py): speed intervals where a stable
admissible P(m,1,0) coexists with the silent state, with the drag law, against a dense speed grid
of the exact orbit flags; interior ends are events located on their defining conditions."""

import numpy as np
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.schemas_envelope import EXAMPLE_ENVELOPE
from solver.boundaries.events import lines_events
from solver.envelope import level_crossings
from solver.envelope.coexistence import SpeedWithDrag, coexistence
from solver.envelope.core import models_along_speed
from solver.model import Design
from solver.orbits.pm10 import pm10_orbits
from solver.plc import epsilon_crit


def pump(e):
    return Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, e, 3000.0)


def grid_flags(d, lo, hi, p, m_max, n=6001):
    s = np.geomspace(lo, hi, n)
    m = models_along_speed(d, s, p)
    pm = pm10_orbits(m, m_max)
    return s, (epsilon_crit(m) > m.epsilon) & np.any(pm.admissible & pm.stable, axis=(1, 2))


def test_speed_with_drag_moves_the_pump_along_speed_with_the_drag_law():
    """The hook lines_events reads (design_fields) gives the same models as models_along_speed."""
    d = pump(1e-6)
    line = SpeedWithDrag("speed_rpm", d, d.to_model(), 1.5)
    v = np.array([500.0, 3000.0, 12000.0])
    ref = models_along_speed(d, v, 1.5)
    got = Design(**line.design_fields(v)).to_model()
    for f in ("delta", "kappa", "epsilon", "eta", "zeta"):
        np.testing.assert_allclose(np.broadcast_to(getattr(got, f), (3,)),
                                   np.broadcast_to(getattr(ref, f), (3,)), rtol=1e-15)


@pytest.mark.parametrize("e,p,rng,m_max", [
    (1e-6, 0.0, (500.0, 4700.0), 3),
    (3e-7, 0.0, (300.0, 6000.0), 3),
    (1e-7, -1.0, (200.0, 8000.0), 3),
    (1e-6, 2.0, (1000.0, 20000.0), 3),
    (1e-6, 1.0, (1000.0, 30000.0), 2),
])
def test_coexistence_intervals_match_a_dense_grid_of_exact_flags(e, p, rng, m_max):
    """Every grid speed more than one grid step from an end is coexisting iff it lies in an
    interval, and every flag change of the grid lies within one grid step of an interval end."""
    d = pump(e)
    res = coexistence(d, rng, p, m_max)
    s, flags = grid_flags(d, *rng, p, m_max)
    step = s[1] / s[0] - 1
    ends = np.array([x for iv in res.intervals for x in iv["speed_rpm"]])
    inside = np.zeros(s.size, bool)
    for iv in res.intervals:
        a, b = iv["speed_rpm"]
        inside |= (s >= a) & (s <= b)
        assert iv["orbits"]
    far = np.ones(s.size, bool) if ends.size == 0 else \
        np.min(np.abs(s[:, None] / ends[None, :] - 1), axis=1) > 2 * step
    assert np.array_equal(inside[far], flags[far])
    for k in np.flatnonzero(np.diff(flags.astype(int))):
        assert ends.size and np.min(np.abs(ends / s[k] - 1)) < 2 * step


def test_coexistence_ends_are_the_roots_of_the_defining_conditions():
    """The interval ends of the example pump (p = 1) are the margin = 1 crossings of the exact
    envelope (rel. 1e-12): the silent state is lost there while P(1,1,0) stays stable; and
    every interior end is one of the events along speed."""
    d = pump(1e-6)
    res = coexistence(d, (1000.0, 30000.0), 1.0, 2)
    _, cross, _ = level_crossings(d, 1000.0, 30000.0, 1e-6, 1.0)
    ends = [x for iv in res.intervals for x in iv["speed_rpm"] if x not in (1000.0, 30000.0)]
    np.testing.assert_allclose(ends, cross, rtol=1e-12)
    values = [ev.value for ev in res.events]
    for x in ends:
        assert min(abs(v / x - 1) for v in values) < 1e-15


def test_events_along_speed_use_the_drag_law():
    """With p = 2 the events are those of the pump whose drag grows with speed: the PLC event
    equals the exact envelope's crossing and differs from the constant-drag one."""
    d = pump(1e-6)
    line = SpeedWithDrag("speed_rpm", d, d.to_model(), 2.0)
    ev = lines_events([(line, 1000.0, 20000.0)], m_max=1)[0]
    plc = [x.value for x in ev if x.kind == "plc"]
    _, cross, _ = level_crossings(d, 1000.0, 20000.0, 1e-6, 2.0)
    np.testing.assert_allclose(plc, cross, rtol=1e-12)
    _, cross0, _ = level_crossings(d, 1000.0, 20000.0, 1e-6, 0.0)
    assert cross0.size != cross.size or not np.allclose(cross0, cross, rtol=1e-3)


def test_envelope_request_with_coexistence():
    c = TestClient(create_app())
    body = {**EXAMPLE_ENVELOPE, "points": 0, "coexistence": {"m_max": 2}}
    r = c.post("/v1/envelope", json=body)
    assert r.status_code == 200
    co = r.json()["coexistence"]
    assert co[0]["speed_rpm"][0] == 1000.0 and "P(1,1,0) in" in co[0]["orbits"]
    r = c.post("/v1/envelope", json={**EXAMPLE_ENVELOPE, "coexistence": {"m_max": 9}})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "coexistence.m_max"
    assert c.post("/v1/envelope", json=EXAMPLE_ENVELOPE).json()["coexistence"] is None
