"""`envelope` as a job analysis (app/jobs registry): a sweep screens designs for their worst-case
margin in one job, each result equal to POST /v1/envelope of that design; a batch job too, with
an invalid item's own error."""

import time

import orjson
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.schemas import EXAMPLE_DESIGN
from app.settings import Settings

OPTIONS = {"speed_rpm": [1000.0, 30000.0], "drag_law": {"exponent": 1.0}, "points": 0,
           "eccentricity_distribution": {"kind": "rayleigh", "scale": 8e-7}}


@pytest.fixture
def client(tmp_path):
    with TestClient(create_app(Settings(db_path=str(tmp_path / "jobs.sqlite3")))) as c:
        yield c


def _wait(c, job_id, timeout=240.0):
    t0 = time.time()
    while time.time() - t0 < timeout:
        job = c.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in ("done", "failed", "cancelled"):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} not finished: {job}")


def _rows(c, job_id):
    r = c.get(f"/v1/jobs/{job_id}/results", params={"format": "ndjson"})
    return [orjson.loads(line) for line in r.content.splitlines()]


def test_sweep_screens_designs_for_their_worst_case_margin(client):
    """A Sobol sweep of 300 designs over inertia_x, damping_y and mesh_stiffness: every row's
    worst point and probability equal POST /v1/envelope of that design (rel. 1e-13)."""
    spec = {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN}, "analysis": "envelope",
            "axes": {"inertia_x": {"start": 0.03, "stop": 0.09},
                     "damping_y": {"start": 1.5e-4, "stop": 3.5e-4},
                     "mesh_stiffness": {"start": 2e7, "stop": 8e7}},
            "sampling": "sobol", "samples": 300, "seed": 4, "options": OPTIONS,
            "outputs": ["worst", "rattle_speeds", "probability_silent", "silent_everywhere"]}
    r = client.post("/v1/jobs", json=spec)
    assert r.status_code == 202, r.text
    job = _wait(client, r.json()["id"])
    assert job["status"] == "done" and job["failed_items"] == 0
    rows = _rows(client, job["id"])
    assert len(rows) == 300
    for row in rows[::37]:
        body = {"design": {**EXAMPLE_DESIGN, **row["inputs"]}, **OPTIONS}
        ref = client.post("/v1/envelope", json=body).json()
        res = row["result"]
        assert set(res) == {"worst", "rattle_speeds", "probability_silent", "silent_everywhere"}
        assert res["worst"]["eccentricity_crit"] == pytest.approx(ref["worst"]["eccentricity_crit"], rel=1e-13)
        assert res["worst"]["speed_rpm"] == pytest.approx(ref["worst"]["speed_rpm"], rel=1e-13)
        assert res["probability_silent"] == pytest.approx(ref["probability_silent"], rel=1e-12)
        assert len(res["rattle_speeds"]) == len(ref["rattle_speeds"])


def test_batch_job_of_envelopes_with_an_invalid_item(client):
    items = [{"design": EXAMPLE_DESIGN, **OPTIONS},
             {"design": {**EXAMPLE_DESIGN, "inertia_x": 0.08}, **OPTIONS, "points": 11},
             {"design": EXAMPLE_DESIGN, **OPTIONS, "speed_rpm": [3000.0, 1000.0]}]
    r = client.post("/v1/jobs", json={"kind": "batch", "analysis": "envelope", "items": items})
    assert r.status_code == 202, r.text
    job = _wait(client, r.json()["id"])
    assert job["status"] == "done" and job["failed_items"] == 1
    rows = _rows(client, job["id"])
    results = [row.get("result", row) for row in rows]
    for item, res in zip(items[:2], results[:2]):
        ref = client.post("/v1/envelope", json=item).json()
        assert res["worst"] == pytest.approx(ref["worst"], rel=1e-13)
        assert len(res["curve"]["speed_rpm"]) == len(ref["curve"]["speed_rpm"])
    assert "error" in str(rows[2])


def test_an_envelope_sweep_needs_a_design_base(client):
    spec = {"kind": "sweep", "base": {"model": {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 1e-5}},
            "analysis": "envelope", "axes": {"delta": {"values": [1e-4, 2e-4]}}, "options": OPTIONS}
    r = client.post("/v1/jobs", json=spec)
    assert r.status_code == 422
