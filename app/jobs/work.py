"""Chunk functions: top-level and picklable, run in a worker process (local pool or Dask).

Each takes plain data (lists, dicts, numpy arrays, :class:`~app.settings.Settings`) and returns
``(data, count, failed)``: the chunk's results encoded as bytes, the number of items and how
many carry an `error`. On the local pool :func:`store_chunk` wraps them: the worker commits its
own chunk to the job store (results and progress in one transaction, exactly as the runner
would), so that the results never travel through the pool's pipe and the server process does
no per-chunk work but bookkeeping. A Dask worker may run on another machine: it returns the
bytes and the runner stores them.

The results are computed by the code paths of the single-analysis endpoints and of
``POST /v1/batch`` (app/service.py): a PLC chunk is one vectorised solver call, and each item of
the slower analyses goes through the same request model and service function as its route.

Two encodings of a chunk (see :func:`rows_of`):

- JSON ``{"rows": [...]}``: one result dict per item;
- a PLC sweep chunk as binary columns (``GRC1``, :func:`encode_columns`): the response fields
  as raw float64 / bool arrays (closed_forms.* and model.* flattened), 8 bytes a number instead
  of ~20 as JSON text, and without the swept values, which :func:`app.jobs.plan.sweep_points`
  regenerates exactly from the stored spec. Turned into rows when read.
"""

from __future__ import annotations

import fcntl
import gc
import math
import os
import threading
from collections import OrderedDict
from contextlib import contextmanager
from typing import Any

import numpy as np
import orjson

from solver.errors import DomainError, SolverError
from solver.model import DESIGN_FIELDS, MODEL_FIELDS, Design, Model

from .. import service
from ..errors import detail
from ..settings import Settings
from . import analyses
from .store import JobStore

_DUMP = orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS


def _encode(obj: Any) -> bytes:
    return orjson.dumps(obj, option=_DUMP)


def _failed(rows: list[dict]) -> int:
    return sum(1 for r in rows if isinstance(r, dict) and "error" in r)


def _run_items(analysis: str, items: list, settings: Settings) -> list[dict]:
    """Per-item results, exactly as POST /v1/batch computes them; an item that failed
    validation at submission (:data:`app.jobs.plan.ITEM_ERROR_KEY`) gets its stored error, and
    an item whose computation raises carries its own error (the others are computed)."""
    from .plan import ITEM_ERROR_KEY

    stored = {i: it[ITEM_ERROR_KEY] for i, it in enumerate(items)
              if type(it) is dict and ITEM_ERROR_KEY in it}
    if stored:
        keep = [i for i in range(len(items)) if i not in stored]
        rows = _run_items(analysis, [items[i] for i in keep], settings)
        out: list = [None] * len(items)
        for i, r in zip(keep, rows):
            out[i] = r
        for i, e in stored.items():
            out[i] = e
        return out
    a = analyses.get(analysis)
    if a.run_items is not None:  # vectorised over the chunk (plc, envelope)
        return a.run_items(items)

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


def stored_batch_chunk(db_path: str, analysis: str, job_id: str, idx: int, settings: Settings
                       ) -> tuple[bytes, int, int]:
    """:func:`batch_chunk` of chunk ``idx`` of a job whose items are in the store."""
    store, _ = _store(db_path)
    return batch_chunk(analysis, store.items(job_id, idx), settings)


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
    return cols


#: Rows per vectorised PLC solver call inside a chunk: the solver's few dozen temporaries of
#: 5 * 10^4 float64 stay in a core's cache, and 10^6 designs solve ~10 % faster in such blocks
#: than in blocks of 10^5 (and ~30 % faster than in blocks of 2 * 10^5); a chunk, the unit
#: that is stored, can be larger.
PLC_BLOCK = 50_000


def plc_blocks(n: int) -> list[tuple[int, int]]:
    """(start, stop) of the solver calls of a PLC chunk of ``n`` rows."""
    return [(a, min(a + PLC_BLOCK, n)) for a in range(0, n, PLC_BLOCK)]


