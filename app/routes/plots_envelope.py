"""POST /v1/plots/envelope and /v1/plots/production: figures of the operating envelope (PNG by
default, SVG with ``?format=svg`` or ``Accept: image/svg+xml``), thin over app/plots_envelope.py.

/v1/plots/envelope reports the worst point in the ``X-Pump-Point`` header (as app/routes/plots.py
does for the pump's point); /v1/plots/production marks no point (empty header).
"""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Response
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from .. import plots_envelope, service_envelope
from ..jsonio import JSONRoute
from ..schemas import ERROR_RESPONSES, STRICT, JSONInt
from ..schemas_envelope import EXAMPLE_ENVELOPE, EnvelopeRequest, Speed
from ..service_envelope import _design, envelope_result, production_envelope
from .plots import (
    IMAGE_RESPONSE,
    AcceptHeader,
    FormatQuery,
    _draw,
    _width,
    choose_format,
)

router = APIRouter(prefix="/v1/plots", tags=["plots"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)


def _domain(rule: str) -> PydanticCustomError:
    """A rule the JSON schema cannot state (a power of 2, a joint cap, parameters that go
    together): a 422 of type ``domain_error`` naming field, value and rule, like every
    valid-but-outside-the-domain request (never a schema-layer refusal of a schema-valid body)."""
    return PydanticCustomError("domain_error", "{rule}", {"rule": rule})


class JumpIn(BaseModel):
    """A jump between silent and rattling seen on a speed ramp (e.g. from a run-up / run-down
    simulation), drawn on the margin curve."""

    model_config = STRICT

    speed_rpm: Speed = Field(description="Speed of the jump [rpm], 1 to 1e6.", examples=[14200.0])
    direction: Literal["up", "down"] = Field(description="On the run-up or on the run-down.",
                                             examples=["up"])
    becomes: Literal["rattle", "silent"] = Field(description="The state after the jump.",
                                                 examples=["rattle"])


class EnvelopePlotRequest(EnvelopeRequest):
    """The margin against speed, rattle intervals shaded, the exact worst point and the given
    jumps marked."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [
        {**EXAMPLE_ENVELOPE, "jumps": [{"speed_rpm": 14200.0, "direction": "up", "becomes": "rattle"},
                                       {"speed_rpm": 12500.0, "direction": "down", "becomes": "silent"}]}]})

    jumps: list[JumpIn] = Field([], max_length=100, description="Run-up / run-down jumps to mark "
                                                                "(at most 100).")
    width: JSONInt = _width()

    @field_validator("jumps")
    @classmethod
    def _jumps_inside(cls, jumps, info: ValidationInfo):
        rng = info.data.get("speed_rpm")
        for j in jumps:
            # a reversed range is named by the service (speed_rpm), not through the jumps
            if rng and rng[0] < rng[1] and not rng[0] <= j.speed_rpm <= rng[1]:
                raise _domain(f"every jump must lie inside speed_rpm {rng}: one is at "
                                 f"{j.speed_rpm!r} rpm")
        return jumps


class ProductionPlotRequest(EnvelopeRequest):
    """The distribution of worst-case margins over production; needs `eccentricity_distribution`
    or `production`."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [
        {**EXAMPLE_ENVELOPE, "speed_rpm": [1000.0, 6000.0], "drag_law": {"exponent": 0.0}, "points": 0}]})

    bins: JSONInt = Field(60, ge=5, le=400, examples=[60], description="Histogram bins [-].")
    sample: JSONInt = Field(20000, ge=100, le=200_000, examples=[20000],
                            description="Eccentricities drawn (stratified, by inverse CDF) to draw "
                                        "the closed-form case [-]; QMC draws its own pumps.")
    width: JSONInt = _width()

    @model_validator(mode="after")
    def _needs_a_distribution(self):
        if self.eccentricity_distribution is None and self.production is None:
            raise _domain("a production plot needs eccentricity_distribution or production")
        return self


@router.post("/envelope", operation_id="plotEnvelope", response_class=Response,
             responses=IMAGE_RESPONSE, summary="Margin against speed with the rattle speeds")
def plot_envelope(req: EnvelopePlotRequest, format: FormatQuery = None,
                  accept: AcceptHeader = None) -> Response:
    """The margin (log axis) against speed: margin = 1, the rattle intervals shaded, the exact
    worst point and the given run-up / run-down jumps marked; with `coexistence`, the speeds
    where a stable rattle orbit coexists with the silent state hatched. `X-Pump-Point`: the
    worst point."""
    env = envelope_result(req)
    jumps = [plots_envelope.Jump(j.speed_rpm, j.direction, j.becomes) for j in req.jumps]
    data = plots_envelope.margin_curve_data(_design(req), env, jumps,
                                            coexistence=service_envelope.coexistence(req))
    return _draw(plots_envelope.margin_curve_figure, data, req.width, choose_format(format, accept),
                 accept)


@router.post("/production", operation_id="plotProduction", response_class=Response,
             responses=IMAGE_RESPONSE, summary="Worst-case margin over production")
def plot_production(req: ProductionPlotRequest, format: FormatQuery = None,
                    accept: AcceptHeader = None) -> Response:
    """Histogram of the worst-case margin over the speed range across production (silent and
    rattling pumps in two colours) with probability_silent in the title."""
    env = production_envelope(req, req.sample)
    data = plots_envelope.production_data(env, req.bins)
    return _draw(plots_envelope.production_figure, data, req.width, choose_format(format, accept),
                 accept)
