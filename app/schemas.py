"""Request and response models of the HTTP API (contract: ``/work/shared/design/api.md``).

Shared pieces other routers import:

- :class:`DesignIn`, :class:`ModelIn` and :class:`PumpRequest` (exactly one of ``design`` /
  ``model``; subclass it to add fields) and :func:`to_solver_model`;
- :class:`ModelOut`, :data:`Reduction`;
- :func:`finite_or_none` / :func:`json_safe`, which turn every non-finite float into ``None``
  (JSON ``null``): no response ever carries NaN or Infinity;
- :data:`ERROR_RESPONSES` and :class:`ErrorResponse`, the documented 413/422 bodies.

Request models are strict (no string-to-number coercion), forbid unknown keys and reject
NaN/Infinity. Units are in square brackets in each description, ``[-]`` for pure numbers.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from solver.errors import DomainError
from solver.model import Design, Model

from .errors import RequestDomainError
from .schemas_events import MarginOut

STRICT = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False)
#: Response models: a field with a default is still always in the body, so the served schema
#: lists it as required (generated clients then type it as present, not optional).
RESPONSE = ConfigDict(json_schema_serialization_defaults_required=True)

Reduction = Literal["1dof", "2dof", "general"]


def _integral_float(v: Any) -> Any:
    # JSON Schema counts 3.0 as an integer; strict mode would not
    return int(v) if isinstance(v, float) and v.is_integer() else v


JSONInt = Annotated[int, BeforeValidator(_integral_float)]

# --------------------------------------------------------------------------------------------
# JSON-safety helpers


def finite_or_none(x: Any) -> float | None:
    """``float(x)`` if finite, else ``None`` (JSON null)."""
    x = float(x)
    return x if math.isfinite(x) else None


def json_safe(obj: Any) -> Any:
    """Recursively convert numpy scalars/arrays to Python and non-finite floats to ``None``."""
    if isinstance(obj, dict):
        return {k: json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return json_safe(obj.tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return finite_or_none(obj)
    if isinstance(obj, (complex, np.complexfloating)):
        return complex_out(obj)
    if isinstance(obj, np.str_):
        return str(obj)
    return obj


def complex_out(z: Any) -> dict:
    """A complex number as ``{"real", "imag", "abs"}`` (JSON has no complex type)."""
    z = complex(z)
    return {
        "real": finite_or_none(z.real),
        "imag": finite_or_none(z.imag),
        "abs": finite_or_none(abs(z)),
    }


# --------------------------------------------------------------------------------------------
# Describing a pump

EXAMPLE_DESIGN = {
    "inertia_x": 0.06,
    "inertia_y": 0.04,
    "damping_x": 2.5e-4,
    "damping_y": 2.5e-4,
    "mesh_stiffness": 5.0e7,
    "pitch_radius": 0.05,
    "backlash": 2.0e-5,
    "eccentricity": 1.0e-6,
    "speed_rpm": 3000.0,
}
EXAMPLE_MODEL = {
    "delta": 1.0e-4,
    "kappa": 1.0e3,
    "beta": 1.0e-4,
    "epsilon": 2.0e-5,
    "eta": 0.2,
    "zeta": 0.0,
}


#: Accepted range of each design quantity in its SI unit: generous for any real pump, and narrow
#: enough that the derived model (ratios such as eta, zeta and the products in delta, kappa)
#: stays inside double precision, so absurd sizes are a 422 from the schema, not an overflow.
DESIGN_RANGE = {
    "inertia_x": (1e-6, 1e4),
    "inertia_y": (1e-6, 1e4),
    "damping_x": (1e-9, 1e3),
    "damping_y": (1e-9, 1e3),
    "mesh_stiffness": (1.0, 1e12),
    "pitch_radius": (1e-3, 10.0),
    "backlash": (1e-9, 1e-2),
    "eccentricity": (0.0, 1e-2),
    "speed_rpm": (1.0, 1e6),
}
#: The same for the non-dimensional model (angles beta, epsilon at most 1 rad).
MODEL_RANGE = {
    "delta": (1e-12, 1e6),
    "kappa": (1e-12, 1e15),
    "beta": (1e-12, 1.0),
    "epsilon": (0.0, 1.0),
}


def _rdesc(name: str, text: str) -> str:
    """``text`` (ending in its unit) plus the accepted range of ``name``."""
    lo, hi = _range(name).values()
    return f"{text}, {lo:g} to {hi:g}."


def _rf(name: str, text: str, example: float) -> Any:
    return Field(description=_rdesc(name, text), examples=[example], **_range(name))


def _range(name: str) -> dict:
    lo, hi = DESIGN_RANGE[name] if name in DESIGN_RANGE else MODEL_RANGE[name]
    return {"ge": lo, "le": hi}


def _f(description: str, example: float, **constraints) -> Any:
    return Field(description=description, examples=[example], **constraints)


class DesignIn(BaseModel):
    """A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [EXAMPLE_DESIGN]})

    inertia_x: float = _rf(
        "inertia_x", "Inertia of the motor-driven shaft X assembly [kg m^2]", 0.06
    )
    inertia_y: float = _rf(
        "inertia_y", "Inertia of the gear-driven shaft Y assembly [kg m^2]", 0.04
    )
    damping_x: float = _rf("damping_x", "Viscous drag coefficient on shaft X [N m s/rad]", 2.5e-4)
    damping_y: float = _rf("damping_y", "Viscous drag coefficient on shaft Y [N m s/rad]", 2.5e-4)
    mesh_stiffness: float = _rf(
        "mesh_stiffness", "Gear mesh stiffness at the pitch line [N/m]", 5.0e7
    )
    pitch_radius: float = _rf("pitch_radius", "Pitch radius of the 1:1 gears [m]", 0.05)
    backlash: float = _rf("backlash", "Full backlash width at the pitch line [m]", 2.0e-5)
    eccentricity: float = _rf(
        "eccentricity", "Transmission-error amplitude from eccentric gear mounting [m]", 1.0e-6
    )
    speed_rpm: float = _rf("speed_rpm", "Shaft speed [1/min]", 3000.0)


