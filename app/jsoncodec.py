"""JSON parsing and encoding without FastAPI (the CLI imports only this; app.jsonio re-exports
every name and adds the route machinery). See :mod:`app.jsonio` for the rules."""

from __future__ import annotations

import json
from typing import Any

import orjson

DUMP_OPTIONS = orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS

#: Deepest accepted nesting of arrays and objects (no request needs more than 6 levels; orjson
#: cannot encode beyond 254, so a deeper input could not even be stored in a job).
MAX_DEPTH = 64
#: Most keys in one JSON object (no request model has more than ~30 fields; an axes or options
#: object names fields too). Bounds the validation errors of unknown keys.
MAX_KEYS = 256


class BodyError(ValueError):
    """A structural problem of a parsed body: ``loc`` (below body), offending value, rule."""

    def __init__(self, loc: tuple, value: Any, rule: str, type_: str = "json_invalid"):
        super().__init__(rule)
        self.loc, self.value, self.rule, self.type = tuple(loc), value, rule, type_

    def errors(self) -> list[dict]:
        """The error as a FastAPI/pydantic error dict (for :class:`RequestValidationError`)."""
        return [{"type": self.type, "loc": ("body", *self.loc), "msg": self.rule,
                 "input": self.value}]


def _pairs_no_duplicates(pairs: list[tuple[str, Any]]) -> dict:
    out = dict(pairs)
    if len(out) != len(pairs):
        seen: set = set()
        for k, _ in pairs:
            if k in seen:
                raise BodyError((), k, f"duplicate key {k[:200]!r} in one JSON object: "
                                       "each key may appear once", "duplicate_key")
            seen.add(k)
    return out


def _stdlib_loads(data: bytes | str, *, hook: bool) -> Any:
    if isinstance(data, (bytes, bytearray, memoryview)):
        try:
            data = bytes(data).decode("utf-8")
        except UnicodeDecodeError as exc:
            raise json.JSONDecodeError("body is not valid UTF-8", "", exc.start) from exc
    try:
        return json.loads(data, object_pairs_hook=_pairs_no_duplicates if hook else None)
    except RecursionError as exc:  # orjson stops at depth 1024, the stdlib at the C stack
        raise json.JSONDecodeError("nesting too deep", "", 0) from exc
    except BodyError:
        raise
    except ValueError as exc:
        if isinstance(exc, json.JSONDecodeError):
            raise
        # int(): more than sys.get_int_max_str_digits() digits (4300); a 422, not a 400
        raise json.JSONDecodeError(f"number not representable: {str(exc)[:120]}", "", 0) from exc


def loads(data: bytes | str) -> Any:
    """Parse JSON text; NaN/Infinity are parsed (and rejected later by validation)."""
    try:
        return orjson.loads(data)
    except orjson.JSONDecodeError:
        return _stdlib_loads(data, hook=False)


def _valid_unicode(s: str) -> bool:
    try:
        s.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def check_structure(obj: Any, colons: int | None = None) -> None:
    """Raise :class:`BodyError` for nesting beyond :data:`MAX_DEPTH`, an object with more than
    :data:`MAX_KEYS` keys or a string (key or value) that is not valid Unicode.

    ``colons``: the number of ``:`` in the JSON text; when the objects hold fewer keys than
    that, the text may have had a duplicate key (or colons inside strings), and the caller
    re-parses exactly (:func:`loads_checked`). Returns the number of keys seen.
    """
    keys = 0
    stack = [(obj, ())]
    while stack:
        o, path = stack.pop()
        if len(path) >= MAX_DEPTH:
            raise BodyError(path[:8] + ("...",), None,
                            f"JSON nesting deeper than {MAX_DEPTH} levels")
        if type(o) is dict:
            n = len(o)
            if n > MAX_KEYS:
                raise BodyError(path, f"an object with {n} keys",
                                f"a JSON object may have at most {MAX_KEYS} keys")
            keys += n
            for k, v in o.items():
                if not _valid_unicode(k):
                    raise BodyError(path, repr(k)[:200], _SURROGATE_RULE, "string_unicode")
                t = type(v)
                if t is dict or t is list:
                    stack.append((v, (*path, k)))
                elif t is str and not _valid_unicode(v):
                    raise BodyError((*path, k), repr(v)[:200], _SURROGATE_RULE, "string_unicode")
        else:
            for i, v in enumerate(o):
                t = type(v)
                if t is dict or t is list:
                    stack.append((v, (*path, i)))
                elif t is str and not _valid_unicode(v):
                    raise BodyError((*path, i), repr(v)[:200], _SURROGATE_RULE, "string_unicode")
    return keys


_SURROGATE_RULE = ("string must be valid Unicode: a lone UTF-16 surrogate (\\ud800-\\udfff "
                   "without its pair) is not a character")


def loads_checked(data: bytes) -> Any:
    """:func:`loads` plus :func:`check_structure` and the duplicate-key check.

    Raises :class:`json.JSONDecodeError` (malformed) or :class:`BodyError`.
    """
    try:
        obj, exact = orjson.loads(data), False
    except orjson.JSONDecodeError:
        # the fallback (NaN, lone surrogates, > 64-bit integers) is rare: check keys exactly
        obj, exact = _stdlib_loads(data, hook=True), True
    if type(obj) is dict or type(obj) is list:
        keys = check_structure(obj)
        # every key is followed by exactly one colon; fewer keys than colons means a duplicate
        # key was merged, or a string holds a colon: then re-parse, detecting duplicates exactly
        if not exact and keys != data.count(b":"):
            _stdlib_loads(data, hook=True)
    elif type(obj) is str and not _valid_unicode(obj):
        raise BodyError((), repr(obj)[:200], _SURROGATE_RULE, "string_unicode")
    return obj


def dumps(obj: Any, *, indent: bool = False) -> bytes:
    """Serialise to JSON bytes; orjson writes every non-finite float as null."""
    return orjson.dumps(obj, option=DUMP_OPTIONS | (orjson.OPT_INDENT_2 if indent else 0))
