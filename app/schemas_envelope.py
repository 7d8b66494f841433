"""Request and response models of POST /v1/envelope (contract: api.md, "Design-space boundaries
and the operating envelope"), reusing the design piece of app/schemas.py."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from solver.envelope import EXPONENT_RANGE, MAX_POINTS, SPEED_RANGE

from .schemas import EXAMPLE_DESIGN, STRICT, DesignIn, JSONInt


def _domain(rule: str) -> PydanticCustomError:
    """A rule the JSON schema cannot state (a power of 2, a joint cap, parameters that go
    together): a 422 of type ``domain_error`` naming field, value and rule, like every
    valid-but-outside-the-domain request (never a schema-layer refusal of a schema-valid body)."""
    return PydanticCustomError("domain_error", "{rule}", {"rule": rule})


#: Distribution parameters are lengths or the quantity's own unit; generous finite bounds.
PARAM_MAX = 1e6
#: Most pumps one quasi-Monte Carlo estimate samples (samples x scramblings).
MAX_QMC_PUMPS = 65536

Speed = Annotated[float, Field(ge=SPEED_RANGE[0], le=SPEED_RANGE[1],
                               description="Shaft speed [rpm], 1 to 1e6.")]
DistributedKey = Literal["eccentricity", "backlash", "damping_x", "damping_y", "inertia_x",
                         "inertia_y", "mesh_stiffness", "pitch_radius"]


def _f(description: str, example, **kw):
    return Field(description=description, examples=[example], **kw)


class DragLaw(BaseModel):
    """How each shaft's viscous drag coefficient scales with speed: c_i(N) = c_i (N / N0)^p,
    N0 the design's `speed_rpm`."""

    model_config = ConfigDict(**STRICT)

    exponent: float = _f(
        "Drag exponent p [-], -3 to 3: 0 constant viscous drag, -1 constant drag torque, "
        "1 drag torque growing with the square of speed.", 0.0,
        ge=EXPONENT_RANGE[0], le=EXPONENT_RANGE[1], default=0.0)


