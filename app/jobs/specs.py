"""Request and response models of /v1/jobs: job specs (batch, sweep, basins), status, results.

Strict like every request model of the service (no coercion, unknown keys rejected, no
NaN/Infinity); every field carries a description with its unit and an example.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..schemas import EXAMPLE_DESIGN, EXAMPLE_MODEL, STRICT, DesignIn, JSONInt, ModelIn

from . import analyses

#: The analyses a job can run: the names of the registry (app/jobs/analyses.py).
AnalysisName = Literal[analyses.NAMES]  # type: ignore[valid-type]
Status = Literal["queued", "running", "done", "failed", "cancelled"]


def _f(description: str, example: Any, **kw) -> Any:
    return Field(description=description, examples=[example], **kw)


#: exactly one of design / model, as JSON Schema states it
ONE_PUMP = [{"required": ["design"], "not": {"required": ["model"]}},
            {"required": ["model"], "not": {"required": ["design"]}}]


_CHUNK = ("Items per chunk [-] (the unit of progress, persistence and cancellation); default "
          "100000 for plc, 4 for the slower analyses.")


class BatchJobSpec(BaseModel):
    """Many items of one analysis, each shaped like that analysis' request body."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"examples": [
        {"kind": "batch", "analysis": "plc", "items": [{"design": EXAMPLE_DESIGN},
                                                       {"model": EXAMPLE_MODEL}]}]})

    kind: Literal["batch"] = _f("Job kind.", "batch")
    analysis: AnalysisName = _f("Analysis run on every item.", "plc", default="plc")
    items: list[Any] = _f(
        "Request bodies of the analysis ("
        + ", ".join(f"{n}: {a.request.__name__}" for n, a in analyses.REGISTRY.items())
        + "); an invalid item gets its own `error` in the results. At most "
        "GEAR_RATTLE_JOBS_MAX_ITEMS ("
        + ", ".join(n for n, a in analyses.REGISTRY.items() if not a.orbit)
        + ") or GEAR_RATTLE_JOBS_MAX_ORBIT_ITEMS (the others) [-].",
        [{"design": EXAMPLE_DESIGN}], min_length=1)
    chunk_size: JSONInt = _f(_CHUNK, 1000, default=None, ge=1, le=1_000_000)


class Axis(BaseModel):
    """One swept field: explicit `values`, or `start`, `stop` (and `num` for a grid), in the
    field's own unit."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"oneOf": [
        {"required": ["values"], "not": {"anyOf": [{"required": ["start"]}, {"required": ["stop"]},
                                                   {"required": ["num"]}]}},
        {"required": ["start", "stop"], "not": {"required": ["values"]}}]})

    # fail_fast: 10^6 bad values are one error, not 10^6 (issue 15, item 1)
    values: list[float] = _f("Explicit values [unit of the field].", [1e-6, 2e-6], default=None,
                             min_length=1, fail_fast=True)
    start: float = _f("First value of the range [unit of the field].", 1e-7, default=None)
    stop: float = _f("Last value of the range (included in a grid) [unit of the field].", 2e-6,
                     default=None)
    num: JSONInt = _f("Grid points on the range [-] (grid sampling).", 20, default=None, ge=1,
                      le=10_000_000)
    scale: Literal["linear", "log"] = _f(
        "Spacing of grid points or of samples: linear, or log (uniform in log10; start, stop > 0).",
        "linear", default="linear")

    @model_validator(mode="after")
    def _values_or_range(self):
        has_range = self.start is not None or self.stop is not None
        if (self.values is None) == (not has_range):
            raise ValueError("give either 'values' or 'start' and 'stop'")
        if has_range and (self.start is None or self.stop is None):
            raise ValueError("a range needs both 'start' and 'stop'")
        if self.values is not None and self.num is not None:
            raise ValueError("'num' applies to a range, not to 'values'")
        return self


class SweepBase(BaseModel):
    """The design (or model) every sample starts from: exactly one of `design` or `model`."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"oneOf": ONE_PUMP})

    design: DesignIn = Field(None, description="Base pump in SI units; give this or `model`.")
    model: ModelIn = Field(None, description="Base non-dimensional model; give this or `design`.")

    @model_validator(mode="after")
    def _exactly_one(self):
        if (self.design is None) == (self.model is None):
            got = "both" if self.design is not None else "neither"
            raise ValueError(f"exactly one of 'design' or 'model' is required, got {got}")
        return self


