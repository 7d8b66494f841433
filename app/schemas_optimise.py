"""Request and response models of POST /v1/optimise/mass (and of the ``optimise`` job analysis).

Below the routes (architecture: routes, CLI and jobs -> service -> schemas): the route
(app/routes/optimise.py), the jobs (app/jobs/analyses.py) and the service
(app/service_optimise.py) all take them from here.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from .schemas import (EXAMPLE_DESIGN, RESPONSE, STRICT, DesignIn, JSONInt, ModelOut, Reduction)
from .schemas_envelope import DistributionIn, DragLaw

Objective = Literal["max_epsilon_crit", "min_modification", "max_worst_case_margin",
                    "max_probability_silent"]
Status = Literal["optimal", "infeasible", "unbounded", "not_converged", "failed"]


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
