"""Where chunks run: a local process pool (default) or a Dask distributed cluster.

Both take the same top-level chunk functions of :mod:`app.jobs.work` and return
:class:`concurrent.futures.Future` objects, so the runner does not care which one it has.

The local pool uses the ``forkserver`` start method: forking the threaded server process
itself is unsafe, and the fork server (started clean, with the solver and the chunk planning
preloaded) makes new workers cheap. One pool per process is shared by every app (tests build
many apps).

Each local worker keeps the memory it has used (:func:`_keep_heap`): a PLC chunk of 10^5
designs allocates and frees some hundred 0.8 MB arrays, and with glibc's default settings the
freed heap goes back to the OS after each chunk and every page is faulted in again by the next
one (about 10^4 page faults per chunk, half the chunk's time). Measured with
``benchmarks/bench_jobs.py``, which runs its direct baseline under the same settings.
"""

from __future__ import annotations

import atexit
import ctypes
import ctypes.util
import multiprocessing
import os
import sys
from contextlib import contextmanager
import threading
import time
from concurrent.futures import Future, ProcessPoolExecutor
from typing import Any, Callable

from ..settings import Settings

_pools: dict[int, ProcessPoolExecutor] = {}
_pools_lock = threading.Lock()


#: glibc mallopt parameters (malloc.h)
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
#: Blocks up to this size come from the heap (glibc's largest allowed threshold on 64 bits).
_MMAP_THRESHOLD = 32 * 1024 * 1024
#: Free heap above this stays with the process instead of going back to the OS.
_TRIM_THRESHOLD = 1024 * 1024 * 1024


def _keep_heap() -> bool:
    """Let this process reuse freed memory instead of returning it to the OS (glibc only; a
    no-op elsewhere). A worker's footprint stays at its largest chunk's peak, about 0.2 GB for
    10^5 PLC designs. Returns whether the allocator was tuned."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        libc.gnu_get_libc_version  # glibc, not musl: mallopt with these parameters
    except (OSError, AttributeError):
        return False
    return bool(libc.mallopt(_M_MMAP_THRESHOLD, _MMAP_THRESHOLD)) and \
        bool(libc.mallopt(_M_TRIM_THRESHOLD, _TRIM_THRESHOLD))


def _init_worker(server_pid: int) -> None:
    """Worker initializer: keep the heap (:func:`_keep_heap`), and leave when the server
    process is gone (even after kill -9), so that no idle worker, and hence no fork server (the
    workers hold its liveness pipe), stays behind."""
    _keep_heap()

    def watch() -> None:
        while True:
            time.sleep(1.0)
            try:
                os.kill(server_pid, 0)
            except ProcessLookupError:
                os._exit(0)

    threading.Thread(target=watch, daemon=True).start()


@contextmanager
def _main_module_hidden():
    """Start workers without re-running the ``__main__`` module in them (multiprocessing does
    that by default): the chunk functions live in app.jobs.work, and a main script without an
    ``if __name__ == "__main__"`` guard, or stdin, must not break the pool."""
    main = sys.modules.get("__main__")
    saved = {k: main.__dict__[k] for k in ("__file__", "__spec__") if k in main.__dict__}
    main.__dict__.pop("__file__", None)
    main.__spec__ = None
    try:
        yield
    finally:
        main.__dict__.pop("__spec__", None)
        main.__dict__.update(saved)


def _shared_pool(workers: int) -> ProcessPoolExecutor:
    with _pools_lock:
        pool = _pools.get(workers)
        if pool is None:
            ctx = multiprocessing.get_context("forkserver")
            ctx.set_forkserver_preload(["app.jobs.work", "app.jobs.plan"])
            pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx,
                                       initializer=_init_worker,
                                       initargs=(os.getpid(),))
            with _main_module_hidden():  # all workers now (the pool spawns one per submit)
                for f in [pool.submit(time.sleep, 0.1) for _ in range(workers)]:
                    f.result()
            _pools[workers] = pool
        return pool


def _discard_pool(workers: int) -> None:
    with _pools_lock:
        pool = _pools.pop(workers, None)
    if pool is not None:
        pool.shutdown(wait=False, cancel_futures=True)


@atexit.register
def _shutdown_pools() -> None:
    for pool in list(_pools.values()):
        pool.shutdown(wait=False, cancel_futures=True)


class LocalExecutor:
    """A process pool on this machine (``GEAR_RATTLE_JOBS_WORKERS`` processes, default one per
    core)."""

    name = "local"
    #: The workers share this machine's file system: they commit their chunks themselves.
    stores_chunks = True

    def __init__(self, workers: int = 0) -> None:
        self.workers = workers or os.cpu_count() or 1
        # chunks in flight: one per worker, none queued inside the pool, so that the next free
        # worker takes the chunk the runner picks then (the least-served API key's: fair
        # scheduling, issue 15 item 2), not one queued earlier; the hand-over costs the runner's
        # wake-up (~1 ms) per chunk
        self.capacity = self.workers

    def submit(self, fn: Callable, *args: Any) -> Future:
        pool = _shared_pool(self.workers)
        fut = pool.submit(fn, *args)
        fut.gr_pool = pool  # type: ignore[attr-defined]
        return fut

    def cancel(self, fut: Future) -> None:
        fut.cancel()  # only a chunk that has not started; a running one is stopped by kill()

    #: Running chunks can be stopped (:meth:`kill`).
    can_kill = True

    def kill(self, pid: int) -> bool:
        """Stop the worker process ``pid`` now (SIGKILL): the pool breaks, the runner rebuilds
        it and resubmits the other chunks that were in flight. Returns whether it was one of
        this pool's workers."""
        import signal

        pool = _pools.get(self.workers)
        procs = getattr(pool, "_processes", None) or {}
        if pid not in procs:
            return False
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            return False
        return True

    def reset(self, fut: Future | None = None) -> None:
        """Replace a broken pool (a worker died); with ``fut``, only if the pool that ran it is
        still the current one (several chunks report one break)."""
        if fut is not None and getattr(fut, "gr_pool", None) is not _pools.get(self.workers):
            return
        _discard_pool(self.workers)

    def close(self) -> None:
        """The pool is shared by the process; it is shut down at exit."""