class ModelIn(BaseModel):
    """The non-dimensional pump model (physics.md): time in revolutions, angles in radians."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [EXAMPLE_MODEL]})

    delta: float = _rf("delta", "Rescaled mean damping cbar T_p / Ibar [-]", 1.0e-4)
    kappa: float = _rf("kappa", "Rescaled mesh stiffness k r^2 T_p^2 / Ibar [-]", 1.0e3)
    beta: float = _rf("beta", "Half backlash as an angle b / (2 r) [rad]", 1.0e-4)
    epsilon: float = _rf("epsilon", "Eccentricity as an angle e / r [rad]", 2.0e-5)
    eta: float = _f(
        "Inertia asymmetry (I_X - I_Y)/(I_X + I_Y), eq. (5) [-], in (-1, 1).",
        0.2,
        gt=-1,
        lt=1,
        default=0.0,
    )
    zeta: float = _f(
        "Damping asymmetry (c_X - c_Y)/(c_X + c_Y) [-], in (-1, 1); "
        "0 is the paper's 2-dof model (6), zeta = eta its 1-dof model (4).",
        0.0,
        gt=-1,
        lt=1,
        default=0.0,
    )


class ModelOut(BaseModel):
    """The non-dimensional model the analysis used (echoed in every response)."""

    delta: float = _f("Rescaled mean damping [-].", 1.0e-4)
    kappa: float = _f("Rescaled mesh stiffness [-].", 1.0e3)
    beta: float = _f("Half backlash as an angle [rad].", 1.0e-4)
    epsilon: float = _f("Eccentricity as an angle [rad].", 2.0e-5)
    eta: float = _f("Inertia asymmetry [-].", 0.2)
    zeta: float = _f("Damping asymmetry [-].", 0.0)


class PumpRequest(BaseModel):
    """Exactly one of ``design`` (SI) or ``model`` (non-dimensional). Subclass to add options."""

    model_config = ConfigDict(
        **STRICT,
        json_schema_extra={
            "oneOf": [
                {"required": ["design"], "not": {"required": ["model"]}},
                {"required": ["model"], "not": {"required": ["design"]}},
            ],
            "examples": [{"design": EXAMPLE_DESIGN}, {"model": EXAMPLE_MODEL}],
        },
    )

    # Typed without "| None": an explicit null is rejected, absence is the only way to omit one.
    design: DesignIn = Field(None, description="The pump in SI units; give this or `model`.")
    model: ModelIn = Field(None, description="The non-dimensional model; give this or `design`.")

    @model_validator(mode="after")
    def _exactly_one(self):
        if (self.design is None) == (self.model is None):
            got = "both" if self.design is not None else "neither"
            raise ValueError(f"exactly one of 'design' or 'model' is required, got {got}")
        return self


def to_solver_model(req: PumpRequest) -> Model:
    """The solver's :class:`~solver.model.Model` for a request (raises DomainError)."""
    if req.design is None:
        return Model(**req.model.model_dump())
    try:
        with np.errstate(all="ignore"):
            return Design(**req.design.model_dump()).to_model()
    except DomainError as exc:
        raise RequestDomainError(
            ("design",),
            exc.value,
            f"derived {exc.quantity} {exc.rule} (the "
            "design lies outside the range double precision can evaluate)",
        ) from exc


