"""The job store: SQLite (stdlib sqlite3) in WAL mode at ``settings.db_path``.

Two tables: ``jobs`` (spec, status, progress, owner, times) and ``chunks`` (one row per finished
chunk: its results as JSON or binary columns). A chunk's results and the job's progress are
written in one transaction (:meth:`JobStore.finish_chunk`, called by the local worker that ran
the chunk, or by the runner for a Dask worker), so after a crash (kill -9 of the server or of a
worker, even in the middle of a commit, whose uncommitted WAL frames SQLite then ignores) the
store holds exactly the chunks that finished, and a resumed job runs only the missing ones: no
item is lost or duplicated. ``synchronous=NORMAL`` in WAL mode keeps every committed
transaction across a crash of the process: a commit is in the WAL file, in the OS's page cache,
before it returns (only an OS crash or power loss can drop the last ones; the database stays
consistent even then). The fsync happens at checkpoints, not at every chunk.

New stores use 64 KiB pages: a chunk's results are one large BLOB, and committing one of
10^5 PLC designs (1.7 MB) as 27 WAL frames instead of 415 halves the commit's cost.

Each thread uses its own connection; SQLite serialises the writers.

Quotas (issue 15, item 3): each job row carries its estimated result size (``estimate_bytes``,
from :func:`app.jobs.plan.estimate_bytes`), the bytes of its stored chunks (``stored_bytes``)
and its owner's quota when it was created. A submission is refused when the owner's use (stored
bytes, or the estimate while a job is unfinished, whichever is larger) plus the new estimate
passes the quota (:meth:`JobStore.create`, in the same transaction as the insert), and a chunk
that would take its owner past the quota is not written: its job fails naming the quota
(:meth:`JobStore.finish_chunk`), so the store stays within it even when an estimate is low.
New stores use ``auto_vacuum=INCREMENTAL``: the pages of purged jobs are given back to the file
system (:meth:`JobStore.reclaim`).
"""

from __future__ import annotations

import hashlib
import os
import sqlite3
import threading
import time
import uuid
from typing import Any, Iterator

import orjson

_SCHEMA = """
CREATE TABLE IF NOT EXISTS jobs (
    id TEXT PRIMARY KEY,
    owner TEXT NOT NULL,
    kind TEXT NOT NULL,
    analysis TEXT NOT NULL,
    spec BLOB NOT NULL,
    status TEXT NOT NULL,
    total INTEGER NOT NULL,
    done INTEGER NOT NULL DEFAULT 0,
    chunks_total INTEGER NOT NULL,
    chunks_done INTEGER NOT NULL DEFAULT 0,
    failed_items INTEGER NOT NULL DEFAULT 0,
    error TEXT,
    created_at REAL NOT NULL,
    started_at REAL,
    finished_at REAL,
    run_started_at REAL,
    run_done0 INTEGER NOT NULL DEFAULT 0,
    seed INTEGER,
    idempotency_key TEXT,
    request_hash TEXT,
    estimate_bytes INTEGER NOT NULL DEFAULT 0,
    stored_bytes INTEGER NOT NULL DEFAULT 0,
    quota_bytes INTEGER
);
CREATE UNIQUE INDEX IF NOT EXISTS jobs_idempotency ON jobs (owner, idempotency_key);
CREATE INDEX IF NOT EXISTS jobs_status ON jobs (status, created_at);
CREATE INDEX IF NOT EXISTS jobs_owner ON jobs (owner, created_at);
CREATE TABLE IF NOT EXISTS items (
    job_id TEXT NOT NULL,
    idx INTEGER NOT NULL,
    data BLOB NOT NULL,
    PRIMARY KEY (job_id, idx)
);
CREATE TABLE IF NOT EXISTS chunks (
    job_id TEXT NOT NULL,
    idx INTEGER NOT NULL,
    start INTEGER NOT NULL,
    count INTEGER NOT NULL,
    data BLOB NOT NULL,
    PRIMARY KEY (job_id, idx)
);
"""

#: Page size of a new store [bytes] (an existing store keeps its own).
PAGE_SIZE = 65536
#: WAL size that triggers SQLite's own checkpoint inside a commit [bytes]: a safety bound only,
#: for a store that never goes idle; normally the runner checkpoints while no chunk is in flight
#: (:meth:`JobStore.checkpoint_if_large`), so that no worker's commit pays a checkpoint (~25 ms
#: per 40 MB) inside a job.
CHECKPOINT_BYTES = 256 * 1024 * 1024
#: WAL size above which the idle runner checkpoints and truncates the WAL [bytes].
IDLE_CHECKPOINT_BYTES = 4 * 1024 * 1024

