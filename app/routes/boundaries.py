"""POST /v1/boundaries: every event along one parameter (thin over app/service_boundaries.py)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends

from .. import service_boundaries
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES
from ..schemas_boundaries import BoundariesRequest, BoundariesResponse
from ..settings import Settings, get_settings

router = APIRouter(prefix="/v1", tags=["boundaries"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)
SettingsDep = Annotated[Settings, Depends(get_settings)]


@router.post(
    "/boundaries",
    response_model=BoundariesResponse,
    operation_id="analyseBoundaries",
    summary="Design-space boundaries along one parameter",
    description="Every event where the pump's state changes as `parameter` moves up through "
    "`range`, sorted by value: the PLC margin crossing 1, each P(m,1,0)'s existence fold, "
    "admissibility changes on each face and stability changes (period doubling, fold, torus), "
    "and the P(1,1,1) existence folds, admissibility and stability changes. Each value is the "
    "root of the event's own defining condition. The P(1,1,1) part has a compute budget (wall "
    f"clock) of {service_boundaries.REQUEST_WALL_SECONDS:g} s per request: beyond it a 422 "
    "naming `range` (ask for less, set `p111` false, or submit a boundaries job).",
)
def boundaries(req: BoundariesRequest, settings: SettingsDep) -> dict:
    return service_boundaries.boundaries(req, settings, service_boundaries.REQUEST_WALL_SECONDS)
