"""Bad input: every case is a 422 (413 for oversized bodies) naming field, value and rule.

Never a 500, never non-finite numbers in the JSON that comes back.
"""

from __future__ import annotations

import json

import pytest


def _post_raw(client, path: str, text: str | bytes, content_type="application/json"):
    return client.post(path, content=text, headers={"content-type": content_type})


def _detail(r, status=422) -> list[dict]:
    assert r.status_code == status, r.text
    json.loads(r.text, parse_constant=lambda c: pytest.fail(f"non-finite {c} in error body"))
    detail = r.json()["detail"]
    for d in detail:
        assert {"type", "loc", "field", "value", "rule", "msg"} <= set(d)
    return detail


def _one(r, field: str, status=422) -> dict:
    matches = [d for d in _detail(r, status) if d["field"] == field]
    assert matches, f"no error names {field!r}: {r.text}"
    return matches[0]


@pytest.mark.parametrize("text", ['{"model": ', "not json", "[1, 2", '{"model": {"delta": 1e-4,}}'])
def test_malformed_json_is_422(client, text):
    d = _one(_post_raw(client, "/v1/plc", text), "body")
    assert d["type"] == "json_invalid" and d["rule"].startswith("malformed JSON")


def test_absurdly_deep_nesting_is_422(client):
    d = _one(_post_raw(client, "/v1/plc", "[" * 100_000 + "]" * 100_000), "body")
    assert d["type"] == "json_invalid"


def test_invalid_utf8_is_422(client):
    assert _one(_post_raw(client, "/v1/plc", b'{"model": "\xff"}'), "body")["type"] == "json_invalid"


@pytest.mark.parametrize("value", ["1e-4", True, None, [1e-4], {"v": 1}])
def test_wrong_type_is_422_naming_field(client, model, value):
    model["delta"] = value
    d = _one(client.post("/v1/plc", json={"model": model}), "model.delta")
    assert d["value"] == value or d["value"] == {"keys": ["v"]}


def test_integer_where_float_expected_is_accepted(client, model):
    model["kappa"] = 1000
    assert client.post("/v1/plc", json={"model": model}).status_code == 200


def test_missing_field_is_422(client, design):
    del design["backlash"]
    d = _one(client.post("/v1/plc", json={"design": design}), "design.backlash")
    assert d["type"] == "missing" and d["rule"] == "Field required"


@pytest.mark.parametrize("where", ["top", "design"])
def test_unknown_field_is_422(client, design, where):
    body = {"design": design}
    if where == "top":
        body["colour"] = "red"
        field = "colour"
    else:
        design["mass"] = 3.0
        field = "design.mass"
    d = _one(client.post("/v1/plc", json=body), field)
    assert d["type"] == "extra_forbidden"


@pytest.mark.parametrize("const, shown", [("NaN", "NaN"), ("Infinity", "Infinity"),
                                          ("-Infinity", "-Infinity")])
def test_nan_and_infinity_constants_are_422_naming_field(client, const, shown):
    text = '{"model": {"delta": %s, "kappa": 1000.0, "beta": 1e-4, "epsilon": 1e-5}}' % const
    d = _one(_post_raw(client, "/v1/plc", text), "model.delta")
    assert d["type"] == "finite_number" and d["value"] == shown


def test_overflowing_number_is_422(client):
    text = '{"model": {"delta": 1e999, "kappa": 1000.0, "beta": 1e-4, "epsilon": 1e-5}}'
    _one(_post_raw(client, "/v1/plc", text), "model.delta")


def test_huge_integer_is_422(client):
    text = '{"model": {"delta": 1%s, "kappa": 1000.0, "beta": 1e-4, "epsilon": 1e-5}}' % ("0" * 400)
    assert _one(_post_raw(client, "/v1/plc", text), "model.delta")["type"] == "float_type"


@pytest.mark.parametrize("field", ["inertia_x", "inertia_y", "damping_x", "damping_y",
                                   "mesh_stiffness", "pitch_radius", "backlash", "speed_rpm"])
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_zero_or_negative_physical_quantity_is_422(client, design, field, value):
    design[field] = value
    d = _one(client.post("/v1/plc", json={"design": design}), f"design.{field}")
    assert d["value"] == value and d["rule"].startswith("Input should be greater than or equal to")


def test_negative_eccentricity_is_422_but_zero_is_valid(client, design):
    design["eccentricity"] = 0.0
    assert client.post("/v1/plc", json={"design": design}).status_code == 200
    design["eccentricity"] = -1e-6
    _one(client.post("/v1/plc", json={"design": design}), "design.eccentricity")


@pytest.mark.parametrize("field", ["delta", "kappa", "beta"])
def test_nonpositive_model_quantity_is_422(client, model, field):
    model[field] = 0.0  # the solver requires > 0; the schema's floor is 1e-15
    _one(client.post("/v1/plc", json={"model": model}), f"model.{field}")


@pytest.mark.parametrize("field", ["eta", "zeta"])
@pytest.mark.parametrize("value", [1.0, -1.0, 1.5, -7.0])
def test_asymmetry_outside_open_unit_interval_is_422(client, model, field, value):
    model[field] = value
    d = _one(client.post("/v1/plc", json={"model": model}), f"model.{field}")
    assert d["value"] == value and ("less than 1" in d["rule"] or "greater than -1" in d["rule"])


def test_both_design_and_model_is_422(client, design, model):
    d = _one(client.post("/v1/plc", json={"design": design, "model": model}), "body")
    assert "exactly one" in d["rule"] and "both" in d["rule"]
    assert sorted(d["value"]["keys"]) == ["design", "model"]


