"""Service functions of POST /v1/simulate, of the simulating plots and of the ``simulate`` and
``simulate_ramp`` job analyses: a validated :class:`~app.schemas_simulate.SimulateRequest` in,
the response dict out (thin over solver.simulate).

Every path is bounded in time: the schema caps the sizes (revolutions, samples), the solver
refuses more than its mesh-cycle cap, and its wall-clock guard stops a run past the budget
(``wall_seconds``: :data:`~app.schemas_simulate.REQUEST_WALL_SECONDS` for one HTTP request,
:data:`~app.schemas_simulate.JOB_WALL_SECONDS` for one item of a job). A run past its budget is
a 422 naming ``periods`` (a ramp: ``ramp.duration_s``), the value and the budget, never a hang.
"""

from __future__ import annotations

import numpy as np

from solver.simulate import WallClockExceeded, simulate as simulate_run

from .errors import RequestDomainError
from .schemas import finite_or_none, model_out, to_solver_model
from .schemas_simulate import (JOB_WALL_SECONDS, MAX_LISTED_IMPACTS, AttractorOut, InitialState,
                               OrbitStart, SimulateRequest)

def _floats(a) -> list:
    return [finite_or_none(x) for x in a]


def budget_error(exc: WallClockExceeded, loc: tuple, value, work: str, smaller: str,
                 job: str) -> RequestDomainError:
    """A run stopped by its wall-clock guard, as a 422 naming the field that sizes the work."""
    return RequestDomainError(
        loc, value, f"{work} needs more than the {exc.seconds:g} s compute budget of one request "
                    f"(stopped at tau = {exc.reached:.6g} rev); ask for {smaller}, or submit it "
                    f"as {job} (POST /v1/jobs)")


def ramp(req: SimulateRequest, wall_seconds: float) -> dict:
    """A run-up / run-down (solver.simulate.ramp) shaped as :class:`RampSimulateResponse`."""
    from solver.errors import DomainError, SolverError
    from solver.model import Design
    from solver.simulate.ramp import Ramp, simulate_ramp

    if req.design is None:
        raise RequestDomainError(("ramp",), req.ramp.model_dump(),
                                 "a ramp runs in dimensional time: give a design, not a model")
    if not (isinstance(req.initial, str) or isinstance(req.initial, InitialState)):
        raise RequestDomainError(("initial",), req.initial.model_dump(),
                                 "a ramp starts from plc or {phi, psi}")
    initial = req.initial if isinstance(req.initial, str) else {
        "phi": req.initial.phi, "psi": req.initial.psi}
    try:
        design = Design(**req.design.model_dump())
        ramp = Ramp(**req.ramp.model_dump())
        res = simulate_ramp(design, ramp, 0.0 if req.drag_law is None else req.drag_law.exponent,
                            initial, wall_seconds=wall_seconds)
    except WallClockExceeded as exc:
        raise RequestDomainError(("ramp", "duration_s"), req.ramp.duration_s,
                                 f"this ramp needs more than the {exc.seconds:g} s compute budget "
                                 "(stopped early); ask for a shorter ramp, or submit it as a "
                                 "simulate job (POST /v1/jobs)") from exc
    except DomainError as exc:
        loc = tuple(exc.quantity.split(".")) if exc.quantity.startswith(("ramp", "drag_law")) \
            else ("design",)
        raise RequestDomainError(loc, exc.value, exc.rule) from exc
    except SolverError as exc:
        # e.g. duration_s = 5e-324: an acceleration no double can carry (found by schemathesis);
        # the ramp asked for is outside what the model can integrate, so it is named
        raise RequestDomainError(("ramp",), req.ramp.model_dump(),
                                 f"this ramp cannot be integrated: {exc}") from exc
    m = design.to_model()
    n = res.revolution_time_s.size
    take = np.unique(np.linspace(0, n - 1, min(n, req.points)).astype(int)) if n else []
    out = {
        "model": model_out(m), "reduction": m.reduction,
        "jumps": [{"time_s": j.time_s, "speed_rpm": j.speed_rpm, "direction": j.direction,
                   "from_state": j.from_state, "to_state": j.to_state,
                   "becomes": "rattle" if j.to_state == "rattling" else "silent"}
                  for j in res.jumps],
        "quasi_static": res.quasi_static, "initial_state": res.initial_state,
        "final_state": res.final_state, "revolutions": int(n),
        "contact_changes": int(res.change_time_s.size),
        "time_s": _floats(res.revolution_time_s[take]),
        "speed_rpm": _floats(res.revolution_speed_rpm[take]),
        "silent": [bool(x) for x in res.revolution_silent[take]],
        "contact_changes_per_revolution": [int(x) for x in res.revolution_contact_changes[take]],
        "free_fraction": _floats(res.revolution_free_fraction[take]),
    }
    return out


