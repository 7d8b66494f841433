"""``gear-rattle batch FILE.json -o results.ndjson``: run a job spec (batch or sweep, as POSTed
to /v1/jobs) locally on a process pool, or on a server with ``--server URL`` (submit, follow
the progress, download the results). Progress goes to stderr; the results are NDJSON, one line
per item in item order, exactly as ``GET /v1/jobs/{id}/results`` streams them.

Exit status: 0 when the job finished, 1 when the spec was rejected (the 4xx body is printed on
stdout), 2 when the job failed or was cancelled.
"""

from __future__ import annotations

import argparse
import sys
import time
from contextlib import nullcontext
from pathlib import Path
from typing import BinaryIO

import orjson
from pydantic import TypeAdapter, ValidationError

from ..errors import error_body, pydantic_details
from ..jsonio import dumps, loads
from ..settings import Settings
from . import plan, work
from .executors import LocalExecutor
from .runner import Job
from .specs import JobSpec

_SPEC = TypeAdapter(JobSpec)


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The job options of ``gear-rattle batch`` (a file with a `kind` is a job spec)."""
    p.add_argument("-o", "--output", help="write the job's results here as NDJSON (- for stdout)")
    p.add_argument("--server", help="run on this gear-rattle server (URL) instead of locally")
    p.add_argument("--api-key", help="X-API-Key for --server")
    p.add_argument("--poll", type=float, default=0.5, help="progress poll interval [s]")


def wants(args: argparse.Namespace) -> bool:
    """Is this ``batch`` invocation a job (rather than one POST /v1/batch body)?"""
    if getattr(args, "output", None) or getattr(args, "server", None):
        return True
    if args.file == "-":
        return False
    try:
        return isinstance(body := loads(Path(args.file).read_bytes()), dict) and "kind" in body
    except ValueError:
        return False


class _Progress:
    def __init__(self, total: int, stream=None) -> None:
        self.total, self.t0, self.last = total, time.monotonic(), -1.0
        self.stream = stream or sys.stderr

    def __call__(self, done: int, final: bool = False) -> None:
        now = time.monotonic()
        if not final and now - self.last < 0.2:
            return
        self.last = now
        frac = done / self.total if self.total else 1.0
        bar = "#" * int(30 * frac)
        el = now - self.t0
        eta = f" eta {el / frac - el:5.1f} s" if 0 < frac < 1 else ""
        self.stream.write(f"\r[{bar:<30}] {done}/{self.total} {el:6.1f} s{eta}")
        if final:
            self.stream.write("\n")
        self.stream.flush()


def run_local(spec: dict, out: BinaryIO, settings: Settings, progress) -> int:
    """Run a resolved spec on the local process pool, writing NDJSON in item order."""
    job = Job("local", spec, set())
    ex = LocalExecutor(settings.jobs_workers)
    pending: dict[int, object] = {}
    nxt, written, done = 0, 0, 0
    n = len(job.bounds)
    reader = plan.inputs_reader(spec) if spec["kind"] == "sweep" else None
    while written < n:
        while nxt < n and len(pending) < ex.capacity:
            fn, args = job.task(nxt, settings)
            pending[nxt] = ex.submit(fn, *args)
            nxt += 1
        data, count, _ = pending.pop(written).result()
        out.write(b"".join(orjson.dumps(r) + b"\n" for r in work.rows_of(data, reader)))
        written += 1
        done += count
        progress(done, final=written == n)
    return 0


def run_server(body: bytes, url: str, api_key: str | None, out: BinaryIO, poll: float) -> int:
    import httpx

    headers = {"Content-Type": "application/json"}
    if api_key:
        headers["X-API-Key"] = api_key
    base = url.rstrip("/")
    with httpx.Client(base_url=base, headers=headers, timeout=60) as c:
        r = c.post("/v1/jobs", content=body)
        if r.status_code not in (200, 202):
            sys.stdout.buffer.write(r.content + b"\n")
            return 1
        job = r.json()
        print(f"job {job['id']} on {base}", file=sys.stderr)
        progress = _Progress(job["progress"]["total"])
        try:
            while job["status"] in ("queued", "running"):
                time.sleep(poll)
                job = c.get(f"/v1/jobs/{job['id']}").json()
                progress(job["progress"]["done"])
        except KeyboardInterrupt:
            c.delete(f"/v1/jobs/{job['id']}")
            print(f"\ncancelled job {job['id']}", file=sys.stderr)
            return 2
        progress(job["progress"]["done"], final=True)
        if job["status"] != "done":
            print(f"job {job['id']} {job['status']}: {job.get('error')}", file=sys.stderr)
            return 2
        with c.stream("GET", f"/v1/jobs/{job['id']}/results",
                      headers={"Accept": "application/x-ndjson"}) as s:
            for part in s.iter_bytes():
                out.write(part)
    return 0


def run(args: argparse.Namespace, settings: Settings) -> int:
    """``gear-rattle batch`` for a job spec."""
    body = sys.stdin.buffer.read() if args.file == "-" else Path(args.file).read_bytes()
    target = nullcontext(sys.stdout.buffer) if args.output in (None, "-") else \
        open(args.output, "wb")
    if args.server:
        with target as out:
            return run_server(body, args.server, args.api_key, out, args.poll)
    try:
        spec = plan.resolve(_SPEC.validate_python(loads(body)), settings)
    except ValueError as exc:  # malformed JSON (JSONDecodeError) or a rejected spec
        if isinstance(exc, ValidationError):
            details = pydantic_details(exc.errors(include_url=False), ("body",))
        else:
            details = pydantic_details([{"type": "json_invalid", "loc": ("body", 0),
                                         "msg": "JSON decode error", "ctx": {"error": str(exc)}}])
        sys.stdout.buffer.write(dumps(error_body(details)) + b"\n")
        return 1
    except plan.SpecError as exc:
        sys.stdout.buffer.write(dumps(error_body(exc.details)) + b"\n")
        return 1
    with target as out:
        return run_local(spec, out, settings, _Progress(spec["total"]))
