"""HTTP benchmark of the gear-rattle service against a live uvicorn (prints figures, asserts nothing).

    python3 -m uv run --frozen python benchmarks/bench_http.py [--requests 2000] [--url URL]

Without --url it starts ``uvicorn app.main:app`` on a free port (one worker) and stops it at
the end. Figures:

- GET /healthz (trivial baseline) and POST /v1/plc on the same server in the same run:
  requests/s over one keep-alive connection, p50/p99 latency, and the ratio plc / healthz
  (target >= 0.7), twice: with an httpx client (what a Python script sees: the client's own
  cost, larger for a POST with a body than for a GET, is part of every figure) and with a raw
  keep-alive socket that writes prebuilt requests and reads each response by its
  Content-Length (what the server itself costs; the client then takes ~10 us a request);
- POST /v1/batch with 10^4 designs as items, end to end (client encode + request + decode),
  target <= 0.3 s;
- POST /v1/batch columnar with 10^5 designs, end to end, target <= 1 s;
- POST /v1/batch columnar with 10^6 designs end to end in Apache Arrow IPC (the client builds
  the Arrow stream from numpy arrays, posts it, reads the Arrow answer into numpy arrays; target
  < 1 s) beside the same request in JSON (orjson encode, post, orjson decode, numpy arrays) in
  the same run, with the ratio and each path's parts (client encode, request, client decode);
  the Arrow request twice: with httpx (the answer read whole, then decoded) and with the
  standard library's http.client, pyarrow reading the answer's record batches from the socket
  as the server streams them (answers above 131072 rows are sent one record batch per slice
  of rows as each is computed, app/routes/batch.py).
  A 10^6-row design_columns body is 72 MB in Arrow (170 MB in JSON), above the default 64 MiB
  GEAR_RATTLE_MAX_BODY_BYTES: the server this script starts gets 512 MiB (--url: set it there);
- GET /healthz latency (p50, max) from another process while one 10^6-row Arrow batch runs
  (it is computed in a thread of the server process: the event loop must stay responsive).
"""

from __future__ import annotations

import argparse
import os
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

import httpx
import numpy as np
import orjson
import pyarrow as pa

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from app.bulk import Parts  # noqa: E402  (the server's zero-copy IPC sink, reused here)

REPO = Path(__file__).resolve().parent.parent
DESIGN = {"inertia_x": 0.06, "inertia_y": 0.04, "damping_x": 2.5e-4, "damping_y": 2.5e-4,
          "mesh_stiffness": 5.0e7, "pitch_radius": 0.05, "backlash": 2.0e-5,
          "eccentricity": 1.0e-6, "speed_rpm": 3000.0}
MODEL = {"delta": 1.0e-4, "kappa": 1.0e3, "beta": 1.0e-4, "epsilon": 2.0e-5, "eta": 0.2}


