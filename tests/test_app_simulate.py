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


def test_simulate_past_the_request_budget_is_a_422_naming_periods(client, monkeypatch):
    """A schema-valid run that needs longer than the compute budget of one request answers a
    422 naming `periods`, its value and the budget, soon after the budget (never a hang); the
    full default budget is that of REQUEST_WALL_SECONDS, a job item's the longer
    JOB_WALL_SECONDS."""
    import time

    from app import schemas_simulate as budgets

    assert budgets.REQUEST_WALL_SECONDS <= 5.0 < budgets.JOB_WALL_SECONDS
    monkeypatch.setattr(budgets, "REQUEST_WALL_SECONDS", 0.2)
    # 10^5 revolutions of the finite model: about a second of work, five budgets
    body = {"model": _model(), "periods": 100_000, "points": 100}
    start = time.monotonic()
    r = client.post("/v1/simulate", json=body)
    assert time.monotonic() - start < 3.0
    assert r.status_code == 422, r.text
    (d,) = r.json()["detail"]
    assert (d["type"], d["field"], d["value"]) == ("domain_error", "periods", 100_000)
    assert "0.2 s compute budget" in d["rule"] and "POST /v1/jobs" in d["rule"]


def test_simulate_of_an_overdamped_finite_model_ends_within_the_budget(client, monkeypatch):
    """delta at its schema maximum (1e6) once kept the finite model at tau = 0 until the
    client's timeout; the budget answers it with a 422 naming periods instead."""
    import time

    from app import schemas_simulate as budgets

    monkeypatch.setattr(budgets, "REQUEST_WALL_SECONDS", 0.3)
    start = time.monotonic()
    r = client.post("/v1/simulate", json={"model": _model(delta=1e6, beta=1e-4, epsilon=2e-5)})
    assert time.monotonic() - start < 3.0
    assert r.status_code in (200, 422), r.text
    if r.status_code == 422:
        assert r.json()["detail"][0]["field"] == "periods"


def test_simulate_schema_states_the_caps(client):
    """The served schema carries the real caps of a run: maxima and the cross-field rules."""
    from solver.simulate import CAPS

    props = client.get("/openapi.json").json()["components"]["schemas"]["SimulateRequestWithModel"][
        "properties"]
    assert props["periods"]["maximum"] == props["transient_periods"]["maximum"] == \
        CAPS["revolutions"]
    assert props["points"]["maximum"] == CAPS["points"]
    assert "periods + transient_periods at most 100000" in props["periods"]["description"]
    assert "compute budget" in client.get("/openapi.json").json()["paths"]["/v1/simulate"][
        "post"]["description"]


@pytest.mark.parametrize("stiffness", ["finite", "impact"])
@pytest.mark.parametrize("key, value", [("psi", 1e308), ("psi", -1e200), ("z", 1e308),
                                        ("phi", 1e308)])
def test_simulate_absurd_initial_state_is_a_422_naming_it(client, stiffness, key, value):
    """An initial state of 1e200 rad/rev overflowed the motion and the non-finite statistics
    broke the response schema (a 500); the state is now bounded in the schema (|phi| <= 1 rad,
    |psi|, |z| <= 1000 rad/rev)."""
    initial = {"phi": 0.0, "psi": 0.0, "z": 4 * np.pi, key: value}
    r = client.post("/v1/simulate", json={"model": _model(), "stiffness": stiffness,
                                          "initial": initial, "periods": 5, "points": 10})
    assert r.status_code == 422, r.text
    hits = [d for d in r.json()["detail"] if d["field"] == f"initial.InitialState.{key}"]
    assert hits and hits[0]["value"] == value and "than or equal to" in hits[0]["rule"]


@pytest.mark.parametrize("stiffness", ["finite", "impact"])
def test_simulate_state_at_its_bounds_conforms(client, stiffness):
    """At the bounds of the state the answer is a 200 conforming to the response schema (every
    number finite) or a 422 naming `initial`."""
    beta = _model()["beta"]
    phi = beta if stiffness == "impact" else 1.0
    for psi, z in ((1000.0, 1000.0), (-1000.0, -1000.0), (1000.0, -1000.0)):
        r = client.post("/v1/simulate", json={"model": _model(), "stiffness": stiffness,
                                              "initial": {"phi": phi, "psi": psi, "z": z},
                                              "periods": 5, "points": 10})
        assert r.status_code in (200, 422), r.text
        if r.status_code == 422:
            assert r.json()["detail"][0]["field"] == "initial"
        else:
            body = r.json()
            assert None not in body["series"]["phi"] + body["series"]["psi"]
            assert body["attractor"]["rms_impact_velocity"] is not None


def test_simulate_non_finite_motion_is_a_422_naming_initial(client, monkeypatch):
    """Should a motion still leave double precision, the route answers a 422 naming `initial`
    rather than nulls where the schema promises numbers (the old 500)."""
    from app import service_simulate as route

    real = route.simulate_run

    def overflowing(*args, **kw):
        res = real(*args, **kw)
        res.series.phi[3] = np.inf
        return res

    monkeypatch.setattr(route, "simulate_run", overflowing)
    r = client.post("/v1/simulate", json={"model": _model(), "periods": 5, "points": 10})
    assert r.status_code == 422, r.text
    (d,) = r.json()["detail"]
    assert (d["type"], d["field"], d["value"]) == ("domain_error", "initial", "plc")
    assert "double precision" in d["rule"]
