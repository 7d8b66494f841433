"""Against a real uvicorn process on a free port (started by the live_server fixture)."""

from __future__ import annotations

import json
import socket
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from solver.model import Design
from solver.plc import analyse_plc

pytestmark = pytest.mark.slow


def test_live_healthz_and_plc_match_solver(live_server, design):
    with httpx.Client(base_url=live_server, timeout=30) as c:
        assert c.get("/healthz").json()["status"] == "ok"
        r = c.post("/v1/plc", json={"design": design})
        assert r.status_code == 200 and r.headers["content-type"] == "application/json"
        want = analyse_plc(Design(**design).to_model()).epsilon_crit
        assert r.json()["epsilon_crit"] == pytest.approx(want, rel=1e-12)


def test_live_concurrent_requests_all_answer(live_server, design, model):
    bodies = [{"design": design}, {"model": model}] * 20
    with httpx.Client(base_url=live_server, timeout=60) as c, ThreadPoolExecutor(8) as pool:
        results = list(pool.map(lambda b: c.post("/v1/plc", json=b), bodies))
    assert [r.status_code for r in results] == [200] * len(bodies)
    assert len({r.json()["epsilon_crit"] for r in results}) == 1  # same pump, same answer


def test_live_nan_and_malformed_json_are_422(live_server):
    with httpx.Client(base_url=live_server, timeout=30) as c:
        h = {"content-type": "application/json"}
        r = c.post("/v1/plc", content='{"model": {"delta": NaN, "kappa": 1, "beta": 1e-4, '
                                       '"epsilon": 0}}', headers=h)
        assert r.status_code == 422 and r.json()["detail"][0]["field"] == "model.delta"
        assert c.post("/v1/plc", content="{", headers=h).status_code == 422


def test_live_declared_oversized_body_is_413_without_upload(live_server):
    # Content-Length above GEAR_RATTLE_MAX_BODY_BYTES: refused before the body is sent
    host, port = live_server.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=30) as s:
        s.sendall(b"POST /v1/plc HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                  b"Content-Length: 999999999999\r\n\r\n")
        data = b""
        while chunk := s.recv(65536):  # the server closes the connection after a 413
            data += chunk
        head = data.decode()
    assert head.startswith("HTTP/1.1 413")
    body = json.loads(head.split("\r\n\r\n", 1)[1])
    assert body["detail"][0]["type"] == "body_too_large"


def test_live_batch_columnar(live_server):
    cols = {"delta": [1e-4] * 1000, "kappa": [1e3] * 1000, "beta": [1e-4] * 1000,
            "epsilon": [1e-5] * 1000}
    with httpx.Client(base_url=live_server, timeout=60) as c:
        out = c.post("/v1/batch", json={"analysis": "plc", "columns": cols}).json()
    assert out["count"] == 1000 and len(set(out["columns"]["epsilon_crit"])) == 1