def _axis_rules(group: str) -> dict:
    """JSON Schema of the axes of a base ``group``: which fields, and each one's accepted range."""
    from solver.model import DESIGN_FIELDS, MODEL_FIELDS

    from ..schemas import DESIGN_RANGE, MODEL_RANGE

    names, ranges = (DESIGN_FIELDS, DESIGN_RANGE) if group == "design" else (MODEL_FIELDS,
                                                                             MODEL_RANGE)
    props = {}
    for f in names:
        if f in ("eta", "zeta"):
            bound = {"exclusiveMinimum": -1.0, "exclusiveMaximum": 1.0}
        else:
            bound = {"minimum": ranges[f][0], "maximum": ranges[f][1]}
        rule: dict = {"properties": {"values": {"items": bound}, "start": bound, "stop": bound}}
        positive = {"exclusiveMinimum": 0}
        rule["if"] = {"properties": {"scale": {"const": "log"}}, "required": ["scale"]}
        rule["then"] = {"properties": {"values": {"items": positive}, "start": positive,
                                       "stop": positive}}
        props[f] = rule
    return {"propertyNames": {"enum": list(props)}, "properties": props}


def _inline(node: Any, defs: dict) -> Any:
    """``node`` with every local ``$ref`` replaced by its definition (options are inlined)."""
    if isinstance(node, dict):
        if "$ref" in node:
            return _inline(defs[node["$ref"].rsplit("/", 1)[-1]], defs)
        return {k: _inline(v, defs) for k, v in node.items()}
    if isinstance(node, list):
        return [_inline(v, defs) for v in node]
    return node


def _sweep_schema(schema: dict, cls=None) -> None:
    """The rules of a sweep that JSON Schema can state (others are 422s naming the field)."""
    rules = [
        {"if": {"properties": {"base": {"required": ["design"]}}},
         "then": {"properties": {"axes": _axis_rules("design")}},
         "else": {"properties": {"axes": _axis_rules("model")}}},
        {"if": {"properties": {"sampling": {"enum": ["random", "lhs", "sobol"]}},
                "required": ["sampling"]},
         "then": {"required": ["samples"]},
         "else": {"not": {"required": ["samples"]}, "properties": {"axes": {
             "additionalProperties": {"anyOf": [{"required": ["values"]}, {"required": ["num"]}]}}}}},
    ]
    for name, a in analyses.REGISTRY.items():
        req = a.request.model_json_schema()
        req = _inline(req, req.pop("$defs", {}))
        opts = {k: v for k, v in req.get("properties", {}).items() if k not in ("design", "model")}
        options: dict = {"type": "object", "properties": opts, "additionalProperties": False}
        then: dict = {"properties": {"outputs": {"items": {"enum": list(a.response.model_fields)}},
                                     "options": options}}
        if req.get("allOf"):
            options["allOf"] = req["allOf"]
        if a.groups == ("design",):
            then["properties"]["base"] = {"required": ["design"]}
        cond = {"properties": {"analysis": {"const": name}}}
        if name != "plc":
            cond["required"] = ["analysis"]
        rules.append({"if": cond, "then": then})
    schema["allOf"] = rules
    schema["examples"] = SWEEP_EXAMPLES


SWEEP_EXAMPLES = [
        {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN},
         "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 30},
                  "inertia_x": {"values": [0.04, 0.06, 0.08]}},
         "sampling": "grid", "analysis": "plc", "outputs": ["epsilon_crit", "margin", "silent"]}]



class SweepJobSpec(BaseModel):
    """A design-space study: a base pump plus axes over any of its fields, sampled on a grid or
    randomly (plain, Latin hypercube or scrambled Sobol), one analysis per sample."""

    model_config = ConfigDict(**STRICT, json_schema_extra=_sweep_schema)
    kind: Literal["sweep"] = _f("Job kind.", "sweep")
    base: SweepBase = Field(description="The pump every sample starts from.")
    axes: dict[str, Axis] = _f(
        "Swept fields: keys of the base `design` or `model`, and their values or ranges "
        "[unit of each field].", {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 30}},
        min_length=1)
    sampling: Literal["grid", "random", "lhs", "sobol"] = _f(
        "grid: every combination (axis order as given, the last axis fastest); random, lhs "
        "(Latin hypercube) or sobol (scrambled, scipy.stats.qmc): `samples` points over the ranges "
        "(a `values` axis picks among its values).", "grid", default="grid")
    samples: JSONInt = _f("Number of samples [-] (random, lhs, sobol); see the items limits.", 1000,
                          default=None, ge=1, le=10_000_000)
    # the job store keeps the seed as a 64-bit SQLite integer (2**63 and above was a 500); the
    # bound is 2**53 - 1, the largest integer every JSON client (and the schema's own float
    # "maximum") holds exactly
    seed: JSONInt = _f("Random seed [-] (random, lhs, sobol), 0 to 2^53 - 1; chosen and echoed "
                       "when omitted.", 7, default=None, ge=0, le=2**53 - 1)
    analysis: AnalysisName = _f("Analysis run on every sample.", "plc", default="plc")
    options: dict[str, Any] = _f(
        "Further request keys of the analysis, the same for every sample (e.g. m_max, objective, "
        "constraints) [units as in that request].", {}, default_factory=dict)
    outputs: list[str] = _f(
        "Top-level response fields to keep per sample [-]; default all.",
        ["epsilon_crit", "margin", "silent"], default=None, min_length=1)
    chunk_size: JSONInt = _f(_CHUNK, 100000, default=None, ge=1, le=1_000_000)


