"""Property-based conformance of the ASGI app to its own OpenAPI spec (schemathesis, v4 API).

Every operation is covered, the job routes included, and every check schemathesis has runs on
it (the equivalent of ``--checks all``, :data:`ALL_CHECKS`): no 5xx, status codes, content
types, headers and bodies conform to the documented schema, schema-invalid requests are
rejected, schema-valid ones accepted, a missing required header and an unsupported method are
refused, Allow headers are right. Each operation gets schemathesis' explicit phase (its documented
examples plus the coverage cases: every boundary value of every field, and values just outside
it or of the wrong type) and generated cases. "Schema-valid ones accepted" is waived only where
the contract (api.md) itself says a schema-valid request is refused and JSON Schema cannot state
the rule:

- a 422 whose every entry is a ``domain_error`` (a valid request outside the model's domain,
  e.g. a cross-field rule such as periods + transient_periods, no orbit to start from, or a
  run past the compute budget of one request);
- a 413 from a size limit the deployment configures (items per job);
- a columnar batch whose columns have unequal lengths (tested in test_app_batch.py).

Runs are derandomised (the same cases every run) and bounded in time (about 5.5 minutes on one
core, 7 before the memo and the budgets below; about 9700 cases, 1200 of them answered 2xx after
computing): the fast operations get 40 generated examples; rattle, report, optimisation,
simulation and plots 3; the jobs their explicit cases only. Nearly all of the time is the
coverage phase's schema-valid cases of the plots: a figure costs about 0.3 s to draw beside its
computation. The schemas of simulation, plots and jobs admit requests that legitimately compute
for seconds (10^5 periods, 2400 px figures, 40000-start basin jobs), so this file bounds their
work in two documented ways:

- ``_scale_work`` scales the work-size fields of a request down before it is sent (the
  ``SCALED`` table: revolutions, samples, grid sizes, image width, sweep points, job items,
  continuation points, curve seeds):
  only a value inside its schema range is changed, and only to a smaller value inside that range
  (lists are cut only in schema-valid requests), so a schema-valid request stays valid and an
  invalid one stays invalid for the same reason. The full-size requests are timed and checked
  in test_app_simulate.py and test_plots.py;
- the app under test has a compute budget of ``BUDGET_SECONDS`` per request instead of 5 s
  (twice that for the P(1,1,1) part of /v1/boundaries instead of 15 s)
  (``REQUEST_WALL_SECONDS``), the traced-boundary operations (continuation, curves, the
  bifurcation, boundary and existence plots) the same instead of 5 s (3 s for the existence
  plot's curves), and its job store is a temporary SQLite file with one worker, one running
  job and small job limits (413 beyond them). These settings leave the served spec unchanged:
  it is the one of the default Settings (checked below), as committed in openapi/openapi.json.

A case identical to one already sent to a computing (state-free) operation, byte for byte after
scaling (method, path, query, headers but schemathesis' test-case id, body), is checked on the
response to that request instead of computing it again (``_call``): scaling makes many coverage
cases identical (every width, grid or points boundary value becomes the same capped value).
Every check still runs on every case; the job routes are always called.

Why "their documented examples took over 10 minutes" before: in schemathesis v4 the explicit
phase also sends the coverage cases, so "examples only" meant every boundary value at full
size: 10^5 periods, 2000 transient revolutions per time-series run, 2400 px figures, basin maps
at epsilon = 1 (15 s each), and models at delta = 1e6 that kept the finite simulation at tau = 0
until the client's 10 s timeout (the simulate budget was 30 s, the plots' the solver defaults
of 60 s and 600 s).

A job accepted here is then looked up, its results read and cancelled, and each of those
responses is checked against the spec too; the job must still be there after the cancel (no
stored job is lost), and the runner is stopped and the store removed at the end of the module.
"""

from __future__ import annotations

import functools
import json
import re
import shutil
import tempfile
import uuid
from pathlib import Path

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, settings
from schemathesis.checks import CHECKS, load_all_checks
from schemathesis.specs.openapi.checks import positive_data_acceptance

from app.jobs import service
from app.main import create_app
from app import plots_boundaries, service_boundaries, service_continuation
from app import schemas_simulate as simulate_route
from app.settings import Settings
from solver import warmup

load_all_checks()
#: Every registered check (``--checks all``); the stateful ones (use_after_free,
#: ensure_resource_availability) act on the job routes' links when they have a recorder.
ALL_CHECKS = list(CHECKS.get_all())
BUDGET_SECONDS = 1.0
# created by the module fixture, not at import: a run that collects this file but deselects its
# tests leaves nothing behind
STORE = Path(tempfile.gettempdir()) / f"gear-rattle-schemathesis-{uuid.uuid4().hex}"
JOB_SETTINGS = dict(db_path=str(STORE / "jobs.sqlite3"), jobs_workers=1, jobs_max_running=1,
                    jobs_max_items=200, jobs_max_orbit_items=4, jobs_max_queued=1000)
APP = create_app(Settings(**JOB_SETTINGS))
schema = schemathesis.openapi.from_asgi("/openapi.json", APP)

