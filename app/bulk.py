"""Bulk results as tables: Apache Arrow IPC, Parquet and CSV (pyarrow), with provenance.

A result row (the JSON object a job result or an analysis response is) becomes one table row:
nested objects are flattened into dotted column names (``closed_forms.eq7``, ``model.delta``),
lists (``orbits``, ``multipliers``) and columns of mixed kinds are JSON text, numbers stay
IEEE doubles or 64-bit integers, nulls stay nulls. So a download holds exactly the numbers of
the JSON results (tests/test_app_downloads.py compares them bit for bit).

Every table carries, as schema metadata (Arrow, Parquet) or as ``#`` comment lines before the
header (CSV), the service version, the job's spec (JSON) and its seed.
"""

from __future__ import annotations

import io
import struct
from typing import Any, Iterable

import orjson

MEDIA_TYPES = {"arrow": "application/vnd.apache.arrow.stream",
               "parquet": "application/vnd.apache.parquet", "csv": "text/csv"}
SUFFIX = {"arrow": "arrows", "parquet": "parquet", "csv": "csv"}


def flatten(row: dict, prefix: str = "") -> dict[str, Any]:
    """One result object as {dotted column: scalar}; lists become JSON text."""
    out: dict[str, Any] = {}
    for k, v in row.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, name + "."))
        elif isinstance(v, (list, tuple)):
            out[name] = orjson.dumps(v).decode()
        else:
            out[name] = v
    return out


def _kind(v: Any) -> str | None:
    if v is None:
        return None
    if isinstance(v, bool):
        return "bool"
    if isinstance(v, int):
        return "int"
    if isinstance(v, float):
        return "float"
    return "str" if isinstance(v, str) else "json"


def table(rows: Iterable[dict], metadata: dict[str, str]):
    """A pyarrow Table of the flattened rows (columns in first-seen order) with ``metadata``."""
    import pyarrow as pa

    flat = [flatten(r) for r in rows]
    names: dict[str, None] = {}
    for r in flat:
        names.update(dict.fromkeys(r))
    arrays = []
    for name in names:
        values = [r.get(name) for r in flat]
        kinds = {_kind(v) for v in values} - {None}
        if kinds == {"int", "float"}:
            kinds = {"float"}
            values = [None if v is None else float(v) for v in values]
        if kinds <= {"bool"}:
            typ = pa.bool_()
        elif kinds == {"int"}:
            typ = pa.int64()
        elif kinds == {"float"}:
            typ = pa.float64()
        elif kinds == {"str"}:
            typ = pa.string()
        else:  # mixed kinds (an error's echoed value): JSON text, exact
            typ = pa.string()
            values = [None if v is None else orjson.dumps(v).decode() for v in values]
        arrays.append(pa.array(values, type=typ))
    schema = pa.schema([pa.field(n, a.type) for n, a in zip(names, arrays)],
                       metadata={k.encode(): v.encode() for k, v in metadata.items()})
    return pa.Table.from_arrays(arrays, schema=schema)


def encode(tbl, fmt: str) -> bytes:
    """The table as an Arrow IPC stream, a Parquet file or CSV (metadata as # lines)."""
    import pyarrow as pa

    sink = io.BytesIO()
    if fmt == "arrow":
        with pa.ipc.new_stream(sink, tbl.schema) as w:
            w.write_table(tbl)
    elif fmt == "parquet":
        import pyarrow.parquet as pq

        pq.write_table(tbl, sink)
    elif fmt == "csv":
        import pyarrow.csv as pcsv

        for k, v in (tbl.schema.metadata or {}).items():
            sink.write(b"# " + k + b": " + v.replace(b"\n", b" ") + b"\n")
        pcsv.write_csv(tbl, sink)
    else:  # pragma: no cover - the route's Literal admits only the three
        raise ValueError(fmt)
    return sink.getvalue()


