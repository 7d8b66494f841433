"""Request and response models of POST /v1/boundaries and of the report's margins.

Kept beside app/schemas.py (whose common pump request :class:`~app.schemas.PumpRequest` they
extend) so that the boundary analyses grow without touching the shared module.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from solver.boundaries.params import UNITS

from .schemas import (EXAMPLE_DESIGN, EXAMPLE_MODEL, STRICT, JSONInt, ModelOut, PumpRequest,
                      Reduction)
from .schemas_events import EventOut, MarginOut, Parameter  # noqa: F401  (re-exported)

_UNITS_TEXT = ", ".join(f"{k} [{v}]" for k, v in UNITS.items())


class BoundariesRequest(PumpRequest):
    """One pump and one parameter swept over a range: every event where its state changes."""

    # examples of this request (PumpRequest's own lack `parameter` and `range`)
    model_config = ConfigDict(**STRICT, json_schema_extra={
        "oneOf": PumpRequest.model_config["json_schema_extra"]["oneOf"],
        "examples": [{"design": EXAMPLE_DESIGN, "parameter": "eccentricity",
                      "range": [1.0e-7, 5.0e-6], "m_max": 2, "p111": False},
                     {"model": EXAMPLE_MODEL, "parameter": "epsilon", "range": [1.0e-9, 1.0e-4],
                      "m_max": 2, "p111": False}]})

    parameter: Parameter = Field(
        description="The parameter swept: a model key (moves that quantity alone) or a design "
        "key (moves every model quantity that depends on it; speed moves delta and kappa "
        "together); design keys need a `design` pump. Units: " + _UNITS_TEXT + ".",
        examples=["epsilon"])
    range: list[float] = Field(
        min_length=2, max_length=2, examples=[[0.0, 1.0e-3]],
        description="[lo, hi] of the parameter [the parameter's unit], lo < hi, inside the parameter's "
        "accepted range (that of the `design`/`model` field of the same name; eta, zeta in "
        "(-1, 1)).")
    m_max: JSONInt = Field(4, ge=1, le=20, examples=[4],
                           description="Largest period m [revolutions] of the P(m,1,0) orbits "
                           "whose events are listed; capped by GEAR_RATTLE_MAX_M_MAX.")
    p111: bool = Field(True, examples=[True],
                       description="Also list the P(1,1,1) events (existence folds, "
                       "admissibility and stability changes): slower, within the request's "
                       "compute budget. Set explicitly to true, a P(1,1,1) search past the "
                       "budget is a 422 naming `range`; left at its default, the response "
                       "then carries the other events with `p111_status` = \"budget\".")


class BoundariesResponse(BaseModel):
    """Every event along the parameter in the range, sorted by value."""

    parameter: Parameter = Field(description="The parameter swept.", examples=["epsilon"])
    range: list[float] = Field(description="[lo, hi] swept, in the parameter's unit.",
                               examples=[[0.0, 1.0e-3]])
    unit: str = Field(description="The parameter's unit.", examples=["rad"])
    value: float = Field(description="The pump's own value of the parameter [its unit].",
                         examples=[2.0e-5])
    m_max: int = Field(description="Largest period listed [revolutions].", examples=[4])
    events: list[EventOut] = Field(description="Every event in the range, sorted by value.")
    p111_status: Literal["complete", "skipped", "budget"] = Field(
        description="complete: the P(1,1,1) events are listed; skipped: p111 was false; budget: "
        "the P(1,1,1) search did not fit the request's compute budget and is left out (every "
        "PLC and P(m,1,0) event is listed all the same).", examples=["complete"])
    model: ModelOut = Field(description="The non-dimensional model of the pump as given.")
    reduction: Reduction = Field(description="Which reduction is exact: 1-dof (4), 2-dof (6) or "
                                 "general.", examples=["2dof"])
