"""GET /healthz: liveness."""

from fastapi import APIRouter

from .. import __version__
from ..schemas import Health

router = APIRouter(tags=["service"])


# async: a liveness probe must answer even when the thread pool is saturated
@router.get("/healthz", response_model=Health, operation_id="healthz", summary="Liveness check")
async def healthz() -> dict:
    """Answers `{"status": "ok", "version": ...}` while the service is up."""
    return {"status": "ok", "version": __version__}
