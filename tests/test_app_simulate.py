"""POST /v1/simulate, in process: the route returns what solver.simulate.simulate computes."""

from __future__ import annotations

import numpy as np
import pytest

from solver.model import Model
from solver.simulate import simulate


def _model(**kw):
    base = {"delta": 1e-2, "kappa": 1e3, "beta": 1e-2, "epsilon": 1e-3}
    base.update(kw)
    return base


def test_simulate_plc_start_is_silent(client):
    """Below epsilon_crit the `plc` start stays in contact: attractor PLC (section 2)."""
    r = client.post("/v1/simulate", json={"model": _model(), "periods": 20, "points": 50})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["attractor"]["type"] == "PLC"
    assert body["attractor"]["energy_dissipated_per_revolution"] is None
    assert len(body["series"]["tau"]) == 50
    assert body["reduction"] == "1dof" and body["model"]["beta"] == 1e-2  # eta = zeta = 0


def test_simulate_impact_run_matches_solver(client):
    """A rattling start of the impacting model: the route echoes the solver's impacts, series
    and attractor to 1e-12 (it only reshapes floats)."""
    req = {"model": _model(), "stiffness": "impact", "periods": 10, "points": 20,
           "initial": {"phi": 0.0, "psi": 0.05, "z": 4 * np.pi}}
    r = client.post("/v1/simulate", json=req)
    assert r.status_code == 200, r.text
    body = r.json()
    ref = simulate(Model(**_model()), "impact", req["initial"], periods=10, points=20)
    assert body["attractor"]["type"] == ref.attractor.type
    assert len(body["impact_times"]) == ref.impact_times.size > 5
    np.testing.assert_allclose(body["impact_times"], ref.impact_times, rtol=1e-12)
    np.testing.assert_allclose(body["series"]["phi"], ref.series.phi, rtol=1e-12, atol=1e-18)
    assert body["attractor"]["max_impact_velocity"] == pytest.approx(
        ref.attractor.max_impact_velocity, rel=1e-12)


@pytest.mark.parametrize("change, field", [
    ({"periods": 0}, "periods"),
    ({"points": 10**7}, "points"),
    ({"restitution": 0.0}, "restitution"),
    ({"stiffness": "rigid"}, "stiffness"),
    ({"initial": "silent"}, "initial"),
])
def test_simulate_bad_input_is_422(client, change, field):
    r = client.post("/v1/simulate", json={"model": _model(), **change})
    assert r.status_code == 422
    assert field in r.text


def test_simulate_domain_error_is_422(client):
    """|phi| > beta in the impacting model is a valid request outside the domain: 422."""
    r = client.post("/v1/simulate", json={"model": _model(), "stiffness": "impact",
                                          "initial": {"phi": 1.0, "psi": 0.0}})
    assert r.status_code == 422
    assert "initial.phi" in r.text
