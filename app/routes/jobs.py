"""/v1/jobs: background batch, sweep and basin jobs, persistent and restartable (thin over
app/jobs/service.py).

With ``GEAR_RATTLE_API_KEYS`` set, every jobs endpoint needs a valid ``X-API-Key`` (401
otherwise) and a job is visible only to the key that created it (404 for any other key).
"""

from __future__ import annotations

import hashlib
import hmac
from contextlib import asynccontextmanager
from typing import Annotated, Literal

from fastapi import APIRouter, Body, Depends, Header, HTTPException, Query, Request, Response
from fastapi.responses import JSONResponse, StreamingResponse

from ..errors import error_body
from ..jobs import service
from ..jobs.plan import SpecError
from ..jobs.specs import JobList, JobOut, JobSpec, ResultsPage, SweepSummary
from ..jobs.summary import DEFAULT_BINS, summarise
from ..jsonio import JSONRoute, dumps
from ..schemas import ERROR_RESPONSES, ErrorResponse
from ..settings import Settings, get_settings


@asynccontextmanager
async def lifespan(app):
    service.start_if_store_exists(app)
    yield
    service.stop(app)


router = APIRouter(prefix="/v1", tags=["jobs"], route_class=JSONRoute, lifespan=lifespan,
                   responses={**ERROR_RESPONSES,
                              401: {"model": ErrorResponse,
                                    "description": "API keys are enabled and X-API-Key is "
                                                   "missing or not one of them."}})

NOT_FOUND = {404: {"model": ErrorResponse, "description": "No such job (for this API key)."}}
NDJSON = "application/x-ndjson"


def owner(settings: Annotated[Settings, Depends(get_settings)],
          x_api_key: Annotated[str | None, Header(
              description="API key (when GEAR_RATTLE_API_KEYS is set); a job is visible only to "
                          "the key that created it.")] = None) -> str:
    """The caller's identity: a digest of its API key ("" when keys are off)."""
    if not settings.api_keys:
        return ""
    if x_api_key is None or not any(hmac.compare_digest(x_api_key.encode(), k.encode())
                                    for k in settings.api_keys):
        raise HTTPException(401, "a valid X-API-Key header is required",
                            headers={"WWW-Authenticate": "ApiKey"})
    return hashlib.sha256(x_api_key.encode()).hexdigest()[:32]


Owner = Annotated[str, Depends(owner)]


def _job(request: Request, job_id: str, who: str) -> tuple[service.Jobs, dict]:
    jobs = service.jobs_of(request.app)
    row = jobs.store.get(job_id, who)
    if row is None:
        raise HTTPException(404, f"no job {job_id!r}")
    return jobs, row


def _json(obj, status: int = 200) -> Response:
    return Response(dumps(obj), status_code=status, media_type="application/json")


@router.post("/jobs", status_code=202, response_model=JobOut, operation_id="submitJob",
             summary="Submit a batch, sweep or basins job",
             responses={200: {"model": JobOut, "description": "A job with this Idempotency-Key "
                                                              "exists already: that job."},
                        409: {"model": ErrorResponse,
                              "description": "This Idempotency-Key was used for a job with a "
                                             "different spec."},
                        413: {"model": ErrorResponse,
                              "description": "Beyond an items limit, or the job's estimated "
                                             "results alone exceed the per-key quota."},
                        429: {"model": ErrorResponse,
                              "description": "Too many unfinished or stored jobs for this API "
                                             "key, or its stored results plus this job's "
                                             "estimate pass the per-key quota."}})
