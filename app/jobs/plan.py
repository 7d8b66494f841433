"""From a validated job spec to chunks of work: limits, sweep sampling, chunk boundaries.

A job is split into chunks of consecutive items; a chunk is the unit that runs on an executor,
is stored (results and progress in one transaction) and is skipped on resume. Everything a
chunk needs is derived deterministically from the stored spec (the seed of a random sweep is
fixed at submission), so a resumed job recomputes exactly the chunks that were missing.
"""

from __future__ import annotations

import math
import secrets
import warnings
from typing import Any

import numpy as np
from pydantic import ValidationError

from solver.model import DESIGN_FIELDS, MODEL_FIELDS

from ..errors import detail, pydantic_details
from ..schemas import DESIGN_RANGE, MODEL_RANGE
from ..settings import Settings
from . import analyses
from .specs import BasinsJobSpec, BatchJobSpec, SweepJobSpec

#: Default items per chunk: each analysis' own (app/jobs/analyses.py), else a few items of a
#: slow analysis. A PLC sweep's 250000 samples a chunk are stored as binary columns (17 bytes a
#: design for epsilon_crit, margin, silent) and solved in blocks of
#: :data:`app.jobs.work.PLC_BLOCK`, so a larger chunk costs no memory or speed and halves the
#: per-chunk bookkeeping; 10^6 designs are 4 chunks, evenly shared by 2 or 4 workers.
CHUNK_ORBIT = analyses.CHUNK_ORBIT
CHUNK_PLC = analyses.REGISTRY["plc"].chunk
CHUNK_PLC_SWEEP = analyses.REGISTRY["plc"].sweep_chunk
#: Sobol points are balanced in powers of two; other sizes are fine for a sweep.
_SOBOL_WARNING = "The balance properties of Sobol' points require n to be a power of 2"


class SpecError(Exception):
    """A job spec that cannot run: ``status`` 422 (bad spec) or 413 (beyond a limit)."""

    def __init__(self, status: int, details: list[dict]):
        super().__init__(details[0]["msg"] if details else "invalid job spec")
        self.status = status
        self.details = details


def _bad(loc: tuple, value: Any, rule: str, status: int = 422) -> SpecError:
    return SpecError(status, [detail("job_spec", ("body", *loc), value, rule)])


def _limit(a: analyses.Analysis, settings: Settings) -> tuple[int, str]:
    if not a.orbit:  # fast items, vectorised over a chunk's items
        return settings.jobs_max_items, "GEAR_RATTLE_JOBS_MAX_ITEMS"
    return settings.jobs_max_orbit_items, "GEAR_RATTLE_JOBS_MAX_ORBIT_ITEMS"


def _chunk(a: analyses.Analysis, sweep: bool) -> int:
    """Default items per chunk of analysis ``a`` in a batch or a sweep."""
    return (sweep and a.sweep_chunk) or a.chunk or (CHUNK_ORBIT if a.orbit else CHUNK_PLC)


def _analysis(name: str) -> analyses.Analysis:
    a = analyses.get(name)
    if a is None:
        raise _bad(("analysis",), name, f"no analysis '{name}'; one of "
                                        f"{', '.join(analyses.NAMES)}")
    return a


def chunk_bounds(total: int, chunk_size: int) -> list[tuple[int, int]]:
    """(start, count) of every chunk."""
    return [(s, min(chunk_size, total - s)) for s in range(0, total, chunk_size)]


# --------------------------------------------------------------------------------------------
# Resolving a spec: the stored form, with seed, chunk size and total fixed


def resolve(spec, settings: Settings) -> dict:
    """Check a parsed spec against the analyses and the limits; return the dict to store.

    Raises :class:`SpecError` (422 naming field, value and rule, or 413 beyond a limit).
    """
    if isinstance(spec, BatchJobSpec):
        return _resolve_batch(spec, settings)
    if isinstance(spec, SweepJobSpec):
        return _resolve_sweep(spec, settings)
    if isinstance(spec, BasinsJobSpec):
        return _resolve_basins(spec, settings)
    raise TypeError(type(spec).__name__)


def _resolve_batch(spec: BatchJobSpec, settings: Settings) -> dict:
    a = _analysis(spec.analysis)
    limit, name = _limit(a, settings)
    if len(spec.items) > limit:
        raise _bad(("items",), len(spec.items), f"at most {limit} items for analysis "
                                                f"'{a.name}' ({name})", 413)
    out = spec.model_dump()
    # validated exactly as POST /v1/batch validates its items, before anything is stored
    out["items"], _ = checked_items(a, out["items"])
    out["chunk_size"] = spec.chunk_size or _chunk(a, sweep=False)
    out["total"] = len(spec.items)
    return out


