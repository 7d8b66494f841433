"""Jobs benchmark: a sweep of 10^6 PLC designs end to end, and the job overhead against calling
the solver directly on the same work in the same run.

    .venv/bin/python benchmarks/bench_jobs.py [--designs 1000000] [--chunk 100000]

Three figures, each the best of ``--repeat`` runs:

- direct: the same sample points (a 1000 x 1000 grid over eccentricity and speed), the same
  vectorised solver calls on the same chunks and the same response shaping
  (:func:`app.service.plc_columns`), serially in this process: what a script calling the solver
  itself would do, without storing anything;
- job, in process: the job runner of the service (SQLite store in WAL mode, local process pool)
  from submission to `done`, every chunk's results encoded and committed;
- job, end to end over HTTP: POST /v1/jobs to a TestClient app, poll until done, then stream
  every result as NDJSON (the 10^6 rows a client downloads).

Targets: end to end <= 10 s; job overhead (job in process / direct - 1) <= 20 %. The job runs
its chunks on every core, so on two cores it can beat the serial direct call.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np

from app.schemas import EXAMPLE_DESIGN


def spec(n_side: int, chunk: int) -> dict:
    return {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN}, "analysis": "plc",
            "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": n_side},
                     "speed_rpm": {"start": 1000.0, "stop": 6000.0, "num": n_side}},
            "outputs": ["epsilon_crit", "margin", "silent"], "chunk_size": chunk}


def direct(s: dict) -> float:
    """The same chunks through the solver and the response shaping, serially, nothing stored."""
    from app import service
    from app.jobs import plan
    from solver.model import DESIGN_FIELDS, Design

    t0 = time.perf_counter()
    for start, count in plan.chunk_bounds(s["total"], s["chunk_size"]):
        pts = plan.sweep_points(s, start, count)
        d = {k: pts[k] if k in pts else np.full(count, s["base"][k]) for k in DESIGN_FIELDS}
        with np.errstate(all="ignore"):
            m = Design(**d).to_model().broadcast()
        cols = service.plc_columns(service._analyse_plc(m), m, d["pitch_radius"])
        assert np.all(np.isfinite(cols["epsilon_crit"]))
    return time.perf_counter() - t0


def job_in_process(raw: dict, db: str) -> float:
    """Submission to done through the runner, store and process pool (no HTTP)."""
    from app.jobs.service import Jobs, submit
    from app.jobs.specs import SweepJobSpec
    from app.settings import Settings

    jobs = Jobs(Settings(db_path=db))
    try:
        t0 = time.perf_counter()
        row, _ = submit(jobs, "", SweepJobSpec.model_validate(raw), None)
        while (row := jobs.store.get(row["id"]))["status"] not in ("done", "failed"):
            time.sleep(0.002)
        elapsed = time.perf_counter() - t0
        assert row["status"] == "done" and row["done"] == raw_total(raw), row
        return elapsed
    finally:
        jobs.close()


def raw_total(raw: dict) -> int:
    return int(np.prod([ax["num"] for ax in raw["axes"].values()]))


def end_to_end(raw: dict, db: str) -> tuple[float, float, int]:
    """POST, poll, stream NDJSON over a TestClient: (time to done, total time, lines)."""
    from fastapi.testclient import TestClient

    from app.main import create_app
    from app.settings import Settings

    with TestClient(create_app(Settings(db_path=db))) as c:
        t0 = time.perf_counter()
        job = c.post("/v1/jobs", json=raw).json()
        while c.get(f"/v1/jobs/{job['id']}").json()["status"] not in ("done", "failed"):
            time.sleep(0.01)
        t_done = time.perf_counter() - t0
        lines = 0
        with c.stream("GET", f"/v1/jobs/{job['id']}/results",
                      headers={"Accept": "application/x-ndjson"}) as r:
            for part in r.iter_bytes():
                lines += part.count(b"\n")
        return t_done, time.perf_counter() - t0, lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--designs", type=int, default=1_000_000, help="sweep size (a square grid)")
    ap.add_argument("--chunk", type=int, default=100_000, help="designs per chunk")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    side = int(round(args.designs ** 0.5))
    raw = spec(side, args.chunk)
    n = side * side

    from app.jobs import plan
    from app.jobs.executors import LocalExecutor
    from app.jobs.specs import SweepJobSpec
    from app.settings import Settings

    resolved = plan.resolve(SweepJobSpec.model_validate(raw), Settings())
    t = time.perf_counter()
    LocalExecutor().submit(os.getpid).result()  # start the pool once (as a running server has)
    print(f"process pool start (once per server): {time.perf_counter() - t:.2f} s")
    print(f"{n} PLC designs, {len(plan.chunk_bounds(n, args.chunk))} chunks of {args.chunk}, "
          f"{os.cpu_count()} cores")

    tmp = tempfile.mkdtemp(prefix="bench_jobs_")
    t_direct = min(direct(resolved) for _ in range(args.repeat))
    t_job = min(job_in_process(raw, os.path.join(tmp, f"in{i}.sqlite3"))
                for i in range(args.repeat))
    runs = [end_to_end(raw, os.path.join(tmp, f"e2e{i}.sqlite3")) for i in range(args.repeat)]
    t_done, t_e2e, lines = min(runs, key=lambda r: r[1])
    assert lines == n

    print(f"direct solver calls, serial, same chunks:  {t_direct:6.2f} s "
          f"({n / t_direct / 1e6:.2f} M designs/s)")
    print(f"job in process (store + pool), to done:    {t_job:6.2f} s "
          f"({n / t_job / 1e6:.2f} M designs/s)")
    print(f"job overhead vs direct:                    {100 * (t_job / t_direct - 1):+6.1f} % "
          "(target <= +20 %)")
    print(f"end to end over HTTP, submit to done:      {t_done:6.2f} s")
    print(f"end to end over HTTP, incl. NDJSON stream: {t_e2e:6.2f} s  ({lines} lines; "
          "target <= 10 s)")


if __name__ == "__main__":
    main()