#: Largest store converted to incremental vacuum when opened [bytes].
VACUUM_CONVERT_BYTES = 256 * 1024 * 1024

UNFINISHED = ("queued", "running")
FINISHED = ("done", "failed", "cancelled")
_COLUMNS = ("id", "owner", "kind", "analysis", "status", "total", "done", "chunks_total",
            "chunks_done", "failed_items", "error", "created_at", "started_at", "finished_at",
            "run_started_at", "run_done0", "seed", "estimate_bytes", "stored_bytes")
#: Columns added after the first stores were written (added to an old store on open).
_ADDED = {"request_hash": "TEXT", "estimate_bytes": "INTEGER NOT NULL DEFAULT 0",
          "stored_bytes": "INTEGER NOT NULL DEFAULT 0", "quota_bytes": "INTEGER"}
#: An owner's use of the store [bytes]: stored chunks, or the estimate while a job runs.
_USED = ("SELECT COALESCE(SUM(CASE WHEN status IN ('queued', 'running') THEN "
         "MAX(stored_bytes, estimate_bytes) ELSE stored_bytes END), 0), COUNT(*) "
         "FROM jobs WHERE owner = ?")


class QuotaError(Exception):
    """A submission beyond its owner's quota: ``status`` (413: this job alone is too large;
    429: with the owner's stored jobs), field ``what``, ``value`` and ``rule``."""

    def __init__(self, status: int, what: str, value, rule: str):
        super().__init__(rule)
        self.status, self.what, self.value, self.rule = status, what, value, rule


class IdempotencyConflict(Exception):
    """An Idempotency-Key reused with a different job spec."""

    def __init__(self, job_id: str):
        super().__init__(job_id)
        self.job_id = job_id


