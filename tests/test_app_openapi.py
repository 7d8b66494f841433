"""The committed openapi/openapi.json is the served spec, and the spec reads like a datasheet."""

from __future__ import annotations

import json
import re

import pytest

from app.cli import DEFAULT_SPEC, openapi_json
from app.main import create_app
from app.settings import Settings

UNIT = re.compile(r"\[[^\]]+\]")


@pytest.fixture(scope="module")
def spec() -> dict:
    return create_app(Settings()).openapi()


def test_committed_spec_equals_served_spec(spec):
    committed = json.loads(DEFAULT_SPEC.read_text(encoding="utf-8"))
    assert committed == spec, ("openapi/openapi.json is stale: run "
                               "`python3 -m uv run --frozen gear-rattle export-openapi` and commit it")


def test_export_is_byte_identical_to_committed_file():
    assert openapi_json() == DEFAULT_SPEC.read_text(encoding="utf-8")


def test_spec_does_not_depend_on_settings(spec):
    other = create_app(Settings(max_body_bytes=10_000, cors_origins=["https://x.example"])).openapi()
    assert other == spec


def test_operation_ids_and_tags_are_stable(spec):
    ops = {(path, method): op for path, item in spec["paths"].items() for method, op in item.items()}
    # other routers (optimise, simulate, jobs) add theirs; these five never change
    assert {k: v["operationId"] for k, v in ops.items()}.items() >= {
        ("/healthz", "get"): "healthz",
        ("/v1/plc", "post"): "analysePlc",
        ("/v1/rattle", "post"): "analyseRattle",
        ("/v1/report", "post"): "analyseReport",
        ("/v1/batch", "post"): "analyseBatch",
    }.items()
    for (path, _), op in ops.items():
        assert op.get("tags"), path
        if path != "/healthz":
            for status in ("200", "413", "422"):
                assert status in op["responses"], (path, status)
            assert op["responses"]["422"]["content"]["application/json"]["schema"]["$ref"].endswith(
                "/ErrorResponse")


def _numeric(prop: dict) -> bool:
    kinds = [prop.get("type")] + [a.get("type") for a in prop.get("anyOf", [])]
    if prop.get("type") == "array":
        kinds.append(prop.get("items", {}).get("type"))
    return bool({"number", "integer"} & set(kinds))


def test_every_field_is_described_and_numbers_carry_a_unit(spec):
    for name, schema in spec["components"]["schemas"].items():
        assert schema.get("description"), name
        for field, prop in schema.get("properties", {}).items():
            assert prop.get("description"), f"{name}.{field} has no description"
            if _numeric(prop) and name not in ("BatchResponse",):
                assert UNIT.search(prop["description"]), f"{name}.{field}: no [unit]"


def test_request_fields_have_examples(spec):
    for name in ("DesignIn", "ModelIn", "DesignColumns", "ModelColumns"):
        for field, prop in spec["components"]["schemas"][name]["properties"].items():
            assert prop.get("examples"), f"{name}.{field} has no example"


def test_contract_keys_of_api_md_are_in_the_spec(spec):
    s = spec["components"]["schemas"]
    assert set(s["DesignIn"]["properties"]) == {
        "inertia_x", "inertia_y", "damping_x", "damping_y", "mesh_stiffness", "pitch_radius",
        "backlash", "eccentricity", "speed_rpm"}
    assert {"delta", "kappa", "beta", "epsilon", "eta"} <= set(s["ModelIn"]["properties"])
    assert {"epsilon_crit", "margin", "silent", "mean_gap", "closed_forms", "eccentricity_crit",
            "model", "reduction"} <= set(s["PlcResponse"]["properties"])
    assert {"type", "m", "phase", "exists", "admissible", "sigma", "sigma_a", "sigma_b",
            "impact_velocity", "min_phi", "stable", "multipliers"} <= set(s["OrbitOut"]["properties"])
    assert {"verdict", "orbits", "epsilon_crit"} <= set(s["ReportResponse"]["properties"])
    assert {"analysis", "items"} <= set(s["BatchRequestWithItems"]["properties"])
    assert "results" in s["BatchResponse"]["properties"]


SERVICE_SCHEMAS = ("DesignIn", "ModelIn", "ModelOut", "PlcRequest", "PlcResponse", "ClosedForms",
                   "RattleRequest", "RattleResponse", "OrbitOut", "Multiplier", "ReportRequest",
                   "ReportResponse", "BatchRequest", "BatchResponse", "DesignColumns",
                   "ModelColumns", "ItemError", "ItemErrorInfo", "ErrorResponse", "ErrorDetail",
                   "Health")


def test_every_leaf_field_of_the_service_schemas_has_an_example(spec):
    # object-valued fields point to schemas that carry their own examples
    for name in SERVICE_SCHEMAS:
        for field, prop in spec["components"]["schemas"][name].get("properties", {}).items():
            kinds = {prop.get("type")} | {a.get("type") for a in prop.get("anyOf", [])}
            if kinds & {"number", "integer", "string", "boolean"} or "enum" in prop or "const" in prop:
                assert prop.get("examples") is not None, f"{name}.{field} has no example"
