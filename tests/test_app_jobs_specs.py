"""Bounds of the job specs (app/jobs/specs.py) that schemathesis-style fuzzing found: a
schema-valid spec is stored or refused with a 4xx naming field, value and rule, never a 500."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.schemas import EXAMPLE_MODEL
from app.settings import Settings

SWEEP = {"kind": "sweep", "base": {"model": EXAMPLE_MODEL},
         "axes": {"epsilon": {"start": 1e-6, "stop": 1e-4}}, "sampling": "random", "samples": 3}


@pytest.fixture
def client(tmp_path):
    with TestClient(create_app(Settings(db_path=str(tmp_path / "jobs.sqlite3"), jobs_workers=1)),
                    raise_server_exceptions=False) as c:
        yield c


@pytest.mark.parametrize("seed", [2**53, 2**63])
def test_sweep_seed_beyond_the_maximum_is_a_422_naming_seed(client, seed):
    """The store keeps the seed as a 64-bit SQLite integer; 2**63 was accepted by the schema
    and failed on insert (500). The schema's maximum is now 2**53 - 1, exact in every JSON
    client."""
    r = client.post("/v1/jobs", json={**SWEEP, "seed": seed})
    assert r.status_code == 422, r.text
    (d,) = [d for d in r.json()["detail"] if d["type"] == "less_than_equal"]
    # integers beyond 64 bits are echoed as their digits (app/errors.py)
    assert d["field"] == "sweep.seed" and d["value"] in (seed, str(seed))
    assert "9007199254740991" in d["rule"]
    schema = client.get("/openapi.json").json()["components"]["schemas"]["SweepJobSpec"]
    assert schema["properties"]["seed"]["maximum"] == 2**53 - 1


def test_sweep_seed_at_the_maximum_is_stored_and_echoed(client):
    r = client.post("/v1/jobs", json={**SWEEP, "seed": 2**53 - 1})
    assert r.status_code == 202, r.text
    job = client.get(f"/v1/jobs/{r.json()['id']}")
    assert job.status_code == 200 and job.json()["seed"] == 2**53 - 1
    client.delete(f"/v1/jobs/{r.json()['id']}")