SLOW = r"^/v1/(rattle|report|optimise)"
BOUNDED = r"^/v1/(simulate|jobs|plots)"
# no shrink phase: minimising a failing case through slow operations took minutes; the first
# failing case is reported as found
COMMON = dict(deadline=None, derandomize=True, suppress_health_check=list(HealthCheck),
              database=None, phases=[Phase.explicit, Phase.reuse, Phase.generate])

#: Work-size fields scaled down before sending: {path: {field: largest value sent}}; the
#: nested job specs (`kind` basins, sweep axes, batch items) are scaled by ``_scale_job``.
SCALED = {
    "/v1/simulate": {"periods": 20, "transient_periods": 20, "points": 50},
    "/v1/plots/existence": {"grid": 10, "width": 400},
    "/v1/plots/time-series": {"periods": 3, "transient_periods": 5, "points": 50, "width": 400},
    "/v1/plots/basins": {"n_phi": 2, "n_psi": 2, "periods": 3, "transient_periods": 5,
                         "width": 400},
    "/v1/plots/sweep": {"width": 400},
    "/v1/plots/envelope": {"width": 400},
    "/v1/plots/production": {"width": 400},
    "/v1/continuation": {"points": 20},
    "/v1/plots/bifurcation": {"points": 20, "width": 400},
    "/v1/boundaries/curves": {"seed": 8},
    "/v1/plots/boundaries": {"seed": 8, "width": 400},
    "/v1/jobs": {"n_phi": 2, "n_psi": 2, "periods": 3, "transient_periods": 3, "num": 3,
                 "samples": 3},
}
#: the schema's lower bound of each scaled field (a value below it is left as it is)
LOWEST = {"points": 2, "grid": 10, "width": 400, "n_phi": 1, "n_psi": 1, "transient_periods": 0,
          "num": 1, "samples": 1, "seed": 8}
#: list fields cut to this many entries in schema-valid requests (points of a sweep plot,
#: items of a batch job)
LIST_CAP = {"points": 50, "items": 3}


@pytest.fixture(scope="module", autouse=True)
def _bounded_app():
    """The app under test: a small compute budget; afterwards the job runner stops and the
    temporary store is removed."""
    # compiled kernels first (from numba's cache when there is one): a kernel compiled inside a
    # request (~10 s for the continuation's) was a ReadTimeout of the client's 10 s when this file
    # ran alone on a cold cache
    warmup.warm()
    STORE.mkdir()
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(simulate_route, "REQUEST_WALL_SECONDS", BUDGET_SECONDS)
        # /v1/boundaries' P(1,1,1) budget (15 s) is beyond the client's 10 s read timeout: a
        # degenerate model (zeta one ulp below 1) that spends it was a ReadTimeout on a loaded
        # machine
        mp.setattr(service_boundaries, "REQUEST_WALL_SECONDS", 2 * BUDGET_SECONDS)
        # the traced-boundary operations (continuation, curves and their plots: 5 s; the
        # existence plot's curves: 3 s) get BUDGET_SECONDS too; a job passes its own budget
        # explicitly and keeps it
        for name in ("continuation", "curves"):
            mp.setattr(service_continuation, name,
                       functools.partial(getattr(service_continuation, name),
                                         wall_seconds=BUDGET_SECONDS))
        mp.setattr(plots_boundaries, "existence_curves_data",
                   functools.partial(plots_boundaries.existence_curves_data,
                                     wall_seconds=BUDGET_SECONDS))
        try:
            yield
        finally:
            service.stop(APP)
            shutil.rmtree(STORE, ignore_errors=True)


def _int_in_range(value, field: str) -> bool:
    # JSON Schema counts 11.0 as an integer, and so does the service
    integral = isinstance(value, int) or isinstance(value, float) and value.is_integer()
    return integral and not isinstance(value, bool) and value >= LOWEST.get(field, 1)


def _scale(obj: dict, caps: dict, valid: bool) -> None:
    for field, cap in caps.items():
        value = obj.get(field)
        if _int_in_range(value, field) and value > cap:
            obj[field] = type(value)(max(cap, LOWEST.get(field, 1)))
    for field, cap in LIST_CAP.items():
        value = obj.get(field)
        if valid and isinstance(value, list) and len(value) > cap:
            obj[field] = value[:cap]


def _scale_job(body: dict, caps: dict, valid: bool) -> None:
    _scale(body, caps, valid)
    axes = body.get("axes")
    if isinstance(axes, dict):
        for axis in axes.values():
            if isinstance(axis, dict):
                _scale(axis, caps, valid)
                if valid and isinstance(axis.get("values"), list):
                    axis["values"] = axis["values"][:3]
    for item in body.get("items", []) if isinstance(body.get("items"), list) else []:
        if isinstance(item, dict):
            _scale(item, SCALED["/v1/simulate"], valid)


