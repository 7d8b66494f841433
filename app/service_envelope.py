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
from solver.envelope.core import (eccentricity_crit_at, level_crossings,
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


def check_request(req: EnvelopeRequest) -> None:
    """The request rules the schema cannot state, as 422s naming field, value and rule."""
    lo, hi = req.speed_rpm
    if not lo < hi:
        raise RequestDomainError(("speed_rpm",), [lo, hi],
                                 "must be increasing and non-empty: [lo, hi] with lo < hi")
    if req.production is not None and req.eccentricity_distribution is not None:
        raise RequestDomainError(("production",), "given with eccentricity_distribution",
                                 "give eccentricity_distribution or production, not both")


def envelope_result(req: EnvelopeRequest, production_sample: int = 0):
    """The solver's :class:`~solver.envelope.Envelope` of a request (``production_sample``: see
    :func:`solver.envelope.envelope`)."""
    check_request(req)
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


#: Wall-clock budget of the P(1,1,1) search of one request [s] (as POST /v1/simulate's).
COEXISTENCE_WALL_SECONDS = 5.0


def coexistence(req: EnvelopeRequest) -> list | None:
    """The coexistence intervals of a request, or None when not asked."""
    if req.coexistence is None:
        return None
    from solver.envelope.coexistence import coexistence as solve

    res = solve(_design(req), req.speed_rpm, req.drag_law.exponent, req.coexistence.m_max,
                req.coexistence.p111, wall_seconds=COEXISTENCE_WALL_SECONDS)
    return res.intervals


def envelope(req: EnvelopeRequest) -> dict:
    """POST /v1/envelope: the response dict of one request."""
    res = envelope_result(req)
    co = coexistence(req)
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
        "coexistence": co,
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
        try:
            check_request(req)
        except SolverError as exc:
            out[i] = _item_error([solver_detail(exc)])
            continue
        if req.production is not None or req.coexistence is not None:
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
        rows = columns_results(cols, lo, hi, p, [r.points for r in reqs],
                               [r.eccentricity_distribution for r in reqs])
    except DomainError:  # some item is outside the domain: each on its own, with its own error
        for r, i in zip(reqs, where):
            try:
                out[i] = envelope(r)
            except SolverError as exc:
                out[i] = _item_error([solver_detail(exc)])
        return
    for i, row in zip(where, rows):
        out[i] = row


def _rattle_lists(n, lo, hi, rattling_lo, ci, cs, cd) -> list[list]:
    """Per design the [lo, hi] rattle intervals from the sorted crossings (their directions
    alternate: the margin is continuous) and the state at the low end: per design the ends are
    lo (if rattling there), the crossings, hi (if rattling there), taken in pairs."""
    counts = np.bincount(ci, minlength=n)
    rattling_hi = rattling_lo ^ (counts % 2 == 1)
    jl, jh = np.flatnonzero(rattling_lo), np.flatnonzero(rattling_hi)
    owner = np.concatenate([jl, ci, jh])
    order_key = np.concatenate([np.full(jl.size, -1.0), np.arange(ci.size, dtype=float),
                                np.full(jh.size, np.inf)])
    values = np.concatenate([lo[jl], cs, hi[jh]])
    order = np.lexsort((order_key, owner))
    pairs = values[order].reshape(-1, 2).tolist()
    pair_owner = owner[order][::2]
    starts = np.searchsorted(pair_owner, np.arange(n + 1)).tolist()
    out: list[list] = [[] for _ in range(n)]
    for j in np.flatnonzero(np.diff(starts)).tolist():
        out[j] = pairs[starts[j]:starts[j + 1]]
    return out


def columns_results(cols: dict, lo, hi, p, points, distributions, outputs=None) -> list[dict]:
    """POST /v1/envelope's response for each of n designs given as columns (arrays of n per
    design key), with per-design speed ranges, drag exponents, curve points and eccentricity
    distributions (``DistributionIn`` or None, one per design, or one for all). One vectorised
    worst-point call, one crossings call (skipping the designs silent everywhere), the
    closed-form probabilities by distinct distribution; ``outputs`` limits the keys built.
    Raises DomainError when some design is outside the model's domain."""
    with np.errstate(all="ignore"):
        design = Design(**cols)
        design.to_model()
    n = cols["inertia_x"].size
    lo, hi, p = (np.broadcast_to(np.asarray(x, float), (n,)) for x in (lo, hi, p))
    w = worst_point(design, lo, hi, p)
    e = cols["eccentricity"]
    want = set(outputs) if outputs is not None else None
    need = (lambda k: want is None or k in want)  # noqa: E731
    if need("rattle_speeds"):
        ci, cs, cd = level_crossings(design, lo, hi, e, p, worst_eccentricity_crit=w.eccentricity_crit)
        rattling_lo = (eccentricity_crit_at(design, lo, p) < e) & (e > 0)
        rattle = _rattle_lists(n, lo, hi, rattling_lo, ci, cs, cd)
    r_ = cols["pitch_radius"]
    with np.errstate(divide="ignore", invalid="ignore"):
        wm = np.where(e > 0, w.eccentricity_crit / np.where(e > 0, e, 1.0), np.inf)
    prob = [None] * n
    if need("probability_silent") or need("probability_method") or need("probability_standard_error"):
        if isinstance(distributions, list):
            groups: dict = {}
            for j, d in enumerate(distributions):
                if d is not None:
                    groups.setdefault(tuple(d.model_dump().items()), (d, []))[1].append(j)
            for d, js in groups.values():
                js = np.array(js)
                vals = _dist(d).cdf(w.eccentricity_crit[js])
                for j, v in zip(js.tolist(), vals.tolist()):
                    prob[j] = v
        elif distributions is not None:
            prob = _dist(distributions).cdf(w.eccentricity_crit).tolist()
    pts = points if isinstance(points, list) else [points] * n
    ws, wec, wmargin = w.speed_rpm.tolist(), w.eccentricity_crit.tolist(), wm.tolist()
    cells, stat = w.cells.tolist(), w.stationary.tolist()
    lo_l, hi_l, p_l, r_l = lo.tolist(), hi.tolist(), p.tolist(), r_.tolist()
    keys = ("speed_rpm", "drag_law", "worst", "silent_everywhere", "curve", "rattle_speeds",
            "probability_silent", "probability_standard_error", "probability_method",
            "probability_samples", "certificate")
    k_speed, k_drag, k_worst, k_silent, k_curve, k_rattle, k_prob, k_se, k_method, k_samples, \
        k_cert = (need(k) for k in keys)
    rows = []
    for j in range(n):
        row: dict = {}
        if k_speed:
            row["speed_rpm"] = [lo_l[j], hi_l[j]]
        if k_drag:
            row["drag_law"] = {"exponent": p_l[j]}
        if k_worst:
            row["worst"] = {"speed_rpm": ws[j], "eccentricity_crit": wec[j],
                            "margin": finite_or_none(wmargin[j]), "epsilon_crit": wec[j] / r_l[j]}
        if k_silent:
            row["silent_everywhere"] = wmargin[j] > 1
        if k_curve:
            row["curve"] = _curve(design, j, lo_l[j], hi_l[j], p_l[j], pts[j], ws[j],
                                  rattle[j] if k_rattle else [])
        if k_rattle:
            row["rattle_speeds"] = rattle[j]
        if k_prob:
            row["probability_silent"] = prob[j]
        if k_se:
            row["probability_standard_error"] = None if prob[j] is None else 0.0
        if k_method:
            row["probability_method"] = None if prob[j] is None else "closed_form"
        if k_samples:
            row["probability_samples"] = 0
        if k_cert:
            row["certificate"] = {"cells": cells[j], "stationary_points": stat[j]}
        if need("coexistence"):
            row["coexistence"] = None
        rows.append(row)
    return rows


def _curve(design: Design, j: int, lo: float, hi: float, p: float, points: int, worst: float,
           rattle: list) -> dict:
    if not points:
        return {"speed_rpm": [], "eccentricity_crit": [], "margin": [], "silent": []}
    dj = Design(**{k: float(np.asarray(getattr(design, k)).ravel()[j] if np.ndim(getattr(design, k))
                            else getattr(design, k)) for k in DESIGN_FIELDS})
    grid = np.linspace(lo, hi, points) if points >= 2 else np.array([lo])
    ends = [x for iv in rattle for x in iv if x not in (lo, hi)]
    sp = np.unique(np.concatenate([grid, [worst], ends]))
    ec = eccentricity_crit_at(dj, sp, p)
    e = float(dj.eccentricity)
    with np.errstate(divide="ignore"):
        m = np.where(e > 0, ec / (e if e > 0 else 1.0), np.inf)
    return {"speed_rpm": _list(sp), "eccentricity_crit": _list(ec), "margin": _list(m),
            "silent": [bool(x) for x in ec > e]}


def sweep_rows(base: dict, options: dict, outputs, inputs: dict, start: int) -> list[dict] | None:
    """The rows of an envelope sweep chunk (``{"index", "inputs", "result"}``, as
    app/jobs/work.py's per-item path gives them) with no per-sample request validation: the
    options are validated once (with the first sample), the swept values were checked against
    the design ranges when the job was submitted and are checked again here, vectorised.
    None when the per-item path must run (a QMC spread, an invalid sample, a design outside the
    model's domain), which gives each sample its own error."""
    from .schemas import DESIGN_RANGE

    fields = list(inputs)
    n = len(inputs[fields[0]])
    arrays = {k: np.asarray(v, dtype=float) for k, v in inputs.items()}
    try:
        req = EnvelopeRequest.model_validate(
            {"design": {**base, **{k: float(arrays[k][0]) for k in fields}}, **options})
    except ValidationError:
        return None
    try:
        check_request(req)
    except DomainError:
        return None
    if req.production is not None or req.coexistence is not None:
        return None
    cols = {}
    for k in DESIGN_FIELDS:
        v = arrays[k] if k in arrays else np.full(n, float(getattr(req.design, k)))
        lo, hi = DESIGN_RANGE[k]
        if not np.all((v >= lo) & (v <= hi)):
            return None
        cols[k] = v
    try:
        results = columns_results(cols, req.speed_rpm[0], req.speed_rpm[1], req.drag_law.exponent,
                                  req.points, req.eccentricity_distribution, outputs)
    except DomainError:
        return None
    ins = [dict(zip(fields, vals)) for vals in zip(*(arrays[k].tolist() for k in fields))]
    return [{"index": start + j, "inputs": i, "result": r}
            for j, (i, r) in enumerate(zip(ins, results))]
