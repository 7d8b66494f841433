"""POST /v1/optimise/mass (api.md contract) over solver.optimise, incl. concurrent requests."""

from __future__ import annotations

import json
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from solver.model import DESIGN_FIELDS, Design
from solver.optimise import MassConstraints, optimise_mass

URL = "/v1/optimise/mass"
REDISTRIBUTE = {"max_removal_fraction_x": 0.2, "max_removal_fraction_y": 0.2,
                "total_change_min": 0.0, "total_change_max": 0.0}
CONTRACT_KEYS = {"design_optimised", "epsilon_crit_before", "epsilon_crit_after",
                 "eccentricity_crit_before", "eccentricity_crit_after", "margin_before",
                 "margin_after", "active_constraints", "solver"}


def _ok(r) -> dict:
    assert r.status_code == 200, r.text
    json.loads(r.text, parse_constant=lambda c: pytest.fail(f"non-finite {c} in body"))
    return r.json()


def test_max_epsilon_crit_response_has_the_contract_keys_and_the_solver_answer(client, design):
    body = _ok(client.post(URL, json={"design": design, "objective": "max_epsilon_crit",
                                      "constraints": REDISTRIBUTE}))
    assert CONTRACT_KEYS <= set(body)
    assert {"status", "iterations", "time"} <= set(body["solver"])
    assert body["status"] == body["solver"]["status"] == "optimal"
    assert set(body["design_optimised"]) == set(DESIGN_FIELDS)
    ref = optimise_mass(Design(**design), MassConstraints(**REDISTRIBUTE))
    assert body["epsilon_crit_after"] == pytest.approx(ref.epsilon_crit_after, rel=1e-12)
    assert body["delta_inertia_x"] + body["delta_inertia_y"] == pytest.approx(0.0, abs=1e-12)
    assert body["eccentricity_crit_after"] == pytest.approx(
        body["epsilon_crit_after"] * design["pitch_radius"], rel=1e-14)
    assert body["margin_after"] > body["margin_before"]
    names = {a["name"] for a in body["active_constraints"]}
    assert names == {a.name for a in ref.active_constraints}
    assert body["model"]["eta"] == pytest.approx(0.2, rel=1e-12)


def test_min_modification_and_worst_case_objectives(client, design):
    cons = {"max_removal_fraction_x": 0.3, "max_removal_fraction_y": 0.3,
            "max_addition_x": 0.01, "max_addition_y": 0.01}
    body = _ok(client.post(URL, json={"design": design, "objective": "min_modification",
                                      "target_margin": 1.7, "constraints": cons}))
    assert body["status"] == "optimal"
    assert body["margin_after"] == pytest.approx(1.7, rel=1e-7)
    assert body["objective_value"] == pytest.approx(
        abs(body["delta_inertia_x"]) + abs(body["delta_inertia_y"]), rel=1e-12)
    body = _ok(client.post(URL, json={"design": design, "objective": "max_worst_case_margin",
                                      "epsilon_range": [1e-5, 3e-5], "constraints": cons}))
    assert body["status"] == "optimal"
    assert body["worst_case_margin_after"] == pytest.approx(body["epsilon_crit_after"] / 3e-5,
                                                            rel=1e-12)


def test_infeasible_problem_is_200_with_status_infeasible(client, design):
    body = _ok(client.post(URL, json={
        "design": design, "objective": "min_modification", "target_margin": 1e3,
        "constraints": {"max_removal_fraction_x": 0.1, "max_removal_fraction_y": 0.1,
                        "max_addition_x": 0.001, "max_addition_y": 0.001}}))
    assert body["status"] == "infeasible" and body["solver"]["missing_limits"] == []
    assert body["design_optimised"] is None and body["epsilon_crit_after"] is None
    assert body["epsilon_crit_before"] > 0