def provenance(version: str, spec: dict, seed: Any, job_id: str) -> dict[str, str]:
    return {"gear_rattle.version": version, "gear_rattle.job_id": job_id,
            "gear_rattle.spec": orjson.dumps(spec, option=orjson.OPT_SORT_KEYS).decode(),
            "gear_rattle.seed": "null" if seed is None else str(seed)}


# --------------------------------------------------------------------------------------------
# The columnar POST /v1/batch in Arrow IPC (issue 14, item 4)
#
# Request: an Arrow IPC stream (application/vnd.apache.arrow.stream) whose columns are the
# arrays of the JSON columnar form. The column names decide the form: any DesignColumns key
# makes it `design_columns`, otherwise `columns` (ModelColumns). Schema metadata key
# ``analysis`` (optional, default plc) is the JSON form's `analysis`. Float and integer columns
# are accepted (as JSON numbers are); every value is checked with the same rules, and a problem
# is reported as the JSON path would report it (same type, loc, value, rule: tests compare the
# two 422 bodies). Response (Accept: application/vnd.apache.arrow.stream): one column per
# output array, nested fields as dotted names (closed_forms.eq7, model.delta), non-finite
# values as nulls (JSON's null), schema metadata gear_rattle.version, .analysis, .form, .count,
# .failed.

ARROW_STREAM = MEDIA_TYPES["arrow"]


def media_type(header: str | None) -> str:
    """The main type of a Content-Type header, lower case ("" when absent)."""
    return (header or "").split(";", 1)[0].strip().lower()


def wants_arrow(accept: str | None) -> bool:
    """Content negotiation of the batch response: Arrow when ``accept`` ranks the Arrow stream
    above JSON (q values; JSON reached through a wildcard loses a tie), JSON otherwise."""
    q_arrow = q_json = 0.0
    json_exact = False
    for part in (accept or "").split(","):
        kind, *params = [p.strip() for p in part.split(";")]
        q = 1.0
        for param in params:
            key, _, val = param.partition("=")
            if key.strip().lower() == "q":
                try:
                    q = float(val)
                except ValueError:
                    q = 0.0
        q = q if 0.0 <= q <= 1.0 else 0.0
        kind = kind.lower()
        if kind == ARROW_STREAM:
            q_arrow = max(q_arrow, q)
        elif kind in ("application/json", "application/*", "*/*"):
            json_exact |= kind == "application/json" and q > 0
            q_json = max(q_json, q)
    return q_arrow > 0 and (q_arrow > q_json or (q_arrow == q_json and not json_exact))


def _error(type_: str, loc: tuple, value: Any, msg: str) -> dict:
    return {"type": type_, "loc": ("body", *loc), "msg": msg, "input": value}


def _invalid(errors: list[dict]):
    from fastapi.exceptions import RequestValidationError

    return RequestValidationError(errors)


def _column_rules(model) -> dict[str, tuple[Any, list]]:
    """column -> (required, [(numpy comparison that flags a bad value, bound)]) from the
    constraints of a columns model's fields (their annotated_types Ge/Le/Gt/Lt)."""
    import typing

    import annotated_types as at

    out = {}
    for name, field in model.model_fields.items():
        (item,) = typing.get_args(field.annotation)
        checks = []
        for meta in getattr(item, "__metadata__", ()):
            for c in getattr(meta, "metadata", [meta]):
                if isinstance(c, at.Ge):
                    checks.append(("lt", c.ge))
                elif isinstance(c, at.Le):
                    checks.append(("gt", c.le))
                elif isinstance(c, at.Gt):
                    checks.append(("le", c.gt))
                elif isinstance(c, at.Lt):
                    checks.append(("ge", c.lt))
        out[name] = (field.is_required(), checks)
    return out


def _first_bad(values, nulls, checks) -> int | None:
    """Index of the first value that breaks a rule (null, non-finite, out of range), or None."""
    import numpy as np

    with np.errstate(invalid="ignore"):
        bad = ~np.isfinite(values)
        if nulls is not None:
            bad |= nulls
        for op, bound in checks:
            bad |= getattr(np, {"lt": "less", "gt": "greater", "le": "less_equal",
                                "ge": "greater_equal"}[op])(values, bound)
    i = int(np.argmax(bad)) if bad.size else 0
    return i if bad.size and bad[i] else None


