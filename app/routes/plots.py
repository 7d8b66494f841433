"""POST /v1/plots/*: figures of one pump (existence diagram, time series, basins) and of a sweep.

Every route answers an image: PNG by default, SVG when ``?format=svg`` or when the ``Accept``
header prefers ``image/svg+xml``. The pump's own point, where the figure marks it, is reported
in the ``X-Pump-Point`` header as ``x,y`` fractions of the image width and height from the
top-left corner (one pair per panel, separated by ``;``), so that a client can annotate it.

Data come from the solver through :mod:`app.plots` (one solver call per figure); drawing is
serialised by one lock because matplotlib's text and font caches are shared by all figures.
The simulating figures (time series, basins) share the compute budget of POST /v1/simulate
(``REQUEST_WALL_SECONDS``): a figure that needs longer is a 422 naming the field that sizes the
work, never a hang.
"""

from __future__ import annotations

import threading
from typing import Annotated, Any, Literal

import numpy as np
from fastapi import APIRouter, Depends, Header, HTTPException, Query, Request, Response
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from solver.simulate import WallClockExceeded

from .. import plots, plots_boundaries
from ..errors import RequestDomainError
from ..jsonio import JSONRoute
from ..schemas import (ERROR_RESPONSES, EXAMPLE_MODEL, STRICT, ErrorResponse, JSONInt,
                       PumpRequest, _integral_float, to_solver_model)
from ..settings import Settings, get_settings
from .jobs import owner as job_owner
from .. import schemas_simulate as _simulate_schemas
from ..schemas_simulate import STATE_LIMITS
from ..service_simulate import budget_error

router = APIRouter(prefix="/v1/plots", tags=["plots"], route_class=JSONRoute,
                   responses=ERROR_RESPONSES)

_DRAW_LOCK = threading.Lock()

Format = Literal["png", "svg"]

POINT_HEADER = "X-Pump-Point"

IMAGE_RESPONSE: dict[int | str, dict[str, Any]] = {
    200: {
        "description": "The figure: PNG (default) or SVG (`format=svg` or `Accept: image/svg+xml`).",
        # application/octet-stream last: generated clients that know no image type (such as
        # openapi-python-client) take the first content type they support and return the bytes
        "content": {"image/png": {"schema": {"type": "string", "format": "binary"}},
                    "image/svg+xml": {"schema": {"type": "string", "format": "binary"}},
                    "application/octet-stream": {
                        "schema": {"type": "string", "format": "binary",
                                   "description": "The same image bytes (PNG, or SVG with "
                                                  "`format=svg`), labelled as raw bytes when "
                                                  "the Accept header asks only for them."}}},
        "headers": {POINT_HEADER: {
            "description": "Where the pump's point is drawn: `x,y` fractions [-] of the image "
                           "width and height from the top-left corner, one pair per panel "
                           "separated by `;`; empty when the figure marks no point.",
            "schema": {"type": "string"}}},
    },
}

FormatQuery = Annotated[Format | None, Query(
    description="Image format; overrides the Accept header. Default png.")]
AcceptHeader = Annotated[str | None, Header(
    description="image/png or image/svg+xml (used when `format` is not given).")]


def _pump_config(example: dict) -> ConfigDict:
    """STRICT plus PumpRequest's exactly-one-of rule (json_schema_extra is replaced, not merged,
    by a subclass's model_config) and this request's example."""
    one_of = PumpRequest.model_config["json_schema_extra"]["oneOf"]
    return ConfigDict(**STRICT, json_schema_extra={"oneOf": one_of, "examples": [example]})


def _width() -> Any:
    return Field(800, ge=400, le=2400, examples=[800],
                 description="Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72).")


def choose_format(fmt: str | None, accept: str | None) -> str:
    """``format`` if given, else the first of image/png, image/svg+xml the Accept header lists."""
    if fmt:
        return fmt
    accept = (accept or "").lower()
    svg, png = accept.find("image/svg+xml"), accept.find("image/png")
    return "svg" if svg >= 0 and (png < 0 or svg < png) else "png"


