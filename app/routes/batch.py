"""POST /v1/batch: many analyses in one request, PLC items in one vectorised solver call.

Content negotiation (issue 14, item 4): the columnar form may also come as an Arrow IPC stream
(``Content-Type: application/vnd.apache.arrow.stream``, rules in app/bulk.py), and any batch
answers in Arrow IPC when ``Accept`` asks for it; JSON otherwise. Errors are always JSON.
"""

from __future__ import annotations

import asyncio
import weakref
from typing import Annotated

import anyio
import numpy as np
from fastapi import APIRouter, Depends, Request, Response

from .. import __version__, bulk, service
from ..jsonio import JSONRequest, JSONRoute, dumps
from ..schemas import ERROR_RESPONSES, BatchRequest, BatchResponse
from ..settings import Settings, get_settings

BINARY = {"schema": {"type": "string", "format": "binary"}}


def arrow_batch(body: bytes, accept: str | None, settings: Settings) -> Response:
    """The whole Arrow-body request (parse, validate, compute, encode): run in a worker thread
    of the server process, never on the event loop."""
    form, arrays, _ = bulk.read_columns(body)
    m, r = service.columns_model(form, arrays, settings)
    if bulk.wants_arrow(accept) and np.size(m.delta) > service.SLICE_ROWS:
        return _arrow_slices(m, r, form)
    return _respond(service.batch_columns(m, r), accept, form)


def _arrow_slices(m, r, form: str) -> Response:
    """A columnar answer of more than SLICE_ROWS rows as an Arrow stream of one record batch
    per slice of rows, each sent as soon as the shared thread pool has computed it (chunked
    transfer encoding: the length is not known before the end), so that computing and
    sending overlap. The inputs are all validated before the first byte; the computation
    cannot fail on validated rows (non-finite results are nulls). The pool's threads (one per
    core) bound the CPU that concurrent large batches take."""
    from fastapi.responses import StreamingResponse

    n, futures = service.column_slices(m, r)
    meta = bulk.batch_metadata(__version__, {"analysis": "plc", "count": n, "failed": 0}, form)
    return StreamingResponse(slice_stream(futures, meta), media_type=bulk.ARROW_STREAM,
                             headers={"x-gear-rattle-version": __version__, "vary": "accept"})


def slice_stream(futures: list, meta: dict[str, str]):
    """The Arrow stream of the slices' column dicts (futures, in row order) as parts of at most
    4 PART bytes; iterated in worker threads by Starlette (a sync iterator). Closed early (the
    client went away), it cancels the slices not yet started."""
    def tables():
        for f in futures:
            yield bulk.columns_table({"columns": f.result()}, meta)

    try:
        yield from bulk.stream_tables(tables(), 4 * PART)
    finally:
        for f in futures:
            f.cancel()


#: Answers longer than this are sent in parts of this size [bytes] (as app/offload.py does).
PART = 1 << 20
_limiters: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # event loop -> {n: limiter}


def _large_limiter(settings: Settings) -> anyio.CapacityLimiter:
    """At most ``offload_workers`` large Arrow requests computed at once (the bound the offload
    pool gives JSON bodies: memory and CPU of 10^6-row requests), per event loop."""
    per_loop = _limiters.setdefault(asyncio.get_running_loop(), {})
    n = settings.offload_workers
    if n not in per_loop:
        per_loop[n] = anyio.CapacityLimiter(n)
    return per_loop[n]


def _in_parts(parts: list[memoryview], size: int, headers: dict, media_type: str) -> Response:
    """A large body as a StreamingResponse of zero-copy memoryview parts of at most PART
    bytes: one write of it all would copy what the socket cannot take at once into the
    transport's buffer on the event loop."""
    from fastapi.responses import StreamingResponse

    async def chunks():
        for piece in bulk.pieces(parts, PART):
            yield piece

    return StreamingResponse(chunks(), media_type=media_type,
                             headers={**headers, "content-length": str(size)})


