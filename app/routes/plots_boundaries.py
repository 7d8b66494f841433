"""POST /v1/plots/bifurcation and /v1/plots/boundaries: the bifurcation diagram of a continued
orbit branch and the two-parameter boundary plot (figures of app/plots_boundaries.py), as PNG or
SVG like every /v1/plots route. Each computes for at most 5 s (the continuation budget)."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Response
from pydantic import Field

from solver.boundaries.params import UNITS
from solver.model import MODEL_FIELDS

from .. import plots_boundaries as pb
from .. import service_continuation as service
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES, EXAMPLE_MODEL, JSONInt
from ..schemas_continuation import ContinuationRequest, CurvesRequest, _pump_config
from .plots import IMAGE_RESPONSE, AcceptHeader, FormatQuery, _draw, _width, choose_format

router = APIRouter(prefix="/v1/plots", tags=["plots"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)


def _own_value(req, name: str) -> float | None:
    """The request pump's own value of a parameter (a design key or a model key)."""
    pump, model = service._pump(req)
    if name in MODEL_FIELDS:
        return float(getattr(model, name))
    return float(getattr(pump, name)) if req.design is not None else None


class BifurcationPlotRequest(ContinuationRequest):
    """The bifurcation diagram of one orbit branch (the body of POST /v1/continuation)."""

    model_config = _pump_config({"model": {"delta": 1e-2, "kappa": 1e3, "beta": 5e-2,
                                           "epsilon": 1e-3}, "parameter": "epsilon",
                                 "range": [1e-3, 6e-3],
                                 "orbit": {"orbit": "P(m,1,0)", "m": 1, "phase": "in"},
                                 "quantity": "min_phi"})

    quantity: Literal["impact_velocity", "min_phi", "max_phi", "sigma"] = Field(
        "min_phi", examples=["min_phi"],
        description="Vertical axis: impact velocity [rad/rev], min or max Phi [rad] or the impact "
                    "phase sigma [rev].")
    width: JSONInt = _width()


@router.post("/bifurcation", operation_id="plotBifurcation", response_class=Response,
             responses=IMAGE_RESPONSE, summary="Bifurcation diagram of an orbit branch")
def plot_bifurcation(req: BifurcationPlotRequest, format: FormatQuery = None,
                     accept: AcceptHeader = None) -> Response:
    """The parameter against the chosen quantity along the continued branch and the doubled
    branches switched to at its period doublings: stable solid, unstable dashed, inadmissible
    (not a real motion) dotted grey; every event marked; the pump's own value a vertical line."""
    r = service.continuation(req)
    pv = _own_value(req, req.parameter)
    lo, hi = req.range
    pv = pv if pv is not None and lo <= pv <= hi else None
    data = pb.BifurcationData([r] + r["branches"], req.quantity, req.parameter,
                              UNITS[req.parameter], lo > 0 and hi / lo > 20, pv)
    return _draw(pb.bifurcation_figure, data, req.width, choose_format(format, accept), accept)


class BoundaryPlotRequest(CurvesRequest):
    """The two-parameter boundary plot (the body of POST /v1/boundaries/curves)."""

    model_config = _pump_config({"model": {**EXAMPLE_MODEL, "beta": 1.0e-4},
                                 "parameters": ["delta", "epsilon"],
                                 "ranges": [[1e-5, 3e-3], [1e-10, 5e-4]], "periods": [1]})

    width: JSONInt = _width()


@router.post("/boundaries", operation_id="plotBoundaries", response_class=Response,
             responses=IMAGE_RESPONSE, summary="Two-parameter boundary plot")
def plot_boundaries(req: BoundaryPlotRequest, format: FormatQuery = None,
                    accept: AcceptHeader = None) -> Response:
    """Every boundary traced over the rectangle (PLC, existence folds, admissibility on each face,
    period doubling, torus), one colour per kind and phase; the pump is the star."""
    r = service.curves(req)
    (p1, p2), (r1, r2) = req.parameters, req.ranges
    pt = (_own_value(req, p1), _own_value(req, p2))
    inside = all(v is not None for v in pt) and r1[0] <= pt[0] <= r1[1] and r2[0] <= pt[1] <= r2[1]
    data = pb.BoundaryPlotData(r["curves"], r["parameters"], r["units"], r["ranges"],
                               tuple(lo > 0 and hi / lo > 20 for lo, hi in r["ranges"]),
                               pt if inside else None, r["reason"])
    return _draw(pb.boundary_figure, data, req.width, choose_format(format, accept), accept)
