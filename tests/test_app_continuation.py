"""POST /v1/continuation and POST /v1/boundaries/curves through the app."""

import numpy as np
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings
from solver.orbits import pm10_rhs
from solver.model import Model

MODEL = {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5, "eta": 0.2, "zeta": 0.0}


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    return TestClient(create_app(Settings(db_path=str(tmp_path_factory.mktemp("db") / "j.db"))))


def test_continuation_response_shape_and_fold(client):
    """A P(1,1,0) branch along epsilon: points with every key, the fold at |rhs of (18)| (1e-10
    rel.), the period doubling with its doubled branch."""
    r = client.post("/v1/continuation", json={"model": MODEL, "parameter": "epsilon",
                                              "range": [1e-9, 1e-4],
                                              "orbit": {"orbit": "P(m,1,0)", "m": 1, "phase": "in"},
                                              "points": 200})
    assert r.status_code == 200, r.text
    body = r.json()
    p = body["points"][0]
    for k in ("value", "sigma", "impact_velocity", "min_phi", "max_phi", "admissible", "stable",
              "multipliers"):
        assert k in p
    assert body["reason"] == "range" and len(body["points"]) <= 200
    fold = [e for e in body["events"] if e["kind"] == "existence"]
    exact = float(abs(pm10_rhs(Model(**MODEL), 1)))
    assert fold and abs(fold[0]["value"] - exact) < 1e-10 * exact
    pd = [e for e in body["events"] if e["kind"] == "period_doubling"]
    assert pd and body["branches"] and body["branches"][0]["orbit"] == "P(2m,2,0)"
    assert body["branches"][0]["m"] == 2 and body["branches"][0]["points"][0]["sigma_b"] is not None


@pytest.mark.parametrize("change,field", [
    ({"parameter": "nope"}, "parameter"),
    ({"range": [1e-4, 1e-9]}, "range"),
    ({"range": [1e-5, 1e-5]}, "range"),
    ({"range": [-1.0, 1e-4]}, "range"),
    ({"orbit": {"orbit": "P(m,1,0)", "m": 0}}, "orbit.m"),
    ({"orbit": {"orbit": "P(3,1,1)"}}, "orbit.orbit"),
    ({"points": 5000}, "points"),
    ({"parameter": "speed_rpm", "range": [100.0, 200.0]}, "parameter"),
])
def test_continuation_bad_input_is_422_naming_the_field(client, change, field):
    body = {"model": MODEL, "parameter": "epsilon", "range": [1e-9, 1e-4],
            "orbit": {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, **change}
    r = client.post("/v1/continuation", json=body)
    assert r.status_code == 422, r.text
    d = r.json()["detail"][0]
    assert d["field"].startswith(field) and d["rule"]


def test_curves_endpoint_returns_vertices_on_their_conditions(client):
    r = client.post("/v1/boundaries/curves", json={"model": MODEL, "parameters": ["delta", "epsilon"],
                                                   "ranges": [[1e-5, 3e-3], [1e-10, 5e-4]],
                                                   "periods": [1]})
    assert r.status_code == 200, r.text
    body = r.json()
    names = {c["name"] for c in body["curves"]}
    assert {"plc", "existence P(1,1,0)"} <= names
    ex = [c for c in body["curves"] if c["name"] == "existence P(1,1,0)"][0]
    v = np.array(ex["values"])
    ref = np.abs(pm10_rhs(Model(v[:, 0], 1e3, 1e-4, v[:, 1], 0.2, 0.0), 1))
    np.testing.assert_allclose(v[:, 1], ref, rtol=1e-9)
    bad = client.post("/v1/boundaries/curves", json={"model": MODEL, "parameters": ["delta", "delta"],
                                                     "ranges": [[1e-5, 3e-3], [1e-5, 3e-3]]})
    assert bad.status_code == 422


@pytest.mark.parametrize("path,body", [
    ("/v1/plots/bifurcation", {"model": {"delta": 1e-2, "kappa": 1e3, "beta": 5e-2, "epsilon": 1e-3},
                               "parameter": "epsilon", "range": [1e-3, 6e-3],
                               "orbit": {"orbit": "P(m,1,0)", "m": 1, "phase": "in"},
                               "quantity": "min_phi"}),
    ("/v1/plots/boundaries", {"model": MODEL, "parameters": ["delta", "epsilon"],
                              "ranges": [[1e-5, 3e-3], [1e-10, 5e-4]], "periods": [1]}),
    ("/v1/plots/existence", {"model": MODEL, "periods": [1, 2]}),
])
@pytest.mark.parametrize("fmt,magic", [("png", b"\x89PNG"), ("svg", b"<?xml")])
def test_boundary_plots_are_images(client, path, body, fmt, magic, tmp_path):
    r = client.post(f"{path}?format={fmt}", json=body)
    assert r.status_code == 200, r.text
    assert r.content.startswith(magic)
    assert r.headers["content-type"].startswith("image/")