class DistributionIn(BaseModel):
    """A distribution of one non-negative quantity: `rayleigh` (`scale`), `normal` truncated at 0
    (`mean`, `sd`) or `uniform` (`lo`, `hi`); parameters in the quantity's unit."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [
        {"kind": "rayleigh", "scale": 8e-7}, {"kind": "normal", "mean": 1e-6, "sd": 3e-7},
        {"kind": "uniform", "lo": 0.0, "hi": 2e-6}]})

    kind: Literal["rayleigh", "normal", "uniform"] = _f(
        "Distribution family: rayleigh (the length of a radial offset with independent normal "
        "components), normal truncated at 0, or uniform.", "rayleigh")
    scale: float = _f("Rayleigh scale s [unit of the quantity, m for eccentricity], > 0.", 8e-7,
                      default=None, gt=0, le=PARAM_MAX)
    mean: float = _f("Mean of the untruncated normal [unit of the quantity].", 1e-6, default=None,
                     ge=-PARAM_MAX, le=PARAM_MAX)
    sd: float = _f("Standard deviation of the untruncated normal [unit of the quantity], > 0.",
                   3e-7, default=None, gt=0, le=PARAM_MAX)
    lo: float = _f("Lower end of the uniform [unit of the quantity], >= 0.", 0.0, default=None,
                   ge=0, le=PARAM_MAX)
    hi: float = _f("Upper end of the uniform [unit of the quantity], > lo.", 2e-6, default=None,
                   gt=0, le=PARAM_MAX)

    @model_validator(mode="after")
    def _parameters_of_kind(self):
        need = {"rayleigh": ("scale",), "normal": ("mean", "sd"), "uniform": ("lo", "hi")}[self.kind]
        for name in need:
            if getattr(self, name) is None:
                raise _domain(f"a {self.kind} distribution needs '{name}'")
        other = [n for n in ("scale", "mean", "sd", "lo", "hi") if n not in need and getattr(self, n) is not None]
        if other:
            raise _domain(f"a {self.kind} distribution takes only {', '.join(need)}, not {', '.join(other)}")
        return self

    @field_validator("hi")
    @classmethod
    def _above_lo(cls, hi, info: ValidationInfo):
        lo = info.data.get("lo")
        if hi is not None and lo is not None and not hi > lo:
            raise _domain(f"must be > lo = {lo!r} (uniform)")
        return hi


class QuantityDistribution(DistributionIn):
    """One distributed design quantity of the production spread."""

    quantity: DistributedKey = _f("The design key that varies from pump to pump.", "damping_x")


class ProductionSpread(BaseModel):
    """Several design quantities distributed independently over production: probability_silent by
    quasi-Monte Carlo (scrambled Sobol' points, several independent scramblings)."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [{
        "distributions": [{"quantity": "eccentricity", "kind": "rayleigh", "scale": 8e-7},
                          {"quantity": "damping_x", "kind": "normal", "mean": 2.5e-4, "sd": 2e-5}],
        "samples": 1024, "scramblings": 8, "seed": 1}]})

    distributions: list[QuantityDistribution] = _f(
        "The distributed quantities, each at most once; the others keep the design's values.",
        [{"quantity": "eccentricity", "kind": "rayleigh", "scale": 8e-7}], min_length=1, max_length=8)
    samples: JSONInt = _f("Sobol' points per scrambling [-], a power of 2, 64 to 16384.", 1024,
                          default=1024, ge=64, le=16384)
    scramblings: JSONInt = _f("Independent scramblings [-], 2 to 32 (their spread gives the "
                              "standard error).", 8, default=8, ge=2, le=32)
    seed: JSONInt = _f("Seed of the scramblings [-].", 1, default=0, ge=0, le=2**53 - 1)

    @field_validator("samples")
    @classmethod
    def _power_of_two(cls, v):
        if v & (v - 1):
            raise _domain("must be a power of 2 (Sobol' points keep their balance)")
        return v

    @model_validator(mode="after")
    def _check(self):
        if self.samples * self.scramblings > MAX_QMC_PUMPS:
            raise _domain(f"samples * scramblings must be <= {MAX_QMC_PUMPS} (the compute budget "
                             f"of one request), got {self.samples * self.scramblings}")
        keys = [d.quantity for d in self.distributions]
        if len(set(keys)) != len(keys):
            raise _domain(f"each quantity at most once, got {keys}")
        return self


class CoexistenceIn(BaseModel):
    """Ask for the speed intervals where an admissible stable rattle orbit coexists with the
    silent state (the rattle side of the envelope)."""

    model_config = ConfigDict(**STRICT)

    m_max: JSONInt = _f("Largest period m [revolutions] of the P(m,1,0) orbits searched, 1 to 8.",
                        4, default=4, ge=1, le=8)
    p111: bool = _f("Also search P(1,1,1) (torque reversal; slower, within the request's 5 s "
                    "budget).", False, default=False)


class CoexistenceOut(BaseModel):
    """One speed interval where the pump is silent and a stable admissible rattle orbit coexists."""

    speed_rpm: list[float] = _f("The interval [lo, hi] [rpm]; interior ends are events located by "
                                "root finding on their defining conditions.", [1000.0, 13728.22])
    orbits: list[str] = _f("The stable admissible orbits there, e.g. 'P(1,1,0) in'.", ["P(1,1,0) in"])


EXAMPLE_ENVELOPE = {"design": EXAMPLE_DESIGN, "speed_rpm": [1000.0, 30000.0],
                    "drag_law": {"exponent": 1.0},
                    "eccentricity_distribution": {"kind": "rayleigh", "scale": 8e-7}, "points": 201}