def wants_raw(accept: str | None) -> bool:
    """The Accept header asks for application/octet-stream and for no image type."""
    accept = (accept or "").lower()
    return "application/octet-stream" in accept and "image/" not in accept


def _draw(fn, data, width: int, fmt: str, accept: str | None = None) -> Response:
    """Build the figure with ``fn(data, width)`` and answer it as an image."""
    with _DRAW_LOCK:
        body, points = plots.render(fn(data, width), fmt)
    header = ";".join(f"{x:.5f},{y:.5f}" for x, y in points)
    media = "application/octet-stream" if wants_raw(accept) else plots.MEDIA_TYPES[fmt]
    return Response(body, media_type=media, headers={POINT_HEADER: header})


# constraints before the validator: after it, pydantic writes them into the schema as "ge"/"le"
Period = Annotated[int, Field(ge=1, le=8), BeforeValidator(_integral_float)]
DeltaValue = Annotated[float, Field(ge=1e-12, le=1e6)]
EpsilonValue = Annotated[float, Field(ge=1e-18, le=1.0)]


def _axis_range(value: list[float] | None) -> tuple[float, float] | None:
    """[lo, hi] in either order; a single value is widened to one decade either side."""
    if value is None:
        return None
    lo, hi = sorted(value)
    return (lo / 10, hi * 10) if lo == hi else (lo, hi)


# ---------------------------------------------------------------------------------------------
# Existence diagram


class ExistencePlotRequest(PumpRequest):
    """The existence diagram (the paper's Figure 4) of one pump: epsilon against delta at the
    pump's beta, eta, zeta and kappa, with the pump's own (delta, epsilon) marked."""

    model_config = _pump_config({"model": EXAMPLE_MODEL, "periods": [1, 2]})

    periods: list[Period] = Field(
        [1, 2], min_length=1, max_length=4, examples=[[1, 2]],
        description="Periods m [revolutions] of the P(m,1,0) orbits, one panel each (1 to 4 "
                    "panels, m in 1..8).")
    delta_range: list[DeltaValue] = Field(
        None, min_length=2, max_length=2, examples=[[3e-6, 3e-3]],
        description="[lo, hi] of the damping axis delta [-], each in 1e-12 to 1e6 (either "
                    "order; lo = hi widens to a decade either side); default 1.5 decades either "
                    "side of the pump.")
    epsilon_range: list[EpsilonValue] = Field(
        None, min_length=2, max_length=2, examples=[[1e-12, 1e-3]],
        description="[lo, hi] of the eccentricity axis epsilon [rad], each in 1e-18 to 1 "
                    "(either order); default from below the lowest existence bound to above "
                    "beta.")
    grid: JSONInt = Field(60, ge=10, le=100, examples=[60],
                          description="Grid points per axis [-] of the exact admissibility map.")
    width: JSONInt = _width()


@router.post("/existence", operation_id="plotExistence", response_class=Response,
             responses=IMAGE_RESPONSE, summary="Existence diagram epsilon vs delta (Figure 4)")
def plot_existence(req: ExistencePlotRequest, format: FormatQuery = None,
                   accept: AcceptHeader = None) -> Response:
    """Log-log diagram of eccentricity epsilon [rad] against damping delta [-]: the exact PLC
    bound epsilon_crit(delta) (silent state below it), the exact P(m,1,0) existence bound
    |rhs of (18)| (orbits above it), the regions where the in- and out-of-phase orbits are
    admissible (exact, on a grid), every boundary (PLC, existence, each face, period doubling)
    as a curve traced by continuation, and the (22)-(23) boundaries, one panel per period m; the
    pump is the star (at the bottom edge, a triangle, when epsilon = 0)."""
    m = to_solver_model(req)
    # every boundary traced by continuation (app/plots_boundaries.py); the grid shades regions
    data = plots_boundaries.existence_curves_data(
        m, tuple(sorted(set(req.periods))), _axis_range(req.delta_range),
        _axis_range(req.epsilon_range), req.grid)
    return _draw(plots_boundaries.existence_curves_figure, data, req.width,
                 choose_format(format, accept), accept)


