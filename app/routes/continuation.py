"""POST /v1/continuation and POST /v1/boundaries/curves: orbit branches followed through a
parameter range, and boundaries traced over a rectangle of two parameters (thin over
app/service_continuation.py). Sync on purpose (GIL-bound numpy, run in the thread pool); each
request computes for at most REQUEST_WALL_SECONDS, a branch cut by it ends with reason
``budget``."""

from __future__ import annotations

from fastapi import APIRouter

from .. import service_continuation as service
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES
from ..schemas_continuation import (ContinuationRequest, ContinuationResponse, CurvesRequest,
                                    CurvesResponse)

router = APIRouter(prefix="/v1", tags=["boundaries"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)


@router.post("/continuation", response_model=ContinuationResponse, operation_id="continueOrbit",
             summary="Follow a rattle orbit through a parameter range")
def continuation(req: ContinuationRequest) -> dict:
    """Pseudo-arclength continuation of one orbit branch (P(m,1,0) through its existence fold
    into the other phase, or P(1,1,1)) in any model or design parameter, with every point's
    sigma, impact velocity, exact min/max Phi, admissibility, stability and multipliers, and the
    events on the branch (existence folds, admissibility changes, period doubling, fold, torus)
    located on their own conditions. At each period doubling the doubled branch P(2m,2,0) is
    followed too (`branches`). At most 5 s of computing: a branch cut by the budget ends with
    reason `budget`."""
    return service.continuation(req)


@router.post("/boundaries/curves", response_model=CurvesResponse, operation_id="boundaryCurves",
             summary="Every boundary over a rectangle of two parameters")
def boundary_curves(req: CurvesRequest) -> dict:
    """Every boundary (PLC margin = 1, P(m,1,0) existence folds, admissibility on each face,
    period doubling and torus of both phases) over the rectangle, each a polyline traced by
    continuing its defining condition in the two parameters; every vertex satisfies its
    condition to 1e-9. `reason` is `complete` when every sign change on the seed grid is
    explained by a curve."""
    return service.curves(req)
