"""POST /v1/boundaries, the report's margins and the boundaries job analysis."""

from __future__ import annotations

import time

import numpy as np
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings
from solver.boundaries.events import one_parameter_events
from solver.boundaries.margins import pump_margins
from solver.model import Design, Model
from solver.plc import analyse_plc

MODEL = {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5, "eta": 0.2}


def test_boundaries_equal_the_solver_events(client, design):
    """The endpoint lists exactly the solver's events (api.md keys), sorted, in the parameter's unit."""
    body = {"design": design, "parameter": "speed_rpm", "range": [1000, 6000], "m_max": 3,
            "p111": False}
    r = client.post("/v1/boundaries", json=body)
    assert r.status_code == 200, r.json()
    out = r.json()
    assert out["parameter"] == "speed_rpm" and out["range"] == [1000, 6000] and out["unit"] == "1/min"
    assert out["value"] == design["speed_rpm"]
    ref = one_parameter_events(Design(**design), "speed_rpm", 1000, 6000, 3, p111=False)
    assert [e["value"] for e in out["events"]] == [e.value for e in ref]
    for got, want in zip(out["events"], ref):
        for k in ("orbit", "m", "phase", "index", "kind", "value", "becomes", "face"):
            assert got[k] == getattr(want, k)
    assert {"plc", "admissibility", "period_doubling"} <= {e["kind"] for e in out["events"]}


def test_plc_event_along_eccentricity_is_eccentricity_crit(client, design):
    out = client.post("/v1/boundaries", json={"design": design, "parameter": "eccentricity",
                                              "range": [0, 1e-5], "m_max": 1, "p111": False}).json()
    (plc,) = [e for e in out["events"] if e["kind"] == "plc"]
    plc_body = client.post("/v1/plc", json={"design": design}).json()
    assert plc["value"] == pytest.approx(plc_body["eccentricity_crit"], rel=1e-14)
    assert plc["becomes"] == "rattle" and plc["orbit"] == "PLC" and plc["m"] is None


def test_p111_events_are_listed_with_their_index(client):
    """With p111 the P(1,1,1) existence fold appears twice (the two orbits born together), with
    indices i and i + 1, at a point that solves its defining system: the residuals (25), (26)
    vanish there (1e-10 of beta + eps) and so does the determinant of their Jacobian in
    (sigma_A, u_A) (1e-4 of its size 1e-4 relative away in epsilon, where it is O(sqrt) large)."""
    from solver.boundaries import conditions as C

    out = client.post("/v1/boundaries", json={"model": MODEL, "parameter": "epsilon",
                                              "range": [5e-5, 9e-5], "m_max": 1}).json()
    folds = [e for e in out["events"] if e["orbit"] == "P(1,1,1)" and e["kind"] == "existence"]
    assert len(folds) == 2 and folds[0]["value"] == folds[1]["value"]
    assert {e["index"] for e in folds} == {folds[0]["index"], folds[0]["index"] + 1}
    v, sa, ua = folds[0]["value"], folds[0]["sigma_a"], folds[0]["u_a"]
    mod = Model(**{**MODEL, "epsilon": v})
    assert np.max(np.abs(C.p111_residuals(mod, sa, ua))) < 1e-10 * (mod.beta + mod.epsilon)
    off = Model(**{**MODEL, "epsilon": v * (1 + 1e-4)})
    assert abs(C.p111_fold(mod, sa, ua)) < 1e-4 * abs(C.p111_fold(off, sa, ua))


@pytest.mark.parametrize("body, field, rule", [
    ({"parameter": "colour", "range": [0, 1]}, "parameter", "Input should be"),
    ({"parameter": "epsilon", "range": [1e-4, 1e-5]}, "range", "increasing"),
    ({"parameter": "epsilon", "range": [1e-5, 1e-5]}, "range", "increasing"),
    ({"parameter": "epsilon", "range": [0, 2]}, "range", "[0, 1]"),
    ({"parameter": "eta", "range": [-1, 0.5]}, "range", "(-1, 1)"),
    ({"parameter": "epsilon", "range": [1e-5]}, "range", "at least 2"),
    ({"parameter": "epsilon", "range": [0, 1e-4], "m_max": 0}, "m_max", "greater than or equal"),
    ({"parameter": "epsilon", "range": [0, 1e-4], "m_max": 21}, "m_max", "less than or equal"),
    ({"parameter": "speed_rpm", "range": [1, 2]}, "parameter", "needs the pump as a design"),
    ({"parameter": "epsilon"}, "range", "Field required"),
])
def test_bad_boundaries_input_is_422_naming_field_value_and_rule(client, body, field, rule):
    r = client.post("/v1/boundaries", json={"model": MODEL, **body})
    assert r.status_code == 422
    d = r.json()["detail"][0]
    assert d["field"] == field and rule in d["rule"]
    if field in body:
        assert d["value"] == body[field]


def test_boundaries_m_max_capped_by_settings():
    with TestClient(create_app(Settings(max_m_max=3))) as c:
        r = c.post("/v1/boundaries", json={"model": MODEL, "parameter": "epsilon",
                                           "range": [0, 1e-4], "m_max": 4, "p111": False})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "m_max"


