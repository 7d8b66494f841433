"""The attacks of issue 15, each against a live uvicorn (plus in-process isolation tests).

Two servers: ``hard`` with the default limits (two API keys, two job workers) and ``tight``
with small budgets, quotas and timeouts, so that each limit is reached with small inputs. The
sizes are the smallest that showed each defect before its fix (in seconds of a blocked event
loop, megabytes of a response, a 500 or a dropped connection).
"""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import httpx
import orjson
import pytest

from conftest import REPO, free_port

M = {"delta": 1.0e-4, "kappa": 1.0e3, "beta": 1.0e-4, "epsilon": 2.0e-5, "eta": 0.2}
D = {"inertia_x": 0.06, "inertia_y": 0.04, "damping_x": 2.5e-4, "damping_y": 2.5e-4,
     "mesh_stiffness": 5.0e7, "pitch_radius": 0.05, "backlash": 2.0e-5, "eccentricity": 1.0e-6,
     "speed_rpm": 3000.0}
JSON = {"content-type": "application/json"}
K1, K2 = {"x-api-key": "k1"}, {"x-api-key": "k2"}
POSTS = ["/v1/plc", "/v1/rattle", "/v1/report", "/v1/batch", "/v1/optimise/mass", "/v1/simulate",
         "/v1/jobs", "/v1/plots/existence", "/v1/plots/time-series", "/v1/plots/basins",
         "/v1/plots/sweep"]


