"""The Dask executor: with GEAR_RATTLE_DASK_ADDRESS set, the same chunk functions run on a
distributed cluster (here a LocalCluster with one in-process worker) and give the same results
as the single-analysis routes and direct solver calls."""

from __future__ import annotations

import time

import numpy as np
import orjson
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.schemas import EXAMPLE_DESIGN, EXAMPLE_MODEL
from app.settings import Settings
from solver.model import Design
from solver.plc import analyse_plc

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as c:
        yield c


def _wait(c: TestClient, job_id: str, timeout: float = 60) -> dict:
    t0 = time.time()
    while time.time() - t0 < timeout:
        job = c.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in ("done", "failed", "cancelled"):
            return job
        time.sleep(0.02)
    raise AssertionError(job)


def test_dask_executor_runs_sweeps_and_batches(cluster, tmp_path):
    settings = Settings(db_path=str(tmp_path / "jobs.sqlite3"), dask_address=cluster.scheduler_address)
    with TestClient(create_app(settings)) as c:
        sweep = {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN}, "analysis": "plc",
                 "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 40},
                          "damping_y": {"start": 1e-4, "stop": 1e-3, "num": 50, "scale": "log"}},
                 "outputs": ["epsilon_crit", "silent"], "chunk_size": 300}
        job = _wait(c, c.post("/v1/jobs", json=sweep).json()["id"])
        assert job["status"] == "done" and job["progress"] == {
            "done": 2000, "total": 2000, "chunks_done": 7, "chunks_total": 7, "fraction": 1.0,
            "eta_seconds": 0.0}
        assert c.app.state.jobs.runner._executor.name == "dask"
        rows = [orjson.loads(x) for x in
                c.get(f"/v1/jobs/{job['id']}/results", params={"format": "ndjson"}).content.splitlines()]
        ecc, damp = np.meshgrid(np.linspace(1e-7, 3e-6, 40), np.geomspace(1e-4, 1e-3, 50),
                                indexing="ij")
        d = {k: np.full(2000, v) for k, v in EXAMPLE_DESIGN.items()}
        d.update(eccentricity=ecc.ravel(), damping_y=damp.ravel())
        direct = analyse_plc(Design(**d).to_model())
        assert [r["index"] for r in rows] == list(range(2000))
        assert [r["result"]["epsilon_crit"] for r in rows] == direct.epsilon_crit.tolist()
        assert [r["result"]["silent"] for r in rows] == direct.silent.tolist()

        items = [{"model": EXAMPLE_MODEL, "m_max": 1}, {"model": {"delta": 0.0}}]
        job = _wait(c, c.post("/v1/jobs", json={"kind": "batch", "analysis": "rattle",
                                                "items": items}).json()["id"])
        results = c.get(f"/v1/jobs/{job['id']}/results").json()["results"]
        assert results[0] == c.post("/v1/rattle", json=items[0]).json()
        assert "error" in results[1] and job["failed_items"] == 1