def submit_job(request: Request, spec: Annotated[JobSpec, Body()], who: Owner,
               idempotency_key: Annotated[str | None, Header(
                   description="Resubmitting with the same key returns the first job (200) "
                               "instead of starting another; the job's id follows from the key, "
                               "the API key and the spec (the same three give the same id).",
                   max_length=200)] = None
               ) -> Response:
    """Store the job and run it in the background; 202 with the job (`id`, `status` queued).
    Results of a batch are in item order, each shaped like the single-analysis response (an
    invalid item carries its own `error`); a sweep yields one result per sample. 413 beyond
    the items limit, 422 for a bad spec (naming field, value and rule), 409 for an
    Idempotency-Key reused with another spec, 413/429 beyond the per-key storage quota."""
    jobs = service.jobs_of(request.app)
    try:
        row, created = service.submit(jobs, who, spec, idempotency_key)
    except SpecError as exc:
        return JSONResponse(error_body(exc.details), status_code=exc.status)
    return _json(service.job_out(row, jobs.settings), 202 if created else 200)


@router.get("/jobs", response_model=JobList, operation_id="listJobs", summary="List jobs")
def list_jobs(request: Request, who: Owner,
              status: Annotated[Literal["queued", "running", "done", "failed", "cancelled"] | None,
                                Query(description="Only jobs with this status.")] = None,
              limit: Annotated[int, Query(ge=1, le=1000, description="Most jobs listed [-].")] = 100,
              offset: Annotated[int, Query(ge=0, le=10**9, description="Jobs skipped [-].")] = 0
              ) -> Response:
    """The caller's jobs, newest first."""
    jobs = service.jobs_of(request.app)
    rows = jobs.store.list(who, status, limit, offset)
    out = [service.job_out(r, jobs.settings) for r in rows]
    return _json({"jobs": out, "count": len(out)})


#: Longest a GET /v1/jobs/{id}?wait=... holds its answer [s], and how often it looks [s].
MAX_WAIT_SECONDS = 60.0
WAIT_POLL_SECONDS = 0.05


@router.get("/jobs/{job_id}", response_model=JobOut, operation_id="getJob",
            summary="Status and progress of a job", responses=NOT_FOUND)
async def get_job(request: Request, job_id: str, who: Owner,
                  wait: Annotated[float, Query(
                      ge=0, le=MAX_WAIT_SECONDS,
                      description="Wait up to this long for the job to finish before answering "
                                  f"[s], 0 to {MAX_WAIT_SECONDS:g} (long polling; the answer "
                                  "comes as soon as the job is done, failed or cancelled, else "
                                  "after `wait` with the job as it stands).")] = 0.0
                  ) -> Response:
    """`status` (queued, running, done, failed, cancelled) and `progress` (done, total, ETA);
    with `wait`, once the job has finished or `wait` seconds have passed."""
    import time

    import anyio

    from ..jobs.store import FINISHED

    jobs, row = await anyio.to_thread.run_sync(_job, request, job_id, who)
    deadline = time.monotonic() + wait
    # async: a waiting request holds no worker thread, only a look at the store per poll
    while row["status"] not in FINISHED and (left := deadline - time.monotonic()) > 0:
        await anyio.sleep(min(WAIT_POLL_SECONDS, left))
        row = await anyio.to_thread.run_sync(jobs.store.get, job_id) or row
    return _json(service.job_out(row, jobs.settings))


@router.get("/jobs/{job_id}/results", response_model=ResultsPage, operation_id="getJobResults",
            summary="Results of a job, paged JSON or NDJSON",
            responses={**NOT_FOUND, 200: {"content": {NDJSON: {"schema": {
                "type": "string", "description": "One JSON result per line."}}},
                "description": "A page of results (JSON), or every finished result as NDJSON "
                               "(Accept: application/x-ndjson or format=ndjson)."}})
def job_results(request: Request, job_id: str, who: Owner,
                offset: Annotated[int, Query(ge=0, le=10**9, description="First item [-].")] = 0,
                limit: Annotated[int | None, Query(
                    ge=1, le=100_000, description="Page size [-] (JSON default 1000; NDJSON "
                                                  "default: everything finished).")] = None,
                format: Annotated[Literal["json", "ndjson"] | None, Query(
                    description="ndjson streams one result per line (like Accept: "
                                "application/x-ndjson).")] = None) -> Response:
    """Results in item (sample) order, as far as they are finished without a gap. JSON: a page
    from `offset` with `next_offset`; NDJSON: a stream, one result per line."""
    jobs, row = _job(request, job_id, who)
    if format == "ndjson" or (format is None and NDJSON in request.headers.get("accept", "")):
        return StreamingResponse(service.results_ndjson(jobs, row, offset, limit),
                                 media_type=NDJSON)
    return _json(service.results_page(jobs, row, offset, limit or 1000))


