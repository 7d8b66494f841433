"""The background runner: a thread in the server process that feeds chunks to the executor.

One runner per job store: the process holding an exclusive ``flock`` on ``<db_path>-runner``
runs the jobs (other server processes on the same store only answer requests, and take over
when the runner's process dies: the kernel drops its lock at once, even on kill -9). On start
the runner picks up every job left ``running`` (a crash) and runs only its missing chunks.

Loop: promote queued jobs while fewer than ``jobs_max_running`` run, and always one job of an
API key that has none running (so one key's long jobs never hold back another's); keep up to
the executor's capacity of chunks in flight, each next chunk from the least-served key (fewest
chunks in flight), round robin over its jobs; store each finished chunk with its progress in
one transaction (on the local pool the worker commits it itself, see
:func:`app.jobs.work.store_chunk`; a Dask worker returns it and the runner commits it); drop
jobs that were cancelled; purge expired jobs.

Stopping running work (issue 15, item 2): a local worker marks the chunk it runs
(:func:`app.jobs.work.running_marker`: its pid, and the start by the file's mtime). When a job
is cancelled, the workers running its chunks are killed (SIGKILL) at once; the pool is rebuilt
and the other jobs' chunks that were in flight are resubmitted (not counted as failed
attempts). Every chunk has a wall-clock budget (:func:`app.jobs.plan.chunk_budget`, from its
items); a chunk over it is killed the same way and stored with a ``budget_exceeded`` error for
each of its items, so that its job goes on with its next chunk.
"""

from __future__ import annotations

import contextlib
import fcntl
import logging
import os
import queue
import threading
import time
import traceback
from collections import deque
from concurrent.futures import Future
from concurrent.futures.process import BrokenProcessPool

import numpy as np

from ..settings import Settings
from . import plan, work
from .executors import make_executor
from .store import JobStore

log = logging.getLogger("gear_rattle.jobs")

#: Attempts of one chunk when its worker process dies (the pool is rebuilt in between).
CHUNK_ATTEMPTS = 2
#: Longest time [s] between two looks at the store for new and cancelled jobs (sooner when
#: this process submits or cancels one, or a job ends); not after every chunk, whose own
#: commit already refuses a job that stopped running.
POLL = 0.2


class Job:
    """A running job as the runner sees it."""

    def __init__(self, job_id: str, spec: dict, done: set[int], owner: str = "") -> None:
        self.id = job_id
        self.owner = owner
        self.spec = spec
        self.bounds = plan.chunk_bounds(self.spec["total"], self.spec["chunk_size"])
        self.pending = deque(i for i in range(len(self.bounds)) if i not in done)
        self.inflight: set[Future] = set()
        self.attempts: dict[int, int] = {}
        self._points = None
        self._psis = None

    def task(self, idx: int, settings: Settings):
        """(function, args) of chunk ``idx``."""
        start, count = self.bounds[idx]
        s = self.spec
        if s["kind"] == "batch":
            if s.get("items_stored"):  # the items are in the store, per chunk (see _submit)
                return work.stored_batch_chunk, (s["analysis"], self.id, idx, settings)
            return work.batch_chunk, (s["analysis"], s["items"][start:start + count], settings)
        if s["kind"] == "sweep":
            if s["sampling"] == "grid":  # the worker computes its grid points itself
                inputs = {"grid": s, "start": start, "count": count}
            else:  # the whole sample set once (LHS and Sobol are not chunk-separable)
                if self._points is None:
                    self._points = plan.sweep_points(s)
                inputs = {f: v[start:start + count] for f, v in self._points.items()}
            return work.sweep_chunk, (s["analysis"], s["group"], s["base"], s["options"],
                                      s["outputs"], inputs, start, settings)
        if self._psis is None:
            self._psis = basin_psis(s)
        return work.basins_chunk, (s["model_used"], s, self._psis[start:start + count].tolist(),
                                   start)


def basin_psis(spec: dict) -> np.ndarray:
    """Initial Psi of every row of a basins job (the grid of :func:`solver.simulate.basins`)."""
    from solver.model import Model
    from solver.simulate.system import ShaftSystem

    rng = spec["psi_range"]
    if rng is None:
        vr = ShaftSystem.from_model(Model(**spec["model_used"])).reference_velocity
        rng = (-4 * vr, 4 * vr)
    return np.linspace(float(rng[0]), float(rng[1]), spec["n_psi"])