class JobStore:
    """Jobs and their chunked results in one SQLite file."""

    def __init__(self, path: str) -> None:
        self.path = path
        self._local = threading.local()
        db = self._db()
        db.executescript(_SCHEMA)
        if db.execute("PRAGMA auto_vacuum").fetchone()[0] != 2:
            # a store from before incremental vacuum: converted once, if small enough to copy
            # quickly (VACUUM rewrites the file); a larger one keeps its size after purges
            try:
                if os.path.getsize(self.path) <= VACUUM_CONVERT_BYTES:
                    db.execute("VACUUM")
            except (OSError, sqlite3.OperationalError):
                pass
        have = {r[1] for r in db.execute("PRAGMA table_info(jobs)")}
        for col, decl in _ADDED.items():
            if col not in have:
                with self._tx() as tx:
                    tx.execute(f"ALTER TABLE jobs ADD COLUMN {col} {decl}")
                    if col == "stored_bytes":
                        tx.execute("UPDATE jobs SET stored_bytes = (SELECT COALESCE(SUM("
                                   "length(data)), 0) FROM chunks WHERE job_id = jobs.id)")

    def _db(self) -> sqlite3.Connection:
        db = getattr(self._local, "db", None)
        if db is None:
            db = sqlite3.connect(self.path, timeout=60, isolation_level=None,
                                 check_same_thread=False)
            db.execute(f"PRAGMA page_size={PAGE_SIZE}")  # before WAL; a no-op on an old file
            db.execute("PRAGMA auto_vacuum=INCREMENTAL")  # likewise (an old file: see __init__)
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=NORMAL")
            # no automatic checkpoint before CHECKPOINT_BYTES of WAL (SQLite's default, 1000
            # pages, would checkpoint inside every few chunk commits)
            page = db.execute("PRAGMA page_size").fetchone()[0]
            db.execute(f"PRAGMA wal_autocheckpoint={CHECKPOINT_BYTES // page}")
            db.row_factory = sqlite3.Row
            self._local.db = db
        return db

    class _Tx:
        def __init__(self, db: sqlite3.Connection):
            self.db = db

        def __enter__(self) -> sqlite3.Connection:
            self.db.execute("BEGIN IMMEDIATE")
            return self.db

        def __exit__(self, exc_type, exc, tb) -> None:
            self.db.execute("COMMIT" if exc_type is None else "ROLLBACK")

    def _tx(self) -> "JobStore._Tx":
        return JobStore._Tx(self._db())

    def checkpoint_if_large(self, min_bytes: int = IDLE_CHECKPOINT_BYTES,
                            timeout: float = 0.05) -> bool:
        """Checkpoint the WAL into the database and truncate it, if it holds >= ``min_bytes``.

        For an idle runner: a separate connection that gives up at once when a reader or writer
        is busy (it is tried again at the next idle poll). Durability does not depend on it:
        committed transactions are in the WAL either way. Returns whether it checkpointed.
        """
        try:
            if os.path.getsize(self.path + "-wal") < min_bytes:
                return False
        except OSError:
            return False
        db = sqlite3.connect(self.path, timeout=timeout, isolation_level=None)
        try:
            busy = db.execute("PRAGMA wal_checkpoint(TRUNCATE)").fetchone()[0]
        except sqlite3.OperationalError:
            return False
        finally:
            db.close()
        return busy == 0

    # ----------------------------------------------------------------------------------------
    # jobs

    def create(self, owner: str, spec: dict | bytes, chunks_total: int,
               idempotency_key: str | None = None, *, meta: dict | None = None,
               request_hash: str | None = None, estimate: int = 0,
               quota_bytes: int | None = None, max_jobs: int | None = None,
               item_chunks: list[bytes] | None = None) -> tuple[str, bool]:
        """(job id, created): an ``idempotency_key`` already used by ``owner`` gives that job
        (:class:`IdempotencyConflict` when its ``request_hash`` differs). ``spec`` is the
        resolved spec, or its JSON encoding with its ``meta`` (kind, analysis, total, seed).
        Raises :class:`QuotaError` when ``estimate`` [bytes] does not fit the owner's quota
        or the owner already has ``max_jobs`` stored jobs. ``item_chunks``: a batch job's items,
        one JSON array per chunk, stored beside the spec (the runner never loads them all)."""
        blob = spec if isinstance(spec, (bytes, bytearray)) else orjson.dumps(spec)
        meta = meta if meta is not None else spec
        # with an Idempotency-Key the id follows from the owner, the key and the spec (with its
        # seed): a script (such as the README's) knows the id of what it submits. A job purged
        # and submitted again under its key gets its old id only with the same spec and seed,
        # so a chunk of the purged job still in flight holds exactly the results it would compute.
        job_id = "j_" + (uuid.uuid4().hex[:16] if idempotency_key is None else hashlib.sha256(
            f"{owner}\0{idempotency_key}\0{request_hash}\0{meta.get('seed')}".encode()
        ).hexdigest()[:16])
        with self._tx() as db:
            if idempotency_key is not None:
                row = db.execute("SELECT id, request_hash FROM jobs WHERE owner = ? AND "
                                 "idempotency_key = ?", (owner, idempotency_key)).fetchone()
                if row is not None:
                    if request_hash is not None and row[1] is not None and row[1] != request_hash:
                        raise IdempotencyConflict(row[0])
                    return row[0], False
            used, count = db.execute(_USED, (owner,)).fetchone()
            if max_jobs is not None and count >= max_jobs:
                raise QuotaError(429, "jobs", count,
                                 f"at most {max_jobs} stored jobs per API key "
                                 "(GEAR_RATTLE_JOBS_MAX_STORED); delete finished jobs with "
                                 "DELETE /v1/jobs/{id}?purge=true")
            if quota_bytes is not None and estimate > quota_bytes:
                raise QuotaError(413, "estimated_result_bytes", estimate,
                                 f"this job's results are estimated at {estimate} bytes, more "
                                 f"than the per-key quota of {quota_bytes} bytes "
                                 "(GEAR_RATTLE_JOBS_QUOTA_BYTES); split it or keep fewer "
                                 "outputs")
            if quota_bytes is not None and used + estimate > quota_bytes:
                raise QuotaError(429, "estimated_result_bytes", estimate,
                                 f"this key stores {used} bytes of results; with this job's "
                                 f"estimated {estimate} bytes that passes the quota of "
                                 f"{quota_bytes} bytes (GEAR_RATTLE_JOBS_QUOTA_BYTES); purge "
                                 "finished jobs (DELETE /v1/jobs/{id}?purge=true) or wait for "
                                 "running ones")
            db.execute("INSERT INTO jobs (id, owner, kind, analysis, spec, status, total, "
                       "chunks_total, created_at, seed, idempotency_key, request_hash, "
                       "estimate_bytes, quota_bytes) "
                       "VALUES (?, ?, ?, ?, ?, 'queued', ?, ?, ?, ?, ?, ?, ?, ?)",
                       (job_id, owner, meta["kind"], meta["analysis"], blob,
                        meta["total"], chunks_total, time.time(), meta.get("seed"),
                        idempotency_key, request_hash, estimate, quota_bytes))
            if item_chunks:
                db.executemany("INSERT INTO items (job_id, idx, data) VALUES (?, ?, ?)",
                               ((job_id, i, b) for i, b in enumerate(item_chunks)))
        return job_id, True

    def items(self, job_id: str, idx: int) -> list:
        """The items of chunk ``idx`` of a batch job stored with ``item_chunks``."""
        row = self._db().execute("SELECT data FROM items WHERE job_id = ? AND idx = ?",
                                 (job_id, idx)).fetchone()
        return orjson.loads(row[0])

    def used_bytes(self, owner: str) -> int:
        """The owner's use of the store [bytes] (as the quota counts it)."""
        return self._db().execute(_USED, (owner,)).fetchone()[0]

    def reclaim(self) -> None:
        """Give the free pages back to the file system (incremental vacuum), then truncate the
        WAL if no reader is busy."""
        # executescript steps the pragma to its end (execute() frees one page per call)
        self._db().executescript("PRAGMA incremental_vacuum;")
        # the freed pages leave the file at the checkpoint; a busy reader (a worker's commit,
        # the runner's own idle checkpoint) makes it wait, then the runner's idle checkpoint
        # (WAL >= IDLE_CHECKPOINT_BYTES) does it
        for _ in range(3):
            if self.checkpoint_if_large(0, timeout=1.0):
                break
            time.sleep(0.1)

    def get(self, job_id: str, owner: str | None = None) -> dict | None:
        q = f"SELECT {', '.join(_COLUMNS)} FROM jobs WHERE id = ?"
        args: tuple = (job_id,)
        if owner is not None:
            q += " AND owner = ?"
            args += (owner,)
        row = self._db().execute(q, args).fetchone()
        return dict(row) if row else None

    def spec(self, job_id: str) -> dict:
        row = self._db().execute("SELECT spec FROM jobs WHERE id = ?", (job_id,)).fetchone()
        return orjson.loads(row[0])

    def list(self, owner: str | None = None, status: str | None = None, limit: int = 100,
             offset: int = 0) -> list[dict]:
        q, args = f"SELECT {', '.join(_COLUMNS)} FROM jobs WHERE 1 = 1", []
        if owner is not None:
            q += " AND owner = ?"
            args.append(owner)
        if status is not None:
            q += " AND status = ?"
            args.append(status)
        q += " ORDER BY created_at DESC, id LIMIT ? OFFSET ?"
        return [dict(r) for r in self._db().execute(q, (*args, limit, offset))]

    def count_unfinished(self, owner: str) -> int:
        return self._db().execute("SELECT COUNT(*) FROM jobs WHERE owner = ? AND status IN "
                                  "('queued', 'running')", (owner,)).fetchone()[0]

    def statuses(self, ids: list[str]) -> dict[str, str]:
        if not ids:
            return {}
        q = f"SELECT id, status FROM jobs WHERE id IN ({', '.join('?' * len(ids))})"
        return {r[0]: r[1] for r in self._db().execute(q, ids)}

    def unfinished(self) -> list[dict]:
        """Queued and running jobs, oldest first (running first)."""
        return [dict(r) for r in self._db().execute(
            f"SELECT {', '.join(_COLUMNS)} FROM jobs WHERE status IN ('queued', 'running') "
            "ORDER BY status = 'queued', created_at, id")]

    def start(self, job_id: str) -> bool:
        """queued/running -> running for this run (the ETA counts from here)."""
        now = time.time()
        with self._tx() as db:
            cur = db.execute("UPDATE jobs SET status = 'running', started_at = COALESCE("
                             "started_at, ?), run_started_at = ?, run_done0 = done WHERE id = ? "
                             "AND status IN ('queued', 'running')", (now, now, job_id))
            return cur.rowcount == 1

    def cancel(self, job_id: str) -> bool:
        with self._tx() as db:
            cur = db.execute("UPDATE jobs SET status = 'cancelled', finished_at = ? WHERE id = ? "
                             "AND status IN ('queued', 'running')", (time.time(), job_id))
            return cur.rowcount == 1

    def fail(self, job_id: str, error: str) -> None:
        with self._tx() as db:
            db.execute("UPDATE jobs SET status = 'failed', error = ?, finished_at = ? WHERE id = ? "
                       "AND status IN ('queued', 'running')", (error[:2000], time.time(), job_id))

    def delete(self, job_id: str) -> None:
        with self._tx() as db:
            db.execute("DELETE FROM items WHERE job_id = ?", (job_id,))
            db.execute("DELETE FROM chunks WHERE job_id = ?", (job_id,))
            db.execute("DELETE FROM jobs WHERE id = ?", (job_id,))
        self.reclaim()

    def purge(self, older_than: float) -> int:
        """Delete finished jobs that ended before ``older_than`` [s since epoch]."""
        with self._tx() as db:
            ids = [r[0] for r in db.execute(
                "SELECT id FROM jobs WHERE status IN ('done', 'failed', 'cancelled') AND "
                "finished_at < ?", (older_than,))]
            for job_id in ids:
                db.execute("DELETE FROM items WHERE job_id = ?", (job_id,))
                db.execute("DELETE FROM chunks WHERE job_id = ?", (job_id,))
                db.execute("DELETE FROM jobs WHERE id = ?", (job_id,))
        if ids:
            self.reclaim()
        return len(ids)

    # ----------------------------------------------------------------------------------------
    # chunks

    def done_chunks(self, job_id: str) -> set[int]:
        return {r[0] for r in self._db().execute("SELECT idx FROM chunks WHERE job_id = ?",
                                                 (job_id,))}

    def finish_chunk(self, job_id: str, idx: int, start: int, count: int, data: bytes,
                     failed: int) -> str | None:
        """Store one chunk and advance the progress in one transaction.

        Returns the job's new status, or None when the job is no longer running (cancelled or
        deleted meanwhile: nothing is written).
        """
        with self._tx() as db:
            row = db.execute("SELECT status, chunks_done, chunks_total, owner, quota_bytes "
                             "FROM jobs WHERE id = ?", (job_id,)).fetchone()
            if row is None or row[0] != "running":
                return None
            if row[4] is not None:
                stored = db.execute("SELECT COALESCE(SUM(stored_bytes), 0) FROM jobs WHERE "
                                    "owner = ?", (row[3],)).fetchone()[0]
                if stored + len(data) > row[4]:
                    db.execute("UPDATE jobs SET status = 'failed', error = ?, finished_at = ? "
                               "WHERE id = ?",
                               (f"quota: storing chunk {idx} ({len(data)} bytes) would take this "
                                f"key's stored results past {row[4]} bytes "
                                "(GEAR_RATTLE_JOBS_QUOTA_BYTES); the chunks stored so far are "
                                "kept", time.time(), job_id))
                    return "failed"
            cur = db.execute("INSERT OR IGNORE INTO chunks (job_id, idx, start, count, data) "
                             "VALUES (?, ?, ?, ?, ?)", (job_id, idx, start, count, data))
            if cur.rowcount == 0:  # already stored (cannot happen in one runner; stay exact)
                return row[0]
            done = row[1] + 1 == row[2]
            db.execute("UPDATE jobs SET done = done + ?, chunks_done = chunks_done + 1, "
                       "failed_items = failed_items + ?, status = ?, finished_at = ?, "
                       "stored_bytes = stored_bytes + ? WHERE id = ?",
                       (count, failed, "done" if done else "running",
                        time.time() if done else None, len(data), job_id))
            return "done" if done else "running"

    def chunk_index(self, job_id: str) -> list[tuple[int, int, int]]:
        """(idx, start, count) of the stored chunks, in item order."""
        return [tuple(r) for r in self._db().execute(
            "SELECT idx, start, count FROM chunks WHERE job_id = ? ORDER BY start", (job_id,))]

    def chunk_data(self, job_id: str, idx: int) -> bytes:
        return self._db().execute("SELECT data FROM chunks WHERE job_id = ? AND idx = ?",
                                  (job_id, idx)).fetchone()[0]

    def iter_chunks(self, job_id: str) -> Iterator[tuple[int, int, bytes]]:
        """(start, count, data) of the stored chunks in item order (one chunk in memory at a time)."""
        for idx, start, count in self.chunk_index(job_id):
            yield start, count, self.chunk_data(job_id, idx)

    def close(self) -> None:
        db = getattr(self._local, "db", None)
        if db is not None:
            db.close()
            self._local.db = None


def job_row_public(row: dict[str, Any]) -> dict[str, Any]:
    """The stored row without its owner."""
    return {k: v for k, v in row.items() if k != "owner"}