def model_out(m: Model) -> dict:
    return {k: finite_or_none(v) for k, v in m.as_dict().items()}


# --------------------------------------------------------------------------------------------
# Silent operation


class PlcRequest(PumpRequest):
    """Silent-operation (PLC) analysis of one pump."""


class ClosedForms(BaseModel):
    """The paper's printed forms for epsilon_crit evaluated for this model [rad]; null where a form
    is not defined (e.g. a negative square root). Reported beside the exact value, never instead."""

    model_config = ConfigDict(extra="allow")

    eq7: float | None = _f("(7): 1-dof closed form [rad].", 3.18e-5)
    eq8: float | None = _f("(8): stiff limit delta / pi [rad].", 3.18e-5)
    eq10_printed: float | None = _f(
        "(10) exactly as printed (misprinted; do not use) [rad].", 3.2e-5
    )
    eq10_corrected: float | None = _f(
        "(10) with its misprints corrected: exact for (6) [rad].", 3.3e-5
    )
    eq11: float | None = _f("(11): small-eta expansion eps1 (1 + eta^2) [rad].", 3.3e-5)
    eq12: float | None = _f("(12): mass on one shaft, eps1 (1 - mu + 2 mu^2) [rad].", 3.3e-5)
    stiff_limit: float | None = _f("kappa -> infinity limit of the exact form [rad].", 3.3e-5)


class PlcResult(BaseModel):
    """Silent-operation figures (shared by /v1/plc, /v1/report and batch results)."""

    epsilon_crit: float | None = _f(
        "Critical eccentricity: the largest epsilon with a silent (permanent-contact) state "
        "[rad], exact for any inertias and drags.",
        3.3e-5,
    )
    eccentricity_crit: float | None = _f(
        "Critical eccentricity epsilon_crit * pitch_radius [m]; null for a `model` request.",
        1.65e-6,
    )
    margin: float | None = _f(
        "epsilon_crit / epsilon [-]: above 1 a silent state exists. Null when unbounded "
        "(epsilon = 0), see `margin_unbounded`.",
        1.65,
    )
    margin_unbounded: bool = _f(
        "True when epsilon = 0 (a perfect gear): the margin is infinite [-].", False
    )
    silent: bool = _f(
        "A silent (permanent linear contact) state exists: epsilon < epsilon_crit.", True
    )
    mean_gap: float | None = _f(
        "Mean contact deflection Phi_mean - beta of the silent state [rad].", 6.3e-7
    )
    amplitude: float | None = _f("Harmonic amplitude of Phi at this epsilon [rad].", 3.8e-7)
    min_gap: float | None = _f(
        "Smallest Phi - beta over a revolution, mean_gap - amplitude [rad]; "
        "< 0 means the teeth separate.",
        2.5e-7,
    )
    closed_forms: ClosedForms = Field(description="The paper's forms evaluated, keyed by equation.")


class PlcResponse(PlcResult):
    """Silent-operation analysis: exact epsilon_crit, margin, verdict and the paper's forms."""

    model: ModelOut = Field(description="The non-dimensional model used.")
    reduction: Reduction = _f("Which reduction is exact: 1-dof (4), 2-dof (6) or general.", "2dof")


# --------------------------------------------------------------------------------------------
# Rattle orbits


class RattleRequest(PumpRequest):
    """Rattle-orbit analysis of one pump in the impacting limit."""

    m_max: JSONInt = Field(
        4,
        ge=1,
        le=20,
        examples=[4],
        description="Largest period m [revolutions] of the P(m,1,0) orbits listed; "
        "capped by GEAR_RATTLE_MAX_M_MAX.",
    )


class Multiplier(BaseModel):
    """One Floquet multiplier (complex eigenvalue of the linearised impact-to-impact map) [-]."""

    real: float | None = _f("Real part [-].", 0.9999)
    imag: float | None = _f("Imaginary part [-].", 0.001)
    abs: float | None = _f("Modulus [-]: all inside 1 means stable.", 0.99995)


