"""POST /v1/batch: many analyses in one request, PLC items in one vectorised solver call."""

from typing import Annotated

from fastapi import APIRouter, Depends, Response

from .. import service
from ..jsonio import JSONRoute, dumps
from ..schemas import ERROR_RESPONSES, BatchRequest, BatchResponse
from ..settings import Settings, get_settings

router = APIRouter(prefix="/v1", tags=["batch"], route_class=JSONRoute, responses=ERROR_RESPONSES)


@router.post(
    "/batch",
    response_model=BatchResponse,
    operation_id="analyseBatch",
    summary="Many analyses in one request",
)
def batch(req: BatchRequest, settings: Annotated[Settings, Depends(get_settings)]) -> Response:
    """`items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs)."""
    # encoded here with orjson (numpy arrays, non-finite -> null) rather than re-validated
    return Response(dumps(service.batch(req, settings)), media_type="application/json")
