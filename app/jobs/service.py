"""What the /v1/jobs routes do: submit, look up, page and stream results, summarise, cancel.

One :class:`Jobs` per app (``app.state.jobs``), created on the first jobs request or at
startup when the store already exists (so that jobs left unfinished by a crash resume at
once); the runner thread stops with the app.
"""

from __future__ import annotations

import hashlib
import os
import threading
import time
from collections import OrderedDict
from typing import Any, Iterator

import orjson

from ..settings import Settings
from . import plan, work
from .runner import Runner
from .store import FINISHED, IdempotencyConflict, JobStore, QuotaError

_create_lock = threading.Lock()


class Jobs:
    """The job store and its runner for one app."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.store = JobStore(settings.db_path)
        self.runner = Runner(self.store, settings)
        self.runner.start()

    def close(self) -> None:
        self.runner.stop()
        self.store.close()


def jobs_of(app, create: bool = True) -> Jobs | None:
    """The app's :class:`Jobs`, created on first use."""
    jobs = getattr(app.state, "jobs", None)
    if jobs is None and create:
        with _create_lock:
            jobs = getattr(app.state, "jobs", None)
            if jobs is None:
                jobs = app.state.jobs = Jobs(app.state.settings)
    return jobs


def start_if_store_exists(app) -> None:
    """App startup: resume unfinished jobs when there is a store to resume from."""
    if os.path.exists(app.state.settings.db_path):
        jobs_of(app)


def stop(app) -> None:
    jobs = getattr(app.state, "jobs", None)
    if jobs is not None:
        jobs.close()
        app.state.jobs = None


# --------------------------------------------------------------------------------------------
# Shaping


def job_out(row: dict, settings: Settings) -> dict:
    """A stored job row as the JobOut body."""
    done, total = row["done"], row["total"]
    status = row["status"]
    eta = None
    if status == "done":
        eta = 0.0
    elif status == "running" and row["run_started_at"] and done > row["run_done0"]:
        rate = (done - row["run_done0"]) / max(time.time() - row["run_started_at"], 1e-9)
        eta = (total - done) / rate
    finished = row["finished_at"]
    return {
        "id": row["id"], "kind": row["kind"], "analysis": row["analysis"], "status": status,
        "progress": {"done": done, "total": total, "chunks_done": row["chunks_done"],
                     "chunks_total": row["chunks_total"],
                     "fraction": done / total if total else 1.0, "eta_seconds": eta},
        "failed_items": row["failed_items"], "error": row["error"],
        "created_at": row["created_at"], "started_at": row["started_at"],
        "finished_at": finished,
        "expires_at": None if finished is None else
        finished + settings.jobs_retention_days * 86400.0,
        "seed": row["seed"], "results_url": f"/v1/jobs/{row['id']}/results",
    }


def prepare(spec, settings: Settings) -> dict:
    """A parsed spec resolved for storing (raises :class:`plan.SpecError`): its JSON
    encoding, the few columns the store keeps beside it, its estimated result size and the hash
    that an Idempotency-Key is compared by (the spec as the client sent it, items validated)."""
    resolved = plan.resolve(spec, settings)
    given = {**resolved, "seed": getattr(spec, "seed", None)}  # a chosen seed is not the client's
    bounds = plan.chunk_bounds(resolved["total"], resolved["chunk_size"])
    out = {"meta": {k: resolved.get(k) for k in ("kind", "analysis", "total", "seed")},
           "chunks": len(bounds), "estimate": int(plan.estimate_bytes(resolved)),
           "hash": hashlib.sha256(orjson.dumps(given, option=orjson.OPT_SORT_KEYS)).hexdigest(),
           "item_chunks": None}
    if resolved["kind"] == "batch":
        # items stored per chunk: the runner (a thread of the server) then never parses 10^6
        # items at once, and each worker reads only its own chunk's
        items = resolved.pop("items")
        resolved["items_stored"] = True
        out["item_chunks"] = [orjson.dumps(items[a:a + n]) for a, n in bounds]
    out["blob"] = orjson.dumps(resolved)
    return out


def prepare_body(body: bytes, settings: Settings) -> tuple[str, Any, Any]:
    """A raw POST /v1/jobs body parsed, validated and prepared (in an offload worker):
    ``("ok", prepared, None)`` or ``("error", status, error body bytes)``."""
    from fastapi.exceptions import RequestValidationError
    from pydantic import TypeAdapter, ValidationError

    from ..errors import error_body, pydantic_details
    from ..jsonio import dumps, parse_body
    from .specs import JobSpec

    try:
        spec = TypeAdapter(JobSpec).validate_python(parse_body(body))
        return "ok", prepare(spec, settings), None
    except RequestValidationError as exc:
        return "error", 422, dumps(error_body(pydantic_details(exc.errors())))
    except ValidationError as exc:
        return "error", 422, dumps(error_body(pydantic_details(exc.errors(include_url=False),
                                                              prefix=("body",))))
    except plan.SpecError as exc:
        return "error", exc.status, dumps(error_body(exc.details))