def random_designs(n: int, seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {"inertia_x": rng.uniform(0.01, 0.1, n), "inertia_y": rng.uniform(0.01, 0.1, n),
            "damping_x": rng.uniform(1e-4, 1e-3, n), "damping_y": rng.uniform(1e-4, 1e-3, n),
            "mesh_stiffness": rng.uniform(1e7, 1e9, n), "pitch_radius": rng.uniform(0.02, 0.1, n),
            "backlash": rng.uniform(1e-5, 1e-4, n), "eccentricity": rng.uniform(0, 2e-5, n),
            "speed_rpm": rng.uniform(1000, 6000, n)}


def start_server() -> tuple[subprocess.Popen, str]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen([sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1",
                             "--port", str(port), "--log-level", "warning"], cwd=REPO,
                            env={**os.environ, "GEAR_RATTLE_MAX_BODY_BYTES": str(512 << 20)})
    url = f"http://127.0.0.1:{port}"
    for _ in range(600):
        try:
            if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            time.sleep(0.1)
    proc.kill()
    raise SystemExit("server did not start")


def latency_run(client: httpx.Client, method: str, path: str, body: bytes | None, n: int):
    headers = {"content-type": "application/json"}
    for _ in range(min(100, n)):  # warm-up
        client.request(method, path, content=body, headers=headers)
    lat = []
    t0 = time.perf_counter()
    for _ in range(n):
        t = time.perf_counter()
        r = client.request(method, path, content=body, headers=headers)
        lat.append(time.perf_counter() - t)
        assert r.status_code == 200, r.text
    total = time.perf_counter() - t0
    lat.sort()
    return n / total, statistics.median(lat), lat[min(n - 1, int(0.99 * n))]


def raw_run(url: str, method: str, path: str, body: bytes | None, n: int):
    """Sequential requests over one keep-alive socket, prebuilt bytes, response read by its
    Content-Length (status checked): (req/s, p50, p99)."""
    host, port = url.split("//")[1].split(":")
    body = body or b""
    req = (f"{method} {path} HTTP/1.1\r\nhost: {host}\r\ncontent-type: application/json\r\n"
           f"content-length: {len(body)}\r\n\r\n").encode() + body
    with socket.create_connection((host, int(port))) as sock:
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        buf = b""

        def one() -> None:
            nonlocal buf
            sock.sendall(req)
            while b"\r\n\r\n" not in buf:
                buf += sock.recv(65536)
            head, _, buf = buf.partition(b"\r\n\r\n")
            assert head.startswith(b"HTTP/1.1 200"), head[:100]
            length = int(next(line.split(b":")[1] for line in head.split(b"\r\n")
                              if line.lower().startswith(b"content-length")))
            while len(buf) < length:
                buf += sock.recv(65536)
            buf = buf[length:]

        for _ in range(min(100, n)):
            one()
        lat = []
        t0 = time.perf_counter()
        for _ in range(n):
            t = time.perf_counter()
            one()
            lat.append(time.perf_counter() - t)
        total = time.perf_counter() - t0
    lat.sort()
    return n / total, statistics.median(lat), lat[min(n - 1, int(0.99 * n))]


def timed_post(client: httpx.Client, payload: dict, repeat: int = 3) -> tuple[float, dict]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        body = orjson.dumps(payload, option=orjson.OPT_SERIALIZE_NUMPY)
        r = client.post("/v1/batch", content=body, headers={"content-type": "application/json"})
        out = orjson.loads(r.content)
        best = min(best, time.perf_counter() - t)
        assert r.status_code == 200, r.text[:500]
    return best, out


ARROW = "application/vnd.apache.arrow.stream"


def arrow_columnar(client: httpx.Client, cols: dict[str, np.ndarray]):
    """(encode, request, decode) seconds and the columns of one Arrow-in, Arrow-out batch."""
    t0 = time.perf_counter()
    tbl = pa.table(cols)
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, tbl.schema) as w:
        w.write_table(tbl)
    body = sink.getvalue().to_pybytes()
    t1 = time.perf_counter()
    r = client.post("/v1/batch", content=body,
                    headers={"content-type": ARROW, "accept": ARROW})
    t2 = time.perf_counter()
    assert r.status_code == 200, r.text[:500]
    out = pa.ipc.open_stream(r.content).read_all()
    res = {n: out.column(n).to_numpy(zero_copy_only=False) for n in out.schema.names}
    t3 = time.perf_counter()
    return (t1 - t0, t2 - t1, t3 - t2), res


