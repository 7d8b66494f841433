"""The analyses a job can run, as the single-analysis routes run them.

Each entry names the request model, the response model and the service function of one
single-analysis endpoint, so that a job item is validated, computed and shaped exactly like
``POST /v1/<analysis>`` (and like an item of ``POST /v1/batch``).

``simulate`` is looked up lazily: it is available once ``app.service.simulate(req, settings)``
and ``app.schemas.SimulateRequest`` / ``SimulateResponse`` exist (the /v1/simulate route);
until then a job asking for it is a 422 naming ``analysis``.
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
    if name == "simulate":
        run = getattr(service, "simulate", None)
        req = getattr(schemas, "SimulateRequest", None)
        resp = getattr(schemas, "SimulateResponse", None)
        if run is None or req is None or resp is None:
            return None
        return Analysis("simulate", req, resp, run, orbit=True)
    return None


NAMES = ("plc", "rattle", "report", "optimise", "simulate")