def submit_prepared(jobs: Jobs, owner: str, prepared: dict, idempotency_key: str | None
                    ) -> tuple[dict, bool]:
    """Store a prepared spec (raises :class:`plan.SpecError` for the per-key limits and an
    Idempotency-Key reused with another spec); (job row, created)."""
    s = jobs.settings
    if jobs.store.count_unfinished(owner) >= s.jobs_max_queued:
        raise plan.SpecError(429, [plan.detail(
            "too_many_jobs", ["body"], s.jobs_max_queued,
            f"at most {s.jobs_max_queued} unfinished jobs per API key "
            "(GEAR_RATTLE_JOBS_MAX_QUEUED); wait for one to finish or cancel one")])
    try:
        job_id, created = jobs.store.create(
            owner, prepared["blob"], prepared["chunks"], idempotency_key, meta=prepared["meta"],
            request_hash=prepared["hash"], estimate=prepared["estimate"],
            quota_bytes=s.jobs_quota_bytes, max_jobs=s.jobs_max_stored,
            item_chunks=prepared.get("item_chunks"))
    except QuotaError as exc:
        raise plan.SpecError(exc.status, [plan.detail(
            "quota_exceeded", ["body"], exc.value, exc.rule)]) from None
    except IdempotencyConflict as exc:
        raise plan.SpecError(409, [plan.detail(
            "idempotency_conflict", ["header", "idempotency-key"], idempotency_key,
            f"this Idempotency-Key was used for job {exc.job_id} with a different spec; use a "
            "new key for a new job")]) from None
    jobs.runner.notify()
    return jobs.store.get(job_id), created


def submit(jobs: Jobs, owner: str, spec, idempotency_key: str | None) -> tuple[dict, bool]:
    """Resolve and store a spec (raises :class:`plan.SpecError`); (job row, created)."""
    return submit_prepared(jobs, owner, prepare(spec, jobs.settings), idempotency_key)


#: Rows of a binary-column chunk turned into objects at a time while streaming NDJSON (a PLC
#: sweep chunk has 2.5 * 10^5).
STREAM_ROWS = 25_000

_READERS: "OrderedDict[str, object]" = OrderedDict()
_READERS_LOCK = threading.Lock()


def inputs_of(jobs: Jobs, row: dict):
    """The swept-values reader of a sweep job (a few cached: random samples are generated once)."""
    if row["kind"] != "sweep":
        return None
    with _READERS_LOCK:
        reader = _READERS.get(row["id"])
        if reader is None:
            reader = _READERS[row["id"]] = plan.inputs_reader(jobs.store.spec(row["id"]))
            while len(_READERS) > 8:
                _READERS.popitem(last=False)
        else:
            _READERS.move_to_end(row["id"])
        return reader


def _contiguous(index: list[tuple[int, int, int]]) -> tuple[list[tuple[int, int, int]], int]:
    """The stored chunks that form a gap-free prefix from item 0, and its length."""
    out, end = [], 0
    for idx, start, count in index:
        if start != end:
            break
        out.append((idx, start, count))
        end = start + count
    return out, end


def results_page(jobs: Jobs, row: dict, offset: int, limit: int) -> dict:
    index, available = _contiguous(jobs.store.chunk_index(row["id"]))
    reader = inputs_of(jobs, row)
    results: list[dict] = []
    stop = min(offset + limit, available)
    for idx, start, count in index:
        if start + count <= offset or start >= stop:
            continue
        results += work.rows_of(jobs.store.chunk_data(row["id"], idx), reader,
                                max(offset - start, 0), stop - start)
    nxt = stop if stop < available or (stop < row["total"] and row["status"] not in FINISHED) \
        else None
    return {"id": row["id"], "status": row["status"], "offset": offset, "limit": limit,
            "count": len(results), "available": available, "total": row["total"],
            "next_offset": nxt, "results": results}


def results_ndjson(jobs: Jobs, row: dict, offset: int, limit: int | None) -> Iterator[bytes]:
    """One JSON line per result, from ``offset`` (the finished prefix; one chunk's bytes and at
    most :data:`STREAM_ROWS` of its rows in memory)."""
    index, available = _contiguous(jobs.store.chunk_index(row["id"]))
    reader = inputs_of(jobs, row)
    stop = available if limit is None else min(offset + limit, available)
    for idx, start, count in index:
        if start + count <= offset or start >= stop:
            continue
        data = jobs.store.chunk_data(row["id"], idx)
        lo, hi = max(offset - start, 0), min(stop - start, count)
        step = STREAM_ROWS if work.is_columns(data) else hi - lo  # JSON: decoded once
        for a in range(lo, hi, step):
            rows = work.rows_of(data, reader, a, min(a + step, hi))
            with work.no_cyclic_gc():
                lines = b"".join(orjson.dumps(r) + b"\n" for r in rows)
            del rows
            yield lines