def _respond(out: dict, accept: str | None, form: str | None) -> Response:
    headers = {"x-gear-rattle-version": __version__, "vary": "accept"}
    if bulk.wants_arrow(accept):
        meta = bulk.batch_metadata(__version__, out, form)
        tbl = (bulk.columns_table(out, meta) if out["columns"] is not None
               else bulk.table(out["results"], meta))
        parts, size = bulk.stream_parts(tbl)  # views of tbl's buffers, no copy
        if size > PART:
            return _in_parts(parts, size, headers, bulk.ARROW_STREAM)
        return Response(b"".join(parts), media_type=bulk.ARROW_STREAM, headers=headers)
    if out["columns"] is not None and not isinstance(out["columns"]["reduction"], list):
        out["columns"]["reduction"] = out["columns"]["reduction"].tolist()  # orjson: no numpy str
    # encoded here with orjson (numpy arrays, non-finite -> null) rather than re-validated
    return Response(dumps(out), media_type="application/json", headers=headers)


class BatchRoute(JSONRoute):
    """:class:`JSONRoute` that also takes an Arrow IPC body (the FastAPI body model is JSON)."""

    def get_route_handler(self):
        handler = super().get_route_handler()

        async def route_handler(request: Request):
            if (request.method == "POST"
                    and bulk.media_type(request.headers.get("content-type")) == bulk.ARROW_STREAM):
                from .. import offload

                body = await JSONRequest(request.scope, request.receive).body()
                settings = request.app.state.settings
                accept = request.headers.get("accept")
                if offload.wanted(request, body, settings):
                    if not bulk.wants_arrow(accept):  # a large JSON answer: orjson holds the GIL
                        return await offload.run(request, body, settings)
                    # Arrow in and out needs no GIL-bound parsing or encoding (pyarrow, numpy
                    # release it): a thread of this process, no copies to and from an offload
                    # process; still at most offload_workers of these at once
                    return await anyio.to_thread.run_sync(
                        arrow_batch, body, accept, settings, limiter=_large_limiter(settings))
                return await anyio.to_thread.run_sync(arrow_batch, body, accept, settings)
            return await handler(request)

        return route_handler


router = APIRouter(prefix="/v1", tags=["batch"], route_class=BatchRoute, responses=ERROR_RESPONSES)


@router.post(
    "/batch",
    response_model=BatchResponse,
    operation_id="analyseBatch",
    summary="Many analyses in one request",
    # openapi-python-client 0.29 (default options) skips this request media type with a warning
    # and keeps the typed JSON body; declaring it as application/octet-stream instead would
    # make its generated batch module fail to import (README "Bulk formats")
    openapi_extra={"requestBody": {"content": {bulk.ARROW_STREAM: BINARY}}},
    # the Arrow answer (Accept: application/vnd.apache.arrow.stream) is stated here and in
    # `x-alternative-content`, not in the 200 content map: openapi-fetch types `data` as the
    # union of every 200 media type, so `data.count` would no longer compile (README)
    responses={200: {"description": "The batch result: JSON by default, an Arrow IPC stream "
                                    "when Accept asks for application/vnd.apache.arrow.stream.",
                     "x-alternative-content": {bulk.ARROW_STREAM: BINARY}}},
)
def batch(req: BatchRequest, request: Request,
          settings: Annotated[Settings, Depends(get_settings)]) -> Response:
    """`items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Arrow IPC (`application/vnd.apache.arrow.stream`): the columnar form may be sent as an
    Arrow stream instead of JSON, one column per array (any design key makes it
    `design_columns`, else `columns`; schema metadata `analysis`, default plc), with the same
    rules and the same 422 bodies. `Accept: application/vnd.apache.arrow.stream` returns the
    result as an Arrow stream (output columns with dotted names such as `closed_forms.eq7`,
    non-finite values as nulls; schema metadata `gear_rattle.version`, `gear_rattle.analysis`,
    `gear_rattle.form`, `gear_rattle.count`, `gear_rattle.failed`), from either body."""
    out = service.batch(req, settings)
    form = None if req.items is not None else (
        "columns" if req.columns is not None else "design_columns")
    return _respond(out, request.headers.get("accept"), form)
