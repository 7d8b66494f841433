"""Service functions of POST /v1/continuation and POST /v1/boundaries/curves (shared by routes
and jobs): request -> solver call -> response dict."""

from __future__ import annotations

import numpy as np

from solver.boundaries.continuation import Branch, continue_orbit
from solver.boundaries.curves import boundary_curves
from solver.boundaries.params import UNITS
from solver.model import Design, Model

from .schemas import complex_out, finite_or_none, model_out, to_solver_model
from .schemas_continuation import REQUEST_WALL_SECONDS, ContinuationRequest, CurvesRequest


def _pump(req):
    """The request's pump as the solver's Design (design requests) or Model."""
    model = to_solver_model(req)   # validates the design's derived model (422 on overflow)
    if req.design is not None:
        return Design(**req.design.model_dump()), model
    return model, model


def branch_out(br: Branch) -> dict:
    """A solver Branch as the JSON shape of schemas_continuation.Branch."""
    spec, d = br.spec, br.diagnostics
    pts = []
    for i, v in enumerate(br.values):
        x = br.states[i]
        sig = np.mod(x[:, 0], 1.0)
        speeds = np.abs(d["approach"][i])
        # approach[j] is the speed at impact j (impact 0 ends the period's last flight)
        single = spec.n == 1
        pts.append({
            "value": float(v),
            "sigma": float(sig[0]) if single else None,
            "sigma_a": None if single else float(sig[0]),
            "sigma_b": None if single else float(sig[1]),
            "phase": ("in" if np.cos(2 * np.pi * sig[0]) > 0 else "out")
            if spec.name == "P(m,1,0)" else None,
            "impact_velocity": float(speeds[0]),
            "impact_velocity_b": None if single else float(speeds[1]),
            "min_phi": float(d["min_phi"][i]),
            "max_phi": float(d["max_phi"][i]),
            "admissible": bool(d["admissible"][i]),
            "stable": bool(d["admissible"][i] and np.all(np.abs(d["multipliers"][i]) < 1)),
            "multipliers": [complex_out(z) for z in d["multipliers"][i]],
        })
    events = [{k: ev.get(k) for k in ("orbit", "m", "phase", "index", "kind", "value", "becomes",
                                      "face", "position", "located")} for ev in br.events]
    for ev in events:
        ev["value"] = finite_or_none(ev["value"])
    return {"orbit": spec.name, "m": spec.m, "points": pts, "events": events,
            "reason": br.reason, "start_reason": br.start_reason}


def continuation(req: ContinuationRequest, wall_seconds: float = REQUEST_WALL_SECONDS) -> dict:
    pump, model = _pump(req)
    br = continue_orbit(pump, req.parameter, tuple(req.range), req.orbit.model_dump(),
                        points=req.points, wall_seconds=wall_seconds, switch=req.switch)
    out = branch_out(br)
    out.update({"parameter": req.parameter, "unit": UNITS[req.parameter],
                "range": [float(r) for r in req.range],
                "branches": [branch_out(c) for c in br.children],
                "model": model_out(model), "reduction": model.reduction})
    return out


def curves(req: CurvesRequest, wall_seconds: float = REQUEST_WALL_SECONDS) -> dict:
    pump, _ = _pump(req)
    (p1, p2), (r1, r2) = req.parameters, req.ranges
    from .errors import RequestDomainError
    for k, r in enumerate(req.ranges):
        if len(r) != 2:
            raise RequestDomainError(("ranges", k), r, "must be [lo, hi]")
    for m in req.periods:
        if not 1 <= m <= 8:
            raise RequestDomainError(("periods",), m, "every period must be in 1..8")
    res = boundary_curves(pump, p1, tuple(r1), p2, tuple(r2), ms=tuple(sorted(set(req.periods))),
                          seed=req.seed, wall_seconds=wall_seconds)
    res["curves"] = [{k: (np.asarray(c[k]).tolist() if k == "values" else c[k])
                      for k in ("name", "kind", "orbit", "m", "phase", "face", "values", "closed",
                                "ends", "max_residual")} for c in res["curves"]]
    res.pop("evaluations", None)
    return res
