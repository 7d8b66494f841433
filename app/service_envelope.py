"""POST /v1/envelope and the `envelope` job analysis: validated request in, response dict out.

One design per request through :func:`envelope`; many designs (a job chunk) through
:func:`envelope_items`, whose worst points, rattle crossings and closed-form probabilities are
each one vectorised solver call over every valid item.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import TypeAdapter, ValidationError

from solver.envelope import Distribution, envelope as solver_envelope
from solver.envelope.core import (eccentricity_crit_at, intervals_from_crossings, level_crossings,
                                  worst_point)
from solver.errors import DomainError, SolverError
from solver.model import DESIGN_FIELDS, Design

from .errors import RequestDomainError, pydantic_details, solver_detail
from .schemas import finite_or_none
from .schemas_envelope import DistributionIn, EnvelopeRequest


def _dist(d: DistributionIn | None) -> Distribution | None:
    if d is None:
        return None
    return Distribution(d.kind, scale=d.scale, mean=d.mean, sd=d.sd, lo=d.lo, hi=d.hi)


def _design(req: EnvelopeRequest) -> Design:
    try:
        with np.errstate(all="ignore"):
            d = Design(**req.design.model_dump())
            d.to_model()
        return d
    except DomainError as exc:
        raise RequestDomainError(("design",), exc.value, f"derived {exc.quantity} {exc.rule}") from exc


def _list(x) -> list:
    return [finite_or_none(v) for v in np.asarray(x, float).tolist()]


def envelope_result(req: EnvelopeRequest, production_sample: int = 0):
    """The solver's :class:`~solver.envelope.Envelope` of a request (``production_sample``: see
    :func:`solver.envelope.envelope`)."""
    design = _design(req)
    spread = req.production
    distributions = None
    if spread is not None:
        distributions = {q.quantity: _dist(q) for q in spread.distributions}
    try:
        return solver_envelope(
            design, req.speed_rpm, req.drag_law.exponent, req.points,
            eccentricity_distribution=_dist(req.eccentricity_distribution),
            distributions=distributions,
            samples=spread.samples if spread else 1024,
            scramblings=spread.scramblings if spread else 8,
            seed=spread.seed if spread else 0, production_sample=production_sample)
    except DomainError as exc:
        if exc.quantity in DESIGN_FIELDS:  # a sampled pump outside the design's domain
            raise RequestDomainError(("production", "distributions", exc.quantity), exc.value,
                                     exc.rule) from exc
        raise


def production_envelope(req: EnvelopeRequest, sample: int):
    """The envelope with the worst-case margins of production (for the production plot)."""
    return envelope_result(req, production_sample=sample)


def envelope(req: EnvelopeRequest) -> dict:
    """POST /v1/envelope: the response dict of one request."""
    res = envelope_result(req)
    r = req.design.pitch_radius
    return {
        "speed_rpm": [float(x) for x in req.speed_rpm],
        "drag_law": {"exponent": float(req.drag_law.exponent)},
        "worst": {"speed_rpm": res.worst_speed_rpm, "eccentricity_crit": res.worst_eccentricity_crit,
                  "margin": finite_or_none(res.worst_margin),
                  "epsilon_crit": res.worst_eccentricity_crit / r},
        "silent_everywhere": bool(res.worst_margin > 1),
        "curve": {"speed_rpm": _list(res.curve_speed_rpm),
                  "eccentricity_crit": _list(res.curve_eccentricity_crit),
                  "margin": _list(res.curve_margin), "silent": [bool(x) for x in res.curve_silent]},
        "rattle_speeds": res.rattle_speeds,
        "probability_silent": res.probability_silent,
        "probability_standard_error": res.probability_standard_error,
        "probability_method": res.probability_method,
        "probability_samples": res.probability_samples,
        "certificate": {"cells": res.cells, "stationary_points": res.stationary},
    }


# --------------------------------------------------------------------------------------------
# Many designs (job chunks): one vectorised solver call per stage

_ITEMS = TypeAdapter(list[EnvelopeRequest])


def _item_error(details: list[dict]) -> dict:
    return {"error": {k: details[0][k] for k in ("field", "value", "rule")}, "errors": details}


def envelope_items(items: list) -> list[dict]:
    """The response of POST /v1/envelope for each item (or its error), in order.

    Items with a QMC production spread go one by one (each is itself a vectorised call over its
    samples); all others share one vectorised worst-point call, one crossings call, one
    closed-form probability call and one curve call.
    """
    out: list[Any] = [None] * len(items)
    try:
        reqs = _ITEMS.validate_python(items)
    except ValidationError:
        reqs = []
        for i, it in enumerate(items):
            try:
                reqs.append(EnvelopeRequest.model_validate(it))
            except ValidationError as exc:
                out[i] = _item_error(pydantic_details(exc.errors(include_url=False)))
                reqs.append(None)
    vec = []
    for i, req in enumerate(reqs):
        if req is None:
            continue
        if req.production is not None:
            try:
                out[i] = envelope(req)
            except SolverError as exc:
                out[i] = _item_error([solver_detail(exc)])
        else:
            vec.append(i)
    if vec:
        _envelope_vectorised([reqs[i] for i in vec], vec, out)
    return out


def _envelope_vectorised(reqs: list[EnvelopeRequest], where: list[int], out: list) -> None:
    cols = {k: np.array([getattr(r.design, k) for r in reqs], float) for k in DESIGN_FIELDS}
    lo = np.array([r.speed_rpm[0] for r in reqs])
    hi = np.array([r.speed_rpm[1] for r in reqs])
    p = np.array([r.drag_law.exponent for r in reqs])
    try:
        with np.errstate(all="ignore"):
            design = Design(**cols)
            design.to_model()
        w = worst_point(design, lo, hi, p)
    except DomainError:  # some item is outside the domain: each on its own, with its own error
        for r, i in zip(reqs, where):
            try:
                out[i] = envelope(r)
            except SolverError as exc:
                out[i] = _item_error([solver_detail(exc)])
        return
    e = cols["eccentricity"]
    ci, cs, cd = level_crossings(design, lo, hi, e, p, worst_eccentricity_crit=w.eccentricity_crit)
    starts = np.searchsorted(ci, np.arange(len(reqs) + 1))
    rattling_lo = eccentricity_crit_at(design, lo, p) < e
    r_ = cols["pitch_radius"]
    with np.errstate(divide="ignore", invalid="ignore"):
        wm = np.where(e > 0, w.eccentricity_crit / e, np.inf)
    for j, (req, i) in enumerate(zip(reqs, where)):
        s = slice(starts[j], starts[j + 1])
        rattle = intervals_from_crossings(float(lo[j]), float(hi[j]), bool(rattling_lo[j]) and e[j] > 0,
                                          cs[s], cd[s]) if e[j] > 0 else []
        prob = se = method = None
        if req.eccentricity_distribution is not None:
            prob = float(_dist(req.eccentricity_distribution).cdf(w.eccentricity_crit[j]))
            se, method = 0.0, "closed_form"
        curve = {"speed_rpm": [], "eccentricity_crit": [], "margin": [], "silent": []}
        if req.points:
            grid = np.linspace(lo[j], hi[j], req.points) if req.points >= 2 else np.array([lo[j]])
            sp = np.unique(np.concatenate([grid, [w.speed_rpm[j]], cs[s]]))
            dj = Design(**{k: cols[k][j] for k in DESIGN_FIELDS})
            ec = eccentricity_crit_at(dj, sp, p[j])
            with np.errstate(divide="ignore"):
                m = np.where(e[j] > 0, ec / (e[j] if e[j] > 0 else 1.0), np.inf)
            curve = {"speed_rpm": _list(sp), "eccentricity_crit": _list(ec), "margin": _list(m),
                     "silent": [bool(x) for x in ec > e[j]]}
        out[i] = {
            "speed_rpm": [float(lo[j]), float(hi[j])],
            "drag_law": {"exponent": float(p[j])},
            "worst": {"speed_rpm": float(w.speed_rpm[j]), "eccentricity_crit": float(w.eccentricity_crit[j]),
                      "margin": finite_or_none(wm[j]), "epsilon_crit": float(w.eccentricity_crit[j] / r_[j])},
            "silent_everywhere": bool(wm[j] > 1),
            "curve": curve,
            "rattle_speeds": rattle,
            "probability_silent": prob,
            "probability_standard_error": se,
            "probability_method": method,
            "probability_samples": 0,
            "certificate": {"cells": int(w.cells[j]), "stationary_points": int(w.stationary[j])},
        }
