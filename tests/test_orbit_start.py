"""Starting a simulation on a rattle orbit of solver.orbits (issue 5: named initial states)."""

import numpy as np
import pytest

from solver import orbits
from solver.errors import DomainError
from solver.model import Model
from solver.simulate import simulate


@pytest.mark.parametrize("model,m,phase", [
    (Model(1e-2, 1e3, 2e-2, 1e-3), 1, "in"),
    (Model(1e-2, 1e3, 5e-2, 2e-3, -0.2, 0.3), 2, "in"),
    (Model(1e-2, 1e3, 2e-2, 1e-4, 0.2, 0.0), 1, "out"),
])
def test_simulation_started_on_pm10_orbit_reproduces_it(model, m, phase):
    """The impacting-model simulation started with initial={"orbit": "P(m,1,0)", ...} hits +beta
    every m revolutions at phase sigma (to 1e-8) with speed v (rel. 1e-8) for 10 periods and
    classifies P(m,1,0)."""
    res = orbits.pm10_orbits(model, m_max=m)
    k = 0 if phase == "in" else 1
    sigma, v = res.sigma[m - 1, k], res.impact_velocity[m - 1, k]
    run = simulate(model, "impact", {"orbit": "P(m,1,0)", "m": m, "phase": phase},
                   periods=10 * m, transient_periods=0, points=10)
    t = np.asarray(run.impact_times)
    assert len(t) >= 10
    # the start is carried to an integer time, so the orbit may be shifted by whole revolutions
    phase_err = np.abs((t - sigma + 0.5) % 1.0 - 0.5)
    assert phase_err.max() < 1e-8
    np.testing.assert_allclose(np.diff(t), m, atol=1e-8)
    np.testing.assert_allclose(run.impact_velocities, v, rtol=1e-8)
    assert set(np.asarray(run.impact_faces).tolist()) == {1}
    assert run.attractor.type == f"P({m},1,0)"


def test_simulation_started_on_stable_p111_orbit():
    """A stable P(1,1,1) orbit, started by index, is kept: P(1,1,1) with its impact speeds."""
    mod = Model(1e-3, 1e3, 1e-2, 1e-3)
    found = orbits.p111_orbits(mod)
    idx = next(i for i, o in enumerate(found) if o["stable"])
    run = simulate(mod, "impact", {"orbit": "P(1,1,1)", "index": idx}, periods=10,
                   transient_periods=0, points=10)
    assert run.attractor.type == "P(1,1,1)"
    speeds = sorted({round(float(x), 7) for x in run.impact_velocities})
    assert speeds == pytest.approx(sorted([found[idx]["impact_velocity"],
                                           found[idx]["impact_velocity_b"]]), rel=1e-6)


@pytest.mark.parametrize("initial,field", [
    ({"orbit": "P(m,1,0)", "m": 1, "phase": "sideways"}, "initial.phase"),
    ({"orbit": "P(9,9,9)"}, "initial.orbit"),
    ({"orbit": "P(1,1,1)", "index": 99}, "initial.index"),
    ({"orbit": "P(m,1,0)", "m": 0}, "initial.m"),
])
def test_bad_orbit_starts_are_domain_errors(initial, field):
    with pytest.raises(DomainError) as exc:
        simulate(Model(1e-3, 1e3, 1e-2, 1e-3), "impact", initial, periods=5, points=10)
    assert exc.value.quantity == field


def test_nonexistent_orbit_is_a_domain_error():
    with pytest.raises(DomainError):
        simulate(Model(1e-3, 1e3, 1e-2, 0.0), "impact", {"orbit": "P(m,1,0)", "m": 1}, periods=5,
                 points=10)


def test_simulate_route_starts_on_an_orbit():
    """POST /v1/simulate with initial {"orbit": ...}: the attractor is the orbit itself, and an
    orbit that does not exist is a 422 naming `initial`."""
    from fastapi.testclient import TestClient

    from app.main import app

    client = TestClient(app)
    body = {"model": {"delta": 1e-2, "kappa": 1e3, "beta": 2e-2, "epsilon": 1e-3},
            "stiffness": "impact", "initial": {"orbit": "P(m,1,0)", "m": 1, "phase": "in"},
            "periods": 10, "points": 5}
    r = client.post("/v1/simulate", json=body)
    assert r.status_code == 200
    att = r.json()["attractor"]
    v = orbits.pm10_orbits(Model(1e-2, 1e3, 2e-2, 1e-3), m_max=1).impact_velocity[0, 0]
    assert att["type"] == "P(1,1,0)" and att["max_impact_velocity"] == pytest.approx(v, rel=1e-8)
    body["model"]["epsilon"] = 0.0
    r = client.post("/v1/simulate", json=body)
    assert r.status_code == 422
    assert r.json()["detail"][0]["field"] == "initial"
