"""Chunk functions: top-level and picklable, run in a worker process (local pool or Dask).

Each takes plain data (lists, dicts, numpy arrays, :class:`~app.settings.Settings`) and returns
``(data, count, failed)``: the chunk's results encoded as JSON bytes (encoded in the worker, so
that the server process only writes them), the number of items and how many carry an `error`.

The results are computed by the code paths of the single-analysis endpoints and of
``POST /v1/batch`` (app/service.py): a PLC chunk is one vectorised solver call, and each item of
the slower analyses goes through the same request model and service function as its route.

Two encodings of a chunk (see :func:`rows_of`):

- ``{"rows": [...]}``: one result dict per item;
- ``{"start", "n", "inputs": {field: [...]}, "columns": {key: [...] or {sub: [...]}}}``: a PLC
  sweep chunk as columns, turned into rows when read.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import orjson

from solver.errors import DomainError, SolverError
from solver.model import DESIGN_FIELDS, MODEL_FIELDS, Design, Model

from .. import service
from ..errors import detail
from ..settings import Settings
from . import analyses

_DUMP = orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS


def _encode(obj: Any) -> bytes:
    return orjson.dumps(obj, option=_DUMP)


def _failed(rows: list[dict]) -> int:
    return sum(1 for r in rows if isinstance(r, dict) and "error" in r)


def _run_items(analysis: str, items: list, settings: Settings) -> list[dict]:
    """Per-item results, exactly as POST /v1/batch computes them."""
    if analysis == "plc":
        return service._batch_plc_items(items)
    a = analyses.get(analysis)

    def run(req, s):
        try:
            return a.run(req, s)
        except NotImplementedError as exc:  # the route's 501, as this item's error
            raise SolverError(str(exc) or f"{analysis} is not available in this build") from exc

    return service._batch_each(items, a.request, run, settings)


def batch_chunk(analysis: str, items: list, settings: Settings) -> tuple[bytes, int, int]:
    """A chunk of a batch job: the items' single-analysis responses (or errors), in order."""
    rows = _run_items(analysis, items, settings)
    return _encode({"rows": rows}), len(rows), _failed(rows)


def _keep(result: dict, outputs: list[str] | None) -> dict:
    if outputs is None or "error" in result:
        return result
    return {k: result[k] for k in outputs if k in result}


def _sweep_rows(analysis, group, base, options, outputs, inputs, start, settings) -> list[dict]:
    fields = list(inputs)
    n = len(inputs[fields[0]])
    cols = {f: np.asarray(inputs[f], dtype=float).tolist() for f in fields}
    items = [{group: {**base, **{f: cols[f][j] for f in fields}}, **options} for j in range(n)]
    results = _run_items(analysis, items, settings)
    return [{"index": start + j, "inputs": {f: cols[f][j] for f in fields},
             "result": _keep(r, outputs)} for j, r in enumerate(results)]


def _plc_columns(group: str, base: dict, inputs: dict, n: int) -> dict | None:
    """The chunk's PLC response columns, or None when some item needs the per-item path."""
    names = DESIGN_FIELDS if group == "design" else MODEL_FIELDS
    arrays = {k: (np.asarray(inputs[k], dtype=float) if k in inputs else np.full(n, float(base[k])))
              for k in names}
    try:
        with np.errstate(all="ignore"):
            m = Design(**arrays).to_model() if group == "design" else Model(**arrays)
    except DomainError:
        return None
    m = m.broadcast()
    cols = service.plc_columns(service._analyse_plc(m), m,
                               arrays["pitch_radius"] if group == "design" else None)
    if not np.all(np.isfinite(cols["epsilon_crit"])):
        return None  # overflow: those items get the single route's error
    cols["reduction"] = cols["reduction"].tolist()  # orjson encodes no numpy str arrays
    return cols


