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
from typing import TYPE_CHECKING, Any, Iterable

from solver.errors import DomainError, SolverError
from solver.model import DESIGN_FIELDS, MODEL_FIELDS

if TYPE_CHECKING:  # FastAPI is imported by the handlers only: the CLI formats its errors with
    # this module and must not load FastAPI (tests/test_cli_imports.py)
    from fastapi import FastAPI, Request
    from fastapi.exceptions import RequestValidationError
    from fastapi.responses import JSONResponse
    from starlette.exceptions import HTTPException as StarletteHTTPException

#: Inputs echoed back are elided above this many characters (a 30 MB batch is not echoed);
#: field names, location parts and rule texts are cut the same way (a 50 MB unknown key is a
#: key name too).
MAX_ECHO_CHARS = 200
#: Most entries in one error body: the first ones found, then one entry that gives the count.
MAX_ERRORS = 100


def cut(text: str, limit: int = MAX_ECHO_CHARS) -> str:
    """``text`` elided to at most ``limit`` characters (plus "...")."""
    return text if len(text) <= limit else text[:limit] + "..."


def _loc_part(p: Any) -> Any:
    return p if isinstance(p, int) and not isinstance(p, bool) else cut(str(p))


def echo_value(value: Any) -> Any:
    """A JSON-safe, size-bounded copy of an offending input value."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value).replace("inf", "Infinity").replace("nan", "NaN")
    if isinstance(value, str):
        # a lone surrogate cannot be written as UTF-8: echo its escaped form
        value = value if value.isascii() else value.encode("utf-8", "backslashreplace").decode()
        if len(value) <= MAX_ECHO_CHARS:
            return value
    if isinstance(value, bool) or value is None:
        return value
    if isinstance(value, float):
        return value
    if isinstance(value, int):  # beyond 64 bits some JSON clients lose it: send the digits
        return value if abs(value) < 2**63 else repr(value)[:MAX_ECHO_CHARS]
    if isinstance(value, (dict, list)) and len(value) <= 20 and _short_repr(value):
        return (
            [echo_value(v) for v in value]
            if isinstance(value, list)
            else {cut(str(k)): echo_value(v) for k, v in value.items()}
        )
    if isinstance(value, dict):  # a large object: its first keys, never its repr
        keys = [cut(str(k), 40) for k in list(value)[:5]]
        return cut(f"an object with {len(value)} keys: {keys}")
    if isinstance(value, list):
        return cut(f"an array of {len(value)} values: " + _bounded_repr(value))
    return cut(_bounded_repr(value))


def _bounded_repr(value: Any) -> str:
    """repr of at most the first MAX_ECHO_CHARS characters' worth of a value (no O(input) work
    on a 10^6-element list or a 50 MB string)."""
    if isinstance(value, str):
        return repr(value[: MAX_ECHO_CHARS + 1]).encode("utf-8", "backslashreplace").decode()
    if isinstance(value, list):
        return "[" + ", ".join(_bounded_repr(v) for v in value[:10]) + (
            ", ...]" if len(value) > 10 else "]")
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_bounded_repr(k)}: ..." for k in list(value)[:5]) + "}"
    return repr(value)[: MAX_ECHO_CHARS + 1]


def _short_repr(value: Any, budget: int = MAX_ECHO_CHARS) -> bool:
    """Whether ``repr(value)`` fits in ``budget`` characters (without building a long one)."""
    return len(_bounded_repr(value)) <= budget


def _field(loc: Iterable) -> str:
    parts = [str(p) for p in loc]
    if parts and parts[0] == "body":
        parts = parts[1:]
    return ".".join(parts) or "body"


def detail(type_: str, loc: Iterable, value: Any, rule: str) -> dict:
    """One entry of an error body."""
    loc = [_loc_part(p) for p in loc]
    if len(loc) > 32:
        loc = [*loc[:31], "..."]
    field = cut(_field(loc))
    value = echo_value(value)
    rule = cut(str(rule), 2 * MAX_ECHO_CHARS)
    return {
        "type": cut(str(type_), 64),
        "loc": loc,
        "field": field,
        "value": value,
        "rule": rule,
        "msg": f"{field} = {cut(repr(value))}: {rule}",
    }


def capped(details: list[dict], total: int | None = None) -> list[dict]:
    """The first :data:`MAX_ERRORS` entries, then one ``too_many_errors`` entry giving the
    count (``total`` when known, else ``len(details)``)."""
    total = len(details) if total is None else total
    if total <= MAX_ERRORS:
        return details
    return [*details[:MAX_ERRORS], detail(
        "too_many_errors", ["body"], total,
        f"{total} problems found; only the first {MAX_ERRORS} are listed (validation of a "
        "list stops at its first bad value)")]


def pydantic_details(errors: Iterable[dict], prefix: tuple = ()) -> list[dict]:
    """Error entries from pydantic's ``errors()`` (or FastAPI's) list, at most
    :data:`MAX_ERRORS` of them plus a count (:func:`capped`)."""
    out = []
    errors = list(errors) if not isinstance(errors, list) else errors
    total = len(errors)
    for e in errors[:MAX_ERRORS]:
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
            # a whole object is not echoed back, only its keys (the first 20 of them)
            value = {"keys": [cut(str(k), 40) for k in list(value)[:20]]}
        out.append(detail(e.get("type", "invalid"), (*prefix, *loc), value, rule))
    return capped(out, total)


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
    from fastapi.responses import JSONResponse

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
    value = cut(f"{request.method} {request.url.path}") if where == ["path"] else None
    return _json(
        exc.status_code,
        [detail(f"http_{exc.status_code}", where, value, str(exc.detail))],
        headers=getattr(exc, "headers", None),
    )


def install(app: FastAPI) -> None:
    """Register the handlers on an app."""
    from fastapi.exceptions import RequestValidationError
    from starlette.exceptions import HTTPException as StarletteHTTPException

    app.add_exception_handler(RequestValidationError, _validation_handler)
    app.add_exception_handler(SolverError, _solver_handler)
    app.add_exception_handler(NotImplementedError, _not_implemented_handler)
    app.add_exception_handler(StarletteHTTPException, _http_handler)


class RequestDomainError(DomainError):
    """A DomainError raised by the service about a request field at ``loc`` (below ``body``)."""

    def __init__(self, loc: tuple, value: Any, rule: str):
        self.loc = tuple(loc)
        super().__init__(".".join(str(p) for p in self.loc), value, rule)
