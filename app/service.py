"""The code path shared by the routes and the CLI: validated request in, response dict out.

Every function here calls the solver once and shapes its answer; non-finite numbers become
``None`` (JSON null) so that no response carries NaN or Infinity. Solver errors propagate
(``DomainError`` -> 422 in app/errors.py).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import fields as dc_fields
from typing import TYPE_CHECKING, Any

import numpy as np
from pydantic import TypeAdapter, ValidationError

from solver.errors import DomainError, SolverError
from solver.model import DESIGN_FIELDS, MODEL_FIELDS, Design, Model
from solver.plc import PLCResult, analyse_plc

from .errors import RequestDomainError, domain_detail, pydantic_details, solver_detail
from .schemas import (
    BatchRequest,
    PlcRequest,
    PumpRequest,
    RattleRequest,
    ReportRequest,
    complex_out,
    finite_or_none,
    json_safe,
    model_out,
    to_solver_model,
)

if TYPE_CHECKING:  # Settings (pydantic_settings) only in annotations: the CLI's plc path needs
    # none (tests/test_cli_imports.py)
    from .settings import Settings
if TYPE_CHECKING:  # the orbit solver (numba, scipy) is imported where it is used, so that
    from solver.orbits import Orbit  # the CLI's plc path starts without compiling anything

log = logging.getLogger("gear_rattle.service")

PLC_SCALARS = (
    "epsilon_crit",
    "eccentricity_crit",
    "margin",
    "margin_unbounded",
    "silent",
    "mean_gap",
    "amplitude",
    "min_gap",
)


# --------------------------------------------------------------------------------------------
# Silent operation, vectorised


def _safe_list(arr: np.ndarray) -> list:
    """``arr.tolist()`` with non-finite floats as None."""
    arr = np.asarray(arr)
    out = arr.tolist()
    if arr.dtype.kind == "f" and not np.all(np.isfinite(arr)):
        out = [x if math.isfinite(x) else None for x in out]
    return out


def plc_columns(res: PLCResult, model: Model, pitch_radius=None) -> dict[str, Any]:
    """PLC output as one 1-d array per response field (nested dicts for closed_forms, model).

    ``pitch_radius`` [m] (array, NaN for rows that came from a model) gives eccentricity_crit.
    Non-finite values stay NaN here; :func:`plc_rows` and the JSON encoder turn them to null.
    """
    n = np.size(res.epsilon_crit)
    col = lambda x: np.broadcast_to(np.asarray(x), (n,)) if np.ndim(x) == 0 else np.ravel(x)  # noqa: E731
    # float arrays as they are when already contiguous doubles (no copy: 10^6-row batches)
    f64 = lambda x: np.ascontiguousarray(x, dtype=float)
    ec = f64(col(res.epsilon_crit))
    margin = f64(col(res.margin))
    unbounded = np.isposinf(margin)
    r = np.full(n, np.nan) if pitch_radius is None else f64(col(pitch_radius))
    return {
        "epsilon_crit": ec,
        "eccentricity_crit": ec * r,
        "margin": np.where(unbounded, np.nan, margin),
        "margin_unbounded": unbounded,
        "silent": col(res.silent).astype(bool),
        "mean_gap": f64(col(res.mean_gap)),
        "amplitude": f64(col(res.amplitude)),
        "min_gap": f64(col(res.min_gap)),
        "closed_forms": {k: f64(col(v)) for k, v in res.closed_forms.items()},
        "reduction": col(res.reduction).astype(str),
        "model": {k: f64(col(getattr(model, k))) for k in MODEL_FIELDS},
    }


def plc_rows(cols: dict[str, Any]) -> list[dict]:
    """Per-row response dicts (PlcResponse shape) from :func:`plc_columns`."""
    # zip/dict in C: 10^4 rows in a few ms
    flat = zip(*(_safe_list(cols[k]) for k in PLC_SCALARS))
    cf_keys, mo_keys = list(cols["closed_forms"]), list(cols["model"])
    cf = zip(*(_safe_list(cols["closed_forms"][k]) for k in cf_keys))
    mo = zip(*(_safe_list(cols["model"][k]) for k in mo_keys))
    rows = [dict(zip(PLC_SCALARS, v)) for v in flat]
    for row, c, m_, red in zip(rows, cf, mo, cols["reduction"].tolist()):
        row["closed_forms"] = dict(zip(cf_keys, c))
        row["model"] = dict(zip(mo_keys, m_))
        row["reduction"] = red
    return rows


OVERFLOW_RULE = (
    "epsilon_crit is not finite in double precision for this pump (overflow): "
    "values this extreme are outside the model's domain"
)


def _group(req: PumpRequest) -> str:
    return "design" if req.design is not None else "model"


def _analyse_plc(m: Model) -> PLCResult:
    # Overflow in extreme (but valid) inputs is detected on the result, so numpy stays quiet.
    with np.errstate(all="ignore"):
        return analyse_plc(m)


def plc_row(res: PLCResult, model: Model, pitch_radius: float | None = None) -> dict:
    """One response dict (PlcResponse shape) for a scalar result: the per-request fast path of
    :func:`plc_rows` (same keys and values, no array round trip)."""
    f = finite_or_none
    ec, margin = float(res.epsilon_crit), float(res.margin)
    unbounded = margin == math.inf
    return {
        "epsilon_crit": f(ec),
        "eccentricity_crit": None if pitch_radius is None else f(ec * pitch_radius),
        "margin": None if unbounded else f(margin),
        "margin_unbounded": unbounded,
        "silent": bool(res.silent),
        "mean_gap": f(res.mean_gap),
        "amplitude": f(res.amplitude),
        "min_gap": f(res.min_gap),
        "closed_forms": {k: f(v) for k, v in res.closed_forms.items()},
        "reduction": str(res.reduction),
        "model": model_out(model),
    }


def plc(req: PumpRequest) -> dict:
    """POST /v1/plc: silent-operation analysis of one pump."""
    m = to_solver_model(req)
    r = req.design.pitch_radius if req.design is not None else None
    row = plc_row(_analyse_plc(m), m, r)
    if row["epsilon_crit"] is None:
        raise RequestDomainError((_group(req),), None, OVERFLOW_RULE)
    return row


# --------------------------------------------------------------------------------------------
# Rattle orbits and report


def _rattle_orbits(m: Model, m_max: int) -> list[Orbit]:
    from solver.orbits import rattle_orbits

    # flights of extreme (valid) models overflow harmlessly in exp(); the output is sanitised
    with np.errstate(all="ignore"):
        return rattle_orbits(m, m_max=m_max)


def check_m_max(m_max: int, settings: Settings) -> None:
    if m_max > settings.max_m_max:
        raise RequestDomainError(
            ("m_max",), m_max, f"must be <= {settings.max_m_max} (GEAR_RATTLE_MAX_M_MAX)"
        )


def _fnone(x) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


_ORBIT_FLOATS = ("sigma", "sigma_a", "sigma_b", "impact_velocity", "impact_velocity_b",
                 "min_phi", "max_phi")


def orbit_out(o: Orbit) -> dict:
    """One orbit as JSON-safe dict (OrbitOut shape); complex multipliers as {real, imag, abs}.
    Written field by field (the generic json_safe walk cost ~0.2 ms per orbit in 10^4-item
    batches); the keys and values are those of the dataclass, in its order."""
    d = {"type": o.type, "m": int(o.m), "phase": o.phase, "exists": bool(o.exists),
         "admissible": bool(o.admissible)}
    for k in _ORBIT_FLOATS:
        d[k] = _fnone(getattr(o, k))
    d["stable"] = None if o.stable is None else bool(o.stable)
    d["asymptotic"] = json_safe(o.asymptotic)
    d["near_boundary"] = bool(o.near_boundary)
    d["multipliers"] = [
        complex_out(z) for z in np.ravel(o.multipliers if o.multipliers is not None else ())
    ]
    return d


def _rattle_part(orbits: list[Orbit], m_max: int) -> dict:
    return {"m_max": m_max, "orbits": [orbit_out(o) for o in orbits]}


def rattle(req: RattleRequest, settings: Settings) -> dict:
    """POST /v1/rattle: rattle orbits of one pump."""
    check_m_max(req.m_max, settings)
    m = to_solver_model(req)
    out = _rattle_part(_rattle_orbits(m, req.m_max), req.m_max)
    return {"model": model_out(m), "reduction": m.reduction, **out}


def report(req: ReportRequest, settings: Settings) -> dict:
    """POST /v1/report: silent-operation analysis, rattle orbits and the verdict."""
    check_m_max(req.m_max, settings)
    m = to_solver_model(req)
    r = req.design.pitch_radius if req.design is not None else None
    res = _analyse_plc(m)
    row = plc_row(res, m, r)
    if row["epsilon_crit"] is None:
        raise RequestDomainError((_group(req),), None, OVERFLOW_RULE)
    from solver.report import has_stable_rattle, verdict, verdict_reason

    orbits = _rattle_orbits(m, req.m_max)
    v = verdict(res.silent, has_stable_rattle(orbits))
    margins = None
    if getattr(req, "margins", False):
        from .service_boundaries import report_margins

        margins = report_margins(req, req.m_max)
    return {
        **row,
        **_rattle_part(orbits, req.m_max),
        "verdict": v,
        "verdict_reason": verdict_reason(v),
        "margins": margins,
    }


# --------------------------------------------------------------------------------------------
# Batch


def _item_error(details: list[dict]) -> dict:
    infos = [{"field": d["field"], "value": d["value"], "rule": d["rule"]} for d in details]
    return {"error": infos[0], "errors": infos}


def _validate_item(cls, item: Any):
    try:
        return cls.model_validate(item), None
    except ValidationError as exc:
        return None, _item_error(pydantic_details(exc.errors(include_url=False)))


_PLC_ITEMS = TypeAdapter(list[PlcRequest])


def _validate_plc_items(items: list) -> tuple[list[int], dict[int, dict]]:
    """Indices of the valid items and the errors of the others, validating the whole list in one
    pydantic call (10^4 separate calls cost several times more); errors are located by index."""
    bad: dict[int, list[dict]] = {}
    try:
        _PLC_ITEMS.validate_python(items)
    except ValidationError as exc:
        for e in exc.errors(include_url=False):
            bad.setdefault(e["loc"][0], []).append({**e, "loc": e["loc"][1:]})
    good = [i for i in range(len(items)) if i not in bad]
    return good, {i: _item_error(pydantic_details(errs)) for i, errs in bad.items()}


def _stack(items: list, group: str, names: tuple, defaults: dict) -> np.ndarray:
    """(len(items), len(names)) float array from already validated raw item dicts."""
    return np.array([[it[group].get(k, defaults.get(k)) for k in names] for it in items], float)


def _models_of(items: list, group: str) -> tuple[list[Model], dict[int, dict]]:
    """Per-group vectorised design->model; on a DomainError, find the offending items one by one."""
    if not items:
        return [], {}
    if group == "model":
        arr = _stack(items, "model", MODEL_FIELDS, {"eta": 0.0, "zeta": 0.0})
        return [Model(*arr.T)], {}
    try:
        with np.errstate(all="ignore"):
            return [Design(*_stack(items, "design", DESIGN_FIELDS, {}).T).to_model()], {}
    except DomainError:
        pass
    models, bad = [], {}
    for j, it in enumerate(items):
        try:
            models.append(to_solver_model(PlcRequest.model_validate(it)))
        except DomainError as exc:
            bad[j] = _item_error([domain_detail(exc, prefix=())])
    return models, bad


def _batch_plc_items(items: list) -> list[dict]:
    results: list[dict | None] = [None] * len(items)
    good, errors = _validate_plc_items(items)
    for i, err in errors.items():
        results[i] = err
    groups: dict[str, list[int]] = {"design": [], "model": []}
    for i in good:
        groups["design" if "design" in items[i] else "model"].append(i)

    idx, parts, radii = [], [], []
    for group, entries in groups.items():
        raw = [items[i] for i in entries]
        models, bad = _models_of(raw, group)
        for j, err in bad.items():
            results[entries[j]] = err
        kept = [j for j in range(len(entries)) if j not in bad]
        if not kept:
            continue
        idx += [entries[j] for j in kept]
        parts += models
        radii.append(
            np.array([raw[j]["design"]["pitch_radius"] for j in kept], float)
            if group == "design"
            else np.full(len(kept), np.nan)
        )
    if idx:
        # one vectorised solver call for every valid item (both groups)
        m = Model(
            *(
                np.concatenate(
                    [
                        np.atleast_1d(np.broadcast_to(getattr(p, k), np.shape(p.delta)))
                        for p in parts
                    ]
                )
                for k in MODEL_FIELDS
            )
        )
        rows = plc_rows(plc_columns(_analyse_plc(m), m, np.concatenate(radii)))
        for i, row in zip(idx, rows):
            results[i] = (
                row
                if row["epsilon_crit"] is not None
                else _item_error([{"field": "body", "value": None, "rule": OVERFLOW_RULE}])
            )
    return results


def internal_detail(exc: BaseException) -> dict:
    """The error of an item whose computation raised something other than a SolverError (a
    defect, logged): that item carries it, the others of its batch or job are computed."""
    log.exception("batch item failed", exc_info=exc)
    return {"type": "internal_error", "loc": ["body"], "field": "body", "value": None,
            "rule": f"this item could not be computed ({type(exc).__name__}: "
                    f"{str(exc)[:200]}); the other items are unaffected"}


def _budget_error(budget: float) -> dict:
    return _item_error([{"field": "body", "value": None,
                         "rule": f"budget_exceeded: not started within the {budget:g} s "
                                 "wall-clock budget of one batch (GEAR_RATTLE_BATCH_BUDGET_SECONDS)"
                                 "; send it again, or submit long batches as a job "
                                 "(POST /v1/jobs)"}])


_RATTLE_ITEMS = {"rattle": TypeAdapter(list[RattleRequest]), "report": TypeAdapter(list[ReportRequest])}


#: Items computed per vectorised solver call in a rattle/report batch: the budget is checked
#: between chunks, and a chunk costs about 0.1-0.3 s on one core.
RATTLE_CHUNK = 128


def _rattle_orbits_many(models: list[Model], m_max: int):
    """rattle_orbits of many models in one vectorised solver call (None if that call raises:
    the caller then computes each item on its own, isolating the failing one)."""
    import solver.orbits

    arr = Model(*(np.array([float(getattr(m, k)) for m in models]) for k in MODEL_FIELDS))
    try:
        with np.errstate(all="ignore"):
            return solver.orbits.rattle_orbits_batch(arr, m_max=m_max)
    except Exception:  # noqa: BLE001 - retried item by item (isolation)
        return None


def _one_item(req, analysis: str, settings: Settings) -> dict:
    fn = rattle if analysis == "rattle" else report
    try:
        return fn(req, settings)
    except SolverError as exc:
        return _item_error([solver_detail(exc)])
    except Exception as exc:  # noqa: BLE001 - isolate the item (issue 15, item 4)
        return _item_error([internal_detail(exc)])


def rattle_items(items: list, analysis: str, settings: Settings,
                 budget: float | None = None) -> list[dict]:
    """Rattle or report analyses of many items, results in item order (the /v1/batch rattle and
    report path): every item validated in one pydantic call, then per chunk of RATTLE_CHUNK
    items one vectorised solver call per distinct m_max (P(m,1,0) and the certified P(1,1,1)
    search compiled over all of them; for reports one vectorised PLC call). Each result equals
    the single-item response (:func:`rattle`, :func:`report`). An invalid item, or one the solver
    refuses, carries its own ``error``; if a vectorised call raises, its items are computed one by
    one so that only the failing one does; with a ``budget`` [s], the items of chunks not
    started within it carry a budget_exceeded error."""
    from solver.report import has_stable_rattle, verdict, verdict_reason

    deadline = None if budget is None else time.monotonic() + budget
    results: list[dict | None] = [None] * len(items)
    bad: dict[int, list[dict]] = {}
    try:
        _RATTLE_ITEMS[analysis].validate_python(items)
    except ValidationError as exc:
        for e in exc.errors(include_url=False):
            bad.setdefault(e["loc"][0], []).append({**e, "loc": e["loc"][1:]})
    for i, errs in bad.items():
        results[i] = _item_error(pydantic_details(errs))
    cls = RattleRequest if analysis == "rattle" else ReportRequest
    good = [i for i in range(len(items)) if i not in bad]
    for start in range(0, len(good), RATTLE_CHUNK):
        chunk = good[start:start + RATTLE_CHUNK]
        if deadline is not None and time.monotonic() > deadline:
            for i in chunk:
                results[i] = _budget_error(budget)
            continue
        groups: dict[int, list[tuple[int, Model, Any]]] = {}
        for i in chunk:
            try:
                req = cls.model_validate(items[i])
                check_m_max(req.m_max, settings)
                m = to_solver_model(req)
            except SolverError as exc:
                results[i] = _item_error([solver_detail(exc)])
                continue
            groups.setdefault(req.m_max, []).append((i, m, req))
        for m_max, entries in groups.items():
            models = [m for _, m, _ in entries]
            many = _rattle_orbits_many(models, m_max)
            if many is None:
                for i, _, req in entries:
                    results[i] = _one_item(req, analysis, settings)
                continue
            if analysis == "report":
                arr = Model(*(np.array([float(getattr(m, k)) for m in models]) for k in MODEL_FIELDS))
                try:
                    radii = np.array([r.design.pitch_radius if r.design is not None else np.nan
                                      for _, _, r in entries], float)
                    rows = plc_rows(plc_columns(_analyse_plc(arr), arr, radii))
                except Exception:  # noqa: BLE001 - item by item (isolation)
                    for i, _, req in entries:
                        results[i] = _one_item(req, analysis, settings)
                    continue
            for j, ((i, m, req), orbs) in enumerate(zip(entries, many)):
                part = _rattle_part(orbs, m_max)
                if analysis == "rattle":
                    results[i] = {"model": model_out(m), "reduction": m.reduction, **part}
                    continue
                row = rows[j]
                if row["epsilon_crit"] is None:
                    exc = RequestDomainError((_group(req),), None, OVERFLOW_RULE)
                    results[i] = _item_error([solver_detail(exc)])
                    continue
                margins = None
                if getattr(req, "margins", False):
                    # the margins search runs per pump (app.service_boundaries), as in report()
                    from .service_boundaries import report_margins

                    try:
                        margins = report_margins(req, req.m_max)
                    except SolverError as exc:
                        results[i] = _item_error([solver_detail(exc)])
                        continue
                    except Exception as exc:  # noqa: BLE001 - isolate the item
                        results[i] = _item_error([internal_detail(exc)])
                        continue
                v = verdict(bool(row["silent"]), has_stable_rattle(orbs))
                results[i] = {**row, **part, "verdict": v, "verdict_reason": verdict_reason(v),
                              "margins": margins}
    return results


def _batch_each(items: list, cls, fn, settings: Settings, budget: float | None = None
                ) -> list[dict]:
    """Each item validated and computed on its own (a failing one carries its `error`); with a
    ``budget`` [s], items not started within it carry a budget_exceeded error."""
    out = []
    deadline = None if budget is None else time.monotonic() + budget
    for item in items:
        if deadline is not None and time.monotonic() > deadline:
            out.append(_budget_error(budget))
            continue
        req, err = _validate_item(cls, item)
        if err is None:
            try:
                err = fn(req, settings)
            except SolverError as exc:
                err = _item_error([solver_detail(exc)])
            except Exception as exc:  # noqa: BLE001 - isolate the item (issue 15, item 4)
                err = _item_error([internal_detail(exc)])
        out.append(err)
    return out


def batch_plc_isolated(items: list) -> list[dict]:
    """:func:`_batch_plc_items`, and when the vectorised call raises, every item on its own so
    that only the failing ones carry an error."""
    try:
        return _batch_plc_items(items)
    except Exception as exc:  # noqa: BLE001 - retried item by item below
        if len(items) == 1:
            return [_item_error([internal_detail(exc)])]
        out = []
        for item in items:
            try:
                out += _batch_plc_items([item])
            except Exception as exc:  # noqa: BLE001
                out.append(_item_error([internal_detail(exc)]))
        return out


def _columns_model(req: BatchRequest, settings: Settings) -> tuple[Model, np.ndarray | None]:
    name = "columns" if req.columns is not None else "design_columns"
    data = getattr(req, name).model_dump()
    return columns_model(name, {k: v for k, v in data.items() if v is not None}, settings)


def columns_model(name: str, data: dict, settings: Settings) -> tuple[Model, np.ndarray | None]:
    """The solver model of a validated columnar request (``name`` columns or design_columns;
    ``data``: column -> list or float array); equal lengths and the row cap checked here."""
    lengths = {k: len(v) for k, v in data.items()}
    if len(set(lengths.values())) > 1:
        raise RequestDomainError((name,), lengths, "every column must have the same length")
    n = next(iter(lengths.values()))
    if n > settings.max_columnar_rows:
        raise RequestDomainError(
            (name,), n, f"at most {settings.max_columnar_rows} rows (GEAR_RATTLE_MAX_COLUMNAR_ROWS)"
        )
    arrays = {k: np.asarray(v, dtype=float) for k, v in data.items()}
    try:
        if name == "columns":
            return Model(**arrays), None
        with np.errstate(all="ignore"):
            return Design(**arrays).to_model(), arrays["pitch_radius"]
    except DomainError as exc:
        raise RequestDomainError((name, exc.quantity), exc.value, exc.rule) from exc


#: A columnar batch is computed in slices of this many rows, on the cores at once: numpy's
#: loops release the GIL, and 1 MB temporaries stay in cache instead of faulting in fresh
#: pages (10^6 rows: 0.15-0.2 s instead of 0.3-0.45 s, benchmarks/bench_http.py). Every row's
#: arithmetic is elementwise, so its bits do not depend on the slicing (tests/test_arrow_batch.py).
SLICE_ROWS = 1 << 17
_pool: dict = {}  # process id -> its pool (a forked child's copy has no threads: a new one)


def _threads():
    """The process's shared pool of one thread per core (created on first use)."""
    import os

    pid = os.getpid()
    if pid not in _pool:
        from concurrent.futures import ThreadPoolExecutor

        cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
        _pool.clear()
        _pool[pid] = ThreadPoolExecutor(max(1, cores or 1), "gear-rattle-batch")
    return _pool[pid]