@router.get("/jobs/{job_id}/summary", response_model=SweepSummary, operation_id="getJobSummary",
            summary="Verdict fractions and epsilon_crit per axis value of a sweep",
            responses=NOT_FOUND)
def job_summary(request: Request, job_id: str, who: Owner,
                bins: Annotated[int, Query(ge=1, le=1000, description="Bins per randomly "
                                                                      "sampled range axis [-].")]
                = DEFAULT_BINS) -> Response:
    """For each axis value (grid) or bin (random samples): the fraction of designs silent,
    coexisting and rattling (when the analysis gives a verdict), and epsilon_crit statistics;
    the same over the whole sweep. Covers the finished part of an unfinished job."""
    jobs, row = _job(request, job_id, who)
    if row["kind"] != "sweep":
        return JSONResponse(error_body([service.plan.detail(
            "not_a_sweep", ["path", "job_id"], job_id,
            f"summaries are of sweep jobs; this is a {row['kind']} job")]), status_code=422)
    return _json(summarise(jobs.store, row, jobs.store.spec(job_id), bins))


@router.delete("/jobs/{job_id}", response_model=JobOut, operation_id="cancelJob",
               summary="Cancel a job", responses=NOT_FOUND)
def cancel_job(request: Request, job_id: str, who: Owner,
               purge: Annotated[bool, Query(description="Also delete the job and its results "
                                                        "now (any status).")] = False) -> Response:
    """A queued or running job becomes `cancelled`: running work stops at the next chunk, the
    chunks finished so far stay readable. A finished job is unchanged (unless `purge`)."""
    jobs, row = _job(request, job_id, who)
    if jobs.store.cancel(job_id):
        jobs.runner.notify()
    out = service.job_out(jobs.store.get(job_id), jobs.settings)
    if purge:
        jobs.store.delete(job_id)
    return _json(out)


async def submit_large(request: Request, body: bytes, settings: Settings) -> Response:
    """POST /v1/jobs with a large body: parsed, validated and resolved in an offload worker
    (app/offload.py), stored here."""
    import anyio

    from .. import offload
    from ..errors import detail

    who = owner(settings, request.headers.get("x-api-key"))
    key = request.headers.get("idempotency-key")
    if key is not None and len(key) > 200:
        return JSONResponse(error_body([detail("string_too_long", ["header", "idempotency-key"],
                                               key, "at most 200 characters")]), status_code=422)
    kind, a, b = await offload.submit(settings, offload.call_prepare_job, settings, body)
    if kind == "error":
        return Response(b, status_code=a, media_type="application/json")
    jobs = service.jobs_of(request.app)
    try:
        row, created = await anyio.to_thread.run_sync(service.submit_prepared, jobs, who, a, key)
    except SpecError as exc:
        return JSONResponse(error_body(exc.details), status_code=exc.status)
    return _json(service.job_out(row, jobs.settings), 202 if created else 200)


# Two operations share /v1/jobs and /v1/jobs/{job_id}; Starlette's own 405 would name only the
# first route's method in `Allow`, so the other methods get a 405 listing both.
_OTHER_METHODS = ("GET", "POST", "PUT", "PATCH", "DELETE", "OPTIONS", "HEAD", "TRACE")
for _path, _allowed in (("/jobs", ("GET", "POST")), ("/jobs/{job_id}", ("GET", "DELETE"))):
    def _not_allowed(request: Request, _allowed=_allowed) -> Response:
        raise HTTPException(405, "Method Not Allowed", headers={"Allow": ", ".join(_allowed)})

    router.add_api_route(_path, _not_allowed, include_in_schema=False,
                         methods=[m for m in _OTHER_METHODS if m not in _allowed + ("HEAD",)])