def sweep_chunk(analysis: str, group: str, base: dict, options: dict, outputs: list[str] | None,
                inputs: dict[str, np.ndarray], start: int, settings: Settings
                ) -> tuple[bytes, int, int]:
    """A chunk of a sweep: samples ``start ..`` with swept values ``inputs`` (one array per axis,
    or ``{"grid": spec, "start", "count"}`` for a grid, whose points the worker computes).

    PLC: vectorised solver calls on blocks of :data:`PLC_BLOCK` samples, stored as binary
    columns; its rows equal ``POST /v1/plc`` of each sample. Other analyses: one request per
    sample through the route's code path.
    """
    if "grid" in inputs:  # a grid chunk: its points from the spec (no arrays shipped)
        from .plan import sweep_points

        inputs = sweep_points(inputs["grid"], inputs["start"], inputs["count"])
    n = len(next(iter(inputs.values())))
    if analysis == "plc" and not options:
        parts = []
        for a, b in plc_blocks(n):
            try:
                cols = _plc_columns(group, base, {k: v[a:b] for k, v in inputs.items()}, b - a)
            except Exception:  # noqa: BLE001 - the per-item path isolates the failing sample
                cols = None
            if cols is None:
                break
            parts.append({k: cols[k] for k in (outputs or list(cols))})
            del cols
        else:
            return encode_columns(start, n, _joined(parts)), n, 0
    if analysis == "envelope":  # vectorised over the chunk's samples, validated once
        from .. import service_envelope

        rows = service_envelope.sweep_rows(base, options, outputs, inputs, start)
        if rows is not None:
            return _encode({"rows": rows}), n, 0
    rows = _sweep_rows(analysis, group, base, options, outputs, inputs, start, settings)
    return _encode({"rows": rows}), n, sum(1 for r in rows if "error" in r["result"])


def _joined(parts: list[dict]) -> dict:
    """One column dict from per-block ones: numeric columns as lists of their blocks (written
    one after the other by :func:`encode_columns`, not concatenated first)."""
    if len(parts) == 1:
        return parts[0]
    out: dict = {}
    for k, v in parts[0].items():
        if isinstance(v, dict):
            out[k] = {sub: [p[k][sub] for p in parts] for sub in v}
        else:
            out[k] = [p[k] for p in parts]
    return out


def basins_chunk(model: dict, spec: dict, psis: list[float], start: int) -> tuple[bytes, int, int]:
    """Rows ``start ..`` of a basin map: one :func:`solver.simulate.basins` call per initial Psi,
    over the full grid of initial Phi."""
    from solver.simulate import basins

    rows = []
    for j, p in enumerate(psis):
        try:
            res = basins(Model(**model), spec["phi_range"], (p, p), n_phi=spec["n_phi"], n_psi=1,
                         periods=spec["periods"], transient_periods=spec["transient_periods"],
                         z=spec["z"], restitution=spec["restitution"],
                         # specs stored before the option existed are impacting-model maps
                         stiffness=spec.get("stiffness", "impact"))
        except Exception as exc:  # noqa: BLE001 - one failing row carries its own error
            info = (detail("domain_error", ["body"], None, str(exc)) if isinstance(
                exc, SolverError) else service.internal_detail(exc))
            rows.append({"row": start + j, "psi": p,
                         "error": {k: info[k] for k in ("field", "value", "rule")}})
            continue
        rows.append({"row": start + j, "psi": float(p), "phi": res.phi,
                     "types": [str(t) for t in res.types[0]],
                     "max_impact_velocity": res.max_impact_velocity[0],
                     "chatter": res.chatter[0], "counts": res.counts,
                     # when each start was identified [rev] (null: unsettled)
                     "identified_at": [None if np.isnan(x) else float(x)
                                       for x in res.identified_at[0]]})
    return _encode({"rows": rows}), len(rows), _failed(rows)


def budget_rows(spec: dict, start: int, n: int, budget: float) -> bytes:
    """The stored results of a chunk stopped at its wall-clock budget: each item carries a
    ``budget_exceeded`` error (the job goes on with its other chunks)."""
    rule = (f"budget_exceeded: this item's chunk ran past its {budget:.0f} s wall-clock budget "
            "(GEAR_RATTLE_JOBS_CHUNK_BUDGET_SECONDS plus each item's allowance) and was stopped; "
            "submit it with fewer items per chunk or a smaller problem")
    err = {"field": "body", "value": None, "rule": rule}
    item = {"error": err, "errors": [err]}
    if spec["kind"] == "batch":
        rows = [item] * n
    elif spec["kind"] == "sweep":
        from .plan import sweep_points

        pts = sweep_points(spec, start, n)
        cols = {f: np.asarray(v, dtype=float).tolist() for f, v in pts.items()}
        rows = [{"index": start + j, "inputs": {f: cols[f][j] for f in cols}, "result": item}
                for j in range(n)]
    else:
        rows = [{"row": start + j, "psi": None, "error": err} for j in range(n)]
    return _encode({"rows": rows})