class EnvelopeRequest(BaseModel):
    """The silent state of one design over a speed range with a drag law, and over production."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [EXAMPLE_ENVELOPE]})

    design: DesignIn = Field(description="The pump in SI units at its own speed `speed_rpm`, the "
                                         "reference speed N0 of the drag law.")
    speed_rpm: list[Speed] = _f("Speed range [lo, hi] [rpm], 1 <= lo < hi <= 1e6.",
                                [1000.0, 30000.0], min_length=2, max_length=2)
    drag_law: DragLaw = Field(default_factory=DragLaw, description="Drag law c_i(N) = c_i (N/N0)^p.")
    eccentricity_distribution: DistributionIn = Field(
        None, description="Eccentricity over production [m]: probability_silent in closed form.")
    production: ProductionSpread = Field(
        None, description="Several quantities over production: probability_silent by quasi-Monte "
                          "Carlo (replaces eccentricity_distribution; give one or the other).")
    coexistence: CoexistenceIn = Field(
        None, description="Also give the speed intervals where a stable admissible rattle orbit "
                          "coexists with the silent state.")
    points: JSONInt = _f(f"Equally spaced curve speeds [-], 0 to {MAX_POINTS} (0: no curve); the "
                         "worst point and the rattle ends are added.", 201, default=201, ge=0,
                         le=MAX_POINTS)

    # An increasing range and "eccentricity_distribution or production, not both" are rules the
    # schema cannot state: app.service_envelope.check_request makes them domain 422s (as every
    # valid-but-outside-the-domain request), so schema-valid bodies are never refused by the
    # schema layer (schemathesis' positive-data check).


class WorstPointOut(BaseModel):
    """The global minimum of the margin over the speed range (exact, not a grid point)."""

    speed_rpm: float = _f("Speed of the smallest margin [rpm].", 21793.19)
    eccentricity_crit: float = _f("Critical eccentricity there [m]: the exact epsilon_crit of the "
                                  "model at that speed times the pitch radius.", 2.86e-11)
    margin: float | None = _f("eccentricity_crit / eccentricity [-]; null when unbounded "
                              "(eccentricity 0).", 2.9e-5)
    epsilon_crit: float = _f("Critical eccentricity as an angle there [rad].", 5.7e-10)


class CurveOut(BaseModel):
    """The margin along speed (for plotting): equal-length arrays sorted by speed."""

    speed_rpm: list[float] = _f("Speeds [rpm].", [1000.0, 1145.0])
    eccentricity_crit: list[float] = _f("Critical eccentricity at each speed [m].", [4e-6, 3.9e-6])
    margin: list[float | None] = _f("eccentricity_crit / eccentricity [-] (null: unbounded).",
                                    [4.0, 3.9])
    silent: list[bool] = _f("A silent state exists at that speed (margin > 1).", [True, True])


class CertificateOut(BaseModel):
    """Size of the proof that `worst` is the global minimum (branch and bound on interval
    enclosures of the curve and its first two derivatives in log-speed)."""

    cells: int = _f("Speed cells examined [-].", 41)
    stationary_points: int = _f("Interior local minima located by Newton on d(ln margin)/d(ln N) [-].", 1)


class EnvelopeResponse(BaseModel):
    """The operating envelope of one design."""

    speed_rpm: list[float] = _f("The speed range [lo, hi] [rpm].", [1000.0, 30000.0])
    drag_law: DragLaw = Field(description="The drag law used.")
    worst: WorstPointOut = Field(description="The global minimum of the margin over the range.")
    silent_everywhere: bool = _f("margin > 1 at every speed of the range.", False)
    curve: CurveOut = Field(description="The margin along speed.")
    rattle_speeds: list[list[float]] = _f(
        "Every interval [lo, hi] [rpm] where margin < 1, sorted; interior ends located to full "
        "double precision (far inside 1e-10 relative), range ends where the margin is < 1 there.",
        [[13728.22, 27593.88]])
    probability_silent: float | None = _f(
        "Probability that a pump drawn from the distribution is silent at every speed of the "
        "range [-]; null without a distribution.", 0.0)
    probability_standard_error: float | None = _f(
        "Standard error of probability_silent [-]: 0 for the closed form; the spread of the "
        "scramblings for quasi-Monte Carlo.", 0.0)
    probability_method: Literal["closed_form", "qmc"] | None = _f(
        "closed_form (one distributed quantity, the eccentricity) or qmc.", "closed_form")
    probability_samples: int = _f("Pumps sampled by quasi-Monte Carlo [-] (0 for the closed form).", 0)
    certificate: CertificateOut = Field(description="Size of the global-minimum proof.")
    coexistence: list[CoexistenceOut] | None = _f(
        "With `coexistence` in the request: every speed interval where the silent state and an "
        "admissible stable rattle orbit both exist (which state the pump is in depends on its "
        "history), sorted; null when not asked.", None, default=None)