# ---------------------------------------------------------------------------------------------
# Time series


class StateIn(BaseModel):
    """An initial state of the simulation."""

    model_config = STRICT

    phi: float = Field(description="Relative angle Phi [rad], -1 to 1 (within +-beta for the "
                                   "impacting model).", examples=[0.0],
                       ge=-STATE_LIMITS["phi"], le=STATE_LIMITS["phi"])
    psi: float = Field(description="Relative velocity Psi = Phi' [rad/rev], -1000 to 1000.",
                       examples=[0.0], ge=-STATE_LIMITS["psi"], le=STATE_LIMITS["psi"])
    z: float = Field(4 * 3.141592653589793, examples=[12.566],
                     ge=-STATE_LIMITS["z"], le=STATE_LIMITS["z"],
                     description="Z = theta_X' + theta_Y' [rad/rev], -1000 to 1000; default 4 pi.")
    tau: float = Field(0.0, ge=0, le=1e4, examples=[0.0], description="Start time tau [rev].")


class SeriesPlotRequest(PumpRequest):
    """A time series of Phi with the +-beta lines (the paper's Figure 5)."""

    model_config = _pump_config({"model": EXAMPLE_MODEL, "initial": "orbit", "m": 1,
                                 "periods": 4})

    initial: Literal["orbit", "plc", "state"] = Field(
        "orbit", examples=["orbit"],
        description="orbit: start on the P(m,1,0) orbit(s) (both phases that exist unless "
                    "`phase` is given; the stable one grey and thick, the other black, as in "
                    "Figure 5; when none exists, the run from the silent state, labelled so); "
                    "plc: the silent steady state; state: `state`.")
    m: JSONInt = Field(1, ge=1, le=8, examples=[1], description="Period m [revolutions] of the "
                                                                "orbit to start on.")
    phase: Literal["in", "out"] = Field(None, examples=["out"],
                                        description="Only this P(m,1,0) phase; default both.")
    state: StateIn = Field(None, description="Initial state for initial = state (default: "
                                             "Phi = 0, Psi = 0, Z = 4 pi at tau = 0); ignored "
                                             "otherwise.")
    stiffness: Literal["impact", "finite"] = Field(
        "impact", examples=["impact"],
        description="impact: the impacting model (kappa -> infinity, section 3); finite: the "
                    "finite mesh stiffness kappa.")
    periods: JSONInt = Field(4, ge=1, le=200, examples=[4],
                             description="Revolutions shown [rev].")
    transient_periods: JSONInt = Field(0, ge=0, le=2000, examples=[0],
                                       description="Revolutions simulated before those shown [rev].")
    points: JSONInt = Field(1500, ge=50, le=5000, examples=[1500],
                            description="Samples of Phi over the revolutions shown [-].")
    width: JSONInt = _width()


@router.post("/time-series", operation_id="plotTimeSeries", response_class=Response,
             responses=IMAGE_RESPONSE, summary="Time series of Phi with +-beta (Figure 5)")
def plot_time_series(req: SeriesPlotRequest, format: FormatQuery = None,
                     accept: AcceptHeader = None) -> Response:
    """Relative angle Phi [rad] against time tau [rev] from solver.simulate, with the freeplay
    boundaries +-beta, each run labelled with the attractor it settled on. The runs share the
    compute budget of one request (that of POST /v1/simulate): a figure that needs longer is a
    422 naming `periods`."""
    m = to_solver_model(req)
    state = (req.state or StateIn(phi=0.0, psi=0.0)).model_dump()
    try:
        data = plots.series_data(m, req.initial, req.m, req.phase, req.stiffness, req.periods,
                                 req.transient_periods, req.points, state,
                                 wall_seconds=_simulate_schemas.REQUEST_WALL_SECONDS)
    except WallClockExceeded as exc:
        raise budget_error(exc, ("periods",), req.periods,
                           f"this figure of {req.periods + req.transient_periods} revolutions "
                           "per run", "fewer periods + transient_periods",
                           "a simulate job") from exc
    return _draw(plots.series_figure, data, req.width, choose_format(format, accept), accept)