class Runner:
    """Runs the jobs of one store in a background thread."""

    def __init__(self, store: JobStore, settings: Settings) -> None:
        self.store = store
        self.settings = settings
        self._db_path = os.path.abspath(store.path)  # as the workers open it
        self._stop = threading.Event()
        self._done: queue.Queue = queue.Queue()
        self._thread = threading.Thread(target=self._main, name="gear-rattle-jobs", daemon=True)
        self._executor = None
        self._jobs: dict[str, Job] = {}
        self._futures: dict[Future, tuple[str, int, bool]] = {}  # job, chunk, stored by worker
        self._spared: set[Future] = set()  # in flight when the runner killed a worker
        self._over_budget: dict[Future, float] = {}  # killed for their budget [s]
        self._lock_file = None
        self.holds_lock = False
        self._look = True  # look at the store for new and cancelled jobs now

    # ---------------------------------------------------------------------------------------
    def start(self) -> None:
        self._thread.start()

    def stop(self, timeout: float = 10.0) -> None:
        self._stop.set()
        self._done.put(None)
        self._thread.join(timeout)
        for fut in list(self._futures):
            self._cancel(fut)
        if self._executor is not None:
            self._executor.close()
        if self._lock_file is not None:
            self._lock_file.close()

    def notify(self) -> None:
        """A job was submitted or cancelled: look now rather than at the next poll."""
        self._look = True
        self._done.put(None)

    # ---------------------------------------------------------------------------------------
    def _acquire(self) -> bool:
        if self._lock_file is None:
            self._lock_file = open(self.store.path + "-runner", "a+")  # *.sqlite3-* is ignored
        try:
            fcntl.flock(self._lock_file.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return False
        return True

    def _main(self) -> None:
        while not self._stop.is_set() and not self._acquire():
            self._stop.wait(1.0)
        if self._stop.is_set():
            return
        self.holds_lock = True
        log.info("job runner started on %s (pid %d)", self.store.path, os.getpid())
        last_purge = 0.0
        retention = self.settings.jobs_retention_days * 86400.0
        purge_every = min(60.0, max(POLL, retention / 4))
        last_look = 0.0
        while not self._stop.is_set():
            try:
                now = time.time()
                if now - last_purge >= purge_every:
                    self.store.purge(now - retention)
                    last_purge = now
                if self._look or now - last_look >= POLL:
                    self._look, last_look = False, now
                    self._activate()
                    self._drop_cancelled()
                self._submit()
                self._drain(POLL)
                self._watch()
                if not self._futures:  # idle: checkpoint now rather than inside a chunk commit
                    self.store.checkpoint_if_large()
            except Exception:  # noqa: BLE001 - the runner must survive a bad job or a busy DB
                log.exception("job runner iteration failed")
                self._stop.wait(0.5)

    def _activate(self) -> None:
        running = len(self._jobs)
        per_owner: dict[str, int] = {}
        for j in self._jobs.values():
            per_owner[j.owner] = per_owner.get(j.owner, 0) + 1
        for row in self.store.unfinished():
            if row["id"] in self._jobs:
                continue
            if (row["status"] == "queued" and running >= self.settings.jobs_max_running
                    and per_owner.get(row["owner"], 0) > 0):
                continue  # full, and this key has a job running: wait
            if self.store.start(row["id"]):
                self._jobs[row["id"]] = Job(row["id"], self.store.spec(row["id"]),
                                             self.store.done_chunks(row["id"]), row["owner"])
                running += 1
                per_owner[row["owner"]] = per_owner.get(row["owner"], 0) + 1

    def _drop_cancelled(self) -> None:
        statuses = self.store.statuses(list(self._jobs))
        for job_id in list(self._jobs):
            if statuses.get(job_id) != "running":
                self._drop(job_id)

    def _drop(self, job_id: str) -> None:
        job = self._jobs.pop(job_id, None)
        if job is not None:
            self._look = True  # a queued job may start now
            for fut in list(job.inflight):
                self._cancel(fut)
                if not fut.cancelled():  # running: stop its worker now
                    self._kill(job_id, self._futures.get(fut, (None, None))[1])

    def _marker_pid(self, job_id: str, idx: int) -> tuple[int, float] | None:
        """(pid, start time) of the local worker running chunk ``idx``, if it has started."""
        path = work.running_marker(self._db_path, job_id, idx)
        try:
            with open(path) as f:
                return int(f.read().strip() or 0), os.stat(path).st_mtime
        except (OSError, ValueError):
            return None

    def _kill(self, job_id: str, idx: int | None) -> bool:
        ex = self._executor
        if idx is None or ex is None or not getattr(ex, "can_kill", False):
            return False
        found = self._marker_pid(job_id, idx)
        if found is None or not found[0]:
            return False
        # every chunk in flight fails with BrokenProcessPool: resubmitted, not counted as failed
        self._spared |= set(self._futures)
        killed = ex.kill(found[0])
        if killed:
            log.info("stopped worker %d (job %s, chunk %d)", found[0], job_id, idx)
        return killed

    def _watch(self) -> None:
        """Stop chunks that run past their wall-clock budget."""
        ex = self._executor
        if ex is None or not getattr(ex, "can_kill", False):
            return
        now = time.time()
        for fut, (job_id, idx, stored) in list(self._futures.items()):
            job = self._jobs.get(job_id)
            if job is None or not stored or fut in self._over_budget or fut.done():
                continue
            found = self._marker_pid(job_id, idx)
            if found is None:
                continue
            budget = plan.chunk_budget(job.spec, job.bounds[idx][1], self.settings)
            if now - found[1] > budget and self._kill(job_id, idx):
                self._over_budget[fut] = budget
                log.warning("job %s chunk %d passed its %.0f s budget: stopped", job_id, idx,
                            budget)

    def _cancel(self, fut: Future) -> None:
        if self._executor is not None:
            self._executor.cancel(fut)

    def _next_job(self, skip: set[str]) -> Job | None:
        """The job whose chunk goes next: of the key with the fewest chunks in flight, and of
        its jobs the one with the fewest in flight (round robin)."""
        load: dict[str, int] = {}
        for j in self._jobs.values():
            load[j.owner] = load.get(j.owner, 0) + len(j.inflight)
        best, key = None, None
        for order, j in enumerate(self._jobs.values()):
            if not j.pending or j.id in skip:
                continue
            k = (load[j.owner], len(j.inflight), order)
            if key is None or k < key:
                best, key = j, k
        return best

    def _submit(self) -> None:
        if not any(j.pending for j in self._jobs.values()):
            return
        if self._executor is None:
            self._executor = make_executor(self.settings)
        cap = self._executor.capacity
        skip: set[str] = set()
        while len(self._futures) < cap:
            progressed = False
            for job in [self._next_job(skip)]:
                if job is None:
                    return
                idx = job.pending.popleft()
                stored = self._executor.stores_chunks
                try:
                    fn, args = job.task(idx, self.settings)
                    if fn is work.stored_batch_chunk:
                        if stored:  # the worker reads its chunk's items from the store
                            args = (self._db_path, *args)
                        else:  # a Dask worker may have no access to it: the items travel
                            fn, args = work.batch_chunk, (args[0], self.store.items(job.id, idx),
                                                          args[3])
                    if stored:
                        start, n = job.bounds[idx]
                        fn, args = work.store_chunk, (self._db_path, job.id, idx, start, n,
                                                      fn, *args)
                    fut = self._executor.submit(fn, *args)
                except BrokenProcessPool:
                    job.pending.appendleft(idx)
                    self._executor.reset()
                    return
                except Exception as exc:  # noqa: BLE001 - a bad spec fails its job only
                    self._fail(job.id, exc)
                    skip.add(job.id)
                    progressed = True
                    continue
                job.inflight.add(fut)
                self._futures[fut] = (job.id, idx, stored)
                fut.add_done_callback(self._done.put)
                progressed = True
            if not progressed:
                return

    def _drain(self, timeout: float) -> None:
        try:
            item = self._done.get(timeout=timeout)
        except queue.Empty:
            return
        while True:
            if item is not None:  # None: a wake-up from notify() or stop()
                self._finish(item)
            try:
                item = self._done.get_nowait()
            except queue.Empty:
                return

    def _finish(self, fut: Future) -> None:
        job_id, idx, stored = self._futures.pop(fut, (None, None, False))
        if stored and not fut.cancelled() and fut.exception() is not None:  # killed: its marker stays
            with contextlib.suppress(OSError):
                os.unlink(work.running_marker(self._db_path, job_id, idx))
        spared = fut in self._spared
        self._spared.discard(fut)
        budget = self._over_budget.pop(fut, None)
        job = self._jobs.get(job_id)
        if job is None:
            return  # cancelled or failed meanwhile: the result is discarded
        job.inflight.discard(fut)
        if fut.cancelled():
            job.pending.appendleft(idx)
            return
        exc = fut.exception()
        if exc is not None and budget is not None:  # stopped at its budget: items as errors
            start, n = job.bounds[idx]
            self._executor.reset(fut)
            status = self.store.finish_chunk(job_id, idx, start, n,
                                             work.budget_rows(job.spec, start, n, budget), n)
            if status != "running":
                self._drop(job_id)
            return
        if isinstance(exc, BrokenProcessPool) and spared:  # the runner killed a worker
            job.pending.appendleft(idx)
            self._executor.reset(fut)
            return
        if exc is not None:
            if isinstance(exc, BrokenProcessPool) and job.attempts.get(idx, 0) + 1 < CHUNK_ATTEMPTS:
                job.attempts[idx] = job.attempts.get(idx, 0) + 1
                job.pending.appendleft(idx)
                self._executor.reset(fut)
                return
            self._fail(job_id, exc)
            return
        if stored:
            status = fut.result()[0]
        else:
            data, count, failed = fut.result()
            start, n = job.bounds[idx]
            status = self.store.finish_chunk(job_id, idx, start, n, data, failed)
        if status != "running":
            self._drop(job_id)

    def _fail(self, job_id: str, exc: BaseException) -> None:
        log.error("job %s failed: %s", job_id,
                  "".join(traceback.format_exception(type(exc), exc, exc.__traceback__)))
        self.store.fail(job_id, f"{type(exc).__name__}: {exc}")
        self._drop(job_id)