def _field_range(group: str, field: str) -> tuple[float, float, bool]:
    """(lo, hi, open interval) accepted for a swept field."""
    if field in ("eta", "zeta"):
        return -1.0, 1.0, True
    lo, hi = (DESIGN_RANGE if group == "design" else MODEL_RANGE)[field]
    return lo, hi, False


def _resolve_sweep(spec: SweepJobSpec, settings: Settings) -> dict:
    a = _analysis(spec.analysis)
    group = "design" if spec.base.design is not None else "model"
    if group not in a.groups:
        raise _bad(("base", group), {"keys": [group]},
                   f"analysis '{a.name}' needs a base {' or '.join(a.groups)}")
    names = DESIGN_FIELDS if group == "design" else MODEL_FIELDS
    axes = {}
    for key, axis in spec.axes.items():
        field, loc = key, ("axes", key)
        if field not in names:
            raise _bad(loc, key, f"not a field of the base {group}; one of {', '.join(names)}")
        lo, hi, open_ = _field_range(group, field)
        if axis.values is not None:
            checks = [(("values", i), v) for i, v in enumerate(axis.values)]
        else:
            checks = [(("start",), axis.start), (("stop",), axis.stop)]
        for sub, v in checks:
            if (open_ and not lo < v < hi) or (not open_ and not lo <= v <= hi):
                interval = f"({lo:g}, {hi:g})" if open_ else f"[{lo:g}, {hi:g}]"
                raise _bad((*loc, *sub), v, f"{field} must lie in {interval}")
            if axis.scale == "log" and not v > 0:
                raise _bad((*loc, *sub), v, "a log-scaled axis needs values > 0")
        if spec.sampling == "grid" and axis.values is None and axis.num is None:
            raise _bad((*loc, "num"), None, "a range axis needs 'num' for grid sampling")
        axes[field] = axis.model_dump(exclude_none=True)

    if spec.sampling == "grid":
        if spec.samples is not None:
            raise _bad(("samples",), spec.samples, "applies to random, lhs and sobol sampling only")
        total = math.prod(len(ax["values"]) if "values" in ax else ax["num"] for ax in axes.values())
        seed = None
    else:
        if spec.samples is None:
            raise _bad(("samples",), None, f"required for '{spec.sampling}' sampling")
        total, seed = spec.samples, spec.seed if spec.seed is not None else secrets.randbelow(2**31)
    fields = set(a.response.model_fields)
    for i, o in enumerate(spec.outputs or ()):
        if o not in fields:
            raise _bad(("outputs", i), o, f"not a response field of '{a.name}'; one of "
                                          f"{', '.join(a.response.model_fields)}")
    for k in spec.options:
        if k in ("design", "model"):
            raise _bad(("options", k), {"keys": [k]}, "the pump comes from 'base' and 'axes'")
    base = getattr(spec.base, group).model_dump()
    # the first sample's request, validated like a single request: names bad options early
    try:
        a.request.model_validate({group: base, **spec.options})
    except ValidationError as exc:
        details = pydantic_details(exc.errors(include_url=False))
        for d in details:
            loc = d["loc"]
            d.update(detail(d["type"], ("body", "base", *loc) if loc and loc[0] == group
                            else ("body", "options", *loc), d["value"], d["rule"]))
        raise SpecError(422, details) from None
    # the size limit last: a spec that is invalid anyway gets its 422, not a 413
    limit, name = _limit(a, settings)
    if total > limit:
        raise _bad(("axes",) if spec.sampling == "grid" else ("samples",), total,
                   f"at most {limit} samples for analysis '{a.name}' ({name})", 413)
    return {"kind": "sweep", "analysis": a.name, "group": group, "base": base, "axes": axes,
            "sampling": spec.sampling, "samples": spec.samples, "seed": seed,
            "options": spec.options, "outputs": spec.outputs,
            "chunk_size": spec.chunk_size or _chunk(a, sweep=True),
            "total": total}


