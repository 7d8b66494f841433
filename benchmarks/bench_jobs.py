"""Jobs benchmark: a sweep of 10^6 PLC designs end to end, and the job overhead against calling
the solver directly on the same work in the same run.

    .venv/bin/python benchmarks/bench_jobs.py [--designs 1000000] [--chunk 100000] [--repeat 7]

Every figure is the best of ``--repeat`` runs (wall and CPU each; the overheads also as the
median over the runs of each job against the direct run just before it), wall time beside CPU
time (all threads of this process plus the worker processes, from the kernel's per-thread run
times); direct and job runs alternate, so that a load from other programs on the machine hits
both alike.

- direct: the same sample points (a 1000 x 1000 grid over eccentricity and speed), the same
  vectorised solver calls (blocks of :data:`app.jobs.work.PLC_BLOCK` designs) on the same
  chunks and the same response shaping
  (:func:`app.service.plc_columns`), keeping the output columns the job keeps: what a script
  calling the solver itself would do, without storing anything. It runs in processes like the
  job's workers (in the local pool, timed inside, so with the workers' allocator settings,
  :func:`app.jobs.executors._keep_heap`): serially in one worker, and with the chunks dealt
  round robin to one process per core, beside the job on the same number of workers. The
  serial figure in this process, with glibc's default allocator settings, is printed too.
- job, in process: the job runner of the service (SQLite store in WAL mode, local process pool)
  from submission to the commit of its last chunk, every chunk's results encoded and
  committed; on 1 worker and on one worker per core, each on one store for all its repeats,
  as a server has (WAL checkpoints, every ~40 MB, are paid as they come). Its stored results
  are checked equal to the direct ones, bit for bit.
- job, end to end over HTTP: POST /v1/jobs to a TestClient app, poll until done, then stream
  every result as NDJSON (the 10^6 rows a client downloads).

Targets: end to end <= 10 s; job overhead <= 20 % against direct on as many processes, in wall
and in CPU time.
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


def direct(s: dict, part: int = 0, parts: int = 1) -> tuple[float, float, float, dict]:
    """Chunks ``part, part + parts, ..`` through the solver and the response shaping, nothing
    stored: (start, end [s since epoch], CPU [s], {chunk index: output columns per block})."""
    from app import service
    from app.jobs import plan, work
    from solver.model import DESIGN_FIELDS, Design

    t0, c0 = time.time(), time.process_time()
    kept = {}
    for i, (start, count) in enumerate(plan.chunk_bounds(s["total"], s["chunk_size"])):
        if i % parts != part:
            continue
        pts = plan.sweep_points(s, start, count)
        blocks = []
        for a, b in work.plc_blocks(count):  # the job's solver calls
            d = {k: pts[k][a:b] if k in pts else np.full(b - a, s["base"][k])
                 for k in DESIGN_FIELDS}
            with np.errstate(all="ignore"):
                m = Design(**d).to_model().broadcast()
            cols = service.plc_columns(service._analyse_plc(m), m, d["pitch_radius"])
            assert np.all(np.isfinite(cols["epsilon_crit"]))
            blocks.append({k: cols[k] for k in s["outputs"]})
            del cols, m, d
        kept[i] = blocks  # joined after the timing (the job writes them straight to its buffer)
        del pts
    return t0, time.time(), time.process_time() - c0, kept


def direct_on(s: dict, workers: int) -> tuple[float, float, dict[str, np.ndarray]]:
    """:func:`direct` on the local pool of that size, one share per worker, all at once:
    (wall [s], CPU [s], output columns in item order)."""
    import bench_jobs  # this file as a module, so that its functions run in a pool worker
    from app.jobs.executors import LocalExecutor

    ex = LocalExecutor(workers)
    parts = [f.result() for f in [ex.submit(bench_jobs.direct, s, p, workers)
                                  for p in range(workers)]]
    wall = max(p[1] for p in parts) - min(p[0] for p in parts)
    kept = {i: c for p in parts for i, c in p[3].items()}
    cols = {k: np.concatenate([b[k] for i in sorted(kept) for b in kept[i]])
            for k in s["outputs"]}
    return wall, sum(p[2] for p in parts), cols


def _run_time(pids: list[int]) -> float:
    """CPU time [s] the kernel has accounted to every thread of these processes."""
    total = 0
    for pid in pids:
        for tid in os.listdir(f"/proc/{pid}/task"):
            try:
                with open(f"/proc/{pid}/task/{tid}/schedstat") as f:
                    total += int(f.read().split()[0])
            except FileNotFoundError:  # a thread that ended meanwhile
                pass
    return total / 1e9


def _workers(workers: int) -> list[int]:
    from app.jobs.executors import _shared_pool

    return list(_shared_pool(workers)._processes)


def job_in_process(raw: dict, db: str, workers: int) -> tuple[float, float, str]:
    """Submission to done through the runner, store and process pool (no HTTP):
    (wall [s], CPU [s] of this process and the workers, job id)."""
    from app.jobs.service import Jobs, submit
    from app.jobs.specs import SweepJobSpec
    from app.settings import Settings

    jobs = Jobs(Settings(db_path=db, jobs_workers=workers))
    try:
        while not jobs.runner.holds_lock:
            time.sleep(0.01)
        pids = [os.getpid(), *_workers(workers)]
        c0, t0 = _run_time(pids), time.time()
        row, _ = submit(jobs, "", SweepJobSpec.model_validate(raw), None)
        while (row := jobs.store.get(row["id"]))["status"] not in ("done", "failed"):
            time.sleep(0.02)  # the wall time is the store's own commit time of the last chunk
        cpu = _run_time(pids) - c0
        assert row["status"] == "done" and row["done"] == raw_total(raw), row
        return row["finished_at"] - t0, cpu, row["id"]
    finally:
        jobs.close()


def stored_columns(db: str, job_id: str, outputs: list[str]) -> dict[str, np.ndarray]:
    """The output columns a job stored, in item order."""
    from app.jobs import work
    from app.jobs.store import JobStore

    store = JobStore(db)
    try:
        flat = [work.decode_columns(data)[1] for _, _, data in store.iter_chunks(job_id)]
    finally:
        store.close()
    return {k: np.concatenate([f[k] for f in flat]) for k in outputs}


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


def _line(label: str, wall: float, cpu: float, n: int, ref: list[float] | None = None) -> str:
    out = f"{label:<46} wall {wall:5.3f} s  CPU {cpu:5.3f} s  ({n / wall / 1e6:5.2f} M designs/s)"
    if ref is not None:
        out += f"  overhead: wall {100 * (wall / ref[0] - 1):+5.1f} %, CPU " \
               f"{100 * (cpu / ref[1] - 1):+5.1f} %"
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--designs", type=int, default=1_000_000, help="sweep size (a square grid)")
    ap.add_argument("--chunk", type=int, default=None,
                    help="designs per chunk (default: the service's default for a PLC sweep, "
                         "CHUNK_PLC_SWEEP)")
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()

    from app.jobs import plan
    from app.jobs.executors import LocalExecutor
    from app.jobs.specs import SweepJobSpec
    from app.settings import Settings

    side = int(round(args.designs ** 0.5))
    raw = spec(side, args.chunk or plan.CHUNK_PLC_SWEEP)
    n = side * side
    resolved = plan.resolve(SweepJobSpec.model_validate(raw), Settings())
    chunk = resolved["chunk_size"]
    pools = sorted({1, os.cpu_count() or 1})
    t = time.perf_counter()
    for w in pools:  # start the pools once (as a running server has)
        [f.result() for f in [LocalExecutor(w).submit(os.getpid) for _ in range(w)]]
    print(f"process pool start (once per server): {time.perf_counter() - t:.2f} s")
    print(f"{n} PLC designs, {len(plan.chunk_bounds(n, chunk))} chunks of {chunk}, "
          f"{os.cpu_count()} cores, best of {args.repeat}")

    tmp = tempfile.mkdtemp(prefix="bench_jobs_")
    best: dict[str, list[float]] = {}

    runs: dict[str, list[tuple[float, float]]] = {}

    def keep(name: str, wall: float, cpu: float) -> None:
        b = best.setdefault(name, [wall, cpu])
        b[0], b[1] = min(b[0], wall), min(b[1], cpu)
        runs.setdefault(name, []).append((wall, cpu))

    for i in range(args.repeat):
        t0, t1, cpu, _ = direct(resolved)
        keep("here", t1 - t0, cpu)
        for w in pools:
            wall, cpu, ref = direct_on(resolved, w)
            keep(f"direct{w}", wall, cpu)
            db = os.path.join(tmp, f"in{w}.sqlite3")
            wall, cpu, job_id = job_in_process(raw, db, w)
            keep(f"job{w}", wall, cpu)
            if i == 0:  # the job stored what the direct calls computed, bit for bit
                got = stored_columns(db, job_id, raw["outputs"])
                assert all(np.array_equal(got[k], ref[k]) for k in raw["outputs"])
            del ref
    e2e = [end_to_end(raw, os.path.join(tmp, f"e2e{i}.sqlite3")) for i in range(3)]
    t_done, t_e2e, lines = min(e2e, key=lambda r: r[1])
    assert lines == n

    print(_line("direct, serial, this process", *best["here"], n))
    for w in pools:
        procs = f"{w} worker{'s' * (w > 1)}"
        print(_line(f"direct, {procs}", *best[f"direct{w}"], n))
        print(_line(f"job in process, {procs}, submit to done", *best[f"job{w}"], n,
                    best[f"direct{w}"]))
        paired = [(j[0] / d[0] - 1, j[1] / d[1] - 1)
                  for j, d in zip(runs[f"job{w}"], runs[f"direct{w}"])]
        print(f"{'':<46} median of the {len(paired)} paired runs:"
              f" wall {100 * float(np.median([p[0] for p in paired])):+5.1f} %,"
              f" CPU {100 * float(np.median([p[1] for p in paired])):+5.1f} %")
    print("target: job overhead <= +20 % against direct on as many workers")
    print(f"{'end to end over HTTP, submit to done':<46} wall {t_done:5.3f} s")
    print(f"{'end to end over HTTP, incl. NDJSON stream':<46} wall {t_e2e:5.3f} s  ({lines} "
          "lines; target <= 10 s)")


if __name__ == "__main__":
    main()