def test_no_constraints_is_unbounded_naming_the_limit_to_give(client, design):
    """The issue's case: no constraints at all, IPOPT's Solve_Succeeded on the domain guard.
    That is not infeasible (every point is feasible) but unbounded, and the answer says which
    limit is missing; giving it yields an optimum."""
    body = _ok(client.post(URL, json={"design": design, "objective": "max_epsilon_crit",
                                      "constraints": {}}))
    assert body["status"] == body["solver"]["status"] == "unbounded"
    assert body["solver"]["return_status"] == "Solve_Succeeded"
    missing = body["solver"]["missing_limits"]
    assert len(missing) == 1 and missing[0] in body["solver"]["message"]
    assert missing[0].startswith(("max_removal_fraction_", "max_addition_"))
    assert body["design_optimised"] is None
    cons = {missing[0]: 0.2 if "removal" in missing[0] else 0.01}
    cons.update({k: 0.2 for k in ("max_removal_fraction_x", "max_removal_fraction_y")})
    cons.update({k: 0.01 for k in ("max_addition_x", "max_addition_y")})
    fixed = _ok(client.post(URL, json={"design": design, "objective": "max_epsilon_crit",
                                       "constraints": cons}))
    assert fixed["status"] == "optimal" and fixed["solver"]["missing_limits"] == []


@pytest.mark.parametrize("payload, field", [
    ({"constraints": {"max_removal_fraction_x": 1.0}}, "constraints.max_removal_fraction_x"),
    ({"constraints": {"max_removal_fraction_y": -0.1}}, "constraints.max_removal_fraction_y"),
    ({"constraints": {"total_change_min": 0.01, "total_change_max": 0.0}},
     "constraints.total_change_min"),
    ({"constraints": {"kappa_min_factor": 9.0, "kappa_max_factor": 3.0}},
     "constraints.kappa_min_factor"),
    ({"constraints": {"kappa_avoid_band": [3.0, 1.0]}}, "constraints.kappa_avoid_band"),
    ({"constraints": {"max_addition_x": -1.0}}, "constraints.max_addition_x"),
    ({"constraints": {"max_removal_z": 0.1}}, "constraints.max_removal_z"),
    ({"objective": "min_modification"}, "target_margin"),
    ({"objective": "min_modification", "target_margin": -1.0}, "target_margin"),
    ({"objective": "max_worst_case_margin", "epsilon_range": [3e-5, 1e-5]}, "epsilon_range"),
    ({"objective": "max_noise"}, "objective"),
])
def test_bad_constraints_are_422_naming_the_field(client, design, payload, field):
    r = client.post(URL, json={"design": design, **payload})
    assert r.status_code == 422, r.text
    assert field in [d["field"] for d in r.json()["detail"]], r.text


def test_concurrent_requests_are_safe_and_equal_serial_answers(client, design):
    """16 requests from 8 threads at once (FastAPI runs the sync route in its thread pool, so
    the cached IPOPT objects are called concurrently; their locks keep the process alive)."""
    payloads = []
    for k in range(16):
        d = dict(design, inertia_x=design["inertia_x"] * (1 + 0.03 * k))
        cons = dict(REDISTRIBUTE) if k % 2 else {"max_removal_fraction_x": 0.1 + 0.01 * k,
                                                 "max_removal_fraction_y": 0.2,
                                                 "max_addition_x": 0.005,
                                                 "max_addition_y": 0.005}
        payloads.append({"design": d, "constraints": cons})
    serial = [_ok(client.post(URL, json=p))["epsilon_crit_after"] for p in payloads]
    with ThreadPoolExecutor(8) as pool:
        parallel = list(pool.map(lambda p: _ok(client.post(URL, json=p))["epsilon_crit_after"],
                                 payloads * 3))
    assert parallel == serial * 3


def test_committed_openapi_documents_the_route():
    spec = json.loads((Path(__file__).resolve().parent.parent / "openapi" / "openapi.json")
                      .read_text())
    op = spec["paths"][URL]["post"]
    assert op["operationId"] == "optimiseMass"
    schemas = spec["components"]["schemas"]
    for name in ("OptimiseMassRequest", "OptimiseMassResponse", "MassConstraintsIn"):
        for field, prop in schemas[name]["properties"].items():
            assert prop.get("description"), f"{name}.{field} has no description"