def _resolve_basins(spec: BasinsJobSpec, settings: Settings) -> dict:
    from solver.errors import DomainError
    from solver.simulate import CAPS, basins, check_basin_size
    from solver.simulate.system import ShaftSystem

    from ..errors import RequestDomainError, domain_detail
    from ..schemas import to_solver_model

    revs = spec.periods + spec.transient_periods
    if revs > CAPS["basin_revolutions"]:
        raise _bad(("periods",), revs, "periods + transient_periods must be <= "
                                       f"{CAPS['basin_revolutions']}")
    out = spec.model_dump()
    try:
        m = to_solver_model(spec)
        frac = sorted(spec.phi_range or (-1.0, 1.0))
        out["phi_range"] = [frac[0] * float(m.beta), frac[1] * float(m.beta)]
        out["psi_range"] = None if spec.psi_range is None else sorted(spec.psi_range)
        # one start over one revolution checks the ranges and the model with the solver's rules
        basins(m, out["phi_range"], out["psi_range"], n_phi=1, n_psi=1, periods=1,
               transient_periods=0, z=spec.z, restitution=spec.restitution,
               stiffness=spec.stiffness)
    except RequestDomainError as exc:
        raise SpecError(422, [domain_detail(exc)]) from None
    except DomainError as exc:
        loc = (exc.quantity,) if exc.quantity in out else ("model" if spec.model else "design",)
        raise _bad(loc, exc.value, f"{exc.quantity} {exc.rule}") from None
    # the size limits last (the solver's own caps): a spec that is invalid anyway gets its 422
    try:
        check_basin_size(ShaftSystem.from_model(m), spec.n_phi, spec.n_psi, revs, spec.stiffness)
    except DomainError as exc:
        raise _bad(("n_phi",), exc.value, f"{exc.quantity} {exc.rule}", 413) from None
    out["model_used"] = m.as_dict()
    out["analysis"] = "basins"
    out["chunk_size"] = spec.chunk_size or 1
    out["total"] = spec.n_psi
    return out


# --------------------------------------------------------------------------------------------
# Sweep samples


def _axis_grid(ax: dict) -> np.ndarray:
    if "values" in ax:
        return np.asarray(ax["values"], dtype=float)
    if ax.get("scale") == "log":
        return np.geomspace(ax["start"], ax["stop"], ax["num"])
    return np.linspace(ax["start"], ax["stop"], ax["num"])


def grid_values(spec: dict) -> dict[str, np.ndarray]:
    """The values of every grid axis, in axis order."""
    return {f: _axis_grid(ax) for f, ax in spec["axes"].items()}


def unit_samples(sampling: str, n: int, d: int, seed: int) -> np.ndarray:
    """n points in [0, 1)^d: plain random, Latin hypercube or scrambled Sobol."""
    from scipy.stats import qmc  # ~1 s to import: only when a sweep samples randomly

    if sampling == "random":
        return np.random.default_rng(seed).random((n, d))
    if sampling == "lhs":
        return qmc.LatinHypercube(d, rng=seed).random(n)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=_SOBOL_WARNING)
        return qmc.Sobol(d, scramble=True, rng=seed).random(n)


def _map_unit(ax: dict, u: np.ndarray) -> np.ndarray:
    if "values" in ax:
        vals = np.asarray(ax["values"], dtype=float)
        return vals[np.minimum((u * vals.size).astype(np.int64), vals.size - 1)]
    lo, hi = ax["start"], ax["stop"]
    if ax.get("scale") == "log":
        return 10.0 ** (np.log10(lo) + u * (np.log10(hi) - np.log10(lo)))
    return lo + u * (hi - lo)


def sweep_points(spec: dict, start: int = 0, count: int | None = None) -> dict[str, np.ndarray]:
    """Swept values of samples ``start .. start + count`` (all by default), one array per axis.

    Grid order: axis order as given, the last axis fastest (numpy C order).
    """
    total = spec["total"]
    count = total - start if count is None else count
    axes = spec["axes"]
    if spec["sampling"] == "grid":
        vals = grid_values(spec)
        idx = np.unravel_index(np.arange(start, start + count), [v.size for v in vals.values()])
        return {f: v[i] for (f, v), i in zip(vals.items(), idx)}
    u = unit_samples(spec["sampling"], total, len(axes), spec["seed"])[start:start + count]
    return {f: _map_unit(ax, u[:, k]) for k, (f, ax) in enumerate(axes.items())}


def inputs_reader(spec: dict):
    """``(start, count) -> swept values`` of a sweep, for reading its stored chunks (the random
    sample set is generated once per reader)."""
    if spec["sampling"] == "grid":
        return lambda start, count: sweep_points(spec, start, count)
    points: dict[str, np.ndarray] = {}

    def read(start: int, count: int) -> dict[str, np.ndarray]:
        if not points:
            points.update(sweep_points(spec))
        return {f: v[start:start + count] for f, v in points.items()}

    return read


# --------------------------------------------------------------------------------------------
# Items validated before storing (issue 15, items 6 and 11)