def _scale_work(case) -> None:
    """Scale the work-size fields of ``case`` down (see the module docstring)."""
    caps = SCALED.get(case.path)
    if caps is None or not isinstance(case.body, dict):
        return
    meta = case.meta
    valid = meta is None or not meta.generation.mode.is_negative
    body = dict(case.body)
    if case.path == "/v1/jobs":
        _scale_job(body, caps, valid)
    else:
        _scale(body, caps, valid)
    case.body = body


def _unequal_columns(case) -> bool:
    body = case.body if isinstance(case.body, dict) else {}
    for key in ("columns", "design_columns"):
        cols = body.get(key)
        if isinstance(cols, dict):
            if len({len(v) for v in cols.values() if isinstance(v, list)}) > 1:
                return True
    return False


def _refused_by_contract(response) -> bool:
    if response.status_code == 413:
        return True
    if response.status_code != 422:
        return False
    try:
        detail = response.json()["detail"]
    except (ValueError, KeyError, TypeError):
        return False
    return bool(detail) and all(d.get("type") == "domain_error" for d in detail)


#: Responses of the pure (computing, state-free) operations by request: {request key: response}.
#: A coverage case that scaling (or the phases themselves) makes identical to one already sent,
#: byte for byte (method, path, query, headers but the test-case id, body), is checked on the
#: response to that identical request instead of computing it again; every check still runs on
#: every case.
_RESPONSES: dict[str, object] = {}
#: what a response depends on beyond the request itself: the job store (job routes, and basin
#: plots read from a job)
_STATEFUL = r"^/v1/jobs"


@pytest.fixture(autouse=True)
def _responses_of_one_operation():
    """Each test item (one operation) starts with no stored response: they are not kept."""
    _RESPONSES.clear()
    yield
    _RESPONSES.clear()


def _request_key(case) -> str | None:
    if re.match(_STATEFUL, case.path) or case.method.upper() != "POST":
        return None
    if isinstance(case.body, dict) and case.body.get("job_id") is not None:
        return None
    kwargs = case.as_transport_kwargs()
    kwargs["headers"] = {k: v for k, v in (kwargs.get("headers") or {}).items()
                         if k.lower() != "x-schemathesis-testcaseid"}
    return json.dumps(kwargs, sort_keys=True, default=repr)


def _call(case):
    key = _request_key(case)
    if key is None:
        return case.call()
    if key not in _RESPONSES:
        _RESPONSES[key] = case.call()
    return _RESPONSES[key]


def _check(case):
    _scale_work(case)
    response = _call(case)
    waive = _unequal_columns(case) or _refused_by_contract(response)
    case.validate_response(response, checks=ALL_CHECKS,
                           excluded_checks=[positive_data_acceptance] if waive else None)
    return response


def _follow_job(response) -> None:
    """An accepted job: look it up, read its results, cancel it; each response conforms, and
    the job is still stored after the cancel."""
    job_id = response.json()["id"]
    ops = {"get": schema["/v1/jobs/{job_id}"]["GET"],
           "results": schema["/v1/jobs/{job_id}/results"]["GET"],
           "cancel": schema["/v1/jobs/{job_id}"]["DELETE"]}
    for name in ("get", "results", "cancel", "get"):
        case = ops[name].Case(path_parameters={"job_id": job_id})
        r = case.call()
        assert r.status_code == 200, (name, r.status_code, r.text[:500])
        case.validate_response(r, checks=ALL_CHECKS)
        if name != "results":
            assert r.json()["id"] == job_id


@schema.exclude(path_regex=SLOW).exclude(path_regex=BOUNDED).parametrize()
@settings(max_examples=40, **COMMON)
def test_fast_operations_conform_to_the_spec(case):
    _check(case)


@schema.include(path_regex=SLOW).parametrize()
@settings(max_examples=3, **{**COMMON, "phases": [Phase.explicit, Phase.generate]})
def test_solver_heavy_operations_conform_to_the_spec(case):
    _check(case)


# 3 generated cases per operation (was 5): the plot operations that continue branches and trace
# curves take seconds each, and at 5 this test alone took 5-7 of CI's 20 minutes
@schema.include(path_regex=r"^/v1/(simulate|plots)").parametrize()
@settings(max_examples=3, **{**COMMON, "phases": [Phase.explicit, Phase.generate]})
def test_simulation_and_plots_conform_to_the_spec(case):
    _check(case)


# The job spec is a oneOf of bundled variants (app/spec.py's generator-friendly rewrite) that
# schemathesis 4 cannot generate from (UnsupportedSchema): the job routes are exercised with their
# explicit examples here and with adversarial bodies by tests/test_hardening.py.
@schema.include(path_regex=r"^/v1/jobs").parametrize()
@settings(max_examples=5, **{**COMMON, "phases": [Phase.explicit]})
def test_jobs_conform_to_the_spec(case):
    response = _check(case)
    if case.method.upper() == "POST" and response.status_code in (200, 202):
        _follow_job(response)


def test_the_spec_under_test_is_the_one_of_the_default_settings():
    """The small budget and job limits of the app under test do not change what it serves."""
    assert APP.openapi() == create_app(Settings()).openapi()