def _array_echo(col) -> Any:
    """An extra column's echoed value, exactly as the JSON path echoes the same list."""
    from .errors import _bounded_repr, cut

    n = len(col)
    if n <= 20:
        return col.to_pylist()
    return cut(f"an array of {n} values: " + _bounded_repr(col.slice(0, 11).to_pylist()))


def _fb_field(buf: bytes, table: int, field: int) -> int | None:
    """Absolute position of field ``field`` of the flatbuffer table at ``table`` (None: absent)."""
    vtable = table - struct.unpack_from("<i", buf, table)[0]
    size = struct.unpack_from("<H", buf, vtable)[0]
    if 4 + 2 * field + 2 > size:
        return None
    off = struct.unpack_from("<H", buf, vtable + 4 + 2 * field)[0]
    return table + off if off else None


def _fb_table(buf: bytes, pos: int) -> int:
    return pos + struct.unpack_from("<I", buf, pos)[0]


def compressed(body: bytes) -> bool:
    """Whether any record or dictionary batch of an Arrow IPC stream has compressed buffers
    (read from each message's flatbuffer header, Arrow format Message.fbs, before anything is
    decoded: a compressed buffer states its own decompressed size, so a small body could ask
    for gigabytes). Raises ValueError (struct.error) for a header it cannot read."""
    import pyarrow as pa

    for msg in pa.ipc.MessageReader.open_stream(pa.py_buffer(body)):
        if msg.type not in ("record batch", "dictionary batch"):
            continue
        buf = msg.metadata.to_pybytes()
        root = _fb_table(buf, 0)
        header = _fb_field(buf, root, 2)  # Message.header (union value)
        if header is None:
            continue
        batch = _fb_table(buf, header)
        if msg.type == "dictionary batch":  # DictionaryBatch.data: a RecordBatch
            data = _fb_field(buf, batch, 1)
            if data is None:
                continue
            batch = _fb_table(buf, data)
        if _fb_field(buf, batch, 3) is not None:  # RecordBatch.compression
            return True
    return False


