"""A 10^4-item rattle batch end to end over HTTP (issue 13), beside the former per-item path.

Starts a uvicorn on a free port, posts one POST /v1/batch {"analysis": "rattle"} of 10^4 typical
pumps (m_max 4) and reports items/s; beside it, the same service in-process item by item
(app.service._batch_each, the former path) on 100 items. Plain script; nothing is asserted.
Run: python benchmarks/bench_rattle_batch.py
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time

import httpx
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))


def items(n, seed=3):
    rng = np.random.default_rng(seed)
    return [{"model": {"delta": float(10 ** rng.uniform(-5, -3)), "kappa": 1e3,
                       "beta": float(10 ** rng.uniform(-5, -3)), "epsilon": float(10 ** rng.uniform(-6, -3)),
                       "eta": float(rng.uniform(-0.5, 0.5)), "zeta": float(rng.uniform(-0.5, 0.5))},
             "m_max": 4} for _ in range(n)]


def main():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {**os.environ, "GEAR_RATTLE_BATCH_BUDGET_SECONDS": "600", "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "uvicorn", "app.main:app", "--port", str(port),
                             "--log-level", "warning"], env=env)
    try:
        url = f"http://127.0.0.1:{port}"
        for _ in range(600):
            try:
                httpx.get(url + "/healthz", timeout=1)
                break
            except httpx.HTTPError:
                time.sleep(0.2)
        body = {"analysis": "rattle", "items": items(10_000)}
        httpx.post(url + "/v1/batch", json={"analysis": "rattle", "items": items(20)}, timeout=600)
        t = time.perf_counter()
        r = httpx.post(url + "/v1/batch", json=body, timeout=600)
        wall = time.perf_counter() - t
        out = r.json()
        print(f"POST /v1/batch rattle, 10^4 items end to end: {wall:.1f} s, {1e4 / wall:.0f} items/s "
              f"(status {r.status_code}, failed {out.get('failed')}, {len(r.content) / 1e6:.0f} MB)")
    finally:
        proc.terminate()
        proc.wait(10)
    from app import service
    from app.schemas import RattleRequest
    from app.settings import Settings
    it = items(100, seed=4)
    service._batch_each(it[:2], RattleRequest, service.rattle, Settings())
    t = time.perf_counter()
    service._batch_each(it, RattleRequest, service.rattle, Settings())
    one = time.perf_counter() - t
    t = time.perf_counter()
    service.rattle_items(it, "rattle", Settings())
    vec = time.perf_counter() - t
    print(f"  in-process, 100 items: item by item {100 / one:.0f} items/s, vectorised {100 / vec:.0f} items/s")


if __name__ == "__main__":
    main()