def arrow_columnar_stream(url: str, cols: dict[str, np.ndarray]):
    """The same Arrow batch from the standard library's http.client: the body sent as the
    stream's parts (views of the arrays, no copy), the answer read as a stream (pyarrow reads
    each record batch from the socket as the server sends it, as a client of a streamed Arrow
    answer would): (encode, request until the headers, read and decode) seconds, columns."""
    import http.client
    from urllib.parse import urlsplit

    u = urlsplit(url)
    conn = http.client.HTTPConnection(u.hostname, u.port, timeout=120)
    try:
        t0 = time.perf_counter()
        tbl = pa.table(cols)  # on the arrays' memory
        sink = Parts()
        with pa.ipc.new_stream(pa.PythonFile(sink, mode="w"), tbl.schema) as w:
            w.write_table(tbl)  # the stream as views of the arrays, not copied into one buffer
        t1 = time.perf_counter()
        conn.request("POST", "/v1/batch", body=sink.parts,
                     headers={"content-type": ARROW, "accept": ARROW, "content-length": str(sink.size)})
        r = conn.getresponse()
        t2 = time.perf_counter()
        assert r.status == 200, r.read()[:500]
        out = pa.ipc.open_stream(r).read_all()
        res = {n: out.column(n).to_numpy(zero_copy_only=False) for n in out.schema.names}
        t3 = time.perf_counter()
    finally:
        conn.close()
    return (t1 - t0, t2 - t1, t3 - t2), res


def json_columnar(client: httpx.Client, cols: dict[str, np.ndarray]):
    """The same batch in JSON: (encode, request, decode) seconds and the columns as numpy."""
    t0 = time.perf_counter()
    body = orjson.dumps({"analysis": "plc", "design_columns": cols},
                        option=orjson.OPT_SERIALIZE_NUMPY)
    t1 = time.perf_counter()
    r = client.post("/v1/batch", content=body, headers={"content-type": "application/json"})
    t2 = time.perf_counter()
    assert r.status_code == 200, r.text[:500]
    res = {}
    for k, v in orjson.loads(r.content)["columns"].items():
        for kk, vv in (v.items() if isinstance(v, dict) else [("", v)]):
            res[f"{k}.{kk}" if kk else k] = (np.array(vv) if k == "reduction" or
                                             isinstance(vv[0], bool) else
                                             np.array(vv, dtype=float))  # null -> NaN
    t3 = time.perf_counter()
    return (t1 - t0, t2 - t1, t3 - t2), res


_POLLER = """
import http.client, json, sys, time, urllib.parse
u = urllib.parse.urlsplit(sys.argv[1])
c = http.client.HTTPConnection(u.hostname, u.port, timeout=60)
lat = []
print("ready", flush=True)
while not lat or time.monotonic() < stop:
    if not lat:
        stop = time.monotonic() + float(sys.stdin.readline())
    t = time.perf_counter()
    c.request("GET", "/healthz")
    c.getresponse().read()
    lat.append(time.perf_counter() - t)
    time.sleep(0.005)
print(json.dumps(lat))
"""


