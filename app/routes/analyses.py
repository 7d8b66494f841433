"""POST /v1/plc, /v1/rattle, /v1/report: one pump per request, thin over app/service.py."""

from typing import Annotated

from fastapi import APIRouter, Depends, Response

from .. import service
from ..jsonio import JSONRoute, dumps
from ..schemas import (
    ERROR_RESPONSES,
    PlcRequest,
    PlcResponse,
    RattleRequest,
    RattleResponse,
    ReportRequest,
    ReportResponse,
)
from ..settings import Settings, get_settings

router = APIRouter(
    prefix="/v1", tags=["analyses"], route_class=JSONRoute, responses=ERROR_RESPONSES
)
SettingsDep = Annotated[Settings, Depends(get_settings)]


# async on purpose: ~0.2 ms of GIL-bound numpy costs less on the event loop than the thread-pool
# hop a sync route pays. Rattle and report (0.04-0.25 s) stay sync so they never block the loop.
@router.post(
    "/plc",
    response_model=PlcResponse,
    operation_id="analysePlc",
    summary="Silent-operation margin (permanent linear contact)",
)
async def plc(req: PlcRequest) -> Response:
    """Exact critical eccentricity `epsilon_crit`, `margin` = epsilon_crit / epsilon, whether a
    silent state exists, the mean contact gap, and the paper's closed forms beside the exact value.
    A `design` request also gets `eccentricity_crit` [m]."""
    # the row is built to PlcResponse by service.plc_row (tests/test_app_plc.py checks the served
    # body against the schema); encoding it directly skips re-validating it per request, which
    # was a third of the route's cost
    return Response(dumps(service.plc(req)), media_type="application/json")


@router.post(
    "/rattle",
    response_model=RattleResponse,
    operation_id="analyseRattle",
    summary="Rattle orbits P(m,1,0) and P(1,1,1)",
)
def rattle(req: RattleRequest, settings: SettingsDep) -> dict:
    """Every P(m,1,0) orbit for m = 1..m_max (in and out of phase, existing or not) and the
    P(1,1,1) orbits of the impacting model, with admissibility, stability and multipliers."""
    return service.rattle(req, settings)


@router.post(
    "/report",
    response_model=ReportResponse,
    operation_id="analyseReport",
    summary="Silent margin, rattle orbits and verdict",
)
def report(req: ReportRequest, settings: SettingsDep) -> dict:
    """Everything /v1/plc and /v1/rattle return, plus `verdict`: `silent`, `coexisting`
    (a silent state and an admissible stable rattle orbit both exist) or `rattle`."""
    return service.report(req, settings)
