"""Property-based conformance of the ASGI app to its own OpenAPI spec (schemathesis, v4 API).

Every default check runs on every operation: no 5xx, status codes, content types and bodies
conform to the documented schema, schema-invalid requests are rejected, schema-valid ones
accepted. "Schema-valid ones accepted" is waived only where the contract (api.md) itself says a
schema-valid request is refused and JSON Schema cannot state the rule:

- a 422 whose every entry is a ``domain_error`` (a valid request outside the model's domain,
  e.g. a cross-field rule such as periods + transient_periods, or no orbit to start from);
- a 413 from a size limit the deployment configures (items per job);
- a columnar batch whose columns have unequal lengths (tested in test_app_batch.py).

Runs are derandomised (the same cases every run) and bounded in time: the fast operations get
40 generated examples; rattle, report and optimisation (0.1-5 s a call) 3. Simulation, plots
and jobs are left out here: their schemas admit requests of minutes each (10^5 periods, large
basin maps), and even their documented examples took over 10 minutes in this file, beyond the
CI budget. Their bad-input handling is tested in test_app_simulate.py, test_plots.py and
test_jobs.py; bounding their work in the schema is the open item.
"""

from __future__ import annotations

import schemathesis
from hypothesis import HealthCheck, Phase, settings
from schemathesis.specs.openapi.checks import positive_data_acceptance

from app.main import create_app
from app.settings import Settings

schema = schemathesis.openapi.from_asgi("/openapi.json", create_app(Settings()))
SLOW = r"^/v1/(rattle|report|optimise)"
UNBOUNDED = r"^/v1/(simulate|jobs|plots)"
# no shrink phase: minimising a failing case through slow operations took minutes; the first
# failing case is reported as found
COMMON = dict(deadline=None, derandomize=True, suppress_health_check=list(HealthCheck),
              database=None, phases=[Phase.explicit, Phase.reuse, Phase.generate])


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


def _check(case) -> None:
    response = case.call()
    waive = _unequal_columns(case) or _refused_by_contract(response)
    case.validate_response(response, excluded_checks=[positive_data_acceptance] if waive else None)


@schema.exclude(path_regex=SLOW).exclude(path_regex=UNBOUNDED).parametrize()
@settings(max_examples=40, **COMMON)
def test_fast_operations_conform_to_the_spec(case):
    _check(case)


@schema.include(path_regex=SLOW).parametrize()
@settings(max_examples=3, **{**COMMON, "phases": [Phase.explicit, Phase.generate]})
def test_solver_heavy_operations_conform_to_the_spec(case):
    _check(case)
