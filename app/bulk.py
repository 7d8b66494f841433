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
