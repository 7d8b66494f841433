"""Request and response models of POST /v1/continuation and POST /v1/boundaries/curves
(contract: ``/work/shared/design/api.md``, "Design-space boundaries")."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from solver.boundaries.continuation import MAX_POINTS
from solver.boundaries.params import PARAMETERS

from .schemas import (EXAMPLE_MODEL, STRICT, JSONInt, ModelOut, Multiplier, PumpRequest,
                      Reduction)

ParameterName = Literal[tuple(PARAMETERS)]  # type: ignore[valid-type]

#: Wall-clock budget of one continuation or curves request [s] (as /v1/simulate's).
REQUEST_WALL_SECONDS = 5.0


def _f(description: str, example, **kw):
    return Field(description=description, examples=[example], **kw)


def _pump_config(example: dict) -> ConfigDict:
    return ConfigDict(**STRICT, json_schema_extra={
        "oneOf": [{"required": ["design"], "not": {"required": ["model"]}},
                  {"required": ["model"], "not": {"required": ["design"]}}],
        "examples": [example]})


class OrbitSpecIn(BaseModel):
    """The orbit whose branch is followed: `{"orbit": "P(m,1,0)", "m", "phase"}` or
    `{"orbit": "P(1,1,1)", "index"}`."""

    model_config = STRICT

    orbit: Literal["P(m,1,0)", "P(1,1,1)"] = _f(
        "Orbit family: `P(m,1,0)` (one +beta impact every m revolutions) or `P(1,1,1)` (one impact "
        "on each face per revolution) [-].", "P(m,1,0)")
    m: JSONInt = _f("Period of a P(m,1,0) orbit [rev].", 1, default=1, ge=1, le=64)
    phase: Literal["in", "out"] = _f(
        "P(m,1,0) phase at the start: `in` (impact near sigma = 0) or `out` (near 1/2) [-]; the "
        "branch passes through its existence fold into the other phase.", "in", default="in")
    index: JSONInt = _f("Which P(1,1,1) orbit, in the order of POST /v1/rattle at the start "
                        "value [-].", 0, default=0, ge=0, le=1000)


class ContinuationRequest(PumpRequest):
    """Follow one orbit branch through a parameter range (pseudo-arclength, through folds)."""

    model_config = _pump_config({"model": {**EXAMPLE_MODEL, "beta": 1.0e-4},
                                 "parameter": "epsilon", "range": [1e-9, 1e-4],
                                 "orbit": {"orbit": "P(m,1,0)", "m": 1, "phase": "in"},
                                 "points": 200})

    parameter: ParameterName = _f(
        "The parameter moved: a model key (delta, kappa, beta, epsilon, eta, zeta) or a design key "
        "(needs a `design` pump); every model quantity that depends on it moves with it [-].",
        "epsilon")
    range: list[float] = Field(
        min_length=2, max_length=2, examples=[[1e-9, 1e-4]],
        description="[lo, hi] of the parameter, lo < hi, inside its accepted range [the "
                    "parameter's unit]. A range spanning more than a factor 20 is followed in "
                    "log p.")
    orbit: OrbitSpecIn = Field(description="The orbit to follow.")
    points: JSONInt = _f(f"Most points on the branch [-], 2 to {MAX_POINTS}; the step is set so "
                         "that the range is crossed in about this many.", 200, default=200, ge=2,
                         le=MAX_POINTS)
    switch: bool = _f("At every period doubling, also follow the doubled branch P(2m,2,0) [-].",
                      True, default=True)


class BranchPoint(BaseModel):
    """One orbit on the branch."""

    value: float = _f("Parameter value [the parameter's unit].", 2e-5)
    sigma: float | None = _f("Impact phase in [0, 1) [rev]; P(m,1,0) only.", 0.98)
    sigma_a: float | None = _f("Phase of the first impact [rev] (+beta for P(1,1,1), the first "
                               "+beta impact for P(2m,2,0)); null for P(m,1,0).", None)
    sigma_b: float | None = _f("Phase of the second impact [rev] (-beta for P(1,1,1), the second "
                               "+beta impact for P(2m,2,0)); null for P(m,1,0).", None)
    phase: Literal["in", "out"] | None = _f(
        "P(m,1,0): in phase (cos 2 pi sigma > 0) or out of phase; null otherwise.", "in")
    impact_velocity: float = _f("|Psi| at the first impact [rad/rev].", 7.8e-4)
    impact_velocity_b: float | None = _f("|Psi| at the second impact [rad/rev]; null for "
                                         "P(m,1,0).", None)
    min_phi: float = _f("Minimum of Phi over the period (exact flight extremes) [rad].", -5e-5)
    max_phi: float = _f("Maximum of Phi over the period [rad].", 1e-4)
    admissible: bool = _f("The orbit stays inside the freeplay band between impacts and arrives "
                          "at each face from inside [-].", True)
    stable: bool = _f("Admissible and every multiplier inside the unit circle [-].", True)
    multipliers: list[Multiplier] = Field(description="Floquet multipliers of the period's impact "
                                                      "map, largest modulus first [-].")


class BranchEvent(BaseModel):
    """An event on the branch, in the event shape of POST /v1/boundaries."""

    orbit: str = _f("Orbit family: `P(m,1,0)`, `P(1,1,1)`, or the doubled `P(2m,2,0)` and "
                    "`P(2,2,2)` [-].", "P(m,1,0)")
    m: int | None = _f("Period [rev].", 1)
    phase: Literal["in", "out"] | None = _f("P(m,1,0) phase at the event; null otherwise.", "in")
    index: int | None = _f("P(1,1,1) index of the followed orbit; null otherwise [-].", None)
    kind: Literal["existence", "admissibility", "period_doubling", "fold", "torus"] = _f(
        "Event kind [-].", "period_doubling")
    value: float = _f("Parameter value, located on the event's own condition [the parameter's "
                      "unit].", 3.3e-5)
    becomes: str = _f("State on the larger-parameter side: exists/gone, admissible/inadmissible, "
                      "stable/unstable (multipliers) [-].", "unstable")
    face: Literal["minus", "plus"] | None = _f("Admissibility: the face touched; null otherwise.",
                                               None)
    position: float = _f("Where on the branch: fractional index into `points` [-].", 102.5)
    located: bool = _f("The condition was solved to convergence (otherwise interpolated) [-].",
                       True)


class Branch(BaseModel):
    """One followed branch: its points in branch order, its events, and why it ends."""

    orbit: str = _f("Orbit family followed [-].", "P(m,1,0)")
    m: int = _f("Period [rev].", 1)
    points: list[BranchPoint] = Field(description="The branch, point by point in arclength order.")
    events: list[BranchEvent] = Field(description="Events on the branch, in branch order.")
    reason: str = _f("Why the branch ends at its last point: range, points, budget, grazing, "
                     "singular, merged [-].", "range")
    start_reason: str = _f("Why it ends at its first point (the same reasons; a doubled branch: "
                           "period_doubling, where it is born) [-].", "range")


class ContinuationResponse(Branch):
    """The branch asked for, and the doubled branches switched to at its period doublings."""

    parameter: str = _f("The parameter moved [-].", "epsilon")
    unit: str = _f("Its unit [-].", "rad")
    range: list[float] = Field(description="The range followed [the parameter's unit].")
    branches: list[Branch] = Field(description="Branches switched to at the period doublings: "
                                               "P(2m,2,0) (two +beta impacts every 2m rev) from "
                                               "P(m,1,0), P(2,2,2) from P(1,1,1).")
    model: ModelOut = Field(description="The pump's own model.")
    reduction: Reduction = _f("Which reduction of the equations is exact.", "2dof")


class CurvesRequest(PumpRequest):
    """Every boundary over a rectangle of two parameters, traced as polylines."""

    model_config = _pump_config({"model": {**EXAMPLE_MODEL, "beta": 1.0e-4},
                                 "parameters": ["delta", "epsilon"],
                                 "ranges": [[1e-5, 3e-3], [1e-10, 5e-4]], "periods": [1, 2]})

    parameters: list[ParameterName] = Field(
        min_length=2, max_length=2, examples=[["delta", "epsilon"]],
        description="The two parameters of the rectangle (model or design keys) [-].")
    ranges: list[list[float]] = Field(
        min_length=2, max_length=2, examples=[[[1e-5, 3e-3], [1e-10, 5e-4]]],
        description="[[lo, hi], [lo, hi]] of each parameter, lo < hi [the parameters' units]; "
                    "a range spanning more than a factor 20 is traced in log scale.")
    periods: list[JSONInt] = Field(
        [1, 2], min_length=1, max_length=4, examples=[[1, 2]],
        description="Periods m of the P(m,1,0) orbits whose boundaries are traced (1..8) [rev].")
    seed: JSONInt = _f("Seed grid points per axis for the starts [-].", 24, default=24, ge=8,
                       le=64)


class Curve(BaseModel):
    """One boundary as a polyline."""

    name: str = _f("Condition name [-].", "existence P(1,1,0)")
    kind: Literal["plc", "existence", "admissibility", "period_doubling", "torus"] = _f(
        "Event kind of the boundary [-].", "existence")
    orbit: str | None = _f("Orbit family (PLC for the silent bound) [-].", "P(m,1,0)")
    m: int | None = _f("Period [rev].", 1)
    phase: Literal["in", "out"] | None = _f("P(m,1,0) phase [-].", None)
    face: Literal["minus", "plus"] | None = _f("Admissibility face [-].", None)
    values: list[list[float]] = Field(description="Vertices [[p1, p2], ...] [the parameters' "
                                                  "units]; each satisfies the condition to 1e-9.")
    closed: bool = _f("The curve closes on itself [-].", False)
    ends: list[str] = Field(description="Why each end stops: edge (of the rectangle), undefined "
                                        "(the orbit stops existing), closed, singular, budget.")
    max_residual: float = _f("Largest |condition| at the vertices [-].", 1e-15)


class CurvesResponse(BaseModel):
    """The boundaries over the rectangle, each a polyline on its own condition."""

    parameters: list[str] = Field(description="The two parameters [-].")
    ranges: list[list[float]] = Field(description="Their ranges [the parameters' units].")
    units: list[str] = Field(description="Their units [-].")
    curves: list[Curve] = Field(description="Every boundary found in the rectangle.")
    reason: Literal["complete", "budget"] = _f("`complete`: every sign change of every condition "
                                               "on the seed grid is explained by a curve [-].",
                                               "complete")
