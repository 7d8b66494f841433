"""POST /v1/batch: item and columnar forms, one vectorised PLC call, per-item errors, limits."""

from __future__ import annotations

import json

import numpy as np
import pytest

import app.service as service
from solver.model import Design, Model
from solver.plc import analyse_plc

REL = 1e-12


def _random_models(n: int, seed=0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {"delta": 10 ** rng.uniform(-5, -2, n), "kappa": 10 ** rng.uniform(1, 4, n),
            "beta": 10 ** rng.uniform(-5, -3, n), "epsilon": 10 ** rng.uniform(-6, -3, n),
            "eta": rng.uniform(-0.5, 0.5, n), "zeta": rng.uniform(-0.5, 0.5, n)}


def _random_designs(n: int, seed=1) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {"inertia_x": rng.uniform(0.01, 0.1, n), "inertia_y": rng.uniform(0.01, 0.1, n),
            "damping_x": rng.uniform(1e-4, 1e-3, n), "damping_y": rng.uniform(1e-4, 1e-3, n),
            "mesh_stiffness": rng.uniform(1e7, 1e9, n), "pitch_radius": rng.uniform(0.02, 0.1, n),
            "backlash": rng.uniform(1e-5, 1e-4, n), "eccentricity": rng.uniform(0, 2e-5, n),
            "speed_rpm": rng.uniform(1000, 6000, n)}


def _rows(cols: dict[str, np.ndarray]) -> list[dict]:
    n = len(next(iter(cols.values())))
    return [{k: float(v[i]) for k, v in cols.items()} for i in range(n)]


def test_batch_plc_items_in_order_match_single_route(client, design, model):
    items = [{"model": model}, {"design": design}, {"model": {**model, "epsilon": 0.0}},
             {"design": {**design, "eccentricity": 1e-5}}]
    r = client.post("/v1/batch", json={"analysis": "plc", "items": items})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["count"] == 4 and body["failed"] == 0 and body["analysis"] == "plc"
    for item, got in zip(items, body["results"]):
        single = client.post("/v1/plc", json=item).json()
        assert got.keys() == single.keys()
        for k in ("margin", "margin_unbounded", "silent", "reduction", "eccentricity_crit"):
            assert got[k] == pytest.approx(single[k], rel=REL) if isinstance(single[k], float) \
                else got[k] == single[k]
        assert got["epsilon_crit"] == pytest.approx(single["epsilon_crit"], rel=REL)
        assert got["closed_forms"] == pytest.approx(single["closed_forms"], rel=REL)


def test_batch_plc_is_one_vectorised_solver_call(client, monkeypatch):
    calls = []
    real = service.analyse_plc

    def counting(m):
        calls.append(np.size(m.delta))
        return real(m)

    monkeypatch.setattr(service, "analyse_plc", counting)
    models, designs = _rows(_random_models(300)), _rows(_random_designs(200))
    items = [{"model": m} for m in models] + [{"design": d} for d in designs]
    items = [items[i] for i in np.random.default_rng(3).permutation(len(items))]
    body = client.post("/v1/batch", json={"analysis": "plc", "items": items}).json()
    assert calls == [500]
    for item, got in zip(items, body["results"]):
        m = Model(**item["model"]) if "model" in item else Design(**item["design"]).to_model()
        assert got["epsilon_crit"] == pytest.approx(float(real(m).epsilon_crit), rel=1e-12)


def test_batch_invalid_items_carry_their_own_error(client, model, design):
    items = [{"model": model}, {"model": {**model, "delta": -1.0}}, {"design": design},
             {"design": design, "model": model}, "not an object", {"model": {**model, "eta": 1.0}}]
    r = client.post("/v1/batch", json={"analysis": "plc", "items": items})
    assert r.status_code == 200
    res = r.json()["results"]
    assert r.json()["failed"] == 4
    assert "epsilon_crit" in res[0] and "epsilon_crit" in res[2]
    assert res[1]["error"]["field"] == "model.delta" and res[1]["error"]["value"] == -1.0
    assert res[1]["error"]["rule"].startswith("Input should be greater than or equal to")
    assert "exactly one" in res[3]["error"]["rule"]
    assert res[4]["error"]["field"] == "body" and res[4]["error"]["value"] == "not an object"
    assert res[5]["error"]["field"] == "model.eta" and res[5]["error"]["value"] == 1.0
    assert res[0]["epsilon_crit"] == pytest.approx(analyse_plc(Model(**model)).epsilon_crit, rel=REL)


def test_batch_item_with_nan_is_an_item_error_not_a_failed_request(client, model):
    text = ('{"analysis": "plc", "items": [{"model": {"delta": NaN, "kappa": 1.0, "beta": 1e-4, '
            '"epsilon": 0.0}}, {"model": {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 0.0}}]}')
    r = client.post("/v1/batch", content=text, headers={"content-type": "application/json"})
    assert r.status_code == 200
    json.loads(r.text, parse_constant=lambda c: pytest.fail(f"non-finite {c} in response"))
    res = r.json()["results"]
    assert res[0]["error"] == {"field": "model.delta", "value": "NaN",
                               "rule": "Input should be a finite number"}
    assert res[1]["margin_unbounded"] is True


def test_batch_rattle_and_report_items(client, model):
    """Rattle and report items go through one vectorised solver call (service.rattle_items);
    each result equals the single-item response exactly, a bad item carries its own error."""
    items = [{"model": model, "m_max": 2}, {"model": model, "m_max": 0},
             {"model": {**model, "epsilon": 2 * model["epsilon"]}, "m_max": 3}]
    for analysis in ("rattle", "report"):
        res = client.post("/v1/batch", json={"analysis": analysis, "items": items}).json()["results"]
        assert res[1]["error"]["field"] == "m_max"
        assert sum(o["type"] == "P(m,1,0)" for o in res[0]["orbits"]) == 4
        for k in (0, 2):
            single = client.post(f"/v1/{analysis}", json=items[k]).json()
            assert res[k] == single


def test_batch_columnar_models_match_solver(client):
    cols = _random_models(1000)
    r = client.post("/v1/batch", json={"analysis": "plc",
                                       "columns": {k: v.tolist() for k, v in cols.items()}})
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["count"] == 1000 and out["results"] is None
    res = analyse_plc(Model(**cols))
    c = out["columns"]
    np.testing.assert_allclose(c["epsilon_crit"], res.epsilon_crit, rtol=REL)
    np.testing.assert_allclose(c["margin"], res.margin, rtol=REL)
    assert c["silent"] == res.silent.tolist() and c["reduction"] == res.reduction.tolist()
    np.testing.assert_allclose(c["closed_forms"]["eq7"], res.closed_forms["eq7"], rtol=REL)
    np.testing.assert_allclose(c["model"]["eta"], cols["eta"], rtol=0)
    assert "eccentricity_crit" not in c


def test_batch_columnar_designs_give_eccentricity_crit(client):
    cols = _random_designs(500)
    cols["eccentricity"][:3] = 0.0
    r = client.post("/v1/batch", json={"analysis": "plc",
                                       "design_columns": {k: v.tolist() for k, v in cols.items()}})
    assert r.status_code == 200 and "Infinity" not in r.text
    c = r.json()["columns"]
    m = Design(**cols).to_model()
    res = analyse_plc(m)
    np.testing.assert_allclose(c["epsilon_crit"], res.epsilon_crit, rtol=REL)
    np.testing.assert_allclose(c["eccentricity_crit"], res.epsilon_crit * cols["pitch_radius"], rtol=REL)
    np.testing.assert_allclose(c["model"]["kappa"], m.kappa, rtol=REL)
    assert c["margin"][:3] == [None] * 3 and c["margin_unbounded"][:3] == [True] * 3


def test_batch_columnar_eta_zeta_default_to_zero(client):
    r = client.post("/v1/batch", json={"columns": {"delta": [1e-4, 2e-4], "kappa": [1e3, 1e3],
                                                   "beta": [1e-4, 1e-4], "epsilon": [1e-5, 0.0]}})
    c = r.json()["columns"]
    assert c["model"]["eta"] == [0.0, 0.0] and c["reduction"] == ["1dof", "1dof"]


def test_batch_columnar_unequal_lengths_is_422(client):
    r = client.post("/v1/batch", json={"columns": {"delta": [1e-4, 2e-4], "kappa": [1e3],
                                                   "beta": [1e-4, 1e-4], "epsilon": [1e-5, 0.0]}})
    assert r.status_code == 422
    d = r.json()["detail"][0]
    assert d["field"] == "columns" and d["value"]["kappa"] == 1 and "same length" in d["rule"]


def test_batch_columnar_bad_element_names_its_index(client):
    r = client.post("/v1/batch", json={"columns": {"delta": [1e-4, -2e-4], "kappa": [1e3, 1e3],
                                                   "beta": [1e-4, 1e-4], "epsilon": [1e-5, 0.0]}})
    assert r.status_code == 422
    assert r.json()["detail"][0]["field"] == "columns.delta.1"


@pytest.mark.parametrize("body, rule", [
    ({"analysis": "rattle", "columns": {"delta": [1.0], "kappa": [1.0], "beta": [0.1], "epsilon": [0.0]}},
     "'plc' only"),
    ({"analysis": "plc"}, "exactly one"),
    ({"analysis": "plc", "items": [], "columns": {"delta": [], "kappa": [], "beta": [], "epsilon": []}},
     "exactly one"),
])
def test_batch_shape_errors_are_422(client, body, rule):
    r = client.post("/v1/batch", json=body)
    assert r.status_code == 422 and rule in r.json()["detail"][0]["rule"]


def test_batch_unknown_analysis_is_422(client, model):
    r = client.post("/v1/batch", json={"analysis": "simulate", "items": [{"model": model}]})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "analysis"


def test_batch_too_many_items_is_422(small_client, model):
    r = small_client.post("/v1/batch", json={"analysis": "plc", "items": [{"model": model}] * 4})
    d = r.json()["detail"][0]
    assert r.status_code == 422 and d["field"] == "items" and d["value"] == 4 and "at most 3" in d["rule"]
    r = small_client.post("/v1/batch", json={"analysis": "rattle", "items": [{"model": model}] * 3})
    assert r.status_code == 422 and "at most 2" in r.json()["detail"][0]["rule"]


def test_batch_too_many_columnar_rows_is_422(small_client):
    cols = {k: [1e-3] * 6 for k in ("delta", "kappa", "beta", "epsilon")}
    r = small_client.post("/v1/batch", json={"columns": cols})
    assert r.status_code == 422 and r.json()["detail"][0]["value"] == 6


def test_batch_empty_items_and_empty_columns(client):
    assert client.post("/v1/batch", json={"items": []}).json()["results"] == []
    cols = {k: [] for k in ("delta", "kappa", "beta", "epsilon")}
    assert client.post("/v1/batch", json={"columns": cols}).json()["columns"]["epsilon_crit"] == []


def test_scalar_fast_path_equals_vectorised_rows():
    from solver.model import Model as M

    for eps in (1e-5, 0.0):
        m = M(1e-4, 1e3, 1e-4, eps, 0.3, -0.2)
        res = analyse_plc(m)
        assert service.plc_row(res, m, 0.05) == service.plc_rows(service.plc_columns(res, m, 0.05))[0]
        assert service.plc_row(res, m) == service.plc_rows(service.plc_columns(res, m))[0]


def test_batch_domain_error_isolates_the_offending_design(client, design, monkeypatch):
    # the solver may reject a schema-valid design; only that item fails, the others are answered
    from solver.errors import DomainError

    class Strict(Design):
        def to_model(self):
            if np.any(np.asarray(self.inertia_x) == 0.0123):
                raise DomainError("inertia_x", 0.0123, "rejected by this test")
            return super().to_model()

    monkeypatch.setattr(service, "Design", Strict)
    import app.schemas as schemas

    monkeypatch.setattr(schemas, "Design", Strict)
    items = [{"design": design}, {"design": {**design, "inertia_x": 0.0123}}, {"design": design}]
    res = client.post("/v1/batch", json={"analysis": "plc", "items": items}).json()["results"]
    assert "epsilon_crit" in res[0] and "epsilon_crit" in res[2]
    assert res[1]["error"]["field"] == "design" and "rejected by this test" in res[1]["error"]["rule"]