class OrbitOut(BaseModel):
    """One periodic impacting orbit: P(m,1,0) (one impact at +beta per m revolutions) or
    P(1,1,1) (one impact at each side per revolution: torque reversal)."""

    model_config = RESPONSE

    type: Literal["P(m,1,0)", "P(1,1,1)"] = _f("Orbit family.", "P(m,1,0)")
    m: int = _f("Period [revolutions].", 1)
    phase: Literal["in", "out"] | None = _f(
        "P(m,1,0) solution: in phase (sigma near 0) or out of phase (near 1/2); null for P(1,1,1).",
        "out",
    )
    exists: bool = _f(
        "The orbit's defining equations have a solution ((18): |arcsin arg| <= 1).", True
    )
    admissible: bool = _f(
        "The solution stays inside the freeplay band between impacts: a real motion of the pump.",
        True,
    )
    sigma: float | None = _f("Impact phase in [0, 1) [revolutions]; P(m,1,0) only.", 0.5)
    sigma_a: float | None = _f("Impact phase at +beta [revolutions]; P(1,1,1) only.", None)
    sigma_b: float | None = _f("Impact phase at -beta [revolutions]; P(1,1,1) only.", None)
    impact_velocity: float | None = _f(
        "Relative velocity |Psi| at the +beta impact [rad/revolution].", 1.0e-3
    )
    impact_velocity_b: float | None = _f(
        "Relative velocity |Psi| at the -beta impact [rad/revolution]; P(1,1,1) only.", None
    )
    min_phi: float | None = _f("Minimum of Phi over the flight(s) [rad].", -5.0e-5)
    max_phi: float | None = _f("Maximum of Phi over the flight(s) [rad].", 1.0e-4)
    stable: bool | None = _f(
        "All multipliers inside the unit circle; null when not admissible.", True
    )
    multipliers: list[Multiplier] = Field(
        description="Floquet multipliers of the impact-to-impact map [-]; empty if not applicable."
    )
    near_boundary: bool = _f(
        "The orbit lies within 1e-9 (relative) of an existence or admissibility boundary "
        "(a near-degenerate or fold-pair root, a flight within 1e-9 of +-beta, a grazing "
        "approach): a change of the inputs in their last digits may add, remove or re-classify "
        "it [-].",
        False,
    )
    asymptotic: dict[str, Any] = Field(
        default_factory=dict,
        examples=[{"sigma_eq19": 0.50001, "admissible_eq22_23": True}],
        description="The paper's asymptotic values ((19), (22)/(23)) beside the exact ones, keyed "
        "by quantity and equation "
        "[units as the matching exact field].",
    )


class RattleResult(BaseModel):
    m_max: int = _f("Largest period listed [revolutions].", 4)
    orbits: list[OrbitOut] = Field(
        description="Every P(m,1,0) for m = 1..m_max, both phases, existing or not; then the "
        "P(1,1,1) orbits found."
    )


class RattleResponse(RattleResult):
    """Rattle orbits of the impacting model (kappa -> infinity), with admissibility and stability."""

    model: ModelOut = Field(description="The non-dimensional model used.")
    reduction: Reduction = _f("Which reduction is exact: 1-dof (4), 2-dof (6) or general.", "2dof")


# --------------------------------------------------------------------------------------------
# Report


class ReportRequest(RattleRequest):
    """Silent-operation and rattle analysis of one pump, with a verdict."""

    margins: bool = Field(
        True,
        examples=[True],
        description="Also give `margins`: the distance to the nearest boundary along each "
        "parameter, up and down (about 0.1-0.5 s per pump).",
    )


class ReportResponse(RattleResult, PlcResponse):
    """Everything /v1/plc and /v1/rattle return, plus the verdict."""

    verdict: Literal["silent", "coexisting", "rattle"] = _f(
        "silent: only the silent state; coexisting: silent and an admissible stable rattle orbit "
        "(which one the pump sits in depends on its history); rattle: no silent state.",
        "coexisting",
    )
    verdict_reason: str = _f("One sentence explaining the verdict.", "silent state exists ...")
    margins: list[MarginOut] | None = Field(
        None,
        description="For the pump as given, the nearest boundary along each parameter (the "
        "design keys for a `design`, the model keys for a `model`), up and down: the silent "
        "state lost or gained, or an admissible stable P(m,1,0) (m <= m_max) gained or lost; "
        "null when the request set `margins` false.",
    )