def simulate(req: SimulateRequest, wall_seconds: float = JOB_WALL_SECONDS) -> dict:
    """Run one simulation and shape the response; the jobs' simulate analysis calls this with
    the job budget, POST /v1/simulate with :data:`REQUEST_WALL_SECONDS`."""
    if req.ramp is not None:
        return ramp(req, wall_seconds)
    m = to_solver_model(req)
    if isinstance(req.initial, str):
        initial = req.initial
    elif isinstance(req.initial, OrbitStart):
        o = req.initial
        initial = ({"orbit": o.orbit, "m": o.m, "phase": o.phase} if o.orbit == "P(m,1,0)"
                   else {"orbit": o.orbit, "index": o.index})
    else:
        initial = req.initial.model_dump()
    try:
        res = simulate_run(m, req.stiffness, initial, periods=req.periods,
                       transient_periods=req.transient_periods, points=req.points,
                       restitution=req.restitution, wall_seconds=wall_seconds)
    except WallClockExceeded as exc:
        raise budget_error(exc, ("periods",), req.periods,
                           f"this run of {req.periods + req.transient_periods} revolutions",
                           "fewer periods + transient_periods",
                           "a simulate job") from exc
    a = res.attractor
    att = {k: getattr(a, k) for k in AttractorOut.model_fields}
    for k in ("impacts_per_revolution", "max_impact_velocity", "rms_impact_velocity",
              "fraction_out_of_contact", "energy_dissipated_per_revolution"):
        att[k] = None if att[k] is None else finite_or_none(att[k])
    s = res.series
    last = slice(-MAX_LISTED_IMPACTS, None)
    out = {
        "model": model_out(m), "reduction": m.reduction, "stiffness": res.stiffness,
        "window": [float(x) for x in res.window], "attractor": att,
        "impact_times": _floats(res.impact_times[last]),
        "impact_velocities": _floats(res.impact_velocities[last]),
        "impact_faces": [int(x) for x in res.impact_faces[last]], "truncated": bool(res.truncated),
        "series": {"tau": _floats(s.tau), "phi": _floats(s.phi), "psi": _floats(s.psi),
                   "z": _floats(s.z), "regime": [int(x) for x in s.regime]},
    }
    _require_finite(out, req)
    return out


def _require_finite(out: dict, req: SimulateRequest) -> None:
    """The response has no null where the schema promises a number: a motion that left double
    precision is a 422 naming the start, not a response that breaks its own schema (a 500)."""
    att = out["attractor"]
    numbers = [att[k] for k in ("impacts_per_revolution", "max_impact_velocity",
                                "rms_impact_velocity", "fraction_out_of_contact")]
    lists = [out["impact_times"], out["impact_velocities"], *(out["series"][k] for k in
                                                              ("tau", "phi", "psi", "z"))]
    if any(x is None for x in numbers) or any(None in xs for xs in lists):
        value = req.initial if isinstance(req.initial, str) else req.initial.model_dump()
        raise RequestDomainError(("initial",), value,
                                 "the motion from this start leaves double precision "
                                 "(non-finite values); start closer to the silent state")