def sweep_chunk(analysis: str, group: str, base: dict, options: dict, outputs: list[str] | None,
                inputs: dict[str, np.ndarray], start: int, settings: Settings
                ) -> tuple[bytes, int, int]:
    """A chunk of a sweep: samples ``start ..`` with swept values ``inputs`` (one array per axis).

    PLC: one vectorised solver call on the whole chunk, stored as columns; its rows equal
    ``POST /v1/plc`` of each sample. Other analyses: one request per sample through the route's
    code path.
    """
    n = len(next(iter(inputs.values())))
    if analysis == "plc" and not options:
        cols = _plc_columns(group, base, inputs, n)
        if cols is not None:
            keep = outputs or list(cols)
            return _encode({"start": start, "n": n, "inputs": inputs,
                            "columns": {k: cols[k] for k in keep}}), n, 0
    rows = _sweep_rows(analysis, group, base, options, outputs, inputs, start, settings)
    return _encode({"rows": rows}), n, sum(1 for r in rows if "error" in r["result"])


def basins_chunk(model: dict, spec: dict, psis: list[float], start: int) -> tuple[bytes, int, int]:
    """Rows ``start ..`` of a basin map: one :func:`solver.simulate.basins` call per initial Psi,
    over the full grid of initial Phi."""
    from solver.simulate import basins

    rows = []
    for j, p in enumerate(psis):
        try:
            res = basins(Model(**model), spec["phi_range"], (p, p), n_phi=spec["n_phi"], n_psi=1,
                         periods=spec["periods"], transient_periods=spec["transient_periods"],
                         z=spec["z"], restitution=spec["restitution"])
        except SolverError as exc:
            info = detail("domain_error", ["body"], None, str(exc))
            rows.append({"row": start + j, "psi": p,
                         "error": {k: info[k] for k in ("field", "value", "rule")}})
            continue
        rows.append({"row": start + j, "psi": float(p), "phi": res.phi,
                     "types": [str(t) for t in res.types[0]],
                     "max_impact_velocity": res.max_impact_velocity[0],
                     "chatter": res.chatter[0], "counts": res.counts})
    return _encode({"rows": rows}), len(rows), _failed(rows)


# --------------------------------------------------------------------------------------------
# Reading stored chunks


def _column_rows(obj: dict) -> list[dict]:
    start, n = obj["start"], obj["n"]
    inputs, cols = obj["inputs"], obj["columns"]
    flat = {k: v for k, v in cols.items() if not isinstance(v, dict)}
    nested = {k: v for k, v in cols.items() if isinstance(v, dict)}
    fields = list(inputs)
    rows = []
    for j in range(n):
        result = {}
        for k in cols:  # keep the stored key order (the response's field order)
            if k in flat:
                result[k] = flat[k][j]
            else:
                result[k] = {s: c[j] for s, c in nested[k].items()}
        rows.append({"index": start + j, "inputs": {f: inputs[f][j] for f in fields},
                     "result": result})
    return rows


def rows_of(data: bytes) -> list[dict]:
    """The result rows of one stored chunk."""
    obj = orjson.loads(data)
    return obj["rows"] if "rows" in obj else _column_rows(obj)


def columns_of(data: bytes) -> dict:
    """One stored chunk as columns: ``{"inputs": {field: list}, "result": {key: list},
    "error": [bool]}`` (what the sweep summary reads)."""
    obj = orjson.loads(data)
    if "rows" not in obj:
        cols = obj["columns"]
        return {"inputs": obj["inputs"], "result": {k: v for k, v in cols.items()
                                                    if not isinstance(v, dict)},
                "error": [False] * obj["n"]}
    rows = obj["rows"]
    fields = list(rows[0]["inputs"]) if rows else []
    keys = sorted({k for r in rows if "error" not in r["result"] for k in r["result"]})
    return {"inputs": {f: [r["inputs"][f] for r in rows] for f in fields},
            "result": {k: [r["result"].get(k) for r in rows] for k in keys},
            "error": ["error" in r["result"] for r in rows]}
