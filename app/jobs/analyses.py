"""The analyses a job can run, as the single-analysis routes run them.

Each entry names the request model, the response model and the service function of one
single-analysis endpoint, so that a job item is validated, computed and shaped exactly like
``POST /v1/<analysis>`` (and like an item of ``POST /v1/batch``).

``simulate`` comes from app/routes/simulate.py (its request and response models and the route
function); a build without it answers a job asking for it with a 422 naming ``analysis``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from pydantic import BaseModel

from .. import schemas, service


@dataclass(frozen=True)
class Analysis:
    """How one analysis validates an item, computes it and what its response looks like."""

    name: str
    request: type[BaseModel]
    response: type[BaseModel]
    run: Callable[[Any, Any], dict]     # (validated request, Settings) -> response dict
    orbit: bool                          # slow per item (root finding, IPOPT, integration)
    groups: tuple[str, ...] = ("design", "model")


def _plc(req, settings) -> dict:
    return service.plc(req)


def _optimise(req, settings) -> dict:
    from ..routes.optimise import optimise

    return optimise(req)


def _simulate(req, settings) -> dict:
    from ..routes.simulate import simulate_route

    return simulate_route(req)


def _boundaries(req, settings) -> dict:
    from .. import service_boundaries

    return service_boundaries.boundaries(req, settings, service_boundaries.JOB_WALL_SECONDS)


def _simulate_ramp(req, settings) -> dict:
    from ..errors import RequestDomainError
    from ..routes.simulate import JOB_WALL_SECONDS, ramp_route

    if req.ramp is None:
        raise RequestDomainError(("ramp",), None, "is required for the simulate_ramp analysis")
    return ramp_route(req, JOB_WALL_SECONDS)


def get(name: str) -> Analysis | None:
    """The analysis called ``name``, or None when it is not available in this build."""
    if name == "plc":
        return Analysis("plc", schemas.PlcRequest, schemas.PlcResponse, _plc, orbit=False)
    if name == "rattle":
        return Analysis("rattle", schemas.RattleRequest, schemas.RattleResponse, service.rattle,
                        orbit=True)
    if name == "report":
        return Analysis("report", schemas.ReportRequest, schemas.ReportResponse, service.report,
                        orbit=True)
    if name == "optimise":
        from ..routes.optimise import OptimiseMassRequest, OptimiseMassResponse

        return Analysis("optimise", OptimiseMassRequest, OptimiseMassResponse, _optimise,
                        orbit=True, groups=("design",))
    if name == "envelope":
        from .. import service_envelope
        from ..schemas_envelope import EnvelopeRequest, EnvelopeResponse

        # vectorised over a chunk's items in app/jobs/work.py (service_envelope.envelope_items)
        return Analysis("envelope", EnvelopeRequest, EnvelopeResponse,
                        lambda req, settings: service_envelope.envelope(req), orbit=False,
                        groups=("design",))
    if name == "simulate":
        try:
            from ..routes import simulate as route
        except ImportError:
            return None
        return Analysis("simulate", route.SimulateRequest, route.SimulateResponse,
                        _simulate, orbit=True)
    if name == "simulate_ramp":     # run-up / run-down (solver.simulate.ramp), design items
        try:
            from ..routes import simulate as route
        except ImportError:
            return None
        return Analysis("simulate_ramp", route.SimulateRequest, route.RampSimulateResponse,
                        _simulate_ramp, orbit=True, groups=("design",))
    if name == "boundaries":
        from ..schemas_boundaries import BoundariesRequest, BoundariesResponse

        return Analysis("boundaries", BoundariesRequest, BoundariesResponse, _boundaries,
                        orbit=True)
    return None


NAMES = ("plc", "rattle", "report", "optimise", "simulate", "simulate_ramp", "envelope",
         "boundaries")