#: Key of a stored batch item that failed validation at submission: its value is the item's
#: `error` result (so that no invalid input, such as an integer beyond 64 bits, NaN or deep
#: nesting, is ever stored; the chunk answers it without computing).
ITEM_ERROR_KEY = "__item_error__"
#: Items validated per pydantic call (one call holds the GIL; 10^4 PLC items take ~10 ms).
_VALIDATE_SLICE = 10_000


def checked_items(analysis: analyses.Analysis, items: list) -> tuple[list, int]:
    """The items to store: each valid item as given, each invalid one replaced by
    ``{ITEM_ERROR_KEY: error}`` (the error exactly as POST /v1/batch gives it); and how many
    were invalid. An item that is valid but cannot be stored as JSON (orjson: integers beyond
    64 bits) is invalid too."""
    import orjson

    from .. import service

    out = list(items)
    bad: dict[int, dict] = {}
    if analysis.name == "plc":
        for a in range(0, len(items), _VALIDATE_SLICE):
            _, errors = service._validate_plc_items(items[a:a + _VALIDATE_SLICE])
            bad.update({a + i: e for i, e in errors.items()})
    else:
        for i, item in enumerate(items):
            _, err = service._validate_item(analysis.request, item)
            if err is not None:
                bad[i] = err
    for i, err in bad.items():
        out[i] = {ITEM_ERROR_KEY: err}
    try:
        orjson.dumps(out)
    except (TypeError, orjson.JSONEncodeError):
        for i, item in enumerate(out):
            try:
                orjson.dumps(item)
            except (TypeError, orjson.JSONEncodeError) as exc:
                out[i] = {ITEM_ERROR_KEY: service._item_error([detail(
                    "not_representable", (), None,
                    f"this item cannot be stored as JSON ({exc}); numbers must fit in 64 bits")])}
                bad[i] = out[i]
    return out, len(bad)


# --------------------------------------------------------------------------------------------
# Result sizes and chunk budgets (issue 15, items 2 and 3)

#: Wall-clock allowance of one basin row of a chunk [s] (at the solver's work cap); that of an
#: analysis' item is its registry entry's ``item_seconds`` (app/jobs/analyses.py).
BASIN_ROW_SECONDS = 300.0


def _row_bytes(analysis: str, options: dict) -> int:
    return analyses.REGISTRY[analysis].row_bytes(options)


def _plc_sweep_row_bytes(spec: dict) -> int:
    """Bytes per sample of a PLC sweep stored as binary columns (exact: from one sample)."""
    from .work import _plc_columns

    cols = _plc_columns(spec["group"], spec["base"], {}, 1)
    if cols is None:
        return 200
    outputs = spec["outputs"] or list(cols)
    n = 0
    for k in outputs:
        v = cols[k]
        for a in (v.values() if isinstance(v, dict) else [v]):
            a = np.asarray(a)
            n += 1 if a.dtype.kind in "bUS" else 8
    return n


def estimate_bytes(spec: dict) -> int:
    """Estimated stored size of a resolved job's results [bytes] (an upper estimate: the quota
    counts it until the job ends, then the bytes really stored)."""
    total = spec["total"]
    if spec["kind"] == "basins":
        return total * (1_000 + 100 * spec["n_phi"])  # phi, type, speed, identified_at per start
    if spec["kind"] == "sweep":
        if spec["analysis"] == "plc" and not spec["options"]:
            return total * _plc_sweep_row_bytes(spec) + 1_000
        per = _row_bytes(spec["analysis"], spec["options"])
        if spec["outputs"]:
            per = min(per, 200 * len(spec["outputs"]) + 400)
        return total * (per + 60 * len(spec["axes"]))
    per = _row_bytes(spec["analysis"], {})
    key = analyses.REGISTRY[spec["analysis"]].size_key
    if key is not None:
        opts = [it for it in spec["items"][:1000] if isinstance(it, dict)]
        vals = [it.get(key) for it in opts if isinstance(it.get(key), int)]
        per = _row_bytes(spec["analysis"], {key: max(vals)} if vals else {})
    return total * per


def chunk_budget(spec: dict, count: int, settings: Settings) -> float:
    """Wall-clock budget of a chunk of ``count`` items [s]: the base budget plus each item's
    allowance (its analysis' ``item_seconds``, :data:`BASIN_ROW_SECONDS` for a basin row)."""
    a = analyses.get(spec["analysis"])
    per = (BASIN_ROW_SECONDS if a is None else a.item_seconds) * settings.jobs_item_budget_factor
    return settings.jobs_chunk_budget_seconds + count * per