class DaskExecutor:
    """A Dask distributed cluster at ``address``: the same chunk functions as tasks."""

    name = "dask"
    #: Workers may be elsewhere: they return the results and the runner stores them.
    stores_chunks = False

    def __init__(self, address: str) -> None:
        from distributed import Client

        self.client = Client(address, set_as_default=False, timeout=30)
        threads = sum(w.get("nthreads", 1) for w in
                      self.client.scheduler_info().get("workers", {}).values()) or 1
        self.capacity = 2 * threads

    def submit(self, fn: Callable, *args: Any) -> Future:
        dfut = self.client.submit(fn, *args, pure=False)
        fut: Future = Future()
        fut.dask_future = dfut  # type: ignore[attr-defined]

        def done(d) -> None:
            try:
                fut.set_result(d.result())
            except BaseException as exc:  # noqa: BLE001 - handed to the runner
                fut.set_exception(exc)

        dfut.add_done_callback(done)
        return fut

    def cancel(self, fut: Future) -> None:
        fut.dask_future.cancel()  # type: ignore[attr-defined]

    #: A Dask task runs to its end (its result is discarded).
    can_kill = False

    def reset(self, fut: Future | None = None) -> None:
        """Nothing to rebuild: the cluster reschedules lost tasks itself."""

    def close(self) -> None:
        self.client.close()


def make_executor(settings: Settings):
    """Dask when ``GEAR_RATTLE_DASK_ADDRESS`` is set, else the local process pool."""
    if settings.dask_address:
        return DaskExecutor(settings.dask_address)
    return LocalExecutor(settings.jobs_workers)