def _slice_columns(m: Model, r: np.ndarray | None, s: slice) -> dict:
    sub = m if s == slice(None) else Model(**{f: getattr(m, f)[s] for f in MODEL_FIELDS})
    cols = plc_columns(_analyse_plc(sub), sub, None if r is None else r[s])
    if r is None:
        del cols["eccentricity_crit"]
    return cols


def _join(parts: list[dict]) -> dict:
    """Column dicts of consecutive row slices as one (nested dicts kept)."""
    return {k: _join([p[k] for p in parts]) if isinstance(v, dict)
            else np.concatenate([p[k] for p in parts]) for k, v in parts[0].items()}


def column_slices(m: Model, r: np.ndarray | None) -> tuple[int, list]:
    """The rows of :func:`columns_model`'s result and futures of the output column dicts
    (``plc_columns`` shape; ``reduction`` a numpy str array) of its consecutive slices of
    SLICE_ROWS rows, all submitted to the shared thread pool at once (the Arrow answer
    streams each slice as it is done: app/routes/batch.py). Columns are 1-d (columns_model)."""
    m = m.broadcast()
    n = int(np.size(m.delta))
    pool = _threads()
    return n, [pool.submit(_slice_columns, m, r, slice(a, min(a + SLICE_ROWS, n)))
               for a in range(0, n, SLICE_ROWS)]