class BasinsJobSpec(BaseModel):
    """Basins of attraction of one pump (impacting model, or the finite-stiffness model) over a
    grid of initial (Phi, Psi); one result per row of initial Psi."""

    model_config = ConfigDict(**STRICT, json_schema_extra={"oneOf": ONE_PUMP, "examples": [
        {"kind": "basins", "model": EXAMPLE_MODEL, "n_phi": 20, "n_psi": 20, "periods": 50,
         "transient_periods": 200}]})

    kind: Literal["basins"] = _f("Job kind.", "basins")
    design: DesignIn = Field(None, description="The pump in SI units; give this or `model`.")
    model: ModelIn = Field(None, description="The non-dimensional model; give this or `design`.")
    n_phi: JSONInt = _f("Grid points in initial Phi [-].", 50, default=50, ge=1, le=200)
    n_psi: JSONInt = _f("Grid points in initial Psi [-] (one result row each).", 50, default=50,
                        ge=1, le=200)
    phi_range: list[Annotated[float, Field(ge=-1, le=1)]] = _f(
        "Range of initial Phi as fractions of the half backlash beta [-], both ends in [-1, 1] "
        "(in either order); default [-1, 1], the whole freeplay band.", [-1.0, 1.0],
        default=None, min_length=2, max_length=2)
    psi_range: list[float] = _f("Range of initial Psi [rad/rev] (in either order); default "
                                "+-4 x the P(1,1,0) impact velocity.", [-0.01, 0.01],
                                default=None, min_length=2, max_length=2)
    # with these caps every grid stays within the solver's work limit (40000 starts x 10^4 rev)
    periods: JSONInt = _f("The last revolutions of each start's budget, where a start not yet "
                          "identified gets the periodicity test [rev].", 100, default=100, ge=1,
                          le=500)
    transient_periods: JSONInt = _f(
        "Revolutions each start may run before those `periods` [rev]; a start identified "
        "earlier (proven PLC, or converged impacts) stops there, one not identified within "
        "periods + transient_periods is `unsettled`.", 1900, default=1900, ge=0, le=9500)
    restitution: float = _f("Impact restitution r in (0, 1] [-] (impacting model only).", 1.0,
                            default=1.0, gt=0, le=1)
    z: float = _f("Initial Z = theta_X' + theta_Y' of every start [rad/rev].", 12.566,
                  default=12.566370614359172)
    stiffness: Literal["impact", "finite"] = _f(
        "`impact`: the impacting model (kappa -> infinity, restitution r); `finite`: the "
        "finite-stiffness model at the pump's kappa (exact event-driven integration; about "
        "100x the work per start at kappa = 1e3; starts x revolutions x mesh cycles per "
        "revolution must be <= 5e8).", "impact", default="impact")
    chunk_size: JSONInt = _f("Rows of initial Psi per chunk [-]; default 1.", 1, default=None,
                             ge=1, le=200)

    @model_validator(mode="after")
    def _exactly_one(self):
        if (self.design is None) == (self.model is None):
            got = "both" if self.design is not None else "neither"
            raise ValueError(f"exactly one of 'design' or 'model' is required, got {got}")
        return self


JobSpec = Annotated[Union[BatchJobSpec, SweepJobSpec, BasinsJobSpec], Field(discriminator="kind")]


# --------------------------------------------------------------------------------------------
# Responses


class Progress(BaseModel):
    """How far a job is."""

    done: int = _f("Items (or basin rows) finished [-].", 300000)
    total: int = _f("Items (or basin rows) in the job [-].", 1000000)
    chunks_done: int = _f("Chunks finished [-].", 3)
    chunks_total: int = _f("Chunks in the job [-].", 10)
    fraction: float = _f("done / total [-].", 0.3)
    eta_seconds: float | None = _f("Estimated time to completion at the current rate [s]; null "
                                   "until a chunk has finished, 0 when finished.", 2.1)


