"""Large requests run in separate worker processes, so that the server's event loop never does
O(body) work (issue 15, items 1 and 10).

Parsing 32 MB of JSON (orjson: 0.8 s), validating 10^6 values (pydantic: 0.1-1 s) and building
their error list (1 s per 10^6) are each ONE call into compiled code that holds the GIL the
whole time: in a thread of the server process it would still stop /healthz for that long. A
request body of at least ``settings.offload_body_bytes`` is therefore sent, as bytes, to a
process of a small pool (``settings.offload_workers``) that runs the same app on it (the same
routes, validation, error handlers and encoders) and sends back the response bytes. The server
process only moves bytes through a pipe (which releases the GIL).

POST /v1/jobs needs the server's job store: its worker only parses, validates and resolves the
spec (:func:`app.jobs.service.prepare_body`) and returns the encoded spec; the server process
then checks the quotas and stores it.

The pool also bounds the memory of large requests: at most ``offload_workers`` are processed at
once, each in its own process (documented per worker in the README).
"""

from __future__ import annotations

import asyncio
import contextlib
import multiprocessing
import os
import tempfile
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from fastapi import Request
from fastapi.responses import Response, StreamingResponse

#: True inside an offload worker: its app serves every request itself.
IN_WORKER = False

_pool: ProcessPoolExecutor | None = None
_pool_key: int | None = None
_pool_lock = threading.Lock()
_apps: dict[str, Any] = {}

#: Responses longer than this are sent in parts of this size [bytes].
STREAM_PART = 1 << 20
#: Headers the server process adds itself.
_HOP = {b"content-length", b"connection", b"transfer-encoding"}


def wanted(request: Request, body: bytes, settings) -> bool:
    """Whether this request goes to an offload worker."""
    return (not IN_WORKER and settings is not None and settings.offload_body_bytes > 0
            and len(body) >= settings.offload_body_bytes)


def _init_worker(server_pid: int) -> None:
    global IN_WORKER
    IN_WORKER = True

    def watch() -> None:  # leave when the server is gone (even after kill -9)
        while True:
            time.sleep(1.0)
            try:
                os.kill(server_pid, 0)
            except ProcessLookupError:
                os._exit(0)

    threading.Thread(target=watch, daemon=True).start()


def _get_pool(workers: int) -> ProcessPoolExecutor:
    global _pool, _pool_key
    with _pool_lock:
        if _pool is None or _pool_key != workers:
            ctx = multiprocessing.get_context("forkserver")
            ctx.set_forkserver_preload(["app.main"])
            from .jobs.executors import _main_module_hidden

            _pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx,
                                        initializer=_init_worker, initargs=(os.getpid(),))
            _pool_key = workers
            _sweep_files()
            with _main_module_hidden():
                for f in [_pool.submit(time.sleep, 0.05) for _ in range(workers)]:
                    f.result()
        return _pool


def _reset_pool() -> None:
    global _pool
    with _pool_lock:
        pool, _pool = _pool, None
    if pool is not None:
        pool.shutdown(wait=False, cancel_futures=True)


def _worker_app(settings):
    key = settings.model_dump_json()
    app = _apps.get(key)
    if app is None:
        from .main import create_app

        app = _apps[key] = create_app(settings)
    return app


async def _drive(app, scope: dict, body: bytes) -> tuple[int, list, bytes | memoryview]:
    """Run one request through an ASGI app; (status, headers, body)."""
    given = False
    never = asyncio.get_running_loop().create_future()
    status, headers, chunks = 500, [], []

    async def receive() -> dict:
        nonlocal given
        if not given:
            given = True
            return {"type": "http.request", "body": body, "more_body": False}
        await never  # the client "stays connected" until the response is complete
        return {"type": "http.disconnect"}

    async def send(message: dict) -> None:
        nonlocal status, headers
        if message["type"] == "http.response.start":
            status, headers = message["status"], list(message.get("headers", []))
        elif message["type"] == "http.response.body":
            chunks.append(message.get("body", b""))

    await app(scope, receive, send)
    # one part (a Response's whole body, possibly a memoryview) is not copied
    return status, headers, chunks[0] if len(chunks) == 1 else b"".join(chunks)


def serve(settings, scope: dict, body: bytes) -> tuple[int, list, bytes | memoryview]:
    """In a worker: the whole request through this process' app.

    Not asyncio.run: in the main thread it installs a SIGINT handler (a partial holding the
    main task) and, restoring the old one, signal.signal formats that handler's repr, in
    which the pending thread call's arguments appear through reprlib, which calls repr() on
    the whole body before cutting it: 9 s for a 72 MB body (found profiling bench_http.py).
    """
    loop = asyncio.new_event_loop()
    try:
        return loop.run_until_complete(_drive(_worker_app(settings), scope, body))
    finally:
        try:
            loop.run_until_complete(loop.shutdown_asyncgens())
            loop.run_until_complete(loop.shutdown_default_executor())
        finally:
            loop.close()


# Bodies and answers of at least FILE_BYTES travel between the processes as files in a memory
# file system (/dev/shm): a write and a read each way (memory speed) instead of pickling
# through a pipe (a 72 MB Arrow body with its 165 MB answer: 2.5 s through the pipe on the
# loaded 2-core test machine). A file that cannot be written (a full or missing /dev/shm, as
# Docker's default 64 MB one can be) falls back to the pipe. The server unlinks a body file
# when the worker is done with it, an answer file as soon as it has opened it; files a killed
# server left behind are removed when the next pool starts (older than an hour).

