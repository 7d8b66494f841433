"""GET /v1/jobs/{job_id}/results/download: a job's finished results as one Arrow IPC stream,
Parquet file or CSV (app/bulk.py), carrying the service version, the spec and the seed.

Added beside app/routes/jobs.py (same API-key rule and 404s, through its ``owner`` dependency)
rather than inside it.
"""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request, Response

from .. import __version__, bulk
from ..jobs import service
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES
from .jobs import NOT_FOUND, Owner, _job

router = APIRouter(prefix="/v1", tags=["jobs"], route_class=JSONRoute, responses=ERROR_RESPONSES)

DOWNLOAD_RESPONSE = {
    200: {"description": "Every finished result (the gap-free prefix, in item order) as one "
                         "table: nested fields flattened to dotted columns, lists as JSON text. "
                         "Metadata gear_rattle.version, gear_rattle.spec, gear_rattle.seed, "
                         "gear_rattle.job_id: Arrow/Parquet schema metadata, CSV # lines.",
          "content": {m: {"schema": {"type": "string", "format": "binary"}}
                      for m in bulk.MEDIA_TYPES.values()}},
    **NOT_FOUND,
}


@router.get("/jobs/{job_id}/results/download", operation_id="downloadJobResults",
            summary="Results of a job as Arrow, Parquet or CSV", responses=DOWNLOAD_RESPONSE,
            response_class=Response)
def download_job_results(request: Request, job_id: str, who: Owner,
                         format: Annotated[Literal["arrow", "parquet", "csv"], Query(
                             description="arrow: Arrow IPC stream "
                                         "(application/vnd.apache.arrow.stream); parquet; "
                                         "csv.")] = "arrow") -> Response:
    """The finished results of a job, with the version, spec and seed that produced them."""
    jobs, row = _job(request, job_id, who)
    page = service.results_page(jobs, row, 0, max(int(row["total"]), 1))
    meta = bulk.provenance(__version__, jobs.store.spec(job_id), row.get("seed"), job_id)
    body = bulk.encode(bulk.table(page["results"], meta), format)
    return Response(body, media_type=bulk.MEDIA_TYPES[format], headers={
        "content-disposition": f'attachment; filename="{job_id}.{bulk.SUFFIX[format]}"',
        "x-gear-rattle-version": __version__, "x-job-status": row["status"],
        "x-results-count": str(page["count"])})