# ---------------------------------------------------------------------------------------------
# Basins


#: start-revolutions of one basin figure computed within a request (n_phi x n_psi x (periods +
#: transient_periods)): 8 x 8 starts of 10^4 revolutions, or 12 x 12 of 4400. Starts retire
#: when identified, so the time is that of the unsettled ones: ~1.5 s for 8 x 8 x 2000 when
#: none settles; a map past the request's wall-clock budget is a 422 naming n_phi
BASIN_PLOT_WORK = 640_000

_ONLY = lambda k, others: {"required": [k], "not": {"anyOf": [{"required": [o]}  # noqa: E731
                                                             for o in others]}}


class BasinPlotRequest(PumpRequest):
    """A basin-of-attraction map (impacting or finite-stiffness model) over initial (Phi, Psi):
    exactly one of `design`, `model` (the map is computed within the request's compute budget:
    at most 12 x 12 starts and 640000 start-revolutions) or `job_id` (a finished basins job of
    POST /v1/jobs, up to 200 x 200 starts, drawn as stored). Each start runs until its
    attractor is identified (proven PLC, or a periodic impact sequence) or its revolutions are
    spent (`unsettled`)."""

    model_config = ConfigDict(**STRICT, json_schema_extra={
        "oneOf": [_ONLY("design", ("model", "job_id")), _ONLY("model", ("design", "job_id")),
                  _ONLY("job_id", ("design", "model"))],
        "examples": [{"model": EXAMPLE_MODEL, "n_phi": 8, "n_psi": 8, "periods": 20,
                      "transient_periods": 1980}, {"job_id": "j_0123456789abcdef"}]})

    job_id: str = Field(None, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_-]+$",
                        examples=["j_0123456789abcdef"],
                        description="A finished basins job (POST /v1/jobs, kind basins) to draw, "
                                    "instead of `design` or `model`; visible only to the API key "
                                    "that created it. The grid options below are then the "
                                    "job's own and are ignored here.")
    n_phi: JSONInt = Field(8, ge=2, le=12, examples=[8],
                           description="Initial Phi values across [-beta, beta] [-].")
    n_psi: JSONInt = Field(8, ge=2, le=12, examples=[8],
                           description="Initial Psi values [-] (range +-4 P(1,1,0) impact "
                                       "velocities).")
    periods: JSONInt = Field(20, ge=1, le=100, examples=[20],
                             description="The last revolutions of each start's budget, where a "
                                         "start not yet identified gets the periodicity test "
                                         "[rev].")
    transient_periods: JSONInt = Field(
        1980, ge=0, le=10_000, examples=[1980],
        description="Revolutions each start may run before those `periods` [rev]; a start "
                    "identified earlier (proven PLC, or converged impacts) stops there; one "
                    "still unidentified after periods + transient_periods is `unsettled` (rattle "
                    "orbits with multipliers near 1 can need ~10^4 revolutions at delta = 1e-2). "
                    "n_phi x n_psi x (periods + transient_periods) at most 640000 (422 naming "
                    "transient_periods beyond; larger maps: a basins job).")
    stiffness: Literal["impact", "finite"] = Field(
        "impact", examples=["impact"],
        description="`impact`: the impacting model (kappa -> infinity); `finite`: the "
                    "finite-stiffness model at the pump's kappa (more work per start: within "
                    "the request's compute budget only for small maps).")
    width: JSONInt = _width()

    @model_validator(mode="after")
    def _exactly_one(self):  # replaces PumpRequest's: job_id is the third choice
        given = [k for k in ("design", "model", "job_id") if getattr(self, k) is not None]
        if len(given) != 1:
            got = " and ".join(given) if given else "none"
            raise ValueError(f"exactly one of 'design', 'model' or 'job_id' is required, got {got}")
        return self