@contextlib.contextmanager
def _server(tmp: Path, **env):
    port = free_port()
    full = {**os.environ, "GEAR_RATTLE_DB_PATH": str(tmp / "jobs.sqlite3"),
            "GEAR_RATTLE_API_KEYS": "k1,k2",
            **{f"GEAR_RATTLE_{k.upper()}": str(v) for k, v in env.items()}}
    proc = subprocess.Popen([sys.executable, "-m", "uvicorn", "app.main:app", "--host",
                             "127.0.0.1", "--port", str(port), "--log-level", "warning"],
                            cwd=REPO, env=full, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            if proc.poll() is not None:
                raise RuntimeError(proc.stderr.read().decode()[-2000:])
            with contextlib.suppress(httpx.HTTPError):
                if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                    break
            assert time.monotonic() < deadline, "uvicorn did not start"
            time.sleep(0.1)
        yield url, proc.pid, tmp / "jobs.sqlite3"
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@pytest.fixture(scope="module")
def hard(tmp_path_factory):
    with _server(tmp_path_factory.mktemp("hard"), offload_body_bytes=65536, jobs_workers=2,
                 jobs_max_running=2) as s:
        yield s


@pytest.fixture(scope="module")
def tight(tmp_path_factory):
    with _server(tmp_path_factory.mktemp("tight"), offload_body_bytes=65536, offload_workers=1,
                 max_large_bodies=2, large_body_wait_seconds=0.5, body_idle_timeout_seconds=3,
                 body_read_timeout_seconds=5, batch_budget_seconds=0.5,
                 jobs_quota_bytes=8_000_000, jobs_chunk_budget_seconds=1,
                 jobs_item_budget_factor=0.05, jobs_workers=1) as s:
        yield s


class Pinger:
    """GET /healthz every 20 ms in a thread; the longest answer time [s]."""

    def __init__(self, url: str):
        self.url, self.times, self._stop = url, [], threading.Event()
        self._t = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        with httpx.Client(timeout=30) as c:
            while not self._stop.is_set():
                t = time.perf_counter()
                assert c.get(self.url + "/healthz").status_code == 200
                self.times.append(time.perf_counter() - t)
                time.sleep(0.02)

    def __enter__(self):
        self._t.start()
        time.sleep(0.1)
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._t.join()


def _wait(url, job_id, headers, statuses=("done", "failed", "cancelled"), timeout=120) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        job = httpx.get(f"{url}/v1/jobs/{job_id}", headers=headers).json()
        if job["status"] in statuses:
            return job
        assert time.monotonic() < deadline, job
        time.sleep(0.2)


# --------------------------------------------------------------------------------------------
# 1. a small invalid request froze the server; 8. error bodies echoed large inputs


def test_many_invalid_values_get_a_small_422_while_healthz_answers(hard):
    url = hard[0]
    n = 300_000  # before: ~3 s of the event loop building 300000 errors, a 90 MB 422
    cols = {k: [v] * n for k, v in M.items()}
    cols["eta"] = [5.0] * n
    with Pinger(url) as p:
        r = httpx.post(url + "/v1/batch", content=orjson.dumps({"columns": cols}), headers=JSON,
                       timeout=60)
    assert r.status_code == 422 and len(r.content) < 5_000, (r.status_code, len(r.content))
    assert r.json()["detail"][0]["loc"] == ["body", "columns", "eta", 0]
    assert max(p.times) < 1.0, max(p.times)  # a liveness bound, generous for a shared machine


def test_sweep_with_many_bad_axis_values_is_one_small_422(hard):
    url = hard[0]
    spec = {"kind": "sweep", "base": {"model": M}, "axes": {"epsilon": {"values": ["x"] * 200_000}}}
    with Pinger(url) as p:
        r = httpx.post(url + "/v1/jobs", content=orjson.dumps(spec), headers={**JSON, **K1},
                       timeout=60)
    assert r.status_code == 422 and len(r.content) < 5_000
    assert r.json()["detail"][0]["field"].endswith("axes.epsilon.values.0")
    assert max(p.times) < 1.0, max(p.times)


def test_error_list_is_capped_at_100_plus_a_count(hard):
    body = {"model": M, **{f"unknown_{i}": 0 for i in range(200)}}
    r = httpx.post(hard[0] + "/v1/plc", json=body)
    detail = r.json()["detail"]
    assert r.status_code == 422 and len(detail) == 101
    assert detail[-1]["type"] == "too_many_errors" and detail[-1]["value"] == 200
    assert all(d["type"] == "extra_forbidden" for d in detail[:100])


def test_an_object_with_thousands_of_keys_is_one_422(hard):
    body = {"model": M, **{f"k{i}": 0 for i in range(20_000)}}
    r = httpx.post(hard[0] + "/v1/plc", json=body)
    assert r.status_code == 422 and len(r.content) < 2_000
    assert "at most 256 keys" in r.json()["detail"][0]["rule"]


def test_a_huge_unknown_key_and_a_huge_job_id_are_not_echoed(hard):
    url = hard[0]
    r = httpx.post(url + "/v1/plc", json={"model": M, "k" * 1_000_000: 1}, timeout=60)
    assert r.status_code == 422 and len(r.content) < 3_000, len(r.content)
    r = httpx.get(url + "/v1/jobs/" + "j" * 60_000, headers=K1)
    assert r.status_code == 404 and len(r.content) < 3_000, len(r.content)


# --------------------------------------------------------------------------------------------
# 5. a lone surrogate was a 500 and dropped the connection


@pytest.mark.parametrize("path", POSTS)
def test_lone_surrogate_is_422_and_the_connection_stays_usable(hard, path):
    with httpx.Client(base_url=hard[0], headers=K1) as c:
        r = c.post(path, content=b'{"model": "\\ud800"}', headers=JSON)
        assert r.status_code == 422, r.text
        assert r.json()["detail"][0]["type"] == "string_unicode"
        assert c.get("/healthz").status_code == 200  # the same keep-alive connection


# --------------------------------------------------------------------------------------------
# 6. and 11. job items validated as batch items; JSON consistency


def test_job_items_are_validated_like_batch_items_before_storing(hard):
    url = hard[0]
    text = ('{"kind": "batch", "analysis": "plc", "items": [{"model": %s}, {"model": {"delta": 1%s, '
            '"kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5}}, {"model": {"delta": NaN, "kappa": 1e3, '
            '"beta": 1e-4, "epsilon": 2e-5}}]}') % (orjson.dumps(M).decode(), "0" * 400)
    r = httpx.post(url + "/v1/jobs", content=text, headers={**JSON, **K1})
    assert r.status_code == 202, r.text
    assert _wait(url, r.json()["id"], K1)["status"] == "done"
    res = httpx.get(f"{url}/v1/jobs/{r.json()['id']}/results", headers=K1).json()["results"]
    assert res[0]["epsilon_crit"] > 0
    assert res[1]["error"]["field"] == "model.delta"
    assert res[2]["error"]["field"] == "model.delta" and res[2]["error"]["value"] == "NaN"


@pytest.mark.parametrize("path", ["/v1/batch", "/v1/jobs"])
def test_deep_nesting_is_422_on_batch_and_jobs_alike(hard, path):
    deep = "[" * 300 + "]" * 300
    text = '{"kind": "batch", "analysis": "plc", "items": [%s]}' % deep
    if path == "/v1/batch":
        text = '{"analysis": "plc", "items": [%s]}' % deep
    r = httpx.post(hard[0] + path, content=text, headers={**JSON, **K1})
    assert r.status_code == 422 and "nesting deeper than 64" in r.json()["detail"][0]["rule"]


def test_duplicate_keys_and_5000_digit_integers_are_422(hard):
    url = hard[0]
    r = httpx.post(url + "/v1/plc", headers=JSON,
                   content=b'{"model": {"delta": 1e-4, "delta": 2e-4, "kappa": 1e3, "beta": 1e-4,'
                           b' "epsilon": 2e-5}}')
    assert r.status_code == 422 and r.json()["detail"][0]["type"] == "duplicate_key"
    r = httpx.post(url + "/v1/plc", headers=JSON,
                   content=b'{"model": {"delta": 1' + b"0" * 5000 + b'}}')
    assert r.status_code == 422, r.status_code


def test_idempotency_key_reused_with_another_spec_is_409(hard):
    url = hard[0]
    spec = {"kind": "batch", "analysis": "plc", "items": [{"model": M}]}
    h = {**K1, "idempotency-key": "same-key"}
    first = httpx.post(url + "/v1/jobs", json=spec, headers=h)
    again = httpx.post(url + "/v1/jobs", json=spec, headers=h)
    assert first.status_code == 202 and again.status_code == 200
    assert again.json()["id"] == first.json()["id"]
    spec["items"][0]["model"] = {**M, "eta": 0.3}
    other = httpx.post(url + "/v1/jobs", json=spec, headers=h)
    assert other.status_code == 409 and first.json()["id"] in other.json()["detail"][0]["rule"]


# --------------------------------------------------------------------------------------------
# 7. extreme floats


@pytest.mark.parametrize("margin", [5e-324, 1e-300, 1.7e308])
def test_extreme_target_margin_is_answered_not_500(hard, margin):
    r = httpx.post(hard[0] + "/v1/optimise/mass", timeout=60,
                   json={"design": D, "objective": "min_modification", "target_margin": margin})
    assert r.status_code in (200, 422), r.text


# --------------------------------------------------------------------------------------------
# 2. cancel stops running chunks; fair scheduling across keys


def _cpu_ticks(root: int) -> int:
    """utime + stime of every descendant of process ``root`` [clock ticks]."""
    parent, ticks = {}, {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                stat = Path(f"/proc/{d}/stat").read_text()
            except OSError:
                continue
            fields = stat.rsplit(")", 1)[1].split()
            parent[int(d)] = int(fields[1])
            ticks[int(d)] = int(fields[11]) + int(fields[12])
    total = 0
    for pid in ticks:
        p = pid
        while p in parent and p != root and p > 1:
            p = parent[p]
        if p == root and pid != root:
            total += ticks[pid]
    return total


def _cpu_cores(root: int, seconds: float = 1.0) -> float:
    a = _cpu_ticks(root)
    time.sleep(seconds)
    return (_cpu_ticks(root) - a) / os.sysconf("SC_CLK_TCK") / seconds


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_cancel_stops_running_workers_and_another_key_is_served(hard):
    url, pid, db = hard
    long_item = {"model": {**M, "kappa": 1e5}, "stiffness": "finite", "periods": 15_000,
                 "transient_periods": 15_000, "points": 2}  # ~8 s each
    ids = []
    for _ in range(2):
        r = httpx.post(url + "/v1/jobs", headers=K1, json={
            "kind": "batch", "analysis": "simulate", "items": [long_item] * 4, "chunk_size": 1})
        assert r.status_code == 202, r.text
        ids.append(r.json()["id"])
    for job_id in ids:
        _wait(url, job_id, K1, ("running",))
    time.sleep(1.0)
    # another key's one-item job is served while key 1's long jobs hold both workers
    r = httpx.post(url + "/v1/jobs", headers=K2,
                   json={"kind": "batch", "analysis": "plc", "items": [{"model": M}]})
    assert _wait(url, r.json()["id"], K2, timeout=60)["status"] == "done"
    assert all(httpx.get(f"{url}/v1/jobs/{i}", headers=K1).json()["status"] == "running"
               for i in ids)
    # the workers computing key 1's chunks (their marker files name them)
    running = Path(str(db) + "-running")
    workers = {int(p.read_text()) for p in running.iterdir() if p.read_text().strip()}
    assert len(workers) == 2 and _cpu_cores(pid) > 0.1
    for job_id in ids:
        assert httpx.delete(f"{url}/v1/jobs/{job_id}", headers=K1).json()["status"] == "cancelled"
    time.sleep(4.0)
    assert not any(_alive(w) for w in workers)  # stopped, not left to finish their chunks
    # back to idle: the killed workers' chunks (~8 s each, 8 of them) do not run on. The
    # replacement pool's start-up (a forkserver importing the solver) costs a few CPU seconds
    # that, on a loaded CI machine, can reach past the first second window: poll for an idle
    # second within 20 s, well short of the ~60 CPU seconds the cancelled chunks would take.
    deadline = time.monotonic() + 20.0
    while (load := _cpu_cores(pid)) >= 0.2:
        assert time.monotonic() < deadline, load


def test_chunk_past_its_budget_is_stopped_and_its_items_carry_the_error(tight):
    url = tight[0]
    item = {"model": {**M, "kappa": 1e5}, "stiffness": "finite", "periods": 50_000,
            "transient_periods": 50_000, "points": 2}  # ~30 s; the chunk budget is 1 + 2 s
    r = httpx.post(url + "/v1/jobs", headers=K1, json={
        "kind": "batch", "analysis": "simulate", "items": [item], "chunk_size": 1})
    marker = Path(str(tight[2]) + "-running") / f"{r.json()['id']}.0"
    deadline = time.monotonic() + 60  # the worker pool starts first
    while not marker.exists():
        assert time.monotonic() < deadline
        time.sleep(0.1)
    t = time.monotonic()  # the chunk started
    job = _wait(url, r.json()["id"], K1, timeout=60)
    assert job["status"] == "done" and job["failed_items"] == 1
    assert time.monotonic() - t < 12
    res = httpx.get(f"{url}/v1/jobs/{job['id']}/results", headers=K1).json()["results"]
    assert res[0]["error"]["rule"].startswith("budget_exceeded")


# --------------------------------------------------------------------------------------------
# 9. rattle/report batches have a wall-clock budget


def test_rattle_batch_stops_at_its_budget_with_the_rest_as_errors(tight):
    # rattle items run vectorised in chunks (~1 ms each): enough of them to exceed 0.5 s
    items = [{"model": {**M, "eta": 0.1 + 1e-3 * i}, "m_max": 20} for i in range(600)]
    t = time.monotonic()
    r = httpx.post(tight[0] + "/v1/batch", json={"analysis": "rattle", "items": items},
                   timeout=120)
    assert r.status_code == 200
    results = r.json()["results"]
    late = [x for x in results if "error" in x and x["error"]["rule"].startswith("budget_exceeded")]
    assert late and "orbits" in results[0]
    assert len(late) + sum("orbits" in x for x in results) == len(items)
    assert time.monotonic() - t < 15


# --------------------------------------------------------------------------------------------
# 3. disk quotas and space reclaimed after purges


def _store_bytes(path: Path) -> int:
    return sum(p.stat().st_size for p in (path, Path(str(path) + "-wal")) if p.exists())


def test_quota_refuses_jobs_before_work_and_purges_give_space_back(tight):
    url, _, db = tight
    big = {"kind": "sweep", "base": {"model": M}, "analysis": "plc",
           "axes": {"epsilon": {"start": 1e-6, "stop": 1e-4, "num": 1000},
                    "delta": {"start": 1e-5, "stop": 1e-3, "num": 1000}}}
    r = httpx.post(url + "/v1/jobs", headers=K2, json=big)  # 10^6 samples: ~160 MB alone
    assert r.status_code == 413 and r.json()["detail"][0]["type"] == "quota_exceeded"
    small = {**big, "axes": {"epsilon": {"start": 1e-6, "stop": 1e-4, "num": 150},
                             "delta": {"start": 1e-5, "stop": 1e-3, "num": 150}}}
    ids = []
    while True:
        r = httpx.post(url + "/v1/jobs", headers=K2, json=small)
        if r.status_code != 202:
            break
        ids.append(r.json()["id"])
        assert len(ids) < 5
    assert r.status_code == 429 and "quota" in r.json()["detail"][0]["rule"]
    assert ids
    for job_id in ids:
        assert _wait(url, job_id, K2)["status"] == "done"
    r = httpx.post(url + "/v1/jobs", headers=K1, json=small)  # the quota is per key
    assert r.status_code == 202 and _wait(url, r.json()["id"], K1)["status"] == "done"
    full = _store_bytes(db)
    for job_id in ids:
        httpx.delete(f"{url}/v1/jobs/{job_id}?purge=true", headers=K2)
    deadline = time.monotonic() + 10
    while _store_bytes(db) >= full - 0.5 * len(ids) * 3_000_000:  # ~3.6 MB per job
        assert time.monotonic() < deadline, (full, _store_bytes(db))
        time.sleep(0.2)


# --------------------------------------------------------------------------------------------
# 10. body-read timeout and the cap on large bodies


def _stalled_upload(url: str, declared: int, sent: int) -> socket.socket:
    host, port = url.removeprefix("http://").split(":")
    s = socket.create_connection((host, int(port)))
    s.sendall(b"POST /v1/plc HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
              b"Content-Length: %d\r\n\r\n" % declared + b" " * sent)
    return s


def _response_of(s: socket.socket, timeout: float) -> bytes:
    s.settimeout(timeout)
    data = b""
    with contextlib.suppress(socket.timeout, ConnectionError):
        while b"\r\n\r\n" not in data:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
    return data


def test_stalled_uploads_time_out_and_large_bodies_are_capped(tight):
    url = tight[0]
    t = time.monotonic()
    held = [_stalled_upload(url, 10_000_000, 100_000) for _ in range(2)]  # both large slots
    time.sleep(0.3)
    third = httpx.post(url + "/v1/plc", content=b" " * 200_000, headers=JSON)
    assert third.status_code == 429 and third.headers["retry-after"]
    for s in held:
        head = _response_of(s, 10)
        assert head.startswith(b"HTTP/1.1 408"), head[:100]
        s.close()
    assert time.monotonic() - t < 8
    assert httpx.post(url + "/v1/plc", json={"model": M}).status_code == 200


# --------------------------------------------------------------------------------------------
# 4. isolation of a failing item (the solver monkeypatched to raise for one item)


def test_a_raising_item_of_a_batch_carries_its_error_and_the_others_are_computed(monkeypatch):
    from fastapi.testclient import TestClient

    from app import service
    from app.main import create_app
    from app.settings import Settings

    import solver.orbits

    real_orbits, real_plc = solver.orbits.rattle_orbits, service.analyse_plc

    def orbits(m, m_max):
        if abs(float(m.eta) - 0.3) < 1e-12:
            raise ZeroDivisionError("float division by zero")
        return real_orbits(m, m_max=m_max)

    def plc(m):
        import numpy as np

        if np.any(np.isclose(np.asarray(m.eta), 0.3)):
            raise ZeroDivisionError("float division by zero")
        return real_plc(m)

    # service imports rattle_orbits lazily (or at module level in older builds): patch both
    monkeypatch.setattr(solver.orbits, "rattle_orbits", orbits)
    monkeypatch.setattr(service, "rattle_orbits", orbits, raising=False)
    monkeypatch.setattr(service, "analyse_plc", plc)
    real_batch = solver.orbits.rattle_orbits_batch

    def orbits_batch(ms, m_max=4, p111=True):   # the vectorised rattle/report path, same defect
        import numpy as np

        if np.any(np.isclose(np.asarray(ms.eta), 0.3)):
            raise ZeroDivisionError("float division by zero")
        return real_batch(ms, m_max=m_max, p111=p111)

    monkeypatch.setattr(solver.orbits, "rattle_orbits_batch", orbits_batch)
    items = [{"model": {**M, "eta": eta}} for eta in (0.2, 0.3, 0.1)]
    with TestClient(create_app(Settings()), raise_server_exceptions=False) as c:
        for analysis in ("plc", "rattle", "report"):
            r = c.post("/v1/batch", json={"analysis": analysis, "items": items})
            assert r.status_code == 200, (analysis, r.text[:300])
            res = r.json()["results"]
            assert "ZeroDivisionError" in res[1]["error"]["rule"]
            assert "error" not in res[0] and "error" not in res[2]
            assert r.json()["failed"] == 1


def test_a_raising_item_of_a_job_chunk_carries_its_error(monkeypatch):
    from app import service
    from app.jobs import work
    from app.settings import Settings

    import solver.orbits

    real = solver.orbits.rattle_orbits

    def orbits(m, m_max):
        if abs(float(m.eta) - 0.3) < 1e-12:
            raise RuntimeError("solver defect")
        return real(m, m_max=m_max)

    monkeypatch.setattr(solver.orbits, "rattle_orbits", orbits)
    monkeypatch.setattr(service, "rattle_orbits", orbits, raising=False)
    items = [{"model": {**M, "eta": eta}} for eta in (0.2, 0.3)]
    data, count, failed = work.batch_chunk("rattle", items, Settings())
    rows = orjson.loads(data)["rows"]
    assert (count, failed) == (2, 1)
    assert "orbits" in rows[0] and "RuntimeError: solver defect" in rows[1]["error"]["rule"]
    data, count, failed = work.sweep_chunk("rattle", "model", M, {}, None,
                                           {"eta": [0.2, 0.3]}, 0, Settings())
    rows = orjson.loads(data)["rows"]
    assert failed == 1 and "error" in rows[1]["result"] and "orbits" in rows[0]["result"]


def test_batch_job_items_are_stored_per_chunk_not_in_the_spec(tmp_path):
    """The runner (a thread of the server) reads a job's spec on every start: 10^6 items in it
    were a second of parsing with the GIL held; each chunk's items are stored on their own."""
    from fastapi.testclient import TestClient

    from app.jobs import service
    from app.main import create_app
    from app.settings import Settings

    app = create_app(Settings(db_path=str(tmp_path / "j.sqlite3"), jobs_workers=1))
    items = [{"model": {**M, "eta": 0.01 * i}} for i in range(5)] + [{"model": "\u00e9"}]
    with TestClient(app) as c:
        r = c.post("/v1/jobs", json={"kind": "batch", "items": items, "chunk_size": 4})
        job_id = r.json()["id"]
        store = service.jobs_of(app).store
        assert "items" not in store.spec(job_id) and store.spec(job_id)["items_stored"]
        assert store.items(job_id, 0) == items[:4] and len(store.items(job_id, 1)) == 2
        assert store.items(job_id, 1)[0] == items[4]
        assert set(store.items(job_id, 1)[1]) == {"__item_error__"}  # the invalid one: its error
        deadline = time.monotonic() + 120
        while c.get(f"/v1/jobs/{job_id}").json()["status"] != "done":
            assert time.monotonic() < deadline
            time.sleep(0.2)
        res = c.get(f"/v1/jobs/{job_id}/results").json()["results"]
        assert [x["model"]["eta"] for x in res[:5]] == [0.01 * i for i in range(5)]
        assert res[5]["error"]["field"] == "model"
