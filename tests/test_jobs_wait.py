"""GET /v1/jobs/{id}?wait=... (long polling, bounded) and job ids that follow from an
Idempotency-Key: what lets a script (the README's `$ curl` examples) submit a job, wait for it
and read it without parsing ids out of responses."""

from __future__ import annotations

import time

import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.schemas import EXAMPLE_MODEL
from app.settings import Settings

SWEEP = {"kind": "sweep", "analysis": "plc", "base": {"model": EXAMPLE_MODEL},
         "axes": {"epsilon": {"start": 1e-5, "stop": 5e-5, "num": 5}}}


@pytest.fixture
def make(tmp_path):
    clients = []

    def _make(name: str = "jobs", **overrides) -> TestClient:
        c = TestClient(create_app(Settings(db_path=str(tmp_path / f"{name}.sqlite3"),
                                           **overrides)))
        c.__enter__()
        clients.append(c)
        return c

    yield _make
    for c in clients:
        c.__exit__(None, None, None)


def test_wait_answers_once_the_job_has_finished(make):
    """A job read with wait answers with status done (the same body as a later plain GET),
    not before."""
    c = make()
    job = c.post("/v1/jobs", json=SWEEP).json()
    assert job["status"] == "queued"
    r = c.get(f"/v1/jobs/{job['id']}", params={"wait": 60})
    assert r.status_code == 200 and r.json()["status"] == "done", r.text
    assert r.json()["progress"]["done"] == 5
    assert c.get(f"/v1/jobs/{job['id']}").json() == r.json()


def test_wait_on_a_running_job_answers_after_wait_with_the_job_as_it_stands(make):
    """A job that needs seconds (a 10^5-revolution finite-stiffness simulation) read with
    wait = 0.3 answers, unfinished, no sooner than 0.3 s."""
    c = make()
    item = {"model": EXAMPLE_MODEL, "periods": 100_000, "points": 10}
    job = c.post("/v1/jobs", json={"kind": "batch", "analysis": "simulate",
                                   "items": [item]}).json()
    t0 = time.monotonic()
    r = c.get(f"/v1/jobs/{job['id']}", params={"wait": 0.3})
    assert time.monotonic() - t0 >= 0.3
    assert r.status_code == 200 and r.json()["status"] in ("queued", "running"), r.text
    c.delete(f"/v1/jobs/{job['id']}")


@pytest.mark.parametrize("wait", ["61", "-1", "nan", "inf", "soon"])
def test_wait_out_of_bounds_is_a_422_naming_it(make, wait):
    c = make()
    job = c.post("/v1/jobs", json=SWEEP).json()
    r = c.get(f"/v1/jobs/{job['id']}", params={"wait": wait})
    assert r.status_code == 422, r.text
    assert r.json()["detail"][0]["field"] == "query.wait"


def test_an_idempotency_key_gives_a_known_id(make):
    """The same key and spec give the same id in any store (so a script knows it); another
    spec, another key or another API key give another; a resubmission gives the job (200)."""
    a, b = make("a"), make("b")
    key = {"Idempotency-Key": "readme-sweep"}
    ra, rb = a.post("/v1/jobs", json=SWEEP, headers=key), b.post("/v1/jobs", json=SWEEP, headers=key)
    assert ra.status_code == rb.status_code == 202
    assert ra.json()["id"] == rb.json()["id"]
    again = a.post("/v1/jobs", json=SWEEP, headers=key)
    assert again.status_code == 200 and again.json()["id"] == ra.json()["id"]
    other = b.post("/v1/jobs", json={**SWEEP, "sampling": "grid"}, headers={
        "Idempotency-Key": "another"})
    assert other.json()["id"] != ra.json()["id"]
    spec2 = {**SWEEP, "axes": {"epsilon": {"start": 1e-5, "stop": 5e-5, "num": 6}}}
    assert make("c").post("/v1/jobs", json=spec2, headers=key).json()["id"] != ra.json()["id"]
    keyed = make("d", api_keys=["k1"])
    r = keyed.post("/v1/jobs", json=SWEEP, headers={**key, "X-API-Key": "k1"})
    assert r.status_code == 202 and r.json()["id"] != ra.json()["id"]
    # without a key, ids stay random
    assert a.post("/v1/jobs", json=SWEEP).json()["id"] != a.post("/v1/jobs", json=SWEEP).json()["id"]
