"""POST /v1/envelope (app/routes/envelope.py, app/service_envelope.py): the contract's keys, the
values against the solver, bad input as 422 naming field, value and rule, and the vectorised
many-design path (jobs) equal to one request per design."""

import copy

import numpy as np
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.schemas_envelope import EXAMPLE_ENVELOPE, EnvelopeResponse
from app.service_envelope import envelope_items
from solver.envelope import eccentricity_crit_at, worst_point
from solver.model import Design


@pytest.fixture(scope="module")
def client():
    return TestClient(create_app())


def _design(body):
    return Design(**body["design"])


def test_example_response_has_the_contract_keys_and_exact_values(client):
    """worst {speed_rpm, eccentricity_crit, margin}, curve arrays, rattle_speeds, and
    probability_silent; worst equals the solver's exact worst point, and the curve holds it."""
    r = client.post("/v1/envelope", json=EXAMPLE_ENVELOPE)
    assert r.status_code == 200
    body = r.json()
    EnvelopeResponse.model_validate(body)
    d = _design(EXAMPLE_ENVELOPE)
    w = worst_point(d, 1000.0, 30000.0, 1.0)
    assert body["worst"]["speed_rpm"] == pytest.approx(w.speed_rpm[0], rel=1e-14)
    assert body["worst"]["eccentricity_crit"] == pytest.approx(w.eccentricity_crit[0], rel=1e-14)
    assert body["worst"]["margin"] == pytest.approx(w.eccentricity_crit[0] / 1e-6, rel=1e-14)
    c = body["curve"]
    assert len(c["speed_rpm"]) == len(c["eccentricity_crit"]) == len(c["margin"]) == len(c["silent"])
    assert min(c["margin"]) == pytest.approx(body["worst"]["margin"], rel=1e-14)
    assert np.all(np.diff(c["speed_rpm"]) > 0)
    # a grid of 201 speeds alone would miss the dip by orders of magnitude
    grid = eccentricity_crit_at(d, np.linspace(1000.0, 30000.0, 201), 1.0)
    assert grid.min() > 100 * body["worst"]["eccentricity_crit"]
    # rattle intervals: margin < 1 inside, silent outside, ends on the curve
    (lo, hi), = body["rattle_speeds"]
    for s, m, silent in zip(c["speed_rpm"], c["margin"], c["silent"]):
        if lo < s < hi:
            assert m < 1 and not silent
        elif s < lo or s > hi:
            assert m > 1 and silent
    assert body["probability_method"] == "closed_form"
    scale = EXAMPLE_ENVELOPE["eccentricity_distribution"]["scale"]
    x = body["worst"]["eccentricity_crit"]
    assert body["probability_silent"] == pytest.approx(-np.expm1(-x * x / (2 * scale**2)), rel=1e-12)


def test_silent_range_has_no_rattle_speeds(client):
    """Viscous drag (p = 0), 1000..4000 rpm: the margin falls with speed and stays above 1 (it
    reaches 1 at 4738 rpm): no rattle speeds, the worst point is the range's top."""
    body = copy.deepcopy(EXAMPLE_ENVELOPE)
    body.update(speed_rpm=[1000.0, 4000.0], drag_law={"exponent": 0.0}, points=11)
    r = client.post("/v1/envelope", json=body).json()
    assert r["rattle_speeds"] == [] and r["silent_everywhere"] is True
    assert r["worst"]["speed_rpm"] == 4000.0
    assert len(r["curve"]["speed_rpm"]) == 11


def test_zero_eccentricity_has_an_unbounded_margin(client):
    body = copy.deepcopy(EXAMPLE_ENVELOPE)
    body["design"]["eccentricity"] = 0.0
    r = client.post("/v1/envelope", json=body).json()
    assert r["worst"]["margin"] is None and r["silent_everywhere"] is True
    assert r["rattle_speeds"] == [] and all(m is None for m in r["curve"]["margin"])


def test_production_spread_gives_a_qmc_estimate_with_its_standard_error(client):
    body = copy.deepcopy(EXAMPLE_ENVELOPE)
    del body["eccentricity_distribution"]
    body.update(speed_rpm=[1000.0, 5000.0], points=0, production={
        "distributions": [{"quantity": "eccentricity", "kind": "rayleigh", "scale": 1e-6},
                          {"quantity": "damping_y", "kind": "uniform", "lo": 1.5e-4, "hi": 3.5e-4}],
        "samples": 256, "scramblings": 4, "seed": 2})
    r = client.post("/v1/envelope", json=body).json()
    assert r["probability_method"] == "qmc" and r["probability_samples"] == 1024
    assert 0 < r["probability_silent"] < 1 and 0 < r["probability_standard_error"] < 1e-3
    assert r["curve"]["speed_rpm"] == []


def _bad(**changes):
    body = copy.deepcopy(EXAMPLE_ENVELOPE)
    for k, v in changes.items():
        body[k] = v
    return body