class JobOut(BaseModel):
    """One job: what it is, where it stands, when it ran."""

    id: str = _f("Job id.", "j_3f9c2a7e5b1d4c08")
    kind: Literal["batch", "sweep", "basins"] = _f("Job kind.", "sweep")
    analysis: str = _f("Analysis run (basins for a basins job).", "plc")
    status: Status = _f("queued, running, done, failed or cancelled.", "running")
    progress: Progress = Field(description="Items finished, total and ETA.")
    failed_items: int = _f("Items whose result is an `error` [-].", 0)
    error: str | None = _f("Why the job failed (status failed).", None)
    created_at: float = _f("Submission time [s since 1970-01-01 UTC].", 1.7e9)
    started_at: float | None = _f("First start [s since 1970-01-01 UTC].", 1.7e9)
    finished_at: float | None = _f("End time [s since 1970-01-01 UTC].", None)
    expires_at: float | None = _f("When the finished job and its results are purged "
                                  "[s since 1970-01-01 UTC].", None)
    seed: int | None = _f("Random seed used (random, lhs, sobol sweeps) [-].", None)
    results_url: str = _f("Where the results are.", "/v1/jobs/j_3f9c2a7e5b1d4c08/results")


class JobList(BaseModel):
    """Jobs visible to the caller, newest first."""

    jobs: list[JobOut] = Field(description="The jobs.")
    count: int = _f("Number of jobs listed [-].", 1)


class ResultsPage(BaseModel):
    """One page of a job's results, in item (or sample) order."""

    id: str = _f("Job id.", "j_3f9c2a7e5b1d4c08")
    status: Status = _f("Job status when the page was read.", "done")
    offset: int = _f("Index of the first item of the page [-].", 0)
    limit: int = _f("Page size asked for [-].", 1000)
    count: int = _f("Items in this page [-].", 1000)
    available: int = _f("Items finished so far, contiguous from 0 [-].", 1000000)
    total: int = _f("Items in the job [-].", 1000000)
    next_offset: int | None = _f("Offset of the next page [-]; null when none is available yet.",
                                 1000)
    results: list[dict[str, Any]] = _f(
        "batch: each item's single-analysis response (or its `error`); sweep: {index, inputs "
        "(swept values, [unit of each field]), result (the response restricted to `outputs`)}; "
        "basins: one row of initial Psi per result ({row, psi [rad/rev], phi [rad] per start, "
        "types per start: PLC, P(m,n+,n-) or unsettled (not identified within its revolutions), "
        "max_impact_velocity [rad/rev], chatter, counts, identified_at [rev] per start, null "
        "when unsettled}).", [{"epsilon_crit": 3.3e-5}])


class Fractions(BaseModel):
    """Share of designs per verdict; null where the analysis gives no such verdict."""

    silent: float | None = _f("Fraction with only the silent state (plc: with a silent "
                              "state) [-].", 0.6)
    coexisting: float | None = _f("Fraction where a silent state and a stable rattle orbit "
                                  "coexist (report only) [-].", 0.1)
    rattle: float | None = _f("Fraction without a silent state [-].", 0.3)


class EpsilonStats(BaseModel):
    """epsilon_crit over a set of designs [rad]."""

    count: int = _f("Designs with a finite epsilon_crit [-].", 100)
    min: float | None = _f("Smallest epsilon_crit [rad].", 1e-5)
    max: float | None = _f("Largest epsilon_crit [rad].", 5e-5)
    mean: float | None = _f("Mean epsilon_crit [rad].", 3e-5)
    median: float | None = _f("Median epsilon_crit [rad].", 3e-5)


class AxisBin(BaseModel):
    """Designs sharing one value of one axis (grid), or falling into one bin of it (random)."""

    value: float = _f("Axis value, or the bin centre [unit of the field].", 1e-6)
    low: float = _f("Lower edge of the bin (= value on a grid) [unit of the field].", 1e-6)
    high: float = _f("Upper edge of the bin (= value on a grid) [unit of the field].", 1e-6)
    count: int = _f("Designs at this value (or in this bin) [-].", 100)
    failed: int = _f("Of which failed with an error [-].", 0)
    fractions: Fractions = Field(description="Share silent / coexisting / rattle.")
    epsilon_crit: EpsilonStats = Field(description="epsilon_crit statistics [rad].")


class AxisSummary(BaseModel):
    """One axis of a sweep."""

    field: str = _f("Swept field.", "eccentricity")
    bins: list[AxisBin] = Field(description="Per axis value (grid) or per bin (random samples).")


class SweepSummary(BaseModel):
    """Verdict fractions and epsilon_crit per axis value, and over the whole sweep."""

    id: str = _f("Job id.", "j_3f9c2a7e5b1d4c08")
    status: Status = _f("Job status; a summary of an unfinished job covers the finished part.",
                        "done")
    analysis: str = _f("Analysis run.", "plc")
    count: int = _f("Samples summarised [-].", 1000000)
    failed: int = _f("Samples that failed [-].", 0)
    fractions: Fractions = Field(description="Over all samples.")
    epsilon_crit: EpsilonStats = Field(description="Over all samples [rad].")
    axes: list[AxisSummary] = Field(description="Per axis.")
