"""Service function of POST /v1/optimise/mass and of the ``optimise`` job analysis: a validated
:class:`~app.schemas_optimise.OptimiseMassRequest` in, the response dict out (thin over
solver.optimise).

Thread safety: FastAPI runs the sync route in its thread pool, so requests call the cached
IPOPT objects of ``solver.optimise`` concurrently. Each cached NLP carries its own lock
(``solver.optimise.mass._Built.lock``), taken around every IPOPT call; one IPOPT object called from
two threads at once crashes the process, and tests/test_app_optimise.py checks concurrent
requests against serial answers.
"""

from __future__ import annotations

from solver.errors import DomainError
from solver.model import Design
from solver.optimise import MassConstraints, MassOptimisation, optimise_mass

from .errors import RequestDomainError
from .schemas import finite_or_none, json_safe, model_out
from .schemas_optimise import OptimiseMassRequest, SolverInfoOut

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
