"""POST /v1/optimise/mass: mass redistribution with CasADi (thin over app/service_optimise.py;
request and response models in app/schemas_optimise.py)."""

from __future__ import annotations

from fastapi import APIRouter

from .. import service_optimise
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES
from ..schemas_optimise import OptimiseMassRequest, OptimiseMassResponse

router = APIRouter(prefix="/v1", tags=["optimise"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)


@router.post("/optimise/mass", response_model=OptimiseMassResponse, operation_id="optimiseMass",
             summary="Move inertia between the shafts to keep the pump silent")
def optimise_mass_route(req: OptimiseMassRequest) -> dict:
    """Inertia changes dI_X, dI_Y [kg m^2] that maximise the exact epsilon_crit, reach a target
    margin with the least modification, or maximise the worst-case margin over an eccentricity
    band, under named constraints (removal and addition limits, total change, a kappa band away
    from the mesh resonance, one-sided rattle orbits). A problem without a feasible point
    answers 200 with `status` `infeasible`; one with feasible points but no optimum (a shaft
    would be stripped or made ever heavier) with `unbounded` and, in `solver.missing_limits`,
    the limit to give; an unconverged solve is never reported as optimal."""
    return service_optimise.optimise(req)