@pytest.mark.parametrize("body", [{}, {"m_max": 4}])
def test_neither_design_nor_model_is_422(client, body):
    path = "/v1/plc" if not body else "/v1/rattle"
    d = _one(client.post(path, json=body), "body")
    assert "exactly one" in d["rule"] and "neither" in d["rule"]


def test_explicit_null_design_is_422(client, model):
    _one(client.post("/v1/plc", json={"design": None, "model": model}), "design")


def test_body_not_an_object_is_422(client):
    _one(_post_raw(client, "/v1/plc", "[1, 2, 3]"), "body")


def test_missing_content_type_is_422(client, model):
    r = client.post("/v1/plc", content=json.dumps({"model": model}), headers={"content-type": ""})
    assert r.status_code == 422


@pytest.mark.parametrize("field, value", [("inertia_x", 1e-320), ("mesh_stiffness", 1e300),
                                          ("eccentricity", 2.0), ("speed_rpm", 1e-13)])
def test_absurd_design_sizes_are_422(client, design, field, value):
    # bounds keep every derived quantity inside double precision: no overflow reaches the solver
    design[field] = value
    d = _one(client.post("/v1/plc", json={"design": design}), f"design.{field}")
    assert d["value"] == value and "should be" in d["rule"]


@pytest.mark.parametrize("field, value", [("delta", 1e300), ("kappa", 1e-300), ("epsilon", 1e16)])
def test_absurd_model_sizes_are_422(client, model, field, value):
    model[field] = value
    assert _one(client.post("/v1/plc", json={"model": model}), f"model.{field}")["value"] == value


def test_model_overflow_in_solver_is_domain_422_not_null(client, model, monkeypatch):
    import app.service as service

    real = service.analyse_plc
    monkeypatch.setattr(service, "analyse_plc",
                        lambda m: real(type(m)(m.delta, m.kappa * 1e-320, m.beta, m.epsilon)))
    d = _one(client.post("/v1/plc", json={"model": model}), "model")
    assert d["type"] == "domain_error" and "overflow" in d["rule"]


def test_domain_error_from_solver_maps_to_422(client, model, monkeypatch):
    from solver.errors import DomainError

    import app.service as service

    def boom(m):
        raise DomainError("beta", 5.0, "must be < 1 for this test")

    monkeypatch.setattr(service, "analyse_plc", boom)
    d = _one(client.post("/v1/plc", json={"model": model}), "model.beta")
    assert d == {"type": "domain_error", "loc": ["body", "model", "beta"], "field": "model.beta",
                 "value": 5.0, "rule": "must be < 1 for this test",
                 "msg": "model.beta = 5.0: must be < 1 for this test"}


def test_convergence_error_is_422_not_500(client, model, monkeypatch):
    from solver.errors import ConvergenceError

    def boom(m, m_max=4):
        raise ConvergenceError("P(1,1,1) root finding did not converge")

    monkeypatch.setattr("solver.orbits.rattle_orbits", boom)  # app.service imports it lazily
    d = _detail(client.post("/v1/rattle", json={"model": model}))[0]
    assert d["type"] == "ConvergenceError" and "converge" in d["rule"]


def test_not_implemented_solver_feature_is_501(client, model, monkeypatch):
    def todo(m, m_max=4):
        raise NotImplementedError

    monkeypatch.setattr("solver.orbits.rattle_orbits", todo)  # app.service imports it lazily
    assert _detail(client.post("/v1/report", json={"model": model}), 501)[0]["type"] == "not_implemented"


@pytest.mark.parametrize("m_max", [0, -1, 21])
def test_m_max_outside_schema_range_is_422(client, model, m_max):
    _one(client.post("/v1/rattle", json={"model": model, "m_max": m_max}), "m_max")


def test_m_max_above_setting_is_422(small_client, model):
    d = _one(small_client.post("/v1/rattle", json={"model": model, "m_max": 7}), "m_max")
    assert d["value"] == 7 and "GEAR_RATTLE_MAX_M_MAX" in d["rule"]


@pytest.mark.parametrize("m_max", [2.5, "2", True])
def test_m_max_must_be_an_integer(client, model, m_max):
    _one(client.post("/v1/rattle", json={"model": model, "m_max": m_max}), "m_max")


def test_m_max_integral_float_is_an_integer_as_in_json_schema(client, model):
    assert client.post("/v1/rattle", json={"model": model, "m_max": 2.0}).json()["m_max"] == 2


def test_oversized_body_by_content_length_is_413(small_client, model):
    r = _post_raw(small_client, "/v1/plc", json.dumps({"model": model}) + " " * 5000)
    d = _one(r, "body", status=413)
    assert d["type"] == "body_too_large" and "4096" in d["rule"]


def test_oversized_streamed_body_is_413(small_client, model):
    def chunks():  # no Content-Length: chunked transfer
        yield json.dumps({"model": model}).encode()
        for _ in range(10):
            yield b" " * 1000

    r = small_client.post("/v1/plc", content=chunks(), headers={"content-type": "application/json"})
    assert _one(r, "body", status=413)["type"] == "body_too_large"


def test_streamed_body_under_the_limit_is_served(small_client, model):
    def chunks():
        text = json.dumps({"model": model}).encode()
        yield text[:10]
        yield text[10:]

    r = small_client.post("/v1/plc", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 200, r.text


def test_huge_value_is_not_echoed_back_in_full(client):
    r = client.post("/v1/plc", json={"model": {"delta": "x" * 100_000, "kappa": 1.0, "beta": 1.0,
                                               "epsilon": 0.0}})
    assert r.status_code == 422 and len(r.content) < 2000


def test_unknown_path_and_method_keep_their_status_in_error_shape(client):
    assert _detail(client.get("/v1/nothing"), 404)[0]["value"] == "GET /v1/nothing"
    assert _detail(client.get("/v1/plc"), 405)[0]["type"] == "http_405"
