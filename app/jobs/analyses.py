"""The analyses a job can run: one registry, :data:`REGISTRY`, name -> :class:`Analysis`.

Each entry names the request model, the service function and the response model of one
single-analysis endpoint, so that a job item is validated, computed and shaped exactly like
``POST /v1/<analysis>`` (and like an item of ``POST /v1/batch``). Everything the jobs need to
know about an analysis is in its entry: the job-spec schema (app/jobs/specs.py: the
``analysis`` enum, the sweep's per-analysis option rules), the plan (app/jobs/plan.py: item
limits, chunk sizes, wall-clock allowances, result-size estimates) and the workers
(app/jobs/work.py) read it from here and name no analysis of their own, except for the
vectorised PLC paths (binary columns).

Adding an analysis is one entry here, over its schemas module (request/response models) and
its service module (``request -> response dict``), both below the routes: the route, the CLI
and the jobs then share one code path (README, "Layout").

The service modules are imported when an item runs, not with this module: the job-spec schema
needs the request models only (CasADi, for example, loads with app/service_optimise.py).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from pydantic import BaseModel

from .. import schemas
from ..schemas_boundaries import BoundariesRequest, BoundariesResponse
from ..schemas_continuation import (ContinuationRequest, ContinuationResponse, CurvesRequest,
                                    CurvesResponse)
from ..schemas_envelope import EnvelopeRequest, EnvelopeResponse
from ..schemas_optimise import OptimiseMassRequest, OptimiseMassResponse
from ..schemas_simulate import (JOB_WALL_SECONDS as SIMULATE_JOB_SECONDS, RampSimulateResponse,
                                SimulateRequest, SimulateResponse)


@dataclass(frozen=True)
class Analysis:
    """How one analysis validates an item, computes it, what its response looks like, and how
    a job schedules it."""

    name: str
    request: type[BaseModel]
    response: type[BaseModel]
    run: Callable[[Any, Any], dict]     # (validated request, Settings) -> response dict
    #: slow per item (root finding, IPOPT, integration): small chunks (:data:`CHUNK_ORBIT`)
    #: and the orbit items limit (GEAR_RATTLE_JOBS_MAX_ORBIT_ITEMS)
    orbit: bool
    #: the pump groups an item (or a sweep's base) may give
    groups: tuple[str, ...] = ("design", "model")
    #: wall-clock allowance of one item of a chunk [s], on top of the chunk's base budget
    item_seconds: float = 60.0
    #: estimated JSON bytes of one result, from the options common to the items (for a batch:
    #: the largest of their size options; see :func:`app.jobs.plan.estimate_bytes`)
    row_bytes: Callable[[dict], int] = lambda options: 2_000
    #: the request key that sizes ``row_bytes`` in a batch's items (None: none does)
    size_key: str | None = None
    #: items per chunk of a batch when the spec gives none (None: :data:`CHUNK_ORBIT` for an
    #: orbit analysis); and of a sweep (None: as for a batch)
    chunk: int | None = None
    sweep_chunk: int | None = None
    #: vectorised over a chunk's items: ``items -> results`` (each an item's response or its
    #: ``error``), replacing the per-item loop over :attr:`run`
    run_items: Callable[[list], list] | None = None


#: Default items per chunk of the slow analyses.
CHUNK_ORBIT = 4


def _int_option(options: dict, key: str, default: int, worst: int) -> int:
    """An integer size option, ``worst`` when it is given but not an integer (checked later)."""
    v = options.get(key, default)
    return v if isinstance(v, int) else worst


# ---- service calls (imported per call: see the module docstring)

def _plc(req, settings) -> dict:
    from .. import service

    return service.plc(req)


def _plc_items(items: list) -> list:
    from .. import service

    return service.batch_plc_isolated(items)


def _rattle(req, settings) -> dict:
    from .. import service

    return service.rattle(req, settings)


def _report(req, settings) -> dict:
    from .. import service

    return service.report(req, settings)


def _optimise(req, settings) -> dict:
    from .. import service_optimise

    return service_optimise.optimise(req)


def _envelope(req, settings) -> dict:
    from .. import service_envelope

    return service_envelope.envelope(req)


def _envelope_items(items: list) -> list:
    from .. import service_envelope

    return service_envelope.envelope_items(items)


def _simulate(req, settings) -> dict:
    from .. import service_simulate

    return service_simulate.simulate(req, SIMULATE_JOB_SECONDS)


def _simulate_ramp(req, settings) -> dict:
    from .. import service_simulate
    from ..errors import RequestDomainError

    if req.ramp is None:
        raise RequestDomainError(("ramp",), None, "is required for the simulate_ramp analysis")
    return service_simulate.ramp(req, SIMULATE_JOB_SECONDS)


def _boundaries(req, settings) -> dict:
    from .. import service_boundaries

    return service_boundaries.boundaries(req, settings, service_boundaries.JOB_WALL_SECONDS)


#: Wall-clock budget of one continuation or curves item of a job [s] (a request's is
#: :data:`app.schemas_continuation.REQUEST_WALL_SECONDS`): a branch cut by it ends with reason
#: ``budget``, a curve with end ``budget`` and the response's reason ``budget``, as in a request.
CONTINUATION_JOB_SECONDS = 30.0


def _continuation(req, settings) -> dict:
    from .. import service_continuation

    return service_continuation.continuation(req, wall_seconds=CONTINUATION_JOB_SECONDS)


def _curves(req, settings) -> dict:
    from .. import service_continuation

    return service_continuation.curves(req, wall_seconds=CONTINUATION_JOB_SECONDS)


# ---- result sizes (measured on typical pumps: plc 590-660 bytes, rattle 6.3 kB at m_max 4 and
# 27 kB at 20, simulate 42 kB at 500 points), with headroom

def _orbit_rows(extra: int):
    def size(options: dict) -> int:
        m_max = _int_option(options, "m_max", 4, 20)
        return 2_000 + 1_400 * (2 * m_max + 4) + extra
    return size


def _simulate_rows(options: dict) -> int:
    pts = _int_option(options, "points", 500, 10**5)
    return 4_000 + 90 * pts + 60 * 10_000  # the series, and up to 10^4 listed impacts


def _continuation_rows(options: dict) -> int:
    # measured: 0.5-0.8 kB a branch point (multipliers included) and the doubled branches
    # followed at period doublings (switch) about as many points again
    return 4_000 + 2 * 800 * _int_option(options, "points", 200, 10**4)


def _envelope_rows(options: dict) -> int:  # ~100 bytes per curve point (4 arrays) + fixed part
    return 1_500 + 100 * (_int_option(options, "points", 201, 10**4) + 3)


# ---- the registry

REGISTRY: dict[str, Analysis] = {a.name: a for a in (
    Analysis("plc", schemas.PlcRequest, schemas.PlcResponse, _plc, orbit=False,
             item_seconds=1e-3, row_bytes=lambda options: 800, chunk=100_000,
             sweep_chunk=250_000, run_items=_plc_items),
    Analysis("rattle", schemas.RattleRequest, schemas.RattleResponse, _rattle, orbit=True,
             item_seconds=10.0, row_bytes=_orbit_rows(0), size_key="m_max"),
    Analysis("report", schemas.ReportRequest, schemas.ReportResponse, _report, orbit=True,
             item_seconds=10.0, row_bytes=_orbit_rows(800), size_key="m_max"),
    Analysis("optimise", OptimiseMassRequest, OptimiseMassResponse, _optimise, orbit=True,
             groups=("design",), item_seconds=60.0),
    # simulate items stop at their own budget (SIMULATE_JOB_SECONDS)
    Analysis("simulate", SimulateRequest, SimulateResponse, _simulate, orbit=True,
             item_seconds=40.0, row_bytes=_simulate_rows, size_key="points"),
    # run-up / run-down (solver.simulate.ramp), design items
    Analysis("simulate_ramp", SimulateRequest, RampSimulateResponse, _simulate_ramp, orbit=True,
             groups=("design",), row_bytes=lambda options: 60_000),
    # ~0.1 ms an item vectorised (one with a QMC spread at its cap of 65536 pumps a few seconds);
    # 25000 items a chunk, so that 10^5 designs are four chunks the workers share
    Analysis("envelope", EnvelopeRequest, EnvelopeResponse, _envelope, orbit=False,
             groups=("design",), item_seconds=5.0, row_bytes=_envelope_rows, chunk=25_000,
             run_items=_envelope_items),
    Analysis("boundaries", BoundariesRequest, BoundariesResponse, _boundaries, orbit=True),
    # each item stops at its own budget (CONTINUATION_JOB_SECONDS), with reason `budget`
    Analysis("continuation", ContinuationRequest, ContinuationResponse, _continuation,
             orbit=True, item_seconds=40.0, row_bytes=_continuation_rows, size_key="points"),
    Analysis("curves", CurvesRequest, CurvesResponse, _curves, orbit=True, item_seconds=40.0,
             row_bytes=lambda options: 100_000),
)}

NAMES = tuple(REGISTRY)


def get(name: str) -> Analysis | None:
    """The analysis called ``name``, or None when there is none."""
    return REGISTRY.get(name)