# --------------------------------------------------------------------------------------------
# Batch


def _col(description: str, **constraints) -> Any:
    # fail_fast: a column of 10^6 bad values is one error, not 10^6 (issue 15, item 1)
    return Field(description=description, fail_fast=True, **constraints)


def _range_col(name: str) -> Any:
    return list[Annotated[float, Field(**_range(name))]]


Asym = Annotated[float, Field(gt=-1, lt=1)]


class DesignColumns(BaseModel):
    """Designs as columns: one equal-length array per key of DesignIn (same units and rules)."""

    model_config = STRICT

    inertia_x: _range_col("inertia_x") = _col(
        _rdesc("inertia_x", "Shaft X inertias [kg m^2]"), examples=[[0.06, 0.05]]
    )
    inertia_y: _range_col("inertia_y") = _col(
        _rdesc("inertia_y", "Shaft Y inertias [kg m^2]"), examples=[[0.04, 0.05]]
    )
    damping_x: _range_col("damping_x") = _col(
        _rdesc("damping_x", "Shaft X drags [N m s/rad]"), examples=[[2.5e-4, 2.5e-4]]
    )
    damping_y: _range_col("damping_y") = _col(
        _rdesc("damping_y", "Shaft Y drags [N m s/rad]"), examples=[[2.5e-4, 2.5e-4]]
    )
    mesh_stiffness: _range_col("mesh_stiffness") = _col(
        _rdesc("mesh_stiffness", "Mesh stiffnesses [N/m]"), examples=[[5.0e7, 5.0e7]]
    )
    pitch_radius: _range_col("pitch_radius") = _col(
        _rdesc("pitch_radius", "Pitch radii [m]"), examples=[[0.05, 0.05]]
    )
    backlash: _range_col("backlash") = _col(
        _rdesc("backlash", "Full backlash widths [m]"), examples=[[2.0e-5, 2.0e-5]]
    )
    eccentricity: _range_col("eccentricity") = _col(
        _rdesc("eccentricity", "Eccentricities [m]"), examples=[[1.0e-6, 0.0]]
    )
    speed_rpm: _range_col("speed_rpm") = _col(
        _rdesc("speed_rpm", "Shaft speeds [1/min]"), examples=[[3000.0, 3600.0]]
    )


class ModelColumns(BaseModel):
    """Models as columns: one equal-length array per key of ModelIn (eta, zeta default to 0)."""

    model_config = STRICT

    delta: _range_col("delta") = _col(
        _rdesc("delta", "Rescaled damping [-]"), examples=[[1.0e-4, 2.0e-4]]
    )
    kappa: _range_col("kappa") = _col(
        _rdesc("kappa", "Rescaled stiffness [-]"), examples=[[1.0e3, 1.0e3]]
    )
    beta: _range_col("beta") = _col(
        _rdesc("beta", "Half backlash [rad]"), examples=[[1.0e-4, 1.0e-4]]
    )
    epsilon: _range_col("epsilon") = _col(
        _rdesc("epsilon", "Eccentricity [rad]"), examples=[[2.0e-5, 0.0]]
    )
    eta: list[Asym] = _col(
        "Inertia asymmetry [-], in (-1, 1); omitted: all 0.", default=None, examples=[[0.2, 0.0]]
    )
    zeta: list[Asym] = _col(
        "Damping asymmetry [-], in (-1, 1); omitted: all 0.", default=None, examples=[[0.0, 0.0]]
    )


