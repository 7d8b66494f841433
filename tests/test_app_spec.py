"""The served OpenAPI document as generators read it (app/spec.py): exclusive groups are named
variants whose excluded keys admit no value, request defaults are documented but not declared,
response fields with defaults are required, and the schema still accepts exactly what the
pydantic models accept on the exclusive-group rule."""

from __future__ import annotations

import jsonschema_rs
import pytest

from app.main import create_app
from app.schemas import EXAMPLE_DESIGN, EXAMPLE_MODEL


@pytest.fixture(scope="module")
def doc() -> dict:
    return create_app().openapi()


def _validator(doc: dict, name: str):
    return jsonschema_rs.validator_for({"$ref": f"#/components/schemas/{name}",
                                        "components": doc["components"]})


@pytest.mark.parametrize("name", ["PlcRequest", "RattleRequest", "ReportRequest",
                                  "SimulateRequest", "ExistencePlotRequest", "SeriesPlotRequest",
                                  "BasinPlotRequest"])
def test_exactly_one_of_design_or_model_in_the_schema(doc, client, name):
    v = _validator(doc, name)
    assert v.is_valid({"model": EXAMPLE_MODEL}) and v.is_valid({"design": EXAMPLE_DESIGN})
    assert not v.is_valid({"model": EXAMPLE_MODEL, "design": EXAMPLE_DESIGN})
    assert not v.is_valid({})
    s = doc["components"]["schemas"]
    refs = s[name]["oneOf"]
    assert {"$ref": f"#/components/schemas/{name}WithDesign"} in refs
    assert {"$ref": f"#/components/schemas/{name}WithModel"} in refs
    assert "design" in s[f"{name}WithDesign"]["required"]
    assert "model" in s[f"{name}WithModel"]["required"]


def test_excluded_keys_admit_no_value(doc):
    forbidden = doc["components"]["schemas"]["PlcRequestWithDesign"]["properties"]["model"]
    v = jsonschema_rs.validator_for(forbidden)
    for value in (None, True, 0, "x", {}, [], EXAMPLE_MODEL):
        assert not v.is_valid(value)


def test_batch_forms_are_three_variants_and_columns_are_plc_only(doc):
    v = _validator(doc, "BatchRequest")
    cols = {"delta": [1e-4], "kappa": [1e3], "beta": [1e-4], "epsilon": [0.0]}
    assert v.is_valid({"items": [{}]}) and v.is_valid({"columns": cols})
    assert not v.is_valid({"columns": cols, "analysis": "rattle"})
    assert not v.is_valid({"columns": cols, "items": []})
    assert not v.is_valid({"analysis": "plc"})


def test_request_defaults_are_described_not_declared(doc):
    s = doc["components"]["schemas"]
    eta = s["ModelIn"]["properties"]["eta"]
    assert "default" not in eta and eta["description"].endswith("Default: 0.0.")
    m_max = s["RattleRequestWithModel"]["properties"]["m_max"]
    assert "default" not in m_max and "Default: 4." in m_max["description"]
    assert "eta" not in s["ModelIn"]["required"]


def test_response_fields_with_defaults_are_required(doc, client):
    s = doc["components"]["schemas"]
    orbit = s["OrbitOut"]
    assert "asymptotic" in orbit["required"]
    body = client.post("/v1/rattle", json={"model": EXAMPLE_MODEL, "m_max": 1}).json()
    for o in body["orbits"]:
        assert set(orbit["required"]) <= set(o)
