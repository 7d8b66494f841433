"""POST /v1/simulate: time simulation of one pump (thin over app/service_simulate.py; request
and response models in app/schemas_simulate.py).

Sync on purpose: a run takes milliseconds to seconds of GIL-bound numpy and plain Python, so
FastAPI runs it in its thread pool, within the compute budget of one request
(:data:`app.schemas_simulate.REQUEST_WALL_SECONDS`, read at each call).
"""

from __future__ import annotations

from fastapi import APIRouter

from .. import schemas_simulate, service_simulate
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES
from ..schemas_simulate import (REQUEST_WALL_SECONDS, RampSimulateResponse, SimulateRequest,
                               SimulateResponse)

router = APIRouter(prefix="/v1", tags=["simulate"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)


@router.post("/simulate", response_model=SimulateResponse | RampSimulateResponse,
             operation_id="simulate",
             summary="Time simulation: attractor and motion of one pump",
             description="Exact event-driven simulation (finite-stiffness or impacting model) "
                         "from `initial`, then the attractor after `transient_periods`: `PLC`, "
                         "`P(m,n+,n-)` or `unsettled`, with impact statistics and a `series` of "
                         "`points` samples over the window. The computation of one request has a "
                         f"compute budget (wall clock) of {REQUEST_WALL_SECONDS:g} s: a run "
                         "that needs longer is a 422 naming `periods` (longer runs belong in a "
                         "simulate job, POST /v1/jobs). With `ramp` (a design request): "
                         "run-up / run-down through a slow speed ramp in dimensional time, the "
                         "motor torque following the ramp and the eccentricity tied to the shaft "
                         "angle; the response then lists the jumps between silent and rattling "
                         "on the way up and down (hysteresis) beside the quasi-static "
                         "prediction.")
def simulate_endpoint(req: SimulateRequest) -> dict:
    """POST /v1/simulate: :func:`app.service_simulate.simulate` within the budget of one
    request."""
    return service_simulate.simulate(req, schemas_simulate.REQUEST_WALL_SECONDS)