def read_columns(body: bytes) -> tuple[str, dict[str, Any], dict]:
    """Parse and validate an Arrow columnar batch request: (form, column -> float64 array,
    the JSON-equivalent request sans columns, e.g. {"analysis": "plc"}). Raises a 422
    (RequestValidationError) shaped as the JSON columnar path's for the same data."""
    import numpy as np
    import pyarrow as pa
    from pydantic import ValidationError

    from .schemas import BatchRequest, DesignColumns, ModelColumns

    try:
        if compressed(body):
            raise _invalid([_error("arrow_compressed", (), f"{len(body)} bytes",
                                   "compressed Arrow IPC buffers (LZ4, ZSTD) are not accepted: "
                                   "send the stream uncompressed")])
        with pa.ipc.open_stream(pa.py_buffer(body)) as reader:
            tbl = reader.read_all()
        tbl.validate(full=True)  # offsets, lengths, UTF-8 before any value is read
    except (pa.ArrowException, ValueError, OSError, struct.error, IndexError) as exc:
        raise _invalid([_error("arrow_invalid", (), f"{len(body)} bytes",
                               f"malformed Arrow IPC stream: {exc}")]) from None
    names = tbl.schema.names
    seen: set[str] = set()
    for n in names:
        if n in seen:
            raise _invalid([_error("duplicate_key", (), n,
                                   f"duplicate column {n[:200]!r} in the Arrow schema: each "
                                   "column may appear once")])
        seen.add(n)
    meta = {k.decode("utf-8", "backslashreplace"): v.decode("utf-8", "backslashreplace")
            for k, v in (tbl.schema.metadata or {}).items()}
    form = "design_columns" if seen & set(DesignColumns.model_fields) else "columns"
    model = DesignColumns if form == "design_columns" else ModelColumns
    rules = _column_rules(model)

    # a stand-in JSON request: each column by its first bad value (or no value), so that
    # pydantic itself writes the errors; their index is then the column's real one
    proxy: dict[str, Any] = {}
    index: dict[str, int] = {}
    arrays: dict[str, Any] = {}
    types: dict[str, Any] = {}  # columns that are not numbers
    for n in names:
        col = tbl.column(n)
        if n not in rules:
            proxy[n] = _array_echo(col)
            continue
        _, checks = rules[n]
        typ = col.type
        if pa.types.is_dictionary(typ):  # dictionary-encoded: its values are the column
            col = col.cast(typ.value_type)
            typ = col.type
        if not (pa.types.is_floating(typ) or pa.types.is_integer(typ)):
            types[n] = typ
            # not numbers (strings, booleans, lists, ...): the first value is the error
            first = col.slice(0, 1).to_pylist()
            proxy[n] = first if first else []
            index[n] = 0
            if not first:
                arrays[n] = np.empty(0)
            continue
        if typ != pa.float64():
            col = col.cast(pa.float64(), safe=False)  # as float(int) in the JSON path
        values = col.to_numpy()  # zero copy for one chunk without nulls; nulls as NaN
        nulls = col.is_null().to_numpy(zero_copy_only=False) if col.null_count else None
        i = _first_bad(values, nulls, checks)
        if i is None:
            proxy[n] = []
            arrays[n] = values
        else:
            proxy[n] = [None if nulls is not None and nulls[i] else float(values[i])]
            index[n] = i
    req = {"analysis": meta["analysis"]} if "analysis" in meta else {}
    try:
        BatchRequest.model_validate({**req, form: proxy})
    except ValidationError as exc:
        errors = []
        for e in exc.errors(include_url=False):
            loc = e["loc"]
            if len(loc) == 3 and loc[0] == form and loc[1] in index and loc[2] == 0:
                loc = (form, loc[1], index[loc[1]])
            errors.append({**e, "loc": ("body", *loc)})
        raise _invalid(errors) from None
    wrong = [n for n in index if n not in arrays]
    if wrong:  # a column that is not numbers but whose first value pydantic took (a decimal)
        raise _invalid([_error("float_type", (form, n), f"an Arrow column of type {types.get(n)}",
                               "Input should be a valid number: a float or integer column")
                        for n in wrong])
    return form, arrays, req


def _float_array(v):
    """A float64 Arrow array on ``v``'s memory, non-finite values null (the validity bitmap is
    packed by numpy: pa.array(v, mask=...) takes 0.1 s per 10^6 values)."""
    import numpy as np
    import pyarrow as pa

    v = np.ascontiguousarray(v, dtype=np.float64)
    finite = np.isfinite(v)
    if finite.all():
        return pa.array(v)
    bits = np.packbits(finite, bitorder="little")
    return pa.Array.from_buffers(pa.float64(), len(v), [pa.py_buffer(bits), pa.py_buffer(v)])


def _label_array(v, most: int = 16):
    """A string Arrow array of a numpy str array with few distinct values (``reduction``),
    through integer codes (pa.array of a numpy str array takes 0.25 s per 10^6 values)."""
    import numpy as np
    import pyarrow as pa

    codes = np.full(len(v), -1, dtype=np.int8)
    labels: list[str] = []
    left = np.ones(len(v), dtype=bool)
    while left.any():
        if len(labels) == most:
            return pa.array(v)
        label = v[int(np.argmax(left))]
        hit = v == label
        codes[hit] = len(labels)
        left &= ~hit
        labels.append(str(label))
    return pa.DictionaryArray.from_arrays(pa.array(codes), pa.array(labels, pa.string())).cast(
        pa.string())