def batch_columns(m: Model, r: np.ndarray | None) -> dict:
    """The columnar batch response (numpy arrays; ``reduction`` a numpy str array) of
    :func:`columns_model`'s result: shared by the JSON and the Arrow paths (app/bulk.py).
    More than SLICE_ROWS rows are computed in slices of SLICE_ROWS rows on a thread pool;
    fewer in this thread, in one piece."""
    m = m.broadcast()
    n = int(np.size(m.delta))
    if n <= SLICE_ROWS:
        cols = _slice_columns(m, r, slice(None))
    else:
        cols = _join([f.result() for f in column_slices(m, r)[1]])
    return {"analysis": "plc", "count": n, "failed": 0, "results": None, "columns": cols}


def batch(req: BatchRequest, settings: Settings) -> dict:
    """POST /v1/batch. Returns a dict with numpy arrays in the columnar form (encode with
    :func:`app.jsonio.dumps`)."""
    if req.items is None:
        out = batch_columns(*_columns_model(req, settings))
        out["columns"]["reduction"] = out["columns"]["reduction"].tolist()  # orjson: no numpy str
        return out

    n = len(req.items)
    limit = settings.max_batch_items if req.analysis == "plc" else settings.max_batch_orbit_items
    if n > limit:
        raise RequestDomainError(
            ("items",), n, f"at most {limit} items for analysis '{req.analysis}'"
        )
    budget = settings.batch_budget_seconds
    if req.analysis == "plc":
        results = batch_plc_isolated(req.items)
    else:
        results = rattle_items(req.items, req.analysis, settings, budget)
    failed = sum(1 for r in results if "error" in r)
    return {
        "analysis": req.analysis,
        "count": n,
        "failed": failed,
        "results": results,
        "columns": None,
    }