@pytest.mark.parametrize("body,field,rule", [
    (_bad(speed_rpm=[3000.0, 1000.0]), "speed_rpm", "increasing"),
    (_bad(speed_rpm=[1000.0, 1000.0]), "speed_rpm", "non-empty"),
    (_bad(speed_rpm=[0.5, 1000.0]), "speed_rpm.0", "greater than or equal to 1"),
    (_bad(speed_rpm=[10.0, 2e6]), "speed_rpm.1", "less than or equal to 1000000"),
    (_bad(speed_rpm=[10.0]), "speed_rpm", "at least 2"),
    (_bad(drag_law={"exponent": 3.5}), "drag_law.exponent", "less than or equal to 3"),
    (_bad(drag_law={"exponent": -4}), "drag_law.exponent", "greater than or equal to -3"),
    (_bad(eccentricity_distribution={"kind": "rayleigh", "scale": 0.0}),
     "eccentricity_distribution.scale", "greater than 0"),
    (_bad(eccentricity_distribution={"kind": "rayleigh", "scale": -1e-6}),
     "eccentricity_distribution.scale", "greater than 0"),
    (_bad(eccentricity_distribution={"kind": "normal", "mean": 1e-6, "sd": -1.0}),
     "eccentricity_distribution.sd", "greater than 0"),
    (_bad(eccentricity_distribution={"kind": "uniform", "lo": 2e-6, "hi": 1e-6}),
     "eccentricity_distribution.hi", "> lo"),
    (_bad(eccentricity_distribution={"kind": "rayleigh"}), "eccentricity_distribution", "needs 'scale'"),
    (_bad(eccentricity_distribution={"kind": "gamma", "scale": 1.0}), "eccentricity_distribution.kind", "rayleigh"),
    (_bad(points=10_001), "points", "less than or equal to 10000"),
    (_bad(points=-1), "points", "greater than or equal to 0"),
    (_bad(production={"distributions": [{"quantity": "damping_y", "kind": "rayleigh", "scale": 1e-4}],
                      "samples": 100}), "production.samples", "power of 2"),
    (_bad(production={"distributions": [{"quantity": "damping_y", "kind": "rayleigh", "scale": 1e-4}],
                      "samples": 16384, "scramblings": 32}), "production", "65536"),
])
def test_bad_input_is_a_422_naming_field_value_and_rule(client, body, field, rule):
    r = client.post("/v1/envelope", json=body)
    assert r.status_code == 422
    d = r.json()["detail"][0]
    assert d["field"] == field and rule in d["rule"]
    assert "value" in d


def test_a_sampled_pump_outside_the_domain_is_a_422_not_a_500(client):
    body = _bad(production={"distributions": [{"quantity": "damping_y", "kind": "uniform", "lo": 0.0,
                                               "hi": 1e-12}], "samples": 64, "scramblings": 2})
    del body["eccentricity_distribution"]
    r = client.post("/v1/envelope", json=body)
    assert r.status_code == 422
    assert r.json()["detail"][0]["field"].startswith("production")


def test_many_designs_vectorised_equal_one_request_each(client):
    """envelope_items (the job path: one vectorised solver call for all items) gives each item
    exactly the response of POST /v1/envelope, and an invalid item its own error."""
    rng = np.random.default_rng(7)
    items = []
    for j in range(6):
        b = copy.deepcopy(EXAMPLE_ENVELOPE)
        b["design"]["inertia_x"] = float(rng.uniform(0.03, 0.09))
        b["design"]["eccentricity"] = float(rng.uniform(2e-8, 2e-6))
        b["drag_law"] = {"exponent": float(rng.uniform(-3, 3))}
        b["speed_rpm"] = [float(rng.uniform(500, 5000)), float(rng.uniform(20000, 60000))]
        b["points"] = [0, 5, 201][j % 3]
        items.append(b)
    items.append(_bad(speed_rpm=[5.0, 1.0]))
    rows = envelope_items(items)
    for item, row in zip(items[:-1], rows[:-1]):
        ref = client.post("/v1/envelope", json=item).json()
        assert row["worst"]["speed_rpm"] == pytest.approx(ref["worst"]["speed_rpm"], rel=1e-13)
        assert row["worst"]["eccentricity_crit"] == pytest.approx(ref["worst"]["eccentricity_crit"], rel=1e-13)
        assert len(row["rattle_speeds"]) == len(ref["rattle_speeds"])
        np.testing.assert_allclose(np.ravel(row["rattle_speeds"]), np.ravel(ref["rattle_speeds"]), rtol=1e-13)
        assert row["probability_silent"] == pytest.approx(ref["probability_silent"], rel=1e-12)
        np.testing.assert_allclose(row["curve"]["speed_rpm"], ref["curve"]["speed_rpm"], rtol=1e-13)
        EnvelopeResponse.model_validate(row)
    assert rows[-1]["error"]["field"] == "speed_rpm"
