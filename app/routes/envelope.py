"""POST /v1/envelope: the operating envelope of one design (thin over app/service_envelope.py)."""

from fastapi import APIRouter

from .. import service_envelope
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES
from ..schemas_envelope import EnvelopeRequest, EnvelopeResponse

router = APIRouter(prefix="/v1", tags=["envelope"], route_class=JSONRoute, responses=ERROR_RESPONSES)


@router.post(
    "/envelope",
    response_model=EnvelopeResponse,
    operation_id="analyseEnvelope",
    summary="Silent margin over a speed range and over production",
)
def envelope(req: EnvelopeRequest) -> dict:
    """The margin along speed with a drag law c_i(N) = c_i (N/N0)^p: its exact global minimum
    `worst` (not a grid point: the mesh resonance can hide a sharp dip between grid speeds),
    the `curve`, every speed interval where the pump must rattle (`rattle_speeds`, margin < 1),
    and with a distribution the probability that a pump from production is silent at every
    speed (closed form for the eccentricity alone, quasi-Monte Carlo with a standard error for
    several quantities)."""
    return service_envelope.envelope(req)
