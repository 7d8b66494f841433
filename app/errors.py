"""Error bodies and the exception handlers: every deliberate error names field, value and rule.

- request validation (pydantic, malformed JSON) -> 422
- :class:`solver.errors.DomainError` (valid request outside the model's domain) -> 422, in ONE
  handler; any other :class:`~solver.errors.SolverError` (e.g. no convergence) -> 422 too, as
  the request cannot be answered, never a silent result
- a solver feature not written yet (``NotImplementedError``) -> 501
- HTTP errors (404, 405, 400, 413) keep their status, in the same body shape.
"""

from __future__ import annotations

import math
from typing import Any, Iterable

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from solver.errors import DomainError, SolverError
from solver.model import DESIGN_FIELDS, MODEL_FIELDS

#: Inputs echoed back are elided above this many characters (a 30 MB batch is not echoed).
MAX_ECHO_CHARS = 200


def echo_value(value: Any) -> Any:
    """A JSON-safe, size-bounded copy of an offending input value."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value).replace("inf", "Infinity").replace("nan", "NaN")
    if (
        isinstance(value, bool)
        or value is None
        or isinstance(value, str)
        and len(value) <= MAX_ECHO_CHARS
    ):
        return value
    if isinstance(value, float):
        return value
    if isinstance(value, int):  # beyond 64 bits some JSON clients lose it: send the digits
        return value if abs(value) < 2**63 else repr(value)[:MAX_ECHO_CHARS]
    if isinstance(value, (dict, list)) and len(repr(value)) <= MAX_ECHO_CHARS:
        return (
            [echo_value(v) for v in value]
            if isinstance(value, list)
            else {str(k): echo_value(v) for k, v in value.items()}
        )
    text = repr(value)
    return text[:MAX_ECHO_CHARS] + ("..." if len(text) > MAX_ECHO_CHARS else "")


def _field(loc: Iterable) -> str:
    parts = [str(p) for p in loc]
    if parts and parts[0] == "body":
        parts = parts[1:]
    return ".".join(parts) or "body"


def detail(type_: str, loc: Iterable, value: Any, rule: str) -> dict:
    """One entry of an error body."""
    loc = [p if isinstance(p, int) else str(p) for p in loc]
    field = _field(loc)
    value = echo_value(value)
    return {
        "type": type_,
        "loc": loc,
        "field": field,
        "value": value,
        "rule": rule,
        "msg": f"{field} = {value!r}: {rule}",
    }


def pydantic_details(errors: Iterable[dict], prefix: tuple = ()) -> list[dict]:
    """Error entries from pydantic's ``errors()`` (or FastAPI's) list."""
    out = []
    for e in errors:
        rule = e.get("msg", "invalid")
        ctx = e.get("ctx") or {}
        if e.get("type") == "json_invalid" and "error" in ctx:
            rule = f"malformed JSON: {ctx['error']}"
        elif e.get("type") == "value_error":
            rule = rule.removeprefix("Value error, ")
        value, loc = e.get("input"), tuple(e.get("loc", ()))
        if e.get("type") == "missing":
            value = None
        elif e.get("type") == "json_invalid":
            # FastAPI puts the character offset into loc; report it as the value instead
            value, loc = f"character {loc[-1]}" if len(loc) > 1 else None, loc[:1]
        elif isinstance(value, dict):
            value = {"keys": list(value)}  # a whole object is not echoed back, only its keys
        out.append(detail(e.get("type", "invalid"), (*prefix, *loc), value, rule))
    return out


def domain_detail(exc: DomainError, prefix: tuple = ("body",)) -> dict:
    """Error entry for a DomainError; the loc says whether the quantity is a design or model key."""
    if isinstance(exc, RequestDomainError):
        return detail("domain_error", (*prefix, *exc.loc), exc.value, exc.rule)
    q = exc.quantity
    group = ("design",) if q in DESIGN_FIELDS else ("model",) if q in MODEL_FIELDS else ()
    return detail("domain_error", (*prefix, *group, q), exc.value, exc.rule)


def error_body(details: list[dict]) -> dict:
    return {"detail": details}


def _json(status: int, details: list[dict], headers: dict | None = None) -> JSONResponse:
    return JSONResponse(error_body(details), status_code=status, headers=headers)


async def _validation_handler(request: Request, exc: RequestValidationError) -> JSONResponse:
    return _json(422, pydantic_details(exc.errors()))


async def _solver_handler(request: Request, exc: SolverError) -> JSONResponse:
    """The one place solver errors become HTTP: DomainError and every other SolverError -> 422."""
    return _json(422, [solver_detail(exc)])


def solver_detail(exc: SolverError) -> dict:
    if isinstance(exc, DomainError):
        return domain_detail(exc)
    return detail(type(exc).__name__, ["body"], None, str(exc))


async def _not_implemented_handler(request: Request, exc: NotImplementedError) -> JSONResponse:
    return _json(
        501,
        [
            detail(
                "not_implemented",
                ["body"],
                None,
                str(exc) or "this analysis is not available in this build yet",
            )
        ],
    )


async def _http_handler(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    where = ["path"] if exc.status_code in (404, 405) else ["body"]
    value = f"{request.method} {request.url.path}" if where == ["path"] else None
    return _json(
        exc.status_code,
        [detail(f"http_{exc.status_code}", where, value, str(exc.detail))],
        headers=getattr(exc, "headers", None),
    )


def install(app: FastAPI) -> None:
    """Register the handlers on an app."""
    app.add_exception_handler(RequestValidationError, _validation_handler)
    app.add_exception_handler(SolverError, _solver_handler)
    app.add_exception_handler(NotImplementedError, _not_implemented_handler)
    app.add_exception_handler(StarletteHTTPException, _http_handler)


class RequestDomainError(DomainError):
    """A DomainError raised by the service about a request field at ``loc`` (below ``body``)."""

    def __init__(self, loc: tuple, value: Any, rule: str):
        self.loc = tuple(loc)
        super().__init__(".".join(str(p) for p in self.loc), value, rule)