#: Smallest body or answer sent as a file [bytes].
FILE_BYTES = 1 << 20
_SHM = "/dev/shm"


def _file_dir() -> str | None:
    return _SHM if os.path.isdir(_SHM) and os.access(_SHM, os.W_OK) else None


def _write_file(data, prefix: str) -> str | None:
    """``data`` in a new file of the memory file system; its path, or None (not possible)."""
    where = _file_dir()
    if where is None:
        return None
    path = None
    try:
        fd, path = tempfile.mkstemp(prefix=prefix, dir=where)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        return path
    except OSError:
        if path is not None:
            with contextlib.suppress(OSError):
                os.unlink(path)
        return None


def _sweep_files(age: float = 3600.0) -> None:
    where = _file_dir()
    if where is None:
        return
    now = time.time()
    with contextlib.suppress(OSError):
        for entry in os.scandir(where):
            if entry.name.startswith(("gear-rattle-body-", "gear-rattle-answer-")):
                with contextlib.suppress(OSError):
                    if now - entry.stat().st_mtime > age:
                        os.unlink(entry.path)


def _take_file(path: str):
    """The open file at ``path`` (binary), already unlinked."""
    f = open(path, "rb")  # noqa: SIM115 - the caller closes it
    with contextlib.suppress(OSError):
        os.unlink(path)
    return f


def serve_files(settings, scope: dict, body: bytes | None, body_path: str | None):
    """In a worker: :func:`serve` with the body from ``body_path`` when given; a large answer
    comes back as a file: (status, headers, content or None, path or None, size)."""
    if body_path is not None:  # the server unlinks it (a retry after a worker died reads it)
        with open(body_path, "rb") as f:
            body = f.read()
    status, headers, content = serve(settings, scope, body)
    size = len(content)
    if size >= FILE_BYTES:
        path = _write_file(content, "gear-rattle-answer-")
        if path is not None:
            return status, headers, None, path, size
    return status, headers, bytes(content), None, size  # a memoryview does not pickle


def call_prepare_job(settings, body: bytes):
    """In a worker: parse, validate and resolve a job spec (see app.jobs.service)."""
    from .jobs.service import prepare_body

    return prepare_body(body, settings)


def _scope_of(request: Request) -> dict:
    s = request.scope
    return {"type": "http", "asgi": {"version": "3.0"}, "http_version": s.get("http_version", "1.1"),
            "method": s["method"], "scheme": s.get("scheme", "http"), "path": s["path"],
            "raw_path": s.get("raw_path"), "root_path": s.get("root_path", ""),
            "query_string": s.get("query_string", b""), "headers": list(s.get("headers", [])),
            "client": s.get("client"), "server": s.get("server")}


def _drop_answer_file(future) -> None:
    """Done-callback of a :func:`serve_files` call nobody awaits any more (the request was
    cancelled): its answer file, if any, is removed."""
    if future.cancelled() or future.exception() is not None:
        return
    path = future.result()[3]
    if path is not None:
        with contextlib.suppress(OSError):
            os.unlink(path)


async def submit(settings, fn, *args):
    """Run ``fn(*args)`` in the offload pool without blocking the event loop (the pool itself
    is built in a thread: starting its processes takes a second)."""
    loop = asyncio.get_running_loop()
    for attempt in range(2):
        pool = await loop.run_in_executor(None, _get_pool, settings.offload_workers)
        future = pool.submit(fn, *args)
        try:
            return await asyncio.wrap_future(future)
        except asyncio.CancelledError:
            if fn is serve_files:  # the worker may still finish and write an answer file
                future.add_done_callback(_drop_answer_file)
            raise
        except BrokenProcessPool:  # a worker died (killed): a fresh pool, once
            _reset_pool()
            if attempt:
                raise


async def run(request: Request, body: bytes, settings) -> Response:
    """The response of a large request, computed in an offload worker."""
    if request.method == "POST" and request.url.path.rstrip("/") == "/v1/jobs":
        from .routes.jobs import submit_large

        return await submit_large(request, body, settings)
    loop = asyncio.get_running_loop()
    body_path = None
    if len(body) >= FILE_BYTES:  # written in a thread: no O(body) work on the event loop
        body_path = await loop.run_in_executor(None, _write_file, body, "gear-rattle-body-")
    try:
        status, headers, content, path, size = await submit(
            settings, serve_files, settings, _scope_of(request),
            None if body_path else body, body_path)
    finally:
        if body_path is not None:
            with contextlib.suppress(OSError):
                os.unlink(body_path)
    keep = [(k, v) for k, v in headers
            if k.lower() not in _HOP and not k.lower().startswith(b"access-control-")]
    if path is None and size <= STREAM_PART:
        response = Response(content=content, status_code=status)
        response.raw_headers = [h for h in response.raw_headers
                                if h[0] == b"content-length"] + keep
        return response
    # a 300 MB answer is written in parts: one write of it all would copy it into the
    # transport's buffer on the event loop (~0.1 s per 300 MB)
    if path is not None:
        source = _take_file(path)

        async def parts():
            try:
                while part := await loop.run_in_executor(None, source.read, STREAM_PART):
                    yield part
            finally:
                source.close()
    else:
        view = memoryview(content)

        async def parts():
            for a in range(0, len(view), STREAM_PART):
                yield bytes(view[a:a + STREAM_PART])

    response = StreamingResponse(parts(), status_code=status)
    response.raw_headers = [(b"content-length", str(size).encode()), *keep]
    return response
