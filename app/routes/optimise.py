"""POST /v1/optimise/mass: mass redistribution with CasADi (thin over solver.optimise).

Thread safety: FastAPI runs this sync route in its thread pool, so requests call the cached
IPOPT objects of ``solver.optimise`` concurrently. Each cached NLP carries its own lock
(``solver.optimise.mass._Built.lock``), taken around every IPOPT call; one IPOPT object called from
two threads at once crashes the process, and tests/test_app_optimise.py checks concurrent
requests against serial answers.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from fastapi import APIRouter
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field

from solver.errors import DomainError
from solver.model import Design
from solver.optimise import MassConstraints, MassOptimisation, optimise_mass

from ..errors import RequestDomainError
from ..jsonio import JSONRoute
from ..schemas_envelope import DistributionIn, DragLaw
from ..schemas import (ERROR_RESPONSES, EXAMPLE_DESIGN, RESPONSE, STRICT, DesignIn, ModelOut, Reduction,
                       finite_or_none, json_safe, model_out)

router = APIRouter(prefix="/v1", tags=["optimise"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)

Objective = Literal["max_epsilon_crit", "min_modification", "max_worst_case_margin",
                    "max_probability_silent"]
Status = Literal["optimal", "infeasible", "unbounded", "not_converged", "failed"]


# JSON Schema counts 3.0 as an integer; strict mode would not
JSONInt = Annotated[int, BeforeValidator(
    lambda v: int(v) if isinstance(v, float) and v.is_integer() else v)]


def _f(description: str, example: Any, **kw) -> Any:
    return Field(description=description, examples=[example], **kw)


class MassConstraintsIn(BaseModel):
    """Named, optional constraints; an absent key is no constraint, except for the domain
    guards: without a removal limit a shaft keeps at least 1e-3 of its inertia, without an
    addition limit at most 100 times it, and an optimum on a guard is reported `unbounded`
    (no optimum exists: the optimiser would strip the shaft or make it ever heavier), with the
    limit to give in `solver.missing_limits`."""

    model_config = STRICT

    max_removal_fraction_x: float = _f(
        "Largest inertia that may be removed from shaft X, as a fraction of its design inertia "
        "[-], in [0, 1) (structural integrity).", 0.2, default=None, ge=0, lt=1)
    max_removal_fraction_y: float = _f(
        "Largest inertia that may be removed from shaft Y, as a fraction of its design inertia "
        "[-], in [0, 1).", 0.2, default=None, ge=0, lt=1)
    max_addition_x: float = _f("Largest inertia that may be added to shaft X [kg m^2], >= 0.",
                               0.01, default=None, ge=0)
    max_addition_y: float = _f("Largest inertia that may be added to shaft Y [kg m^2], >= 0.",
                               0.01, default=None, ge=0)
    total_change_min: float = _f(
        "Lower bound on dI_X + dI_Y [kg m^2]; with total_change_max = 0 too, a pure "
        "redistribution.", 0.0, default=None)
    total_change_max: float = _f("Upper bound on dI_X + dI_Y [kg m^2].", 0.0, default=None)
    kappa_min_factor: float = _f(
        "Keep kappa >= kappa_min_factor * 2 pi^2 [-] (away from the mesh resonance "
        "kappa = 2 pi^2).", 10.0, default=None, gt=0)
    kappa_max_factor: float = _f("Keep kappa <= kappa_max_factor * 2 pi^2 [-].", 1e4,
                                 default=None, gt=0)
    kappa_avoid_band: list[float] = _f(
        "Keep kappa outside (lo * 2 pi^2, hi * 2 pi^2) [-]: [lo, hi] with 0 < lo < hi.",
        [0.5, 2.0], default=None, min_length=2, max_length=2)
    rattle_m_max: JSONInt = _f(
        "Every P(m,1,0) rattle orbit with m <= rattle_m_max stays one-sided (never reaches "
        "-beta: no torque reversal), to leading order in delta (see rattle_form) [-].", 3,
        default=None, ge=1, le=20)
    rattle_form: Literal["leading_order", "eq22_23"] = _f(
        "Bound used for rattle_m_max: leading_order (default) bounds the whole leading-order "
        "flight, which equals (22) for odd m and corrects (22)-(23) for even m where the flight "
        "is deepest away from mid-flight; eq22_23 uses the paper's (22)-(23) as printed. The "
        "optimum is checked with the exact orbit solver in `rattle_check`.", "leading_order",
        default="leading_order")


class OptimiseMassRequest(BaseModel):
    """Which inertia to take off or put on each shaft: design, objective and constraints."""

    model_config = ConfigDict(**STRICT, json_schema_extra={
        # the objective-specific inputs, stated where JSON Schema can say it
        "allOf": [
            {"if": {"properties": {"objective": {"const": "min_modification"}},
                    "required": ["objective"]},
             "then": {"required": ["target_margin"]}},
            {"if": {"properties": {"objective": {"const": "max_worst_case_margin"}},
                    "required": ["objective"], "not": {"required": ["speed_rpm_range"]}},
             "then": {"required": ["epsilon_range"]}},
            {"if": {"properties": {"objective": {"const": "max_probability_silent"}},
                    "required": ["objective"]},
             "then": {"required": ["eccentricity_distribution"]}},
        ],
        "examples": [{
        "design": EXAMPLE_DESIGN, "objective": "max_epsilon_crit",
        "constraints": {"max_removal_fraction_x": 0.2, "max_removal_fraction_y": 0.2,
                        "total_change_min": 0.0, "total_change_max": 0.0}}]})

    design: DesignIn = Field(description="The pump in SI units.")
    objective: Objective = _f(
        "max_epsilon_crit: maximise the exact critical eccentricity; min_modification: the "
        "least |dI_X| + |dI_Y| reaching epsilon_crit / epsilon >= target_margin; "
        "max_worst_case_margin: maximise min epsilon_crit / epsilon over epsilon_range.",
        "max_epsilon_crit", default="max_epsilon_crit")
    target_margin: float = _f("Required margin epsilon_crit / epsilon [-], > 0 "
                              "(min_modification).", 1.5, default=None, gt=0)
    epsilon_range: list[float] = _f(
        "Eccentricity tolerance band [epsilon_min, epsilon_max] as angles e / r [rad] "
        "(max_worst_case_margin).", [1e-5, 3e-5], default=None, min_length=2, max_length=2)
    constraints: MassConstraintsIn = Field(default_factory=MassConstraintsIn,
                                           description="Named constraints; absent ones are off.")
    scale_damping: bool = _f("Scale each shaft's drag with its inertia (c_i = c_i0 I_i / I_i0); "
                             "default: drag as designed.", False, default=False)
    speed_rpm_range: list[float] = _f(
        "Speed range [lo, hi] [rpm], 1 <= lo < hi <= 1e6: the margins become the worst over "
        "every speed of the range (a semi-infinite program, solved by the exchange method and "
        "verified by the exact envelope); max_epsilon_crit then maximises the worst "
        "epsilon_crit, min_modification reaches target_margin at every speed.", [1000.0, 6000.0],
        default=None, min_length=2, max_length=2)
    drag_law: DragLaw = Field(None, description="Drag law over the speed range "
                                      "(default exponent 0: viscous drag).")
    eccentricity_distribution: DistributionIn = Field(
        None, description="Production spread of the eccentricity, for max_probability_silent "
                          "and min_probability_silent.")
    min_probability_silent: float = _f(
        "Chance constraint: the probability that a pump drawn from eccentricity_distribution is "
        "silent at every speed of the range must be at least this [-], in (0, 1).", 0.9,
        default=None, gt=0, lt=1)


class DesignOut(BaseModel):
    """A pump design in SI units (the keys of `design`)."""

    inertia_x: float = _f("Inertia of shaft X [kg m^2].", 0.06)
    inertia_y: float = _f("Inertia of shaft Y [kg m^2].", 0.04)
    damping_x: float = _f("Viscous drag on shaft X [N m s/rad].", 2.5e-4)
    damping_y: float = _f("Viscous drag on shaft Y [N m s/rad].", 2.5e-4)
    mesh_stiffness: float = _f("Gear mesh stiffness at the pitch line [N/m].", 5.0e7)
    pitch_radius: float = _f("Pitch radius [m].", 0.05)
    backlash: float = _f("Full backlash width at the pitch line [m].", 2.0e-5)
    eccentricity: float = _f("Transmission-error amplitude [m].", 1.0e-6)
    speed_rpm: float = _f("Shaft speed [1/min].", 3000.0)


class ActiveConstraintOut(BaseModel):
    """A constraint active at the optimum, with its multiplier."""

    name: str = _f("The constraint's request key (rattle rows: rattle_m<M>, and with "
                   "eq22_23 also rattle_in_phase_m<M>).", "max_removal_fraction_y")
    side: Literal["lower", "upper"] = _f("Which bound of it the optimum sits on.", "lower")
    bound: float = _f("The bound's value [in `unit`].", 0.2)
    unit: str = _f("Unit of `bound`: -, kg m^2 or rad.", "-")
    multiplier: float | None = _f(
        "d(objective_value)/d(bound) at the optimum [objective unit per bound unit]: for "
        "max_epsilon_crit the gain in epsilon_crit [rad] per unit of the bound; for "
        "min_modification the change of the least modification [kg m^2]; for "
        "max_worst_case_margin the change of the worst-case margin [-]. Rattle rows: per rad of "
        "half backlash beta.", 1.3e-4)


class SolverInfoOut(BaseModel):
    """How the answer was found (IPOPT via CasADi)."""

    status: Status = _f("optimal only for a converged, feasible IPOPT solve; infeasible: no "
                        "point meets the constraints; unbounded: feasible points exist but no "
                        "optimum (a removal or addition limit is missing, see "
                        "missing_limits).", "optimal")
    iterations: int = _f("IPOPT iterations of the start that gave the answer [-].", 6)
    iterations_total: int = _f("IPOPT iterations over all starts [-].", 6)
    time: float = _f("Wall time of the optimisation [s].", 0.002)
    starts: int = _f("IPOPT starts (one per basin found on a grid; the problem is "
                     "non-convex) [-].", 1)
    return_status: str = _f("IPOPT's own status string.", "Solve_Succeeded")
    message: str = _f("Why, when not optimal.", "")
    missing_limits: list[str] = _f(
        "For status unbounded: the constraint keys of which at least one must be given for an "
        "optimum to exist (e.g. max_removal_fraction_x); empty otherwise.", [])


class SpeedRobustOut(BaseModel):
    """The speed-robust answer: worst speeds and exact worst values before and after."""

    speed_rpm_range: list[float] = _f("The speed range [rpm].", [1000.0, 6000.0])
    drag_law: dict[str, float] = _f("The drag law used: {exponent} [-].", {"exponent": 0.0})
    worst_speed_rpm_before: float = _f("Speed of the design's worst margin [rpm].", 6000.0)
    worst_eccentricity_crit_before: float = _f("The design's exact worst eccentricity_crit "
                                               "over the range [m].", 7.7e-7)
    worst_margin_before: float | None = _f("Its worst margin [-] (null: eccentricity 0).", 0.77)
    worst_speed_rpm_after: float | None = _f("Speed of the optimum's worst margin, from its "
                                             "exact envelope [rpm].", 6000.0)
    worst_eccentricity_crit_after: float | None = _f("The optimum's exact worst "
                                                     "eccentricity_crit [m].", 9.7e-7)
    worst_margin_after: float | None = _f("The optimum's exact worst margin [-].", 0.97)
    verified: bool = _f("The optimum was verified by the exact envelope [-].", True)
    speeds: list[float] = _f("The final speed set of the exchange method [rpm].", [1000.0, 6000.0])
    exchange_rounds: int = _f("Exchange rounds of the start that gave the answer [-].", 1)
    probability_silent_before: float | None = _f("P(silent at every speed) of the design, for "
                                                 "eccentricity_distribution [-].", None)
    probability_silent_after: float | None = _f("The same for the optimum [-].", None)
    min_probability_silent: float | None = _f("The chance constraint asked [-].", None)


class OptimiseMassResponse(BaseModel):
    """Optimal inertia changes, epsilon_crit and margins before and after, active constraints."""

    model_config = RESPONSE

    status: Status = _f("Same as solver.status.", "optimal")
    objective: Objective = _f("The objective solved.", "max_epsilon_crit")
    design_optimised: DesignOut | None = Field(
        description="The design with the optimal inertias (and drags, with scale_damping); "
                    "null unless optimal.")
    delta_inertia_x: float | None = _f("Inertia change on shaft X, dI_X [kg m^2].", -0.004)
    delta_inertia_y: float | None = _f("Inertia change on shaft Y, dI_Y [kg m^2].", 0.004)
    epsilon_crit_before: float | None = _f("Exact critical eccentricity of the design [rad].",
                                           3.3e-5)
    epsilon_crit_after: float | None = _f("Exact critical eccentricity after [rad].", 3.6e-5)
    eccentricity_crit_before: float | None = _f("epsilon_crit_before * pitch_radius [m].", 1.6e-6)
    eccentricity_crit_after: float | None = _f("epsilon_crit_after * pitch_radius [m].", 1.8e-6)
    margin_before: float | None = _f("epsilon_crit / epsilon of the design [-]; null when "
                                     "unbounded (eccentricity 0).", 1.6)
    margin_after: float | None = _f("epsilon_crit / epsilon after [-]; null when unbounded.", 1.8)
    margin_unbounded: bool = _f("True when the eccentricity is 0: the margins are infinite.",
                                False)
    worst_case_margin_before: float | None = _f(
        "min epsilon_crit / epsilon over epsilon_range, design [-] (max_worst_case_margin).", None)
    worst_case_margin_after: float | None = _f("The same after [-].", None)
    objective_value: float | None = _f(
        "At the optimum: epsilon_crit [rad], the modification |dI_X| + |dI_Y| [kg m^2], or the "
        "worst-case margin [-].", 3.6e-5)
    active_constraints: list[ActiveConstraintOut] = Field(
        description="Constraints active at the optimum, with multipliers.")
    rattle_check: dict[str, Any] | None = Field(
        None, description="Exact check of the optimum with the rattle-orbit solver when "
                          "rattle_m_max is given and that solver is available: one_sided (bool), "
                          "two_sided_orbits, min_clearance = min(min_phi) + beta [rad].")
    solver: SolverInfoOut = Field(description="Solver status, iterations and time.")
    speed_robust: SpeedRobustOut | None = Field(
        None, description="With speed_rpm_range, eccentricity_distribution or "
                          "min_probability_silent: worst speeds and exact worst values.")
    model: ModelOut = Field(description="The non-dimensional model of the design.")
    model_optimised: ModelOut | None = Field(description="The model of design_optimised.")
    reduction: Reduction = _f("Which reduction is exact for the design: 1-dof (4), 2-dof (6) "
                              "or general.", "2dof")


_TOP_LEVEL = {"objective", "target_margin", "epsilon_range", "speed_rpm_range",
              "min_probability_silent", "eccentricity_distribution"}


def _request_error(exc: DomainError) -> RequestDomainError:
    """Name the offending field where the request has it: constraints.<key> or a top-level key."""
    q = exc.quantity.removeprefix("constraints.")
    if q in MassConstraints.__dataclass_fields__:
        return RequestDomainError(("constraints", q), exc.value, exc.rule)
    if q in _TOP_LEVEL:
        return RequestDomainError((q,), exc.value, exc.rule)
    if q.split(".")[0] in ("drag_law", "eccentricity_distribution"):
        return RequestDomainError(tuple(q.split(".")), exc.value, exc.rule)
    return RequestDomainError(("design",), exc.value, f"{exc.quantity} {exc.rule}")


def response_of(res: MassOptimisation) -> dict:
    """The response body of one result (shared with batch/jobs callers)."""
    m0 = res.design.to_model()
    opt = res.design_optimised
    body = {
        "status": res.status, "objective": res.objective,
        "design_optimised": (None if opt is None
                             else {k: float(v) for k, v in opt.as_dict().items()}),
        "delta_inertia_x": res.delta_inertia_x, "delta_inertia_y": res.delta_inertia_y,
        "epsilon_crit_before": res.epsilon_crit_before,
        "epsilon_crit_after": res.epsilon_crit_after,
        "eccentricity_crit_before": res.eccentricity_crit_before,
        "eccentricity_crit_after": res.eccentricity_crit_after,
        "margin_before": finite_or_none(res.margin_before),
        "margin_after": None if res.margin_after is None else finite_or_none(res.margin_after),
        "margin_unbounded": float(m0.epsilon) == 0.0,
        "worst_case_margin_before": res.worst_case_margin_before,
        "worst_case_margin_after": res.worst_case_margin_after,
        "objective_value": res.objective_value,
        "active_constraints": [a.__dict__ for a in res.active_constraints],
        "rattle_check": res.rattle_check,
        "speed_robust": res.speed_robust,
        "solver": {k: getattr(res.solver, k) for k in SolverInfoOut.model_fields},
        # (missing_limits is a tuple in the solver: json_safe below makes it a list)
        "model": model_out(m0),
        "model_optimised": None if opt is None else model_out(opt.to_model()),
        "reduction": m0.reduction,
    }
    return json_safe(body)


def optimise(req: OptimiseMassRequest) -> dict:
    """Run the solver for one validated request (raises RequestDomainError -> 422)."""
    cons = req.constraints.model_dump(exclude_none=True)
    if "kappa_avoid_band" in cons:
        cons["kappa_avoid_band"] = tuple(cons["kappa_avoid_band"])
    try:
        design = Design(**req.design.model_dump())
        res = optimise_mass(design, MassConstraints(**cons), req.objective,
                            target_margin=req.target_margin, epsilon_range=req.epsilon_range,
                            scale_damping=req.scale_damping, speed_rpm_range=req.speed_rpm_range,
                            drag_law=None if req.drag_law is None else req.drag_law.exponent,
                            eccentricity_distribution=(
                                None if req.eccentricity_distribution is None
                                else req.eccentricity_distribution.model_dump(exclude_none=True)),
                            min_probability_silent=req.min_probability_silent)
    except DomainError as exc:
        raise _request_error(exc) from exc
    return response_of(res)


@router.post("/optimise/mass", response_model=OptimiseMassResponse, operation_id="optimiseMass",
             summary="Move inertia between the shafts to keep the pump silent")
def optimise_mass_route(req: OptimiseMassRequest) -> dict:
    """Inertia changes dI_X, dI_Y [kg m^2] that maximise the exact epsilon_crit, reach a target
    margin with the least modification, or maximise the worst-case margin over an eccentricity
    band, under named constraints (removal and addition limits, total change, a kappa band away
    from the mesh resonance, one-sided rattle orbits). A problem without a feasible point
    answers 200 with `status` `infeasible`; one with feasible points but no optimum (a shaft
    would be stripped or made ever heavier) with `unbounded` and, in `solver.missing_limits`,
    the limit to give; an unconverged solve is never reported as optimal."""
    return optimise(req)