def _job_basins(request: Request, job_id: str, who: str) -> plots.BasinData:
    """The stored map of the caller's finished basins job (404 unknown, 422 not a finished
    basins job)."""
    from ..jobs import service as job_service

    jobs = job_service.jobs_of(request.app)
    row = jobs.store.get(job_id, who)
    if row is None:
        raise HTTPException(404, f"no job {job_id!r}")
    if row["kind"] != "basins" or row["status"] != "done":
        what = f"a {row['kind']} job" if row["kind"] != "basins" else f"{row['status']}"
        raise RequestDomainError(("job_id",), job_id,
                                 f"must be a finished (done) basins job; it is {what}")
    rows = job_service.results_page(jobs, row, 0, int(row["total"]))["results"]
    return plots.basin_data_from_job(jobs.store.spec(job_id), rows)


@router.post("/basins", operation_id="plotBasins", response_class=Response,
             responses={**IMAGE_RESPONSE, 404: {"model": ErrorResponse,
                                                "description": "No such job (for this API key)."}},
             summary="Basins of attraction")
def plot_basins(req: BasinPlotRequest, request: Request,
                settings: Annotated[Settings, Depends(get_settings)],
                format: FormatQuery = None, accept: AcceptHeader = None,
                x_api_key: Annotated[str | None, Header(
                    description="API key (when GEAR_RATTLE_API_KEYS is set), needed with "
                                "`job_id`: a job is visible only to the key that created it.")]
                = None) -> Response:
    """Which attractor (silent PLC, P(m,n+,n-), or `unsettled`: not identified within the
    start's revolutions) each initial (Phi, Psi) at tau = 0 ends on, from
    solver.simulate.basins, one colour per attractor with its count of starts. Each start runs
    until identified, so a silent pump shows its silent basin once the revolutions cover its
    transients. A map of a `design` or `model` has the compute budget of one request (that of
    POST /v1/simulate): one that needs longer is a 422 naming `n_phi`; finer or longer maps are
    a basins job (POST /v1/jobs), drawn here with `job_id`."""
    if req.job_id is not None:
        data = _job_basins(request, req.job_id, job_owner(settings, x_api_key))
        return _draw(plots.basin_figure, data, req.width, choose_format(format, accept))
    work = req.n_phi * req.n_psi * (req.periods + req.transient_periods)
    if work > BASIN_PLOT_WORK:
        raise RequestDomainError(("transient_periods",), req.transient_periods,
                                 f"n_phi x n_psi x (periods + transient_periods) = {work} must be "
                                 f"<= {BASIN_PLOT_WORK} in one request (larger maps: a basins "
                                 "job, POST /v1/jobs, drawn here with job_id)")
    m = to_solver_model(req)
    try:
        data = plots.basin_data(m, req.n_phi, req.n_psi, req.periods, req.transient_periods,
                                wall_seconds=_simulate_schemas.REQUEST_WALL_SECONDS,
                                stiffness=req.stiffness)
    except WallClockExceeded as exc:
        raise budget_error(exc, ("n_phi",), req.n_phi,
                           f"this map of {req.n_phi} x {req.n_psi} starts and "
                           f"{req.periods + req.transient_periods} revolutions",
                           "fewer starts (n_phi x n_psi) or revolutions", "a basins job") from exc
    return _draw(plots.basin_figure, data, req.width, choose_format(format, accept), accept)


# ---------------------------------------------------------------------------------------------
# Sweep heat map


