"""Event and margin models shared by POST /v1/boundaries and the report's ``margins``.

No import from app.schemas, so that app/schemas.py can use them in the report response.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

from solver.boundaries.params import PARAMETERS

Parameter = Literal[PARAMETERS]  # type: ignore[valid-type]


class EventOut(BaseModel):
    """One event: a value of the parameter where something changes as it moves up."""

    orbit: Literal["PLC", "P(m,1,0)", "P(1,1,1)"] = Field(
        description="What changes: the silent state (PLC) or a rattle orbit.", examples=["P(m,1,0)"])
    m: int | None = Field(description="Period [revolutions]; null for PLC.", examples=[1])
    phase: Literal["in", "out"] | None = Field(
        description="P(m,1,0) solution: in phase (sigma near 0) or out of phase; else null.",
        examples=["in"])
    index: int | None = Field(
        description="P(1,1,1) orbit index (by sigma_A among the orbits existing beside the "
        "value) [-]; else null.", examples=[None])
    kind: Literal["plc", "existence", "admissibility", "period_doubling", "fold", "torus"] = Field(
        description="plc: margin = 1; existence: the orbit is born or dies (for P(m,1,0) the "
        "fold of (18) where both phases meet, listed once per phase); admissibility: the orbit "
        "starts or stops touching `face`; period_doubling: a multiplier through -1; fold: a real "
        "multiplier through +1; torus: a complex pair through the unit circle.",
        examples=["period_doubling"])
    value: float = Field(description="Parameter value of the event [the parameter's unit].",
                         examples=[3.3e-5])
    becomes: Literal["silent", "rattle", "exists", "gone", "admissible", "inadmissible", "stable",
                     "unstable"] = Field(
        description="The state just above the value: silent/rattle (plc), exists/gone "
        "(existence), admissible/inadmissible (clear of that face or not), stable/unstable "
        "(every multiplier inside the unit circle or not).", examples=["unstable"])
    face: Literal["minus", "plus"] | None = Field(
        description="admissibility only: minus = the flight touches -beta, plus = it returns to "
        "+beta between impacts; else null.", examples=[None])
    admissible: bool | None = Field(
        description="The orbit is admissible just above the value; null for PLC or where it is gone.",
        examples=[True])
    stable: bool | None = Field(
        description="Every multiplier of the orbit is inside the unit circle just above the value "
        "(whether or not admissible); null for PLC or where it is gone.", examples=[False])
    sigma_a: float | None = Field(
        None, description="P(1,1,1) only: impact phase at +beta at the event [revolutions] (at a "
        "fold, where the two orbits meet); else null.", examples=[None])
    u_a: float | None = Field(
        None, description="P(1,1,1) only: time from the +beta to the -beta impact at the event "
        "[revolutions]; else null.", examples=[None])


class MarginOut(BaseModel):
    """Distance from the pump as given to the nearest boundary along one parameter, one way."""

    parameter: Parameter = Field(description="The parameter moved.", examples=["eccentricity"])
    direction: Literal["up", "down"] = Field(description="Which way it moves.", examples=["up"])
    range: list[float] = Field(description="[lo, hi] searched [parameter's unit]: a factor of 10 "
                               "each way inside the accepted range (eta, zeta: 0.5 each way "
                               "inside (-0.99, 0.99); eccentricity down to 0).",
                               examples=[[1e-6, 1e-5]])
    value: float | None = Field(description="Parameter value of the nearest boundary [its unit]; "
                                "null when none lies in the searched range.", examples=[1.63e-6])
    factor: float | None = Field(description="value / the pump's own value [-] (null for eta, "
                                 "zeta or a zero own value, or when no boundary).", examples=[1.63])
    event: EventOut | None = Field(description="The boundary itself; null when none in range.")
    text: str = Field(description="The margin in one sentence.",
                      examples=["eccentricity may grow by 1.63x before the silent state is lost"])