def test_p111_budget_is_a_422_naming_range(client, monkeypatch):
    from app import service_boundaries

    monkeypatch.setattr(service_boundaries, "REQUEST_WALL_SECONDS", 1e-3)
    body = {"model": MODEL, "parameter": "epsilon", "range": [1e-5, 1e-4], "m_max": 1}
    r = client.post("/v1/boundaries", json={**body, "p111": True})
    assert r.status_code == 422
    d = r.json()["detail"][0]
    assert d["field"] == "range" and "compute budget" in d["rule"]
    # p111 left at its default: the other events, and the status says what is left out
    r = client.post("/v1/boundaries", json=body)
    assert r.status_code == 200 and r.json()["p111_status"] == "budget"
    assert r.json()["events"] == client.post("/v1/boundaries", json={**body, "p111": False}).json()["events"]


def test_report_margins_in_every_direction(client, design):
    """The report gives a margin up and down along every design key; eccentricity grows by the
    PLC margin before the silent state is lost (the plc event is eccentricity_crit)."""
    out = client.post("/v1/report", json={"design": design, "m_max": 2}).json()
    margins = {(g["parameter"], g["direction"]): g for g in out["margins"]}
    assert {p for p, _ in margins} == set(design)
    ecc = margins[("eccentricity", "up")]
    assert ecc["event"]["kind"] == "plc" and ecc["event"]["becomes"] == "rattle"
    assert ecc["factor"] == pytest.approx(out["margin"], rel=1e-12)
    assert ecc["text"].startswith(f"eccentricity may grow by {out['margin']:.3g}x")
    assert "before the silent state is lost" in ecc["text"]
    ref = pump_margins(Design(**design), m_max=2)
    assert [(g.parameter, g.direction, g.value) for g in ref] == [
        (g["parameter"], g["direction"], g["value"]) for g in out["margins"]]
    for g in out["margins"]:
        lo, hi = g["range"]
        assert lo < hi and (g["value"] is None or lo <= g["value"] <= hi)
    plain = client.post("/v1/report", json={"design": design, "m_max": 2, "margins": False}).json()
    assert plain["margins"] is None and plain["verdict"] == out["verdict"]


def test_margin_states_are_those_of_the_orbit_solver():
    """Just past each margin's event (moving away from the pump), the state it names holds: the
    silent state changes, or the named orbit's admissible-and-stable flag changes."""
    from solver.boundaries.params import along
    from solver.orbits import pm10_orbits

    m = Model(**MODEL)
    for g in pump_margins(m, m_max=2):
        if g.event is None:
            continue
        al = along(m, g.parameter)
        step = 1e-7 * max(abs(g.value), 1e-300)
        near, far = (g.value - step, g.value + step) if g.direction == "up" else (g.value + step, g.value - step)
        a, b = al.models(near), al.models(far)
        if g.event.orbit == "PLC":
            assert bool(analyse_plc(a).silent) != bool(analyse_plc(b).silent)
        else:
            k = 0 if g.event.phase == "in" else 1
            ra, rb = pm10_orbits(a, m_max=2), pm10_orbits(b, m_max=2)
            assert bool(ra.stable[g.event.m - 1, k]) != bool(rb.stable[g.event.m - 1, k])


def test_boundaries_and_report_margins_as_job_analyses(tmp_path):
    items = [{"model": MODEL, "parameter": "epsilon", "range": [0, 1e-4], "m_max": 2, "p111": False},
             {"model": MODEL, "parameter": "colour", "range": [0, 1]}]
    with TestClient(create_app(Settings(db_path=str(tmp_path / "j.sqlite3")))) as c:
        job = c.post("/v1/jobs", json={"kind": "batch", "analysis": "boundaries", "items": items})
        assert job.status_code == 202, job.json()
        jid = job.json()["id"]
        t0 = time.time()
        while c.get(f"/v1/jobs/{jid}").json()["status"] not in ("done", "failed", "cancelled"):
            assert time.time() - t0 < 120
            time.sleep(0.05)
        res = c.get(f"/v1/jobs/{jid}/results").json()["results"]
        assert res[0] == c.post("/v1/boundaries", json=items[0]).json()
        assert res[1]["error"]["field"] == "parameter"
        sweep = {"kind": "sweep", "base": {"model": MODEL}, "analysis": "report",
                 "axes": {"epsilon": {"values": [1e-5, 3e-5]}}, "options": {"m_max": 1}}
        job = c.post("/v1/jobs", json=sweep)
        assert job.status_code == 202, job.json()
        jid = job.json()["id"]
        t0 = time.time()
        while c.get(f"/v1/jobs/{jid}").json()["status"] not in ("done", "failed", "cancelled"):
            assert time.time() - t0 < 120
            time.sleep(0.05)
        rows = [r["result"] for r in c.get(f"/v1/jobs/{jid}/results").json()["results"]]
        assert len(rows) == 2 and all(len(r["margins"]) == 12 for r in rows)
        ecc = [next(g for g in r["margins"] if g["parameter"] == "epsilon" and g["direction"] == "up")
               for r in rows]
        np.testing.assert_allclose([g["factor"] for g in ecc if g["event"]["kind"] == "plc"],
                                   [r["margin"] for r, g in zip(rows, ecc) if g["event"]["kind"] == "plc"],
                                   rtol=1e-12)