def columns_table(out: dict, metadata: dict[str, str]):
    """A columnar batch response (service.batch_columns) as a pyarrow Table: nested objects as
    dotted column names, float arrays with non-finite values as nulls (as JSON writes them)."""
    import numpy as np
    import pyarrow as pa

    names, arrays = [], []

    def add(prefix: str, cols: dict) -> None:
        for k, v in cols.items():
            if isinstance(v, dict):
                add(f"{prefix}{k}.", v)
                continue
            v = np.asarray(v)
            if v.dtype.kind == "f":
                arr = _float_array(v)
            elif v.dtype.kind == "U":
                arr = _label_array(v)
            else:
                arr = pa.array(v)
            names.append(prefix + k)
            arrays.append(arr)

    add("", out["columns"])
    schema = pa.schema([pa.field(n, a.type) for n, a in zip(names, arrays)],
                       metadata={k.encode(): v.encode() for k, v in metadata.items()})
    return pa.Table.from_arrays(arrays, schema=schema)


def batch_metadata(version: str, out: dict, form: str | None) -> dict[str, str]:
    meta = {"gear_rattle.version": version, "gear_rattle.analysis": str(out["analysis"]),
            "gear_rattle.count": str(out["count"]), "gear_rattle.failed": str(out["failed"])}
    if form:
        meta["gear_rattle.form"] = form
    return meta


def stream_bytes(tbl) -> memoryview:
    """An Arrow IPC stream of ``tbl`` (a Starlette Response takes the memoryview as it is)."""
    import pyarrow as pa

    # sized first (no data copied), then written once into its final buffer
    mock = pa.MockOutputStream()
    with pa.ipc.new_stream(mock, tbl.schema) as w:
        w.write_table(tbl)
    out = bytearray(mock.size())
    with pa.ipc.new_stream(pa.FixedSizeBufferWriter(pa.py_buffer(out)), tbl.schema) as w:
        w.write_table(tbl)
    return memoryview(out)


class Parts:
    """A write-only file for pa.PythonFile that keeps what it is given: pyarrow hands the
    IPC writer's body buffers over as they are (views of the table's own memory), so the
    stream is collected without copying its data."""

    closed = False

    def __init__(self) -> None:
        self.parts: list[memoryview] = []
        self.size = 0

    def write(self, data) -> int:
        view = memoryview(data).cast("B")
        self.parts.append(view)
        self.size += len(view)
        return len(view)

    def tell(self) -> int:
        return self.size

    def flush(self) -> None:
        pass

    def close(self) -> None:
        self.closed = True

    def writable(self) -> bool:
        return True


def stream_parts(tbl) -> tuple[list[memoryview], int]:
    """An Arrow IPC stream of ``tbl`` as the list of its parts, in order, and its length: the
    same bytes as :func:`stream_bytes` (tests/test_arrow_batch.py), but the column buffers are
    views of ``tbl``'s memory, not copied (163 MB for 10^6 rows: 0.2 s saved)."""
    import pyarrow as pa

    sink = Parts()
    with pa.ipc.new_stream(pa.PythonFile(sink, mode="w"), tbl.schema) as w:
        w.write_table(tbl)
    return sink.parts, sink.size


def pieces(views, part: int):
    """The memoryviews ``views`` cut into zero-copy pieces of at most ``part`` bytes, in order."""
    for view in views:
        for a in range(0, len(view), part):
            yield view[a:a + part]


def _drain(sink: Parts, part: int):
    views, sink.parts = sink.parts, []
    yield from pieces(views, part)


def stream_tables(tables, part: int):
    """An Arrow IPC stream of consecutive tables of one schema, one record batch each, as
    zero-copy memoryview pieces of at most ``part`` bytes; each table is written as soon as
    ``tables`` gives it, so the first rows are on the wire while later ones are computed. The
    rows read back are those of the tables concatenated (tests/test_arrow_batch.py)."""
    import pyarrow as pa

    sink = Parts()
    writer = None
    for tbl in tables:
        if writer is None:
            writer = pa.ipc.new_stream(pa.PythonFile(sink, mode="w"), tbl.schema)
        writer.write_table(tbl)
        yield from _drain(sink, part)
    if writer is not None:
        writer.close()  # the end-of-stream marker
        yield from _drain(sink, part)