class SweepAxisIn(BaseModel):
    """How one quantity of a sweep is shown: its symbol or name, unit and scale."""

    model_config = STRICT

    name: str = Field(max_length=60, examples=["delta"], description="Quantity shown (symbol "
                                                                     "or name).")
    unit: str = Field("-", max_length=30, examples=["-"], description="Its unit, e.g. rad, "
                                                                      "kg m^2, - for none.")
    log: bool = Field(False, examples=[False],
                      description="Logarithmic scale; values below 1e-150 (e.g. <= 0) are then "
                                  "left out.")


SweepValue = Annotated[float, Field(ge=-plots.SWEEP_LIMIT, le=plots.SWEEP_LIMIT)]


class SweepPointIn(BaseModel):
    """One sweep result: where (x, y) and the value z there."""

    model_config = STRICT

    x: SweepValue = Field(examples=[2e-4], description="x value [in x_axis.unit], |x| at most "
                                                        "1e150.")
    y: SweepValue = Field(examples=[2e-5], description="y value [in y_axis.unit], |y| at most "
                                                        "1e150.")
    z: SweepValue | None = Field(examples=[3.2], description="The swept quantity [in "
                                                             "z_axis.unit], |z| at most 1e150; "
                                                             "null for a failed point.")


class SweepPlotRequest(BaseModel):
    """A heat map of sweep results given as (x, y, z) points, e.g. from POST /v1/batch or a
    sweep job. Points on a full grid (every x with every y) are drawn as cells with optional
    contour lines; scattered points (random, LHS, Sobol sampling) as coloured markers."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [{
        "x_axis": {"name": "delta", "unit": "-"}, "y_axis": {"name": "epsilon", "unit": "rad"},
        "z_axis": {"name": "margin", "unit": "-"},
        "points": [{"x": 1e-4, "y": 1e-5, "z": 3.2}, {"x": 2e-4, "y": 1e-5, "z": 6.4},
                   {"x": 1e-4, "y": 2e-5, "z": 1.6}, {"x": 2e-4, "y": 2e-5, "z": 3.2}],
        "contours": [2.0], "point": [1.5e-4, 1.5e-5]}]})

    x_axis: SweepAxisIn = Field(description="Horizontal axis.")
    y_axis: SweepAxisIn = Field(description="Vertical axis.")
    z_axis: SweepAxisIn = Field(description="Colour: the swept quantity.")
    points: list[SweepPointIn] = Field(min_length=1, max_length=100_000,
                                       description="The sweep results, in any order.")
    contours: list[SweepValue] = Field(None, max_length=10, examples=[[1.0]],
                                  description="Contour levels of z [in z_axis.unit] (grid "
                                              "sweeps), e.g. margin 1, the silent boundary.")
    point: list[SweepValue] = Field(None, min_length=2, max_length=2, examples=[[2e-4, 2e-5]],
                               description="A point to mark, [x, y] [in the axes' units].")
    title: str = Field("", max_length=120, examples=["margin over delta and epsilon"],
                       description="Figure title.")
    width: JSONInt = _width()


def _label(a: SweepAxisIn) -> str:
    return f"{a.name} [{a.unit}]"


@router.post("/sweep", operation_id="plotSweep", response_class=Response,
             responses=IMAGE_RESPONSE, summary="Heat map of a sweep")
def plot_sweep(req: SweepPlotRequest, format: FormatQuery = None,
               accept: AcceptHeader = None) -> Response:
    """Colour map of z over (x, y) with a colour bar, optional contour levels (for example
    margin = 1, the silent boundary) and an optional marked point."""
    pts = np.array([(p.x, p.y, np.nan if p.z is None else p.z) for p in req.points], float)
    data = plots.sweep_data(pts, _label(req.x_axis), _label(req.y_axis), _label(req.z_axis),
                            req.x_axis.log, req.y_axis.log, req.z_axis.log,
                            tuple(req.contours or ()), tuple(req.point) if req.point else None,
                            req.title)
    return _draw(plots.sweep_figure, data, req.width, choose_format(format, accept), accept)