def healthz_during(url: str, fn):
    """fn() while another process polls GET /healthz on its own connection (every ~5 ms, for
    as long as fn took in a first run): fn's result and the polls' latencies [s], the event
    loop's responsiveness during a large request (a poller thread in this process would also
    measure this process's own GIL, held by the client's decoding)."""
    t = time.perf_counter()
    fn()
    took = time.perf_counter() - t
    p = subprocess.Popen([sys.executable, "-c", _POLLER, url], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "ready"
    p.stdin.write(f"{took}\n")
    p.stdin.flush()
    try:
        out = fn()
    finally:
        lat = orjson.loads(p.communicate(timeout=120)[0])
    return out, lat


def best_of(fn, repeat: int):
    """The fastest of ``repeat`` runs of fn() -> (times, result). Only the best run's result is
    kept: holding every 10^6-row answer (163 MB each) made each later run's decoding fault in
    fresh memory for pyarrow's pool, 0.2-0.4 s more than a client that drops its last answer."""
    best = None
    for _ in range(repeat):
        run = fn()
        if best is None or sum(run[0]) < sum(best[0]):
            best = run
        del run
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--url", help="benchmark a running server instead of starting one")
    ap.add_argument("--requests", type=int, default=2000)
    ap.add_argument("--columnar-only", action="store_true", help="only the 10^6-design batches")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each 10^6 batch (best shown)")
    args = ap.parse_args()
    proc, url = (None, args.url) if args.url else start_server()
    try:
        with httpx.Client(base_url=url, timeout=120) as c:
            print(f"server {url}, {args.requests} sequential requests per endpoint, one connection")
            if not args.columnar_only:
                clients = (("httpx client", lambda *a: latency_run(c, *a)),
                           ("raw keep-alive socket client (prebuilt requests: the server's own cost)",
                            lambda *a: raw_run(url, *a)))
                for title, run in clients:
                    print(title)
                    h = run("GET", "/healthz", None, args.requests)
                    pd = run("POST", "/v1/plc", orjson.dumps({"design": DESIGN}), args.requests)
                    pm = run("POST", "/v1/plc", orjson.dumps({"model": MODEL}), args.requests)
                    for name, (rps, p50, p99) in (("GET /healthz", h), ("POST /v1/plc design", pd),
                                                  ("POST /v1/plc model", pm)):
                        print(f"  {name:20s} {rps:7.0f} req/s   p50 {p50 * 1e3:6.2f} ms   "
                              f"p99 {p99 * 1e3:6.2f} ms")
                    print(f"  ratio plc/healthz (req/s): design {pd[0] / h[0]:.2f}, "
                          f"model {pm[0] / h[0]:.2f}   (target >= 0.7)")

                cols = random_designs(10_000)
                items = [{"design": {k: float(v[i]) for k, v in cols.items()}} for i in range(10_000)]
                t, out = timed_post(c, {"analysis": "plc", "items": items})
                assert out["count"] == 10_000 and out["failed"] == 0
                print(f"  POST /v1/batch 10^4 design items, end to end: {t:.3f} s   (target <= 0.3 s)")

                cols = random_designs(100_000, seed=1)
                t, out = timed_post(c, {"analysis": "plc", "design_columns": cols})
                assert out["count"] == 100_000
                print(f"  POST /v1/batch columnar 10^5 designs, end to end: {t:.3f} s   (target <= 1 s)")

            n = 1_000_000
            cols = random_designs(n, seed=2)
            arrow_columnar(c, random_designs(10_000))  # warm-up: the first Arrow request
            arrow_columnar_stream(url, random_designs(10_000))
            ts, rs = best_of(lambda: arrow_columnar_stream(url, cols), args.repeat)
            ta, ra = best_of(lambda: arrow_columnar(c, cols), args.repeat)
            tj, rj = best_of(lambda: json_columnar(c, cols), max(1, args.repeat - 1))
            for r in (ra, rs):
                assert list(r) == list(rj) and all(
                    np.array_equal(r[k], rj[k], equal_nan=r[k].dtype.kind == "f") for k in r)
            for name, t, parts in (
                    ("JSON, httpx", tj, "request"), ("Arrow, httpx", ta, "request"),
                    ("Arrow, http.client, answer read as a stream", ts, "request to the headers")):
                print(f"  POST /v1/batch columnar 10^6 designs {name}, end to end: {sum(t):.3f} s "
                      f"(client encode {t[0]:.3f} s, {parts} {t[1]:.3f} s, client read and decode "
                      f"{t[2]:.3f} s), {n / sum(t):.3g} designs/s")
            print(f"  ratio JSON / Arrow (httpx): {sum(tj) / sum(ta):.1f}, JSON / Arrow (stream): "
                  f"{sum(tj) / sum(ts):.1f}   (Arrow target < 1 s; the results of all three "
                  "equal, NaN positions included)")
            (tp, _), lat = healthz_during(url, lambda: arrow_columnar(c, cols))
            print(f"  GET /healthz from another process during one 10^6 Arrow batch "
                  f"({sum(tp):.3f} s): {len(lat)} polls, "
                  f"p50 {statistics.median(lat) * 1e3:.1f} ms, max {max(lat) * 1e3:.1f} ms")
    finally:
        if proc is not None:
            proc.terminate()
            proc.wait(timeout=10)


if __name__ == "__main__":
    main()
