"""Jobs survive a crash: kill -9 of a live uvicorn mid-job, restart on the same store, the job
completes with every item exactly once and equal to direct solver calls. Also the
``gear-rattle batch`` CLI, locally and against the live server."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import httpx
import numpy as np
import orjson
import pytest

from app.schemas import EXAMPLE_DESIGN
from solver.model import Design
from solver.plc import analyse_plc

from tests.conftest import REPO, free_port

pytestmark = pytest.mark.slow

N_ECC, N_SPEED = 100, 1000
BIG = {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN}, "analysis": "plc",
       "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": N_ECC},
                "speed_rpm": {"start": 1000.0, "stop": 6000.0, "num": N_SPEED}},
       "outputs": ["epsilon_crit", "silent"], "chunk_size": 500}
SMALL = {"kind": "batch", "analysis": "plc",
         "items": [{"design": {**EXAMPLE_DESIGN, "eccentricity": e}} for e in (1e-7, 1e-6, 1e-5)]}


def start_server(db: str, port: int) -> subprocess.Popen:
    env = {**os.environ, "GEAR_RATTLE_DB_PATH": db, "GEAR_RATTLE_JOBS_WORKERS": "2"}
    env.pop("GEAR_RATTLE_DASK_ADDRESS", None)
    proc = subprocess.Popen([sys.executable, "-m", "uvicorn", "app.main:app", "--host",
                             "127.0.0.1", "--port", str(port), "--log-level", "warning"],
                            cwd=REPO, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while True:
        if proc.poll() is not None:
            raise RuntimeError(f"uvicorn exited: {proc.stderr.read().decode()[-2000:]}")
        try:
            if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                return proc
        except httpx.HTTPError:
            pass
        if time.monotonic() > deadline:
            proc.kill()
            raise RuntimeError("uvicorn did not answer within 60 s")
        time.sleep(0.05)


def stop_server(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def wait_done(url: str, job_id: str, timeout: float = 60) -> dict:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        job = httpx.get(f"{url}/v1/jobs/{job_id}").json()
        if job["status"] in ("done", "failed", "cancelled"):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not finish: {job}")


def ndjson(url: str, job_id: str) -> list[dict]:
    r = httpx.get(f"{url}/v1/jobs/{job_id}/results", headers={"Accept": "application/x-ndjson"},
                  timeout=60)
    assert r.status_code == 200
    return [orjson.loads(x) for x in r.content.splitlines()]


def direct_big() -> tuple[np.ndarray, np.ndarray]:
    ecc, speed = np.meshgrid(np.linspace(1e-7, 3e-6, N_ECC), np.linspace(1000.0, 6000.0, N_SPEED),
                             indexing="ij")
    d = {k: np.full(ecc.size, v) for k, v in EXAMPLE_DESIGN.items()}
    d.update(eccentricity=ecc.ravel(), speed_rpm=speed.ravel())
    res = analyse_plc(Design(**d).to_model())
    return res.epsilon_crit, res.silent


@pytest.fixture(scope="module")
def restarted(tmp_path_factory):
    """A live server killed with SIGKILL in the middle of a job, then started again on the same
    store; yields what the test needs to check, the restarted server stays up for the CLI test."""
    db = str(tmp_path_factory.mktemp("crash") / "jobs.sqlite3")
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    proc = start_server(db, port)
    try:
        small = httpx.post(f"{url}/v1/jobs", json=SMALL).json()
        small_before = wait_done(url, small["id"])
        small_results = httpx.get(f"{url}/v1/jobs/{small['id']}/results").json()["results"]
        job = httpx.post(f"{url}/v1/jobs", json=BIG).json()
        while httpx.get(f"{url}/v1/jobs/{job['id']}").json()["progress"]["done"] == 0:
            time.sleep(0.005)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    finally:
        stop_server(proc)
    with sqlite3.connect(db) as con:
        at_kill = con.execute("SELECT status, done FROM jobs WHERE id = ?", (job["id"],)).fetchone()
    proc = start_server(db, port)  # same store: the runner picks the job up again
    try:
        yield {"url": url, "db": db, "job": job, "at_kill": at_kill, "small": small,
               "small_before": small_before, "small_results": small_results}
    finally:
        stop_server(proc)


def test_kill_9_mid_job_then_restart_resumes_without_loss_or_duplicates(restarted):
    url, job = restarted["url"], restarted["job"]
    assert job["progress"]["chunks_total"] == 200
    status, done = restarted["at_kill"]
    assert status == "running" and 0 < done < N_ECC * N_SPEED, (status, done)  # killed mid-job
    small = restarted["small"]["id"]  # a job done before the crash is intact
    assert httpx.get(f"{url}/v1/jobs/{small}").json() == restarted["small_before"]
    assert httpx.get(f"{url}/v1/jobs/{small}/results").json()["results"] == \
        restarted["small_results"]
    final = wait_done(url, job["id"])
    assert final["status"] == "done" and final["progress"]["done"] == N_ECC * N_SPEED
    assert final["progress"]["chunks_done"] == 200
    rows = ndjson(url, job["id"])
    assert [r["index"] for r in rows] == list(range(N_ECC * N_SPEED))  # none missing or twice
    ec, silent = direct_big()
    assert [r["result"]["epsilon_crit"] for r in rows] == ec.tolist()
    assert [r["result"]["silent"] for r in rows] == silent.tolist()
    with sqlite3.connect(restarted["db"]) as con:
        n, items = con.execute("SELECT COUNT(*), SUM(count) FROM chunks WHERE job_id = ?",
                               (job["id"],)).fetchone()
    assert (n, items) == (200, N_ECC * N_SPEED)


def run_cli(capsysbinary, *args: str) -> tuple[int, bytes, bytes]:
    from app.cli import main

    code = main(list(args))
    out, err = capsysbinary.readouterr()
    return code, out, err


def test_cli_batch_local_and_on_a_server_give_the_same_results(tmp_path, capsysbinary, restarted):
    spec = {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN}, "analysis": "plc",
            "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 50},
                     "inertia_y": {"values": [0.03, 0.04]}},
            "outputs": ["epsilon_crit", "margin", "silent"], "chunk_size": 16}
    f = tmp_path / "sweep.json"
    f.write_text(json.dumps(spec))
    local = tmp_path / "local.ndjson"
    code, _, err = run_cli(capsysbinary, "batch", str(f), "-o", str(local))
    assert code == 0 and b"100/100" in err, err
    url = restarted["url"]
    remote = tmp_path / "remote.ndjson"
    code, _, err = run_cli(capsysbinary, "batch", str(f), "-o", str(remote), "--server", url,
                           "--poll", "0.05")
    assert code == 0 and b"100/100" in err, err
    server_rows = ndjson(url, httpx.get(f"{url}/v1/jobs").json()["jobs"][0]["id"])
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**spec, "axes": {"nope": {"values": [1.0]}}}))
    code, out, _ = run_cli(capsysbinary, "batch", str(bad), "--server", url)
    assert code == 1 and json.loads(out)["detail"][0]["field"] == "axes.nope"
    lines = [orjson.loads(x) for x in local.read_bytes().splitlines()]
    assert len(lines) == 100
    assert lines == [orjson.loads(x) for x in remote.read_bytes().splitlines()] == server_rows
    code, out, _ = run_cli(capsysbinary, "batch", str(bad), "-o", str(tmp_path / "x.ndjson"))
    assert code == 1 and json.loads(out)["detail"][0]["field"] == "axes.nope"
    # a plain POST /v1/batch body still runs as before
    plain = tmp_path / "plain.json"
    plain.write_text(json.dumps({"analysis": "plc", "items": [{"design": EXAMPLE_DESIGN}]}))
    code, out, _ = run_cli(capsysbinary, "batch", str(plain))
    assert code == 0 and json.loads(out)["count"] == 1
