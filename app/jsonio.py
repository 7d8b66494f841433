"""JSON in and out, shared by the routes and the CLI.

Parsing tries orjson first (fast for 10^5-row batches) and falls back to the standard library
for what orjson refuses: the non-standard constants NaN/Infinity (so that pydantic can reject
them naming the field, instead of a bare decode error) and integers beyond 64 bits. Malformed
JSON still raises :class:`json.JSONDecodeError`.
"""

from __future__ import annotations

import json
from typing import Any

import orjson
from fastapi import Request
from fastapi.routing import APIRoute

DUMP_OPTIONS = orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS


def loads(data: bytes | str) -> Any:
    """Parse JSON text; NaN/Infinity are parsed (and rejected later by validation)."""
    try:
        return orjson.loads(data)
    except orjson.JSONDecodeError:
        if isinstance(data, (bytes, bytearray, memoryview)):
            try:
                data = bytes(data).decode("utf-8")
            except UnicodeDecodeError as exc:
                raise json.JSONDecodeError("body is not valid UTF-8", "", exc.start) from exc
        try:
            return json.loads(data)
        except RecursionError as exc:  # orjson stops at depth 1024, the stdlib at the C stack
            raise json.JSONDecodeError("nesting too deep", "", 0) from exc


def dumps(obj: Any, *, indent: bool = False) -> bytes:
    """Serialise to JSON bytes; orjson writes every non-finite float as null."""
    return orjson.dumps(obj, option=DUMP_OPTIONS | (orjson.OPT_INDENT_2 if indent else 0))


class JSONRequest(Request):
    async def json(self) -> Any:
        if not hasattr(self, "_json"):
            self._json = loads(await self.body())
        return self._json


class JSONRoute(APIRoute):
    """APIRoute whose request body is parsed by :func:`loads`."""

    def get_route_handler(self):
        handler = super().get_route_handler()

        async def route_handler(request: Request):
            return await handler(JSONRequest(request.scope, request.receive))

        return route_handler