#: Job stores a worker process keeps open (tests use a store per test).
_STORES_OPEN = 4
_stores: "OrderedDict[str, tuple[JobStore, Any]]" = OrderedDict()


def _store(path: str) -> tuple[JobStore, Any]:
    """The store at ``path`` and its commit lock file (``<path>-commit``)."""
    entry = _stores.pop(path, None)
    if entry is None:
        entry = (JobStore(path), open(path + "-commit", "a+"))  # *.sqlite3-* is ignored
    _stores[path] = entry
    while len(_stores) > _STORES_OPEN:
        store, lock = _stores.popitem(last=False)[1]
        store.close()
        lock.close()
    return entry


def running_marker(db_path: str, job_id: str, idx: int) -> str:
    """The file a local worker holds while it runs chunk ``idx`` of ``job_id``: its pid, and by
    its mtime the chunk's start, so that the runner can stop it (cancel, budget)."""
    return os.path.join(db_path + "-running", f"{job_id}.{idx}")


def store_chunk(db_path: str, job_id: str, idx: int, start: int, n: int, fn, *args
                ) -> tuple[str | None, int, int]:
    """Run chunk function ``fn(*args)`` and commit its results to the job store at ``db_path``
    (:meth:`JobStore.finish_chunk`: nothing is written when the job is no longer running).
    Returns (the job's status after the commit or None, count, failed).

    Workers take turns through a file lock around the commit: workers that finish together
    (equal chunks started together) would otherwise meet on SQLite's write lock, whose busy
    handler sleeps 1, 2, 5, 10 ms... where the lock hands over at once.
    """
    marker = running_marker(db_path, job_id, idx)
    try:
        os.makedirs(os.path.dirname(marker), exist_ok=True)
        with open(marker, "w") as f:
            f.write(str(os.getpid()))
    except OSError:
        marker = None
    try:
        data, count, failed = fn(*args)
    finally:
        if marker is not None:
            try:
                os.unlink(marker)
            except OSError:
                pass
    store, lock = _store(db_path)
    fcntl.flock(lock.fileno(), fcntl.LOCK_EX)
    try:
        return store.finish_chunk(job_id, idx, start, n, data, failed), count, failed
    finally:
        fcntl.flock(lock.fileno(), fcntl.LOCK_UN)


# --------------------------------------------------------------------------------------------
# Binary columns


MAGIC = b"GRC1"


def _column(v) -> np.ndarray | list[np.ndarray]:
    if isinstance(v, list):  # blocks of one column (see _joined)
        parts = [np.asarray(a) for a in v]
        return np.concatenate(parts) if parts[0].dtype.kind in "US" else parts
    return np.asarray(v)


def encode_columns(start: int, n: int, cols: dict) -> bytearray:
    """``MAGIC``, header length (4 bytes LE), JSON header, then each column's raw bytes.

    Nested columns (dicts of arrays) are flattened to ``key.sub``; string columns (reduction)
    are stored as uint8 codes into their categories. A column may be given as a list of
    arrays (consecutive blocks). Each column is converted straight into its place in the one
    output buffer (a single copy of the data).
    """
    flat: list[tuple[str, Any]] = []
    for k, v in cols.items():
        if isinstance(v, dict):
            flat += [(f"{k}.{sub}", _column(a)) for sub, a in v.items()]
        else:
            flat.append((k, _column(v)))
    meta, arrays, offset = [], [], 0
    for key, arr in flat:
        parts = arr if isinstance(arr, list) else [arr]
        entry: dict = {"key": key}
        if parts[0].dtype.kind in "US":
            cats, codes = np.unique(parts[0], return_inverse=True)
            entry["categories"] = cats.tolist()
            parts, dtype = [codes], np.dtype(np.uint8)
        else:
            dtype = np.dtype(np.bool_) if parts[0].dtype.kind == "b" else np.dtype("<f8")
        nbytes = sum(p.size for p in parts) * dtype.itemsize
        entry.update(dtype=dtype.str, offset=offset, nbytes=nbytes)
        meta.append(entry)
        arrays.append((parts, dtype))
        offset += nbytes
    header = orjson.dumps({"start": start, "n": n, "columns": meta})
    body = 8 + len(header)
    out = bytearray(body + offset)
    out[:4] = MAGIC
    out[4:8] = len(header).to_bytes(4, "little")
    out[8:body] = header
    for entry, (parts, dtype) in zip(meta, arrays):
        at = body + entry["offset"]
        for p in parts:
            np.frombuffer(out, dtype=dtype, count=p.size, offset=at)[:] = p.ravel()
            at += p.size * dtype.itemsize
    return out


