"""JSON in and out, shared by the routes and the CLI.

Parsing tries orjson first (fast for 10^5-row batches) and falls back to the standard library
for what orjson refuses: the non-standard constants NaN/Infinity (so that pydantic can reject
them naming the field, instead of a bare decode error) and integers beyond 64 bits. Malformed
JSON still raises :class:`json.JSONDecodeError`.

Every request body a route parses is also checked by :func:`check_structure` (issue 15): a
duplicate key in one object, a lone UTF-16 surrogate in a string (which no UTF-8 response can
echo), nesting deeper than :data:`MAX_DEPTH` and objects with more than :data:`MAX_KEYS` keys
are 422s naming where they are. The last two bound the number of validation errors a small
body can provoke (one per unknown key), so that no error list grows with the body.

:class:`JSONRoute` parses and checks a body in a worker thread, never on the event loop, and
hands bodies of at least ``settings.offload_body_bytes`` to a separate process
(:mod:`app.offload`), where parsing, validating, computing and encoding hold no lock of the
server process: /healthz answers while a 64 MB body is processed.
"""

from __future__ import annotations

from typing import Any

import anyio
from fastapi import Request
from fastapi.exceptions import RequestValidationError
from fastapi.routing import APIRoute

# the parser and encoder live in app/jsoncodec.py (no FastAPI import: the CLI's plc path
# loads only that); every name stays importable from here
from .jsoncodec import (  # noqa: F401
    _SURROGATE_RULE,
    DUMP_OPTIONS,
    MAX_DEPTH,
    MAX_KEYS,
    BodyError,
    _pairs_no_duplicates,
    _stdlib_loads,
    _valid_unicode,
    check_structure,
    dumps,
    json,
    loads,
    loads_checked,
)


def parse_body(body: bytes) -> Any:
    """A request body parsed and checked; :class:`RequestValidationError` (a 422) otherwise."""
    try:
        return loads_checked(body)
    except BodyError as exc:
        raise RequestValidationError(exc.errors()) from None
    except json.JSONDecodeError as exc:
        raise RequestValidationError([{"type": "json_invalid", "loc": ("body", exc.pos),
                                       "msg": "JSON decode error", "input": {},
                                       "ctx": {"error": exc.msg}}]) from None


def _is_json(request: Request) -> bool:
    ctype = request.headers.get("content-type")
    if not ctype:
        return False
    main = ctype.split(";", 1)[0].strip().lower()
    return main == "application/json" or (main.startswith("application/")
                                           and main.endswith("+json"))


class JSONRequest(Request):
    async def body(self) -> bytes:
        """The body as the server gave it when it came in one part (BodyLimitMiddleware gives
        it so): ``Request.body`` joins it with the stream's closing empty part, a copy (72 MB
        for a 10^6-row Arrow batch) made on the event loop."""
        if not hasattr(self, "_body"):
            parts = [chunk async for chunk in self.stream() if chunk]
            self._body = parts[0] if len(parts) == 1 else b"".join(parts)
        return self._body

    async def json(self) -> Any:
        if not hasattr(self, "_json"):
            self._json = loads(await self.body())
        return self._json


class JSONRoute(APIRoute):
    """APIRoute whose request body is parsed by :func:`loads_checked` in a worker thread, and
    whose large requests run in the offload process pool (:mod:`app.offload`)."""

    def get_route_handler(self):
        handler = super().get_route_handler()

        async def route_handler(request: Request):
            req = JSONRequest(request.scope, request.receive)
            if request.method in ("POST", "PUT", "PATCH") and _is_json(req):
                body = await req.body()
                if body:
                    from . import offload

                    settings = getattr(request.app.state, "settings", None)
                    if offload.wanted(request, body, settings):
                        return await offload.run(request, body, settings)
                    req._json = await anyio.to_thread.run_sync(parse_body, body)
            return await handler(req)

        return route_handler