class BatchRequest(BaseModel):
    """Many analyses in one request: exactly one of `items` (each shaped like one analysis request),
    `columns` (models as arrays) or `design_columns` (designs as arrays; plc only)."""

    model_config = ConfigDict(
        **STRICT,
        json_schema_extra={
            "oneOf": [
                {
                    "required": ["items"],
                    "not": {"anyOf": [{"required": ["columns"]}, {"required": ["design_columns"]}]},
                },
                {
                    "required": ["columns"],
                    "properties": {"analysis": {"const": "plc"}},
                    "not": {"anyOf": [{"required": ["items"]}, {"required": ["design_columns"]}]},
                },
                {
                    "required": ["design_columns"],
                    "properties": {"analysis": {"const": "plc"}},
                    "not": {"anyOf": [{"required": ["items"]}, {"required": ["columns"]}]},
                },
            ],
            "examples": [
                {"analysis": "plc", "items": [{"design": EXAMPLE_DESIGN}, {"model": EXAMPLE_MODEL}]}
            ],
        },
    )

    analysis: Literal["plc", "rattle", "report"] = Field(
        "plc", description="Which analysis to run on every item.", examples=["plc"]
    )
    # list[Any], not list[object]: an item that is not even an object is that item's error
    items: list[Any] = Field(
        None,
        examples=[[{"model": EXAMPLE_MODEL}]],
        description="Requests shaped like the single-analysis body (PlcRequest, RattleRequest or "
        "ReportRequest); at most GEAR_RATTLE_MAX_BATCH_ITEMS (default 10000), "
        "GEAR_RATTLE_MAX_BATCH_ORBIT_ITEMS (default 10000) for rattle and report.",
    )
    columns: ModelColumns = Field(None, description="Columnar models (plc only).")
    design_columns: DesignColumns = Field(None, description="Columnar designs (plc only).")

    @model_validator(mode="after")
    def _exactly_one(self):
        given = [k for k in ("items", "columns", "design_columns") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                "exactly one of 'items', 'columns' or 'design_columns' is required, "
                f"got {given or 'none'}"
            )
        if given[0] != "items" and self.analysis != "plc":
            raise ValueError(
                f"the columnar form supports analysis 'plc' only, got '{self.analysis}'"
            )
        return self


class ItemErrorInfo(BaseModel):
    """What was wrong with one batch item."""

    field: str = _f("Dotted path of the offending field inside the item.", "design.inertia_x")
    value: Any = _f("The value received (non-finite numbers as strings).", -1.0)
    rule: str = _f("The rule it broke.", "Input should be greater than 0")


class ItemError(BaseModel):
    """A batch item that failed; the other items are unaffected."""

    error: ItemErrorInfo = Field(description="The first problem found.")
    errors: list[ItemErrorInfo] = Field(description="Every problem found.")


class BatchResponse(BaseModel):
    """Item results in request order (each shaped like the single-analysis response, or an
    ItemError), or, for a columnar request, one array per output field."""

    model_config = RESPONSE

    analysis: Literal["plc", "rattle", "report"] = _f("The analysis run.", "plc")
    count: int = _f("Number of items or rows [-].", 2)
    failed: int = _f("Number of items that carry an `error` [-].", 0)
    results: list[PlcResponse | ReportResponse | RattleResponse | ItemError] | None = Field(
        None, description="Per-item results in request order (the `items` form)."
    )
    columns: dict[str, Any] | None = Field(
        None,
        description="Columnar results (the columnar forms): one array per PlcResponse field "
        "(`closed_forms` and `model` as objects of arrays), non-finite as null.",
    )


# --------------------------------------------------------------------------------------------
# Errors


class ErrorDetail(BaseModel):
    """One problem with a request."""

    type: str = _f(
        "Machine-readable error type (pydantic's, or domain_error, body_too_large, ...).",
        "greater_than",
    )
    loc: list[str | int] = _f(
        "Location of the field, from `body`.", ["body", "design", "inertia_x"]
    )
    field: str = _f("Dotted path of the offending field.", "design.inertia_x")
    value: Any = _f(
        "The value received (non-finite numbers as strings, large inputs elided).", -1.0
    )
    rule: str = _f("The rule it broke.", "Input should be greater than 0")
    msg: str = _f("Human-readable message: field = value: rule.", "design.inertia_x = -1.0: ...")


class ErrorResponse(BaseModel):
    """Error body of every 4xx/5xx the service sends on purpose."""

    detail: list[ErrorDetail] = Field(description="Every problem found.")


class Health(BaseModel):
    """Liveness."""

    status: Literal["ok"] = _f("Always ok when the service answers.", "ok")
    version: str = _f("Service version.", "0.1.0")


ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    413: {
        "model": ErrorResponse,
        "description": "Request body larger than GEAR_RATTLE_MAX_BODY_BYTES.",
    },
    422: {
        "model": ErrorResponse,
        "description": "Invalid request (malformed JSON, wrong type, missing or unknown field, "
        "non-finite number, value outside its rule) or a valid request outside "
        "the model's domain; names each field, its value and the rule.",
    },
}

#: Documented 501 for a route over a solver function that still raises NotImplementedError
#: (app/errors.py maps it to 501); drop it from the route once the solver lands.
NOT_IMPLEMENTED_RESPONSE: dict[int | str, dict[str, Any]] = {
    501: {
        "model": ErrorResponse,
        "description": "The solver feature is not available in this build.",
    },
}