def decode_columns(data: bytes) -> tuple[dict, dict[str, np.ndarray]]:
    """(header, {flattened key: array}) of a chunk from :func:`encode_columns`."""
    hlen = int.from_bytes(data[4:8], "little")
    header = orjson.loads(data[8:8 + hlen])
    body = memoryview(data)[8 + hlen:]
    out = {}
    for c in header["columns"]:
        arr = np.frombuffer(body[c["offset"]:c["offset"] + c["nbytes"]], dtype=c["dtype"])
        if "categories" in c:
            arr = np.asarray(c["categories"], dtype=object)[arr]
        out[c["key"]] = arr
    return header, out


def _py(arr: np.ndarray) -> list:
    """Python values of a column, NaN as None (as the single routes answer)."""
    out = arr.tolist()
    if arr.dtype.kind == "f" and not np.all(np.isfinite(arr)):
        out = [x if math.isfinite(x) else None for x in out]
    return out


# --------------------------------------------------------------------------------------------
# Reading stored chunks


_gc_lock = threading.Lock()
_gc_state = {"holders": 0, "was_enabled": True}


@contextmanager
def no_cyclic_gc():
    """Pause the cycle collector while building 10^5 acyclic row dicts: its full passes over
    the growing list halve the speed, and plain reference counting frees these rows anyway."""
    with _gc_lock:
        if _gc_state["holders"] == 0:
            _gc_state["was_enabled"] = gc.isenabled()
        _gc_state["holders"] += 1
        gc.disable()
    try:
        yield
    finally:
        with _gc_lock:
            _gc_state["holders"] -= 1
            if _gc_state["holders"] == 0 and _gc_state["was_enabled"]:
                gc.enable()


def _column_rows(data: bytes, inputs_of, lo: int, hi: int | None) -> list[dict]:
    header, flat = decode_columns(data)
    lo, hi, _ = slice(lo, hi).indices(header["n"])
    hi = max(lo, hi)
    start, n = header["start"] + lo, hi - lo
    flat = {k: v[lo:hi] for k, v in flat.items()}  # only the rows asked for become objects
    inputs = inputs_of(start, n)
    fields = list(inputs)
    groups: dict[str, list[str]] = {}
    for k in flat:  # the response's key order; nested keys grouped under their parent
        groups.setdefault(k.split(".", 1)[0], []).append(k)
    tops, cols = list(groups), []
    for top, keys in groups.items():
        if keys == [top]:
            cols.append(_py(flat[top]))
        else:
            subs = [k.split(".", 1)[1] for k in keys]
            cols.append([dict(zip(subs, v)) for v in zip(*(_py(flat[k]) for k in keys))])
    with no_cyclic_gc():
        return [{"index": i, "inputs": dict(zip(fields, iv)), "result": dict(zip(tops, rv))}
                for i, iv, rv in zip(range(start, start + n),
                                     zip(*(inputs[f].tolist() for f in fields)), zip(*cols))]


def is_columns(data: bytes) -> bool:
    return data[:4] == MAGIC


def rows_of(data: bytes, inputs_of=None, lo: int = 0, hi: int | None = None) -> list[dict]:
    """The result rows ``lo:hi`` of one stored chunk (all by default; a column chunk builds row
    objects for those only); ``inputs_of(start, count)`` gives the swept values of a column
    chunk (:func:`app.jobs.plan.sweep_points` of its spec)."""
    if is_columns(data):
        return _column_rows(data, inputs_of, lo, hi)
    return orjson.loads(data)["rows"][lo:hi]


def columns_of(data: bytes, inputs_of=None) -> dict:
    """One stored chunk as columns: ``{"inputs": {field: array}, "result": {key: array or
    list}, "error": bool array}`` (what the sweep summary reads)."""
    if is_columns(data):
        header, flat = decode_columns(data)
        return {"inputs": inputs_of(header["start"], header["n"]),
                "result": {k: v for k, v in flat.items() if "." not in k},
                "error": np.zeros(header["n"], dtype=bool)}
    rows = orjson.loads(data)["rows"]
    fields = list(rows[0]["inputs"]) if rows else []
    keys = sorted({k for r in rows if "error" not in r["result"] for k in r["result"]})
    return {"inputs": {f: np.array([r["inputs"][f] for r in rows], dtype=float) for f in fields},
            "result": {k: [r["result"].get(k) for r in rows] for k in keys},
            "error": np.array(["error" in r["result"] for r in rows], dtype=bool)}
