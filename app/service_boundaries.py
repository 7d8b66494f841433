"""Service functions of the boundary analyses (POST /v1/boundaries, the report's margins and
the ``boundaries`` job analysis): validated request in, response dict out."""

from __future__ import annotations

import numpy as np

from solver.boundaries.events import BudgetExceeded, one_parameter_events
from solver.boundaries.margins import pump_margins
from solver.boundaries.params import UNITS, along
from solver.model import Design, Model

from .errors import RequestDomainError
from .schemas import PumpRequest, model_out, to_solver_model
from .schemas_boundaries import BoundariesRequest
from .settings import Settings

#: Wall-clock budget of the P(1,1,1) part of one POST /v1/boundaries request [s] (its seeds
#: alone, three complete P(1,1,1) searches, take 1-4 s on one shared core; the P(m,1,0)
#: and PLC part is bounded by construction: fixed grids and iteration caps).
REQUEST_WALL_SECONDS = 15.0
#: The same for one item of a job.
JOB_WALL_SECONDS = 30.0


def solver_pump(req: PumpRequest):
    """The request's pump as the solver's Design (design requests) or Model."""
    m = to_solver_model(req)   # the reduction's own domain checks, as a 422
    if req.design is not None:
        return Design(**req.design.model_dump()), m
    return m, m


def event_out(e) -> dict:
    return e.as_dict()


def boundaries(req: BoundariesRequest, settings: Settings | None = None,
               wall_seconds: float = JOB_WALL_SECONDS) -> dict:
    """Every event along ``req.parameter`` over ``req.range`` for the request's pump."""
    from .service import check_m_max

    if settings is not None:
        check_m_max(req.m_max, settings)
    pump, m = solver_pump(req)
    lo, hi = req.range
    al = along(pump, req.parameter)    # DomainError naming `parameter` -> 422
    status = "complete" if req.p111 else "skipped"
    try:
        with np.errstate(all="ignore"):
            events = one_parameter_events(pump, req.parameter, lo, hi, m_max=req.m_max,
                                          p111=req.p111, wall_seconds=wall_seconds)
    except BudgetExceeded as exc:
        if "p111" in req.model_fields_set:
            raise RequestDomainError(
                ("range",), [lo, hi],
                f"the P(1,1,1) events of this range need more than the {exc.seconds:g} s compute "
                "budget of one request; ask for a narrower range, or p111 = false, or submit a "
                "boundaries job (POST /v1/jobs)") from exc
        # p111 left at its default: the PLC and P(m,1,0) events (always complete) are answered,
        # and the response says that the P(1,1,1) part did not fit the budget
        with np.errstate(all="ignore"):
            events = one_parameter_events(pump, req.parameter, lo, hi, m_max=req.m_max,
                                          p111=False)
        status = "budget"
    return {"parameter": req.parameter, "range": [lo, hi], "unit": UNITS[req.parameter],
            "value": al.value, "m_max": req.m_max, "events": [event_out(e) for e in events],
            "p111_status": status, "model": model_out(m), "reduction": m.reduction}


def margins(pump, m_max: int) -> list[dict]:
    """The report's margins: nearest boundary along each parameter, up and down."""
    with np.errstate(all="ignore"):
        out = pump_margins(pump, m_max=m_max)
    return [{"parameter": g.parameter, "direction": g.direction, "range": list(g.range),
             "value": g.value, "factor": g.factor,
             "event": None if g.event is None else event_out(g.event), "text": g.text}
            for g in out]


def report_margins(req: PumpRequest, m_max: int) -> list[dict]:
    pump, _ = solver_pump(req)
    return margins(pump, m_max)


__all__ = ["boundaries", "margins", "report_margins", "solver_pump", "Model"]
