"""ASGI middleware: request-body size limit (413) on Content-Length and on the streamed length,
body-read timeouts (408) and a cap on large bodies held at once (429).

Memory (issue 15, item 10): a body is buffered whole before the app sees it, so N concurrent
uploads hold N bodies. Bodies of at least ``large_bytes`` take one of ``max_large`` slots for
as long as their request runs (reading, then processing); a large body that finds every slot
taken waits up to ``large_wait`` seconds without being read (the server's flow control keeps
it in the client's socket), then gets a 429 with Retry-After. A body whose parts stop arriving
for ``idle_timeout`` seconds, or which takes longer than ``read_timeout`` seconds in all, gets a
408: a client that declares 80 MB and stalls holds nothing for long.
"""

from __future__ import annotations

import asyncio
import threading
import time

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from .errors import detail, error_body
from .jsonio import dumps

#: Bodies at least this long [bytes] are joined off the event loop.
JOIN_IN_THREAD = 1 << 20


class BodyLimitMiddleware:
    """Reject bodies larger than ``max_bytes`` with 413 before the app parses anything.

    A declared Content-Length above the limit is refused without reading; otherwise the body is
    read (chunked uploads included) while counting, and refused as soon as it passes the limit.
    The buffered body is then replayed to the app as one message.
    """

    def __init__(self, app: ASGIApp, max_bytes: int, large_bytes: int = 0, max_large: int = 4,
                 large_wait: float = 10.0, idle_timeout: float = 10.0,
                 read_timeout: float = 60.0) -> None:
        self.app = app
        self.max_bytes = max_bytes
        self.large_bytes = large_bytes or max_bytes + 1
        self.max_large = max_large
        self.large_wait = large_wait
        self.idle_timeout = idle_timeout
        self.read_timeout = read_timeout
        self._large = 0
        self._large_lock = threading.Lock()  # TestClients run apps on several event loops

    def _try_take(self) -> bool:
        with self._large_lock:
            if self._large >= self.max_large:
                return False
            self._large += 1
            return True

    def _give_back(self) -> None:
        with self._large_lock:
            self._large -= 1

    async def _take_slot(self) -> bool:
        """A large-body slot, waiting up to ``large_wait`` (polling: no loop-bound primitive)."""
        deadline = time.monotonic() + self.large_wait
        while not self._try_take():
            if time.monotonic() >= deadline:
                return False
            await asyncio.sleep(0.02)
        return True

    async def _error(self, send: Send, status: int, type_: str, value, rule: str,
                     extra: list | None = None) -> None:
        body = dumps(error_body([detail(type_, ["body"], value, rule)]))
        await send(
            {
                "type": "http.response.start",
                "status": status,
                "headers": [
                    (b"content-type", b"application/json"),
                    (b"content-length", str(len(body)).encode()),
                    (b"connection", b"close"),
                    *(extra or []),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

    async def _reject(self, send: Send, size: int | str) -> None:
        await self._error(send, 413, "body_too_large", size,
                          f"request body must be at most {self.max_bytes} bytes")

    async def _busy(self, send: Send, size) -> None:
        await self._error(
            send, 429, "too_many_large_bodies", size,
            f"at most {self.max_large} request bodies of {self.large_bytes} bytes or more are "
            "processed at once (GEAR_RATTLE_MAX_LARGE_BODIES); retry shortly",
            [(b"retry-after", b"2")])

    async def _timeout(self, send: Send, size: int, why: str) -> None:
        await self._error(send, 408, "body_timeout", f"{size} bytes received", why)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers") or ()).get(b"content-length")
        n = -1
        if declared is not None:
            try:
                n = int(declared)
            except ValueError:
                n = -1
            if n > self.max_bytes:
                await self._reject(send, n)
                return
        large = False
        try:
            if n >= self.large_bytes:
                if not await self._take_slot():
                    await self._busy(send, n)
                    return
                large = True
            chunks, size = [], 0
            start = time.monotonic()
            while True:
                left = self.read_timeout - (time.monotonic() - start)
                try:
                    message = await asyncio.wait_for(receive(), min(self.idle_timeout, left)
                                                     if left > 0 else 0)
                except asyncio.TimeoutError:
                    why = (f"the request body must arrive within {self.read_timeout:g} s "
                           "(GEAR_RATTLE_BODY_READ_TIMEOUT_SECONDS)" if left <= self.idle_timeout
                           else f"no part of the request body arrived for "
                                f"{self.idle_timeout:g} s (GEAR_RATTLE_BODY_IDLE_TIMEOUT_SECONDS)")
                    await self._timeout(send, size, why)
                    return
                if message["type"] != "http.request":  # client went away
                    return
                chunk = message.get("body", b"")
                size += len(chunk)
                if size > self.max_bytes:
                    await self._reject(send, f"more than {self.max_bytes}")
                    return
                chunks.append(chunk)
                if not large and size >= self.large_bytes:  # chunked upload grew large
                    if not await self._take_slot():
                        await self._busy(send, f"more than {size}")
                        return
                    large = True
                if not message.get("more_body", False):
                    break
            await self._run(scope, receive, send, chunks)
        finally:
            if large:
                self._give_back()

    async def _run(self, scope: Scope, receive: Receive, send: Send, chunks: list) -> None:
        # A body of a MiB or more is joined in a worker thread: bytes.join releases the GIL for
        # such sizes, and 72 MB of fresh pages take the event loop 70 ms otherwise.
        if len(chunks) == 1:
            body = chunks[0]
        elif sum(map(len, chunks)) >= JOIN_IN_THREAD:
            body = await asyncio.get_running_loop().run_in_executor(None, b"".join, chunks)
        else:
            body = b"".join(chunks)
        del chunks[:]
        replayed = False

        async def replay() -> Message:
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)
